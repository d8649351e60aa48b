#include "core/pilling/pilling_options.h"

#include "core/common/error.h"

namespace fabricqa {

void PillingOptions::Check() const {
  leveling.Check();
  CheckOption(edge_margin_mm >= 0 && edge_margin_mm <= 100, "edge_margin_mm", "in [0, 100] mm");
  CheckOption(texture_removal == "spectral" || texture_removal == "none", "texture_removal", "'spectral' or 'none'");
  CheckOption(texture_max_period_mm > 0 && texture_max_period_mm <= 50, "texture_max_period_mm", "in (0, 50] mm");
  CheckOption(texture_peak_ratio > 1 && texture_peak_ratio <= 1000, "texture_peak_ratio", "in (1, 1000]");
  CheckOption(reference_mode == "auto" || reference_mode == "fixed", "reference_mode", "'auto' or 'fixed'");
  CheckOption(reference_offset_mm >= 0 && reference_offset_mm <= 10, "reference_offset_mm", "in [0, 10] mm");
  CheckOption(reference_tail_percent > 0 && reference_tail_percent < 50, "reference_tail_percent",
              "in (0, 50) percent");
  CheckOption(reference_factor > 0 && reference_factor <= 10, "reference_factor", "in (0, 10]");
  CheckOption(min_reference_offset_mm >= 0 && min_reference_offset_mm <= 5, "min_reference_offset_mm",
              "in [0, 5] mm");
  CheckOption(min_relief_mm >= 0 && min_relief_mm <= 1, "min_relief_mm", "in [0, 1] mm");
  CheckOption(min_cluster_area_mm2 >= 0 && min_cluster_area_mm2 <= 100, "min_cluster_area_mm2",
              "in [0, 100] mm^2");
  CheckOption(pill_min_height_mm >= 0 && pill_min_height_mm <= 20, "pill_min_height_mm", "in [0, 20] mm");
  CheckOption(pill_min_area_mm2 >= 0 && pill_min_area_mm2 <= 1000, "pill_min_area_mm2", "in [0, 1000] mm^2");
  CheckOption(peak_smoothing_px >= 0 && peak_smoothing_px <= 10, "peak_smoothing_px", "in [0, 10]");
  CheckOption(split_prominence_mm > 0 && split_prominence_mm <= 5, "split_prominence_mm", "in (0, 5] mm");
  CheckOption(bearing_height_mm >= -10 && bearing_height_mm <= 10, "bearing_height_mm", "in [-10, 10] mm");
  CheckOption(smr_height_mm >= -10 && smr_height_mm <= 10, "smr_height_mm", "in [-10, 10] mm");
  CheckOption(overlay_grid_mm > 0 && overlay_grid_mm <= 100, "overlay_grid_mm", "in (0, 100] mm");
  CheckOption(min_extent_mm >= 1 && min_extent_mm <= 1000, "min_extent_mm", "in [1, 1000] mm");
}

void PillingOptions::Describe(OptionSet& set) {
  leveling.Describe(set);
  set.Add("edge_margin_mm", &edge_margin_mm, "rim of the valid area left out of the analysis (mm)", 0.0, 100.0);
  set.Add("texture_removal", &texture_removal,
          "spectral: remove the periodic yarn relief before the pill map and heights; none: threshold the leveled surface",
          {"spectral", "none"});
  set.Add("texture_max_period_mm", &texture_max_period_mm, "longest yarn-texture period (mm) removed as texture", 0.1, 50.0);
  set.Add("texture_peak_ratio", &texture_peak_ratio, "spectral peak over local background that counts as yarn texture",
          1.01, 1000.0);
  set.Add("reference_mode", &reference_mode,
          "reference plane: auto (from the yarn texture's height distribution) or fixed (reference_offset_mm)",
          {"auto", "fixed"});
  set.Add("reference_offset_mm", &reference_offset_mm, "fixed mode: reference plane above the leveled mean (mm)",
          0.0, 10.0);
  set.Add("reference_tail_percent", &reference_tail_percent,
          "auto mode: low percentile of the leveled heights whose distance to the median is mirrored", 0.01, 49.0);
  set.Add("reference_factor", &reference_factor, "auto mode: multiple of (median - low percentile) above the median",
          0.01, 10.0);
  set.Add("min_reference_offset_mm", &min_reference_offset_mm, "auto mode: smallest height of the plane above the median of the leveled surface (mm)",
          0.0, 5.0);
  set.Add("min_relief_mm", &min_relief_mm, "texture relief below this is reported as 'no texture relief' (mm)", 0.0, 1.0);
  set.Add("min_cluster_area_mm2", &min_cluster_area_mm2, "clusters above the plane smaller than this are noise (mm^2)",
          0.0, 100.0);
  set.Add("subsample_area", &subsample_area,
          "cluster areas count rim samples by the share above the plane (off: whole samples)");
  set.Add("pill_min_height_mm", &pill_min_height_mm, "a pill's peak is at least this high above the fabric level (mm); "
          "lower clusters are fuzz", 0.0, 20.0);
  set.Add("pill_min_area_mm2", &pill_min_area_mm2, "a pill covers at least this area above the plane (mm^2); "
          "smaller clusters are fuzz", 0.0, 1000.0);
  set.Add("peak_smoothing_px", &peak_smoothing_px, "box radius (samples) smoothing the surface for peak heights", 0, 10);
  set.Add("split_prominence_mm", &split_prominence_mm,
          "a cluster is split at a saddle when the lower peak stands at least this high above it (mm)", 0.001, 5.0);
  set.Add("pill_on_patch_base", &pill_on_patch_base,
          "a pill's area is its dome's footprint above the local level of the fuzz patch it stands on "
          "(off: the whole cluster above the plane)");
  set.Add("bearing_height_mm", &bearing_height_mm, "height above the leveled mean of the bearing ratio tp (mm)", -10.0, 10.0);
  set.Add("smr_height_mm", &smr_height_mm, "height c above the leveled mean of the material ratio Smr(c) (mm)", -10.0, 10.0);
  set.Add("overlay_grid_mm", &overlay_grid_mm, "grid spacing of the leveling surface in the overlay data (mm)", 0.01, 100.0);
  set.Add("min_extent_mm", &min_extent_mm, "smallest width and height of the valid area that is analysed (mm)", 1.0, 1000.0);
}

}  // namespace fabricqa
