#pragma once
// The disparity map as a uniform bicubic B-spline with one control vertex per pixel
// (METHOD.md §3): D = W conv B, B = (1/36)[1 4 1; 4 16 4; 1 4 1]. Boundaries are mirrored
// without repeating the edge sample (w[-1] = w[1]), the convention of the IIR prefilter.
#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

// D = W conv B.
void BsplineEvaluate(const cv::Mat& control, cv::Mat& disparity);
// Inverts D = W conv B in place: the recursive cubic B-spline prefilter (pole sqrt(3) - 2)
// along rows, then along columns.
void BsplinePrefilter(cv::Mat& values);
// Control vertices of the same spline on a grid twice as fine (cubic subdivision,
// w[2i] = (w[i-1] + 6 w[i] + w[i+1]) / 8, w[2i+1] = (w[i] + w[i+1]) / 2, per axis), cropped to
// fine_size (pyrDown rounds odd sizes up). Values are not rescaled.
cv::Mat BsplineSubdivide(const cv::Mat& control, cv::Size fine_size);
// The spline evaluated on the fine grid, values times `scale`: BsplineEvaluate of
// scale * BsplineSubdivide(control, fine_size) (the same border rules), in two passes over the
// fine grid's worth of pixels instead of five (the step between pyramid levels).
cv::Mat BsplineUpsample(const cv::Mat& control, cv::Size fine_size, float scale);

}  // namespace fabricqa::stereo
