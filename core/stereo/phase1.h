#pragma once
// Phase 1 of the matcher (METHOD.md §3): discrete NCC block matching with the good-match checks,
// the sub-pixel peak fits, scanline interpolation of the unmatched pixels and the coarse median.
#include <algorithm>

#include <opencv2/core/mat.hpp>

#include "core/stereo/fast_math.h"
#include "core/stereo/match_options.h"
#include "core/stereo/ncc.h"
#include "core/stereo/plane_prior.h"
#include "core/stereo/refine.h"

namespace fabricqa::stereo {

// Fit of a peak sampled at -1, 0, +1 (value at 0 the largest).
struct PeakFit {
  float offset = 0.0f;  // sub-pixel position of the peak relative to the centre sample
  float rho0 = 0.0f;    // Gaussian model height
  float inv_k = 1.0f;   // Gaussian model 1/k
};
// Gaussian rho0 exp(-(t - offset)^2 inv_k) through the three NCC values (the thesis' model).
// The offset is clamped to +/- max_offset samples. Inline and branch-free, with the polynomial
// log / exp: called for nearly every pixel of every level, and loops around it vectorize.
inline PeakFit FitGaussian(float rho_minus, float rho_centre, float rho_plus,
                           float max_offset = 0.5f) {
  constexpr float kFloor = 1e-3f;  // logs of non-positive correlations: a very sharp peak
  const float a = FastLog(std::max(rho_minus, kFloor));
  const float b = FastLog(std::max(rho_centre, kFloor));
  const float c = FastLog(std::max(rho_plus, kFloor));
  const float curv = a - 2.0f * b + c;
  const bool peaked = curv < -1e-6f;  // else a flat top: no curvature to fit
  const float t = std::clamp(0.5f * (a - c) / (peaked ? curv : -1.0f), -max_offset, max_offset);
  PeakFit fit;
  fit.offset = peaked ? t : 0.0f;
  fit.inv_k = peaked ? -0.5f * curv : 1e-3f;
  // Height of the log-parabola at the (clamped) peak; an NCC model never exceeds 1 by much.
  fit.rho0 = peaked ? std::min(FastExp(b + 0.5f * (c - a) * t + 0.5f * curv * t * t), 1.5f)
                    : std::max(rho_centre, kFloor);
  return fit;
}
// Sub-pixel offset of the selected baseline: 0 (integer), parabola through the costs
// (1 - rho)^2, or the Gaussian's centre.
float SubpixelOffset(SubpixelMethod method, float rho_minus, float rho_centre, float rho_plus);

struct Phase1Result {
  cv::Mat disparity;  // CV_32F, sub-pixel at good matches, interpolated elsewhere (dense)
  cv::Mat good;       // CV_8U, 255 = good match (the set M)
  cv::Mat lr_ok;      // CV_8U, 255 = passed the left-right check
  PeakModel model;    // Gaussian model at good matches (rho0 = 0 elsewhere)
  cv::Mat best_rho;   // CV_32F, NCC at the discrete peak
  double good_fraction = 0.0;
};

// Full search over integer disparities [d_lo, d_hi] with fronto-parallel windows; peaks on the
// range ends are not good matches (their neighbours were not measured). With `prior`, each pixel
// searches only the disparities within prior_half_width_px of the plane.
Phase1Result MatchFullRange(const cv::Mat& left, const WindowStats& left_stats,
                            const cv::Mat& right, int d_lo, int d_hi, const MatchOptions& options,
                            SubpixelMethod method, const DisparityPlane* prior = nullptr,
                            double prior_half_width_px = 0.0);

// Linear interpolation along each row between the nearest good matches left and right; row ends
// take the nearest good value; rows without any good match take the nearest row that has one.
// Returns false when there is no good match at all.
bool FillScanlines(cv::Mat& disparity, const cv::Mat& good);

// Median of a float map over size x size windows (quantized through 16-bit steps of the map's
// range, which at the coarse level is far below the refinement's resolution).
void MedianFilterFloat(cv::Mat& disparity, int size);

}  // namespace fabricqa::stereo
