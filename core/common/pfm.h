#pragma once
// Portable float maps as Middlebury writes them: "Pf" (1 channel) or "PF" (3 channels),
// "width height", a scale whose sign gives the byte order (negative = little-endian), then the
// rows bottom-to-top.
#include <string>

#include <opencv2/core/mat.hpp>

namespace fabricqa {

// image: CV_32FC1 or CV_32FC3 (channel order as stored, e.g. X Y Z). Written atomically.
void WritePfm(const std::string& path, const cv::Mat& image);
// Returns CV_32FC1 or CV_32FC3. Throws Error(kBadInput) naming the file and the defect.
cv::Mat ReadPfm(const std::string& path);

}  // namespace fabricqa
