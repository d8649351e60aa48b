#include "core/stereo/match_options.h"

#include "core/common/error.h"

namespace fabricqa::stereo {

SubpixelMethod ParseSubpixelMethod(const std::string& name) {
  if (name == "proposed") return SubpixelMethod::kProposed;
  if (name == "integer") return SubpixelMethod::kInteger;
  if (name == "parabola") return SubpixelMethod::kParabola;
  if (name == "gaussian") return SubpixelMethod::kGaussian;
  ThrowUsage("option '--method' must be one of proposed, integer, parabola, gaussian, got '" +
             name + "'");
}

const char* SubpixelMethodName(SubpixelMethod method) {
  switch (method) {
    case SubpixelMethod::kProposed: return "proposed";
    case SubpixelMethod::kInteger: return "integer";
    case SubpixelMethod::kParabola: return "parabola";
    case SubpixelMethod::kGaussian: return "gaussian";
  }
  return "?";
}

void MatchOptions::Check() const {
  CheckOption(window_px >= 3 && window_px <= 31 && window_px % 2 == 1, "window_px",
              "an odd number in [3, 31]");
  CheckOption(sigma_t >= 0.0, "sigma_t", ">= 0 (grey levels)");
  CheckOption(rho_t > -1.0 && rho_t < 1.0, "rho_t", "in (-1, 1)");
  CheckOption(lr_tolerance_px >= 0.0, "lr_tolerance_px", ">= 0");
  CheckOption(median_px >= 1 && median_px <= 63 && median_px % 2 == 1, "median_px",
              "an odd number in [1, 63] (1 = off)");
  CheckOption(lambda0 >= 0.0, "lambda0", ">= 0");
  CheckOption(beta > 0.0 && beta <= 0.2, "beta", "in (0, 0.2] (larger diverges)");
  CheckOption(alpha >= 0.0 && alpha < 1.0, "alpha", "in [0, 1)");
  CheckOption(iterations_per_level >= 0 && iterations_per_level <= 1000, "iterations_per_level",
              "in [0, 1000]");
  CheckOption(pyramid_levels >= 1 && pyramid_levels <= 8, "pyramid_levels", "in [1, 8]");
  CheckOption(min_coarse_px >= 16, "min_coarse_px", ">= 16");
  CheckOption(band_px >= 1 && band_px <= 8, "band_px", "in [1, 8]");
  CheckOption(refits_per_level >= 0 && refits_per_level <= 10, "refits_per_level", "in [0, 10]");
  CheckOption(refit_step_px > 0.0 && refit_step_px <= 1.0, "refit_step_px", "in (0, 1]");
  ParseSubpixelMethod(method);
  CheckOption(vertical_min_gain >= 0.0 && vertical_min_gain < 1.0, "vertical_min_gain", "in [0, 1) (NCC)");
  CheckOption(vertical_search_px >= 0.0 && vertical_search_px <= 4.0, "vertical_search_px",
              "in [0, 4]");
  CheckOption(support_radius_px >= 0, "support_radius_px", ">= 0");
  CheckOption(min_valid_fraction >= 0.0 && min_valid_fraction <= 1.0, "min_valid_fraction",
              "in [0, 1]");
  CheckOption(threads >= 0, "threads", ">= 0 (0 = all cores)");
  CheckOption(plane_relief_px >= 0.0, "plane_relief_px", ">= 0 (0 = off)");
  CheckOption(phase2_max_pixels >= 0.0, "phase2_max_pixels", ">= 0");
  CheckOption(verify_min_pixels >= 0.0, "verify_min_pixels", ">= 0");
  CheckOption(normalized_fit_weight >= 0.0 && normalized_fit_weight <= 1.0, "normalized_fit_weight",
              "in [0, 1] (0 = off)");
  CheckOption(normalized_fit_full_share >= 0.0 && normalized_fit_full_share < 1.0,
              "normalized_fit_full_share", "in [0, 1)");
  CheckOption(normalized_fit_window_px >= 3 && normalized_fit_window_px <= 31 &&
                  normalized_fit_window_px % 2 == 1,
              "normalized_fit_window_px", "odd, in [3, 31]");
  CheckOption(normalized_fit_floor_grey > 0.0, "normalized_fit_floor_grey", "> 0 (grey levels)");
  CheckOption(cost_filter_radius_px >= 0 && cost_filter_radius_px <= 64, "cost_filter_radius_px",
              "in [0, 64] (0 = off)");
  CheckOption(cost_filter_eps > 0.0, "cost_filter_eps", "> 0 (grey levels squared)");
  CheckOption(cost_filter_refine_passes >= 0 && cost_filter_refine_passes <= 10,
              "cost_filter_refine_passes", "in [0, 10]");
  CheckOption(cost_filter_scales >= 0 && cost_filter_scales <= 8, "cost_filter_scales",
              "in [0, 8] (0 = full resolution only)");
  CheckOption(cost_filter_scale_lambda >= 0.0, "cost_filter_scale_lambda", ">= 0");
  CheckOption(cost_filter_fine_margin >= 0.0, "cost_filter_fine_margin", ">= 0 (similarity)");
  CheckOption(cost_filter_cost == "ad_gradient" || cost_filter_cost == "ncc", "cost_filter_cost",
              "\"ad_gradient\" or \"ncc\"");
  CheckOption(cost_filter_median_radius_px >= 0 && cost_filter_median_radius_px <= 32,
              "cost_filter_median_radius_px", "in [0, 32] (0 = off)");
  CheckOption(cost_filter_segment_min_area_px >= 0, "cost_filter_segment_min_area_px",
              ">= 0 (px; 0 = off)");
  CheckOption(cost_filter_plane_inlier_px > 0.0, "cost_filter_plane_inlier_px", "> 0 (px)");
  CheckOption(verify_rho_t >= -1.0 && verify_rho_t < 1.0, "verify_rho_t", "in [-1, 1) (-1 = off)");
}

void MatchOptions::Describe(OptionSet& set) {
  set.Add("window_px", &window_px, "NCC window size (odd)", 3, 31);
  set.Add("sigma_t", &sigma_t, "minimum grey-level std deviation in the left window", 0.0, 255.0);
  set.Add("rho_t", &rho_t, "minimum NCC of a good match", -0.99, 0.99);
  set.Add("lr_tolerance_px", &lr_tolerance_px, "left-right check tolerance (coarse px)", 0.0, 16.0);
  set.Add("median_px", &median_px, "median filter size at the coarsest level (odd, 1 = off)", 1, 63);
  set.Add("lambda0", &lambda0, "smoothness weight of the refinement", 0.0, 1000.0);
  set.Add("beta", &beta, "gradient-descent learning rate", 1e-6, 0.2);
  set.Add("alpha", &alpha, "gradient-descent momentum", 0.0, 0.999);
  set.Add("iterations_per_level", &iterations_per_level, "refinement iterations per level", 0, 1000);
  set.Add("pyramid_levels", &pyramid_levels, "pyramid levels (upper bound)", 1, 8);
  set.Add("min_coarse_px", &min_coarse_px, "smallest image side at the coarsest level", 16, 4096);
  set.Add("band_px", &band_px, "search band around the upsampled estimate at finer levels", 1, 8);
  set.Add("refits_per_level", &refits_per_level,
          "re-fits of the data term at fractional disparity per level", 0, 10);
  set.Add("refit_step_px", &refit_step_px, "sample spacing of the fractional re-fit", 0.05, 1.0);
  set.Add("method", &method, "disparity method", {"proposed", "integer", "parabola", "gaussian"});
  set.Add("vertical_search_px", &vertical_search_px,
          "residual vertical disparity tolerated after rectification (0 = off)", 0.0, 4.0);
  set.Add("vertical_check", &vertical_check,
          "keep the estimated vertical disparity only where it makes the views correlate better");
  set.Add("vertical_min_gain", &vertical_min_gain,
          "vertical_check: the gain in mean NCC the vertical disparity must bring", 0.0, 1.0);
  set.Add("support_radius_px", &support_radius_px,
          "invalid unless a good match lies this close (px)", 0, 1000);
  set.Add("min_valid_fraction", &min_valid_fraction,
          "fail with 'no texture' below this valid fraction", 0.0, 1.0);
  set.Add("threads", &threads, "worker threads (0 = all cores)", 0, 256);
  set.Add("plane_relief_px", &plane_relief_px,
          "keep the disparity within this of a plane fitted to the coarse matches (px, 0 = off)", 0.0, 10000.0);
  set.Add("phase2_max_pixels", &phase2_max_pixels,
          "levels larger than this (pixels) skip phase 2 and fit the peak next to the coarser estimate", 0.0, 1e300);
  set.Add("verify_min_pixels", &verify_min_pixels, "verify only images of at least this many pixels", 0.0, 1e300);
  set.Add("normalized_fit_weight", &normalized_fit_weight,
          "narrow-fit levels: largest weight of a second peak fit on contrast-normalized views (0 = off)", 0.0, 1.0);
  set.Add("normalized_fit_full_share", &normalized_fit_full_share,
          "the normalized fit has its full weight where the window's contrast sits on this share of "
          "its pixels or fewer, none where it is even", 0.0, 0.99);
  set.Add("normalized_fit_window_px", &normalized_fit_window_px,
          "box of the local contrast normalization (odd, px)", 3, 31);
  set.Add("normalized_fit_floor_grey", &normalized_fit_floor_grey,
          "local contrast below this is not amplified by the normalization (grey levels)", 1e-3, 255.0);
  set.Add("verify_rho_t", &verify_rho_t,
          "textured pixels whose NCC at the final disparity is below this are invalid (-1 = off)", -1.0, 0.99);
  set.Add("cost_filter_radius_px", &cost_filter_radius_px,
          "scenes with depth edges: search the whole range at full resolution with the cost "
          "(cost_filter_cost) filtered edge-aware (guided filter radius, px; 0 = off, the coarse-to-fine "
          "method)", 0, 64);
  set.Add("cost_filter_eps", &cost_filter_eps,
          "guided filter regularization of the cost filter (grey levels squared)", 1e-6, 1e9);
  set.Add("cost_filter_refine_passes", &cost_filter_refine_passes,
          "sub-pixel passes of the cost filter along its estimate", 0, 10);
  set.Add("cost_filter_scales", &cost_filter_scales,
          "cost filter: coarser scales (each half the last) whose filtered cost is blended in (0 = off)",
          0, 8);
  set.Add("cost_filter_scale_lambda", &cost_filter_scale_lambda,
          "cost filter: how strongly each scale's cost is tied to its neighbours' (0 = the finest only)",
          0.0, 1000.0);
  set.Add("cost_filter_fine_margin", &cost_filter_fine_margin,
          "cost filter: the full-resolution winner is kept where it beats the cross-scale winner's "
          "similarity by more than this", 0.0, 1.0);
  set.Add("cost_filter_cost", &cost_filter_cost,
          "similarity the cost filter filters: per-pixel colour + gradient difference, or window NCC",
          {"ad_gradient", "ncc"});
  set.Add("cost_filter_median_radius_px", &cost_filter_median_radius_px,
          "radius of the cost filter's weighted median of its estimate (px, 0 = off)", 0, 32);
  set.Add("cost_filter_segment_min_area_px", &cost_filter_segment_min_area_px,
          "cost filter: a disparity plane per colour region of at least this area (px, 0 = off)",
          0, 1000000);
  set.Add("cost_filter_plane_inlier_px", &cost_filter_plane_inlier_px,
          "cost filter: estimates this close to their region's plane take its value (px)", 1e-3, 100.0);
}

}  // namespace fabricqa::stereo
