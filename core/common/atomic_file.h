#pragma once
// Files are never left looking complete when they are not: everything is written to a temporary
// name in the same directory, flushed to disk, then renamed over the final name.
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace fabricqa {

// Throws Error(kBadInput) naming the path and the OS reason (disk full, read-only, ...).
void WriteFileAtomically(const std::string& path, std::string_view bytes);
// The file is the pieces one after the other, written straight from where they are (writev):
// large maps (a full-resolution xyz_left.pfm is 121 MB) need no file-sized copy first.
void WriteFileAtomically(const std::string& path, const std::vector<std::string_view>& pieces);
// PNG / JPEG / TIFF by extension, through OpenCV's encoders.
void WriteImageAtomically(const std::string& path, const cv::Mat& image);
std::string ReadFileBytes(const std::string& path);

}  // namespace fabricqa
