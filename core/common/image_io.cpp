#include "core/common/image_io.h"

#include <filesystem>
#include <future>

#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"

namespace fabricqa {

cv::Mat ReadImage(const std::string& path, int flags) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    ThrowBadInput("image '" + path + "' does not exist or is not a file");
  }
  cv::Mat image;
  try {
    image = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    ThrowBadInput("cannot decode image '" + path + "': " + e.what());
  }
  if (image.empty()) {
    ThrowBadInput("cannot decode image '" + path + "': corrupt or not a supported image format");
  }
  return image;
}

std::pair<cv::Mat, cv::Mat> ReadImagePair(const std::string& left_path, const std::string& right_path, int flags) {
  std::future<cv::Mat> right = std::async(std::launch::async, [&] { return ReadImage(right_path, flags); });
  cv::Mat left;
  try {
    left = ReadImage(left_path, flags);
  } catch (...) {
    right.wait();
    throw;
  }
  return {std::move(left), right.get()};
}

}  // namespace fabricqa
