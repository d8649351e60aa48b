#include "core/wrinkle/wrinkle_options.h"

#include "core/common/error.h"

namespace fabricqa {

void WrinkleOptions::Check() const {
  CheckOption(analysis_spacing_mm > 0 && analysis_spacing_mm <= 5, "analysis_spacing_mm", "in (0, 5] mm");
  CheckOption(texture_filter_mm >= 0 && texture_filter_mm <= 5, "texture_filter_mm", "in [0, 5] mm");
  CheckOption(profile_averaging_mm >= 0 && profile_averaging_mm <= 50, "profile_averaging_mm", "in [0, 50] mm");
  CheckOption(diffusion_iterations >= 0 && diffusion_iterations <= 100, "diffusion_iterations", "in 0..100");
  CheckOption(diffusion_k_mm > 0, "diffusion_k_mm", "positive (mm)");
  CheckOption(hysteresis_low_fraction > 0 && hysteresis_low_fraction < 1, "hysteresis_low_fraction",
              "in (0, 1)");
  CheckOption(hysteresis_high_fraction >= hysteresis_low_fraction && hysteresis_high_fraction < 1,
              "hysteresis_high_fraction", "in [hysteresis_low_fraction, 1)");
  CheckOption(mean_gradient_floor >= 0, "mean_gradient_floor", "non-negative (mm per mm)");
  CheckOption(min_component_area_mm2 >= 0, "min_component_area_mm2", "non-negative (mm^2)");
  CheckOption(profile_length_mm > 0 && profile_length_mm <= 100, "profile_length_mm", "in (0, 100] mm");
  CheckOption(profile_length_mm >= 4 * analysis_spacing_mm, "profile_length_mm",
              "at least 4 analysis grid steps (4 x analysis_spacing_mm)");
  CheckOption(profile_samples >= 3 && profile_samples <= 1000, "profile_samples", "in 3..1000");
  CheckOption(min_prominence_mm >= 0, "min_prominence_mm", "non-negative (mm)");
  CheckOption(noise_factor >= 0, "noise_factor", "non-negative");
  CheckOption(min_level_fraction >= 0 && min_level_fraction <= 1, "min_level_fraction", "in [0, 1]");
  CheckOption(baseline_block_mm >= 2 && baseline_block_mm <= 1000, "baseline_block_mm", "in [2, 1000] mm");
  CheckOption(link_gap_mm >= 0 && link_gap_mm <= 50, "link_gap_mm", "in [0, 50] mm");
  CheckOption(min_spur_mm >= 0 && min_spur_mm <= 50, "min_spur_mm", "in [0, 50] mm");
  CheckOption(link_angle_deg >= 0 && link_angle_deg <= 90, "link_angle_deg", "in [0, 90] deg");
  CheckOption(profile_smoothing_mm >= 0 && profile_smoothing_mm <= 5, "profile_smoothing_mm", "in [0, 5] mm");
}

void WrinkleOptions::Describe(OptionSet& set) {
  set.Add("analysis_spacing_mm", &analysis_spacing_mm,
          "grid spacing of ridge/valley detection; finer maps are area-averaged to it (mm)", 0.01, 5.0);
  set.Add("texture_filter_mm", &texture_filter_mm,
          "Gaussian sigma against yarn relief before area-averaging to the analysis grid (mm)", 0.0, 5.0);
  set.Add("diffusion_iterations", &diffusion_iterations, "anisotropic diffusion iterations", 0, 100);
  set.Add("diffusion_k_mm", &diffusion_k_mm,
          "diffusion edge threshold k (mm; METHOD's 5 grey levels at 0.1 mm per level)", 0.001, 100.0);
  set.Add("hysteresis_low_fraction", &hysteresis_low_fraction,
          "seed threshold as a fraction of the mean gradient magnitude", 0.001, 0.999);
  set.Add("hysteresis_high_fraction", &hysteresis_high_fraction,
          "growth threshold as a fraction of the mean gradient magnitude", 0.001, 0.999);
  set.Add("mean_gradient_floor", &mean_gradient_floor,
          "hysteresis fractions apply to max(mean gradient, this) (mm per mm)", 0.0, 10.0);
  set.Add("min_component_area_mm2", &min_component_area_mm2,
          "ridge/valley components smaller than this are pruned (mm^2; 16 px at 0.5 mm)", 0.0, 1e4);
  set.Add("profile_length_mm", &profile_length_mm,
          "transverse profile length; must cover a wrinkle's width (mm)", 0.1, 100.0);
  set.Add("profile_averaging_mm", &profile_averaging_mm,
          "profiles are averaged over this length along the wrinkle (mm)", 0.0, 50.0);
  set.Add("profile_samples", &profile_samples, "samples of the resampled profile (sharpness)", 3, 1000);
  set.Add("min_prominence_mm", &min_prominence_mm,
          "a ridge/valley must stand out of the surface on both sides by this much (mm)", 0.0, 100.0);
  set.Add("noise_factor", &noise_factor,
          "... and by this many times the local height noise", 0.0, 100.0);
  set.Add("min_level_fraction", &min_level_fraction,
          "a ridge (valley) must stand above (below) the fabric level by this fraction of its prominence "
          "(0: off)", 0.0, 1.0);
  set.Add("hessian_directions", &hessian_directions,
          "also test for a crest across the local Hessian's principal directions (crossing wrinkles)");
  set.Add("link_gap_mm", &link_gap_mm, "join polyline ends of one type closer than this (mm; 0: off)", 0.0, 50.0);
  set.Add("link_angle_deg", &link_angle_deg, "... when their directions agree within this angle (deg)", 0.0, 90.0);
  set.Add("min_spur_mm", &min_spur_mm, "branches from a junction to a free end shorter than this are dropped (mm)",
          0.0, 50.0);
  set.Add("baseline_block_mm", &baseline_block_mm, "block size of the median fabric level (mm)", 2.0, 1000.0);
  set.Add("profile_smoothing_mm", &profile_smoothing_mm,
          "Gaussian sigma applied before reading profiles (mm)", 0.0, 5.0);
  set.Add("remove_tilt", &remove_tilt, "subtract the least-squares plane before measuring");
}

}  // namespace fabricqa
