#pragma once
// The matcher's last pass at full resolution: which estimates are valid, and their confidence.
// One streaming pass over row stripes: the support counts (good matches within the radius) come
// from column counts kept per stripe instead of an image-sized float copy of the good-match mask
// and its box filter (80 MB of fresh memory at 10 Mpx, ~100 ms of first-touch CPU on this VM),
// and the per-pixel rule runs as a vectorizing row kernel.
#include <opencv2/core/mat.hpp>

#include "core/stereo/refine.h"

namespace fabricqa::stereo {

struct ValiditySummary {
  long long valid = 0;
  float min = 0.0f, max = 0.0f;  // disparity range over the valid pixels (0, 0 when none)
};

// A pixel of `disparity` (CV_32F, changed in place) stays valid when it is finite, a good match
// lies within support_radius_px (a (2r + 1)^2 window, zeros outside the image), its partner
// x - d lies in the image, d is within [range_lo, range_hi] and refuted (CV_8U, may be empty)
// is 0 there; others become +inf. confidence (CV_32F): at good matches the Gaussian model at
// d (rho0 exp(-(d - mu)^2 inv_k), clamped to [0, 1]), elsewhere half the share of good matches
// in the window (at most 0.5), 0 where invalid.
ValiditySummary ValidateDisparity(cv::Mat& disparity, const cv::Mat& good, const PeakModel& model,
                                  const cv::Mat& refuted, int support_radius_px, float range_lo,
                                  float range_hi, cv::Mat& confidence);

}  // namespace fabricqa::stereo
