#pragma once
// Every parameter of the stereo matcher (METHOD.md §3) in one struct, with the method's defaults.
#include <string>

#include "core/common/option_set.h"

namespace fabricqa::stereo {

// How the float disparity is obtained. kProposed is the two-phase coarse-to-fine method; the
// others are the thesis' accuracy ladder: full-resolution NCC block matching (phase 1 only) with
// that sub-pixel step.
enum class SubpixelMethod { kProposed, kInteger, kParabola, kGaussian };

SubpixelMethod ParseSubpixelMethod(const std::string& name);  // throws Error(kUsage)
const char* SubpixelMethodName(SubpixelMethod method);

struct MatchOptions {
  // Phase 1: NCC block matching.
  int window_px = 5;              // square NCC window (odd)
  double sigma_t = 1.0;           // minimum grey-level standard deviation in the left window
  double rho_t = 0.6;             // minimum NCC of a good match
  double lr_tolerance_px = 1.0;   // left-right check tolerance (coarse-level pixels)
  int median_px = 21;             // median filter of the coarsest disparity map (odd)
  // Phase 2: regularized B-spline refinement.
  double lambda0 = 10.0;          // smoothness weight
  // Learning rate: METHOD.md gives none. With lambda ~ 2 lambda0 and momentum 0.9 a larger
  // rate turns 15 iterations into a blur several pixels wide (the quartic data term cannot
  // hold edges); 0.002 smooths noise over about a pixel per level.
  double beta = 0.002;
  double alpha = 0.9;             // momentum constant (0..1)
  int iterations_per_level = 15;
  // Pyramid.
  int pyramid_levels = 5;         // upper bound; small images use fewer (coarsest >= min_coarse_px)
  int min_coarse_px = 48;         // smallest side of the coarsest level
  int band_px = 4;                // finer levels search +/- band_px around the upsampled estimate
  // Beyond the thesis: the data term is re-fitted at fractional disparities around the refined
  // estimate (right image resampled at d and d +/- refit_step_px), then refined again (not at a
  // level followed by a narrow-fit level, which samples the peak again anyway).
  int refits_per_level = 1;
  // Beyond the thesis, for speed: levels with more pixels than this skip phase 2 and only fit the
  // correlation peak next to the upsampled estimate (core/stereo/narrow_fit.h).
  double phase2_max_pixels = 3e6;
  double refit_step_px = 0.25;
  // Beyond the thesis: at a narrow-fit level the peak is fitted a second time on both views with
  // their local contrast equalized (core/stereo/contrast_normalize.h). NCC weighs each pixel by
  // its squared gradient, so where a window's contrast sits on a few pixels (denim: the weft's
  // edges on the ridges' lower flanks) the plain fit reads their disparity. Where both fits find
  // the peak the disparity is blended, the normalized fit weighted by normalized_fit_weight where
  // the window's contrast is carried by normalized_fit_full_share of its pixels or fewer, by 0
  // where it is spread evenly (the plain fit is the less noisy one there), linear between
  // (NarrowFitPair::left_energy); where only the normalized fit finds it, that one. 0 = off.
  double normalized_fit_weight = 1.0;
  double normalized_fit_full_share = 0.5;  // effective share of the window's pixels (0..1)
  int normalized_fit_window_px = 3;        // box of the local mean and contrast (odd)
  double normalized_fit_floor_grey = 2.0;  // contrast below this is not amplified (grey levels)
  std::string method = "proposed";
  // Beyond the thesis.
  double vertical_search_px = 1.0;  // residual vertical disparity tolerated (full-res px); 0 = off
  // Keep each level's estimated vertical field only if the views correlate better with it than
  // without (core/stereo/vertical.h: on a twill the fit can find an offset that is not there).
  bool vertical_check = true;
  double vertical_min_gain = 0.002;  // ... by more than this mean NCC
  int support_radius_px = 8;        // a pixel is valid only with a good match this close (full res)
  double min_valid_fraction = 0.01; // below this the pair has no usable texture (measurement error)
  int threads = 0;                  // 0 = all cores
  // Beyond the thesis: the flat set-up prior (core/stereo/plane_prior.h). > 0: the disparity
  // stays within +/- this many full-resolution px of one plane fitted robustly to the coarse
  // matches (a specimen on a table). 0 = off (the thesis; scenes that are not a flat set-up).
  // ReconstructOptions sets it from max_relief_mm.
  double plane_relief_px = 0.0;
  // Beyond the thesis: a textured window (std > sigma_t) outside the good matches whose NCC at
  // the final disparity is below this is invalid. -1 = off.
  double verify_rho_t = 0.5;
  // ... on images of at least this many pixels: below (quarter scale of the reference rig) the
  // weaves alias and even right estimates correlate weakly (measured: valid 0.94 -> 0.64).
  double verify_min_pixels = 2e6;
  // Beyond the thesis, for scenes with depth edges and thin objects (core/stereo/cost_filter.h):
  // > 0 = the full-resolution estimate comes from the whole range searched at full resolution,
  // each disparity's NCC filtered by a guided filter of this radius steered by the left image
  // (edge-aware cost-volume filtering), with a left-right check. 0 = off (the thesis' coarse to
  // fine estimate: a fabric specimen is one smooth layer).
  int cost_filter_radius_px = 0;
  double cost_filter_eps = 100.0;     // the guided filter's regularization (grey levels^2)
  int cost_filter_refine_passes = 2;  // sub-pixel passes along the estimate (resampled right view)
  // Cross-scale aggregation (core/stereo/cross_scale.h): the similarity is filtered at this many
  // coarser scales too (each half the last) and the scales blended, tied to each other with the
  // strength cost_filter_scale_lambda (Zhang et al., CVPR 2014). 0 = the full resolution only.
  int cost_filter_scales = 4;
  double cost_filter_scale_lambda = 4.0;
  // ... but the full-resolution winner is kept where its filtered similarity (1 = identical)
  // beats its similarity at the cross-scale winner by more than this: a thin object the coarse
  // scales do not resolve.
  double cost_filter_fine_margin = 0.02;
  // The similarity that is filtered: "ad_gradient" (Hosni et al.'s per-pixel cost,
  // core/stereo/pixel_cost.h) or "ncc" (the thesis' window NCC, which loses thin objects).
  std::string cost_filter_cost = "ad_gradient";
  // Then a joint weighted median of the estimate, guided by the left image, over this radius
  // (core/stereo/weighted_median.h; 0 = none).
  int cost_filter_median_radius_px = 9;
  // Then, > 0: a plane per colour region of at least this area (px), grouped into layers, and
  // the estimates on their layer's plane take its value (core/stereo/segment_planes.h); 0 = off.
  int cost_filter_segment_min_area_px = 0;
  double cost_filter_plane_inlier_px = 0.5;  // an estimate this close to a plane supports it (px)

  SubpixelMethod subpixel_method() const { return ParseSubpixelMethod(method); }
  void Check() const;
  void Describe(OptionSet& set);
};

}  // namespace fabricqa::stereo
