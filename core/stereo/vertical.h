#pragma once
// Residual vertical disparity after rectification (METHOD.md §2, §6: a calibration is never
// exact; issue 5 asks for +/- 1 px to be tolerated). It comes from the calibration, so it is one
// smooth field over the image, estimated per pyramid level from the NCC peaks' vertical offsets.
#include <opencv2/core/mat.hpp>

#include "core/stereo/ncc.h"

namespace fabricqa::stereo {

// The band search's samples around each pixel's estimate (CV_32F NCC one column either side of
// the winner and at the estimate, CV_32S winning shift, CV_8U good matches).
struct BandPeakSamples {
  const cv::Mat& rho_minus;
  const cv::Mat& rho_plus;
  const cv::Mat& rho_centre;
  const cv::Mat& best_shift;
  const cv::Mat& good;
};

// Adds to `vertical` (CV_32F, this level's px, y_right - y_left; created as 0 if empty) the
// weighted least-squares quadratic in x and y through the per-pixel 2-D peak offsets, clamped
// to +/- limit. left / warped: this level's left image and the right image resampled along the
// current estimate and `vertical`, with their window stats.
void UpdateVertical(const cv::Mat& left, const WindowStats& ls, const cv::Mat& warped,
                    const WindowStats& ws, const BandPeakSamples& band, double limit, int window_px,
                    cv::Mat& vertical);

// How much better the views correlate with the right view shifted vertically by `vertical`
// than with no vertical shift, the disparity free to follow either way: the difference of the
// mean over good matches of the horizontal NCC peak (the Gaussian's height through the shifts
// -1, 0, +1 around `disparity`, capped at 1), on 4 strips of rows spread over the image (1/10
// of them at most). Why: on oblique stripes (a twill) a vertical shift and a horizontal one look
// alike, and UpdateVertical's fit can settle on an offset that is not there (the simulated
// denim, exact calibration: a field of -0.25 px on average and 0.06 mm of height bias); the
// gain is -0.0005 .. 0 for it at the half- and full-resolution levels (up to +0.008 at the
// quarter-resolution one, from the aliased twill: so every level is checked), and +0.03 / +0.13
// for a real offset (a plane shifted by 1 px, at its two levels).
// left / right: this level's views; disparity, vertical (CV_32F, not empty), good: on its grid.
double VerticalFieldGain(const cv::Mat& left, const cv::Mat& right, const cv::Mat& disparity,
                         const cv::Mat& vertical, const cv::Mat& good, int window_px);

}  // namespace fabricqa::stereo
