#pragma once
// Parameters of the wrinkle measurement (METHOD.md §4), all in physical units so that a height
// map of any grid spacing is measured the same way.
#include "core/common/option_set.h"

namespace fabricqa {

// METHOD.md's k = 5 is in grey levels of a 0..255 range image. We take the reference range image
// to span 25.5 mm of depth, i.e. 0.1 mm per grey level (the rig's depth resolution, a tenth of a
// millimetre), so k = 5 grey levels = 0.5 mm.
inline constexpr double kReferenceDepthRangeMm = 25.5;
inline constexpr double kReferenceGreyLevels = 255.0;
inline constexpr double kMmPerGreyLevel = kReferenceDepthRangeMm / kReferenceGreyLevels;

// The thesis does not state the range image's resolution. Its 3 x 3 operators, 10 diffusion
// iterations and 16-pixel pruning only make sense at wrinkle scale, not at yarn scale, so the
// detection runs on an analysis grid of this reference spacing (a 254 mm specimen becomes a
// ~508 px range image, the size of the thesis' figures); 16 px there are 4 mm^2.
inline constexpr double kReferenceAnalysisSpacingMm = 0.5;
inline constexpr double kReferencePruneAreaPx = 16.0;

struct WrinkleOptions {
  // Grid on which ridges and valleys are detected; finer height maps are area-averaged to it
  // (which also removes yarn texture), coarser ones are used as they are.
  double analysis_spacing_mm = kReferenceAnalysisSpacingMm;
  // Gaussian (sigma) applied before area-averaging to the analysis grid: yarn relief (periods
  // of 0.6..1.6 mm) would otherwise alias into the grid and pass for noise or texture ridges.
  double texture_filter_mm = 0.5;
  int diffusion_iterations = 10;
  double diffusion_k_mm = 5.0 * kMmPerGreyLevel;
  double hysteresis_low_fraction = 0.15;
  double hysteresis_high_fraction = 0.30;
  // The fractions apply to max(mean gradient, this floor) (slope, mm per mm): on a nearly smooth
  // specimen the mean gradient is the noise's, not the wrinkles'.
  double mean_gradient_floor = 0.2;
  double min_component_area_mm2 =
      kReferencePruneAreaPx * kReferenceAnalysisSpacingMm * kReferenceAnalysisSpacingMm;
  // Transverse profile; must cover a wrinkle's full width at its base (14 mm: the widest
  // wrinkles of the simulator's SA-1-like specimens).
  double profile_length_mm = 14.0;
  // Each profile is the mean of parallel profiles spread over this length along the wrinkle:
  // that averages the yarn relief out without blunting the crest across the wrinkle.
  double profile_averaging_mm = 4.0;
  int profile_samples = 20;
  // A ridge (valley) pixel must stand above (below) the surface on BOTH sides, at distances up to
  // half the profile length, by at least this much and by noise_factor times the local noise.
  // This is what keeps flat areas, whose gradient also vanishes, out of the wrinkle map.
  double min_prominence_mm = 0.05;
  // Also test for a crest across the principal directions of the local Hessian, not only across
  // the structure tensor's direction (which follows the stronger of two crossing wrinkles).
  bool hessian_directions = true;
  double noise_factor = 4.0;
  // ...and a ridge (valley) must stand above (below) the fabric level, taken as the median of
  // blocks of baseline_block_mm, by at least min_level_fraction of that prominence: the crest
  // between two close parallel valleys stands above both of them but not above the fabric, so it
  // is no ridge (likewise the trough between two ridges). 0 switches the test off.
  double min_level_fraction = 0.25;
  double baseline_block_mm = 20.0;
  // Profiles are read from the full-resolution map smoothed by this Gaussian (sigma) so that
  // stereo noise does not inflate max - min.
  double profile_smoothing_mm = 0.15;
  // Traced polylines of one type are joined where an end meets another end (or a junction)
  // within link_gap_mm and both continue each other within link_angle_deg: a wrinkle is not two
  // because its crest dips below the thresholds for a millimetre or another wrinkle crosses it.
  double link_gap_mm = 3.0;
  // Branches shorter than this between a junction and a free end are dropped: the forks a
  // wrinkle's tapered tip leaves in the wrinkle map, not wrinkles.
  double min_spur_mm = 4.0;
  double link_angle_deg = 30.0;
  // Subtract the least-squares plane first: a tilted specimen is not a wrinkle.
  bool remove_tilt = true;

  void Check() const;
  void Describe(OptionSet& set);
};

}  // namespace fabricqa
