#include "core/common/pfm.h"

#include <cstring>
#include <sstream>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {

void WritePfm(const std::string& path, const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_32F || (image.channels() != 1 && image.channels() != 3)) {
    ThrowBadInput("WritePfm('" + path + "'): image must be a non-empty float32 1- or 3-channel map");
  }
  const int channels = image.channels();
  std::string header = std::string(channels == 1 ? "Pf" : "PF") + "\n" +
                       std::to_string(image.cols) + " " + std::to_string(image.rows) + "\n-1.0\n";
  const std::size_t row_bytes = static_cast<std::size_t>(image.cols) * channels * sizeof(float);
  // The rows go out from the image itself, bottom to top (x86 and ARM Linux are little-endian,
  // matching the negative scale): no copy of the whole map.
  std::vector<std::string_view> pieces;
  pieces.reserve(static_cast<std::size_t>(image.rows) + 1);
  pieces.emplace_back(header);
  for (int r = image.rows - 1; r >= 0; --r) pieces.emplace_back(reinterpret_cast<const char*>(image.ptr(r)), row_bytes);
  WriteFileAtomically(path, pieces);
}

cv::Mat ReadPfm(const std::string& path) {
  const std::string bytes = ReadFileBytes(path);
  std::size_t pos = 0;
  auto next_token = [&]() {
    while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    const std::size_t start = pos;
    while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    return bytes.substr(start, pos - start);
  };
  const std::string magic = next_token();
  if (magic != "Pf" && magic != "PF") ThrowBadInput("'" + path + "' is not a PFM file (no Pf/PF header)");
  const int channels = magic == "PF" ? 3 : 1;
  int width = 0, height = 0;
  double scale = 0;
  try {
    width = std::stoi(next_token());
    height = std::stoi(next_token());
    scale = std::stod(next_token());
  } catch (const std::exception&) {
    ThrowBadInput("'" + path + "' has a corrupt PFM header");
  }
  ++pos;  // exactly one whitespace byte separates the header from the data
  if (width <= 0 || height <= 0 || width > 100000 || height > 100000 || scale == 0) {
    ThrowBadInput("'" + path + "' has an invalid PFM size or scale");
  }
  const std::size_t row_bytes = static_cast<std::size_t>(width) * channels * sizeof(float);
  if (bytes.size() < pos + row_bytes * height) {
    ThrowBadInput("'" + path + "' is truncated: PFM data shorter than " + std::to_string(width) +
                  " x " + std::to_string(height));
  }
  cv::Mat image(height, width, channels == 1 ? CV_32FC1 : CV_32FC3);
  const char* in = bytes.data() + pos;
  const bool swap = scale > 0;  // big-endian file on a little-endian machine
  for (int r = height - 1; r >= 0; --r) {
    std::memcpy(image.ptr(r), in, row_bytes);
    if (swap) {
      auto* p = reinterpret_cast<uint8_t*>(image.ptr(r));
      for (std::size_t i = 0; i < row_bytes; i += 4) {
        std::swap(p[i], p[i + 3]);
        std::swap(p[i + 1], p[i + 2]);
      }
    }
    in += row_bytes;
  }
  return image;
}

}  // namespace fabricqa
