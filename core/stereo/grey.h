#pragma once
// Grey images for matching. NCC is blind to gain and offset, so what matters is that the
// conversion keeps the fabric's texture: colour pairs are projected on the first principal
// component of the left image's colours (a red print on a green ground keeps its contrast,
// where luminance may nearly cancel it), the same projection for both views, and the result
// stays float (16-bit and dark images keep their fine grey levels; nothing is re-quantized).
#include <utility>

#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

// left, right: CV_8U / CV_16U / CV_32F, 1 or 3 channels, same type. Returns CV_32F images on a
// 0..255 scale, offset so that the left image has zero mean.
std::pair<cv::Mat, cv::Mat> MatchingGrey(const cv::Mat& left, const cv::Mat& right);

}  // namespace fabricqa::stereo
