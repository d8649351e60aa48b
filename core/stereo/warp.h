#pragma once
// Resampling of the right image along the current disparity, so NCC can be evaluated at
// fractional disparities.
#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

// out(x, y) = right(x - disparity(x, y), y + vertical(x, y)) by cubic convolution
// (Catmull-Rom), edges replicated. `vertical` may be empty (no vertical offset: a 4-tap
// horizontal filter). Exact at any fractional position, unlike cv::remap's 1/32 px tables.
void WarpRight(const cv::Mat& right, const cv::Mat& disparity, const cv::Mat& vertical,
               cv::Mat& out);

// One row y of WarpRight (disparity_row: that row of the disparity, right.cols floats) into
// out_row, for passes that consume the resampled image row by row instead of holding all of it.
void WarpRightRow(const cv::Mat& right, const float* disparity_row, const cv::Mat& vertical, int y,
                  float* out_row);

}  // namespace fabricqa::stereo
