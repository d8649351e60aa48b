#pragma once
#include <string>

#include <opencv2/core/mat.hpp>

namespace fabricqa {

// cv::imread with the checks a user needs: missing file, unreadable or corrupt image each give
// Error(kBadInput) naming the file. flags as for cv::imread.
cv::Mat ReadImage(const std::string& path, int flags);

}  // namespace fabricqa
