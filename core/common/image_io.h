#pragma once
#include <string>
#include <utility>

#include <opencv2/core/mat.hpp>

namespace fabricqa {

// cv::imread with the checks a user needs: missing file, unreadable or corrupt image each give
// Error(kBadInput) naming the file. flags as for cv::imread.
cv::Mat ReadImage(const std::string& path, int flags);
// Both images of a pair, decoded on two threads (a full-resolution PNG takes ~0.2 s CPU to
// decode). Throws what ReadImage throws, the left image's error first.
std::pair<cv::Mat, cv::Mat> ReadImagePair(const std::string& left_path, const std::string& right_path, int flags);

}  // namespace fabricqa
