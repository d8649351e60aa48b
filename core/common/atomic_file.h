#pragma once
// Files are never left looking complete when they are not: everything is written to a temporary
// name in the same directory, flushed to disk, then renamed over the final name.
#include <string>
#include <string_view>

#include <opencv2/core/mat.hpp>

namespace fabricqa {

// Throws Error(kBadInput) naming the path and the OS reason (disk full, read-only, ...).
void WriteFileAtomically(const std::string& path, std::string_view bytes);
// PNG / JPEG / TIFF by extension, through OpenCV's encoders.
void WriteImageAtomically(const std::string& path, const cv::Mat& image);
std::string ReadFileBytes(const std::string& path);

}  // namespace fabricqa
