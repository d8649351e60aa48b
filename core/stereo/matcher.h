#pragma once
// The stereo matcher of METHOD.md §3 for an already rectified pair: two-phase (NCC block matching,
// then regularized B-spline refinement), coarse to fine over an image pyramid.
// Deviations from the thesis, each an option of MatchOptions (measured in docs/benchmarks.md):
// - levels above phase2_max_pixels (default 3 Mpx: level 0 of a full-resolution pair) skip
//   phase 2 and fit the NCC peak next to the upsampled estimate (narrow_fit.h) — speed;
// - there, a second peak fit on contrast-normalized views blended in where a window's contrast
//   sits on few pixels (contrast_normalize.h, normalized_fit_*) — albedo that follows the relief;
// - verification: textured pixels outside M that do not correlate at their final disparity are
//   invalid (verify_rho_t, images >= verify_min_pixels);
// - the flat set-up prior (plane_prior.h, plane_relief_px; off here, on in the reconstruction);
// - fractional re-fits of the data term, residual vertical disparity (vertical.h; a field is
//   kept only if the views correlate better with it, vertical_check), support radius;
// - for scenes with depth edges, the cost filter (cost_filter.h, cost_filter_*; off).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/common/error.h"
#include "core/stereo/match_options.h"

namespace fabricqa {
class CancellationToken;
}

namespace fabricqa::stereo {

struct MatchResult {
  // CV_32F, left view, x_right = x_left - d; +inf = invalid: no good match within
  // support_radius_px (untextured, saturated, occluded areas), the right view misses the pixel,
  // or the estimate left the searched range.
  cv::Mat disparity;
  // CV_32F in [0, 1]: at good matches the Gaussian NCC model at the final disparity; elsewhere
  // (interpolated / smoothed pixels) half the share of good matches within support_radius_px;
  // 0 where invalid.
  cv::Mat confidence;
  cv::Mat good_match;          // CV_8U, 255 = good match at full resolution (the set M)
  cv::Mat vertical_disparity;  // CV_32F, y_right - y_left as estimated (0 when not searched)
  double valid_fraction = 0.0;
  double good_fraction = 0.0;
  float min_found = 0.0f, max_found = 0.0f;  // disparity range over valid pixels
  int levels = 1;
  SubpixelMethod method = SubpixelMethod::kProposed;
  std::vector<std::pair<std::string, double>> timings_ms;  // per stage, in order
};

// The measurement could not be made (Error kind kMeasurement); carries the valid fraction.
class MatchFailure : public Error {
 public:
  MatchFailure(const std::string& message, double valid_fraction)
      : Error(ErrorKind::kMeasurement, message), valid_fraction_(valid_fraction) {}
  double valid_fraction() const { return valid_fraction_; }

 private:
  double valid_fraction_;
};

using MatchProgress = std::function<void(double fraction, const std::string& stage)>;

// left, right: rectified pair, same size and type (8/16-bit or float, grey or colour).
// [min_disparity, max_disparity]: search range in full-resolution pixels.
// Throws Error kBadInput (sizes/types differ, empty), kUsage (range or options), MatchFailure
// ("no texture to match ...") and JobCancelled.
MatchResult Match(const cv::Mat& left, const cv::Mat& right, int min_disparity, int max_disparity,
                  const MatchOptions& options = {}, const MatchProgress& progress = {},
                  const CancellationToken* cancel = nullptr);

}  // namespace fabricqa::stereo
