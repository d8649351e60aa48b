#pragma once
// Beyond the thesis, for scenes with depth discontinuities (MatchOptions::cost_filter_radius_px,
// off by default: a fabric specimen is one smooth layer, which the coarse-to-fine B-spline
// method suits). Coarse to fine, a thin object or a depth edge that the coarse levels lost
// cannot come back within the finer levels' +/- band_px, and the B-spline smoothing blurs the
// edges that survive (Middlebury: the lamp arm and the camera of Tsukuba are missing from the
// map even before phase 2). Here the whole range is searched at full resolution instead, with
// each disparity's similarity filtered by a guided filter steered by the left image, in colour
// where it has colour (edge-aware cost-volume filtering, Hosni et al., TPAMI 2013): the filter
// averages the similarity over a large window, but only across pixels of similar colour, so the
// support stops at object edges. The similarity (`cost_filter_cost`) is Hosni et al.'s per-pixel
// truncated colour + gradient difference (core/stereo/pixel_cost.h; the default) or the
// thesis' 5 x 5 NCC, which loses thin objects of little texture. The filter works at the full
// resolution and `cost_filter_scales` coarser scales blended (cross-scale aggregation,
// core/stereo/cross_scale.h), so that regions of little texture wider than the radius get the
// surroundings' support; where the full-resolution volume alone is sure of another winner (by
// `cost_filter_fine_margin`), that winner is kept, which keeps thin objects. Then:
// - sub-pixel: a Gaussian through the filtered similarity at the winner and its neighbours,
//   followed by `cost_filter_refine_passes` passes that resample the right image along that
//   estimate (as the thesis' finer levels do: the window follows slanted surfaces) and fit the
//   filtered NCC again at shifts -1, 0, +1 (with either cost);
// - left-right check on the filtered volume: a pixel whose right-view winner disagrees by more
//   than lr_tolerance_px is occluded (or mismatched) and is returned as not finite;
// - a joint weighted median of the checked estimates (`cost_filter_median_radius_px`, guided by
//   the left image, in colour where it has colour; core/stereo/weighted_median.h), the post-processing of Hosni et al.: it
//   removes isolated false winners and the foreground that the windows carry over low-contrast
//   edges.
#include <opencv2/core/mat.hpp>

#include "core/stereo/match_options.h"

namespace fabricqa::stereo {

struct CostFilterResult {
  cv::Mat disparity;  // CV_32F, left view; NaN where the left-right check fails
  cv::Mat rho;        // CV_32F, filtered similarity at the winner (NCC after refine passes)
};

// left_grey, right_grey: the matcher's grey images (CV_32F, 0..255 scale); left_input,
// right_input: the images as given to Match (colour ones are the guide and the per-pixel
// cost's colour). [min_d, max_d]: search range (full-resolution px).
CostFilterResult CostFilterMatch(const cv::Mat& left_grey, const cv::Mat& right_grey,
                                 const cv::Mat& left_input, const cv::Mat& right_input, int min_d,
                                 int max_d, const MatchOptions& options);

}  // namespace fabricqa::stereo
