#include "core/common/image_io.h"

#include <filesystem>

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

}  // namespace fabricqa
