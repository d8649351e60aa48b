#pragma once
// The periodic yarn structure of the leveled surface, estimated in the Fourier domain: woven and
// knitted fabrics repeat on a lattice, so their relief is a set of sharp spectral peaks, while
// pills and fuzz are isolated bumps whose energy spreads over all frequencies. Keeping only the
// peaks' neighbourhoods and transforming back gives the yarn relief; what remains after
// subtracting it is fabric level + fibre clusters + noise. Pill heights and the pill map are
// measured on that remainder, so a pill's height is not raised or lowered by the yarn crest or
// valley it happens to sit on.
#include <opencv2/core.hpp>

namespace fabricqa {

struct YarnTextureOptions {
  double max_period_mm = 6.0;  // longer periods are drape, not yarn
  double peak_ratio = 12.0;    // spectral peak over its local background (amplitude ratio)
  int notch_radius_bins = 3;   // neighbourhood of each peak that belongs to the texture
  int max_peaks = 400;
  // The yarn crests: this percentile of the estimated relief. 99.9 rather than the maximum, which
  // one noisy sample would set; 99.5 put the reference plane below the crests of plain weave and
  // so enlarged every pill's area above it (+4.9 % mean area error, docs/benchmarks.md).
  double crest_percentile = 99.9;
  // The estimate's fall towards the edge corrected by a gain fitted to the data (yarn_texture.cpp):
  // within edge_gain_zone_mm of the region's edge, over edge_gain_window_mm boxes, at most
  // edge_gain_max. fabricqa-bench-pilling: the small pills within ~9 mm of the edge, which the
  // faded relief moved by up to 0.062 mm, come within 0.05 mm; ~20 ms CPU on 2000 x 1400.
  // edge_gain_window_mm 0 switches it off.
  double edge_gain_window_mm = 3.0;
  double edge_gain_zone_mm = 15.0;
  double edge_gain_max = 4.0;
};

struct YarnTexture {
  cv::Mat relief_mm;            // CV_32F, NaN where the input is NaN; empty when no peak was found
  int peaks = 0;                // spectral peaks (conjugate pairs count twice)
  double dominant_period_mm = 0;
  double upper_extent_mm = 0;   // crest_percentile of the relief: the yarn crests
  double rms_mm = 0;
};

// leveled_mm: CV_32F, NaN = outside the analysed region.
YarnTexture EstimateYarnTexture(const cv::Mat& leveled_mm, double spacing_mm, const YarnTextureOptions& options);

}  // namespace fabricqa
