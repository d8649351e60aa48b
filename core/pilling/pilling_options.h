#pragma once
// Every parameter of the pilling measurement (METHOD.md §5), in physical units. docs/pilling.md
// explains how each one enters the formulas.
#include <string>

#include "core/common/option_set.h"
#include "core/pilling/bspline_leveling.h"

namespace fabricqa {

struct PillingOptions {
  LevelingOptions leveling;

  // The analysed region: the valid area shrunk by this margin, because the specimen's rim (edge
  // taper, frayed cut edge, reconstruction fringe) is neither fabric level nor pill.
  double edge_margin_mm = 3.0;

  // Yarn texture: "spectral" removes the periodic yarn relief (yarn_texture.h) before the pill
  // map and the pill heights; "none" thresholds the leveled surface itself, as the thesis did.
  std::string texture_removal = "spectral";
  double texture_max_period_mm = 6.0;
  double texture_peak_ratio = 12.0;

  // Reference plane. "auto": the yarn texture's upward extent mirrored from its lower tail,
  // which pills (all above the fabric) do not contaminate:
  //   z_ref = median + reference_factor * (median - P_low),  P_low = reference_tail_percent
  // With the yarn relief removed, the plane is at the relief's crests (its 99.9th percentile)
  // above the median, and at least the mirrored rule applied to what remains (noise).
  // "fixed": z_ref = leveled mean + reference_offset_mm.
  std::string reference_mode = "auto";
  double reference_offset_mm = 0.15;
  double reference_tail_percent = 0.5;
  double reference_factor = 1.1;
  double min_reference_offset_mm = 0.03;   // floor of the auto plane above the median (surfaces without relief)
  double min_relief_mm = 0.005;            // below this the texture counts as "no relief"

  // Clusters and the pill / fuzz separation (thesis §5.2: by height and size).
  double min_cluster_area_mm2 = 0.05;      // smaller blobs above the plane are noise
  // Cluster areas with the rim samples counted by the share above the plane (linear height
  // change across a sample) instead of whole samples; docs/pilling.md §4.
  bool subsample_area = true;
  double pill_min_height_mm = 0.25;        // peak above the fabric level
  double pill_min_area_mm2 = 0.1;          // projected area above the reference plane
  int peak_smoothing_px = 1;               // box radius locating the peak; quadratic-fit radius
  // A cluster is split at a saddle when the lower peak stands at least this high above it: two
  // pills joined by a fuzz patch are two pills. Above what the yarn relief leaves on the
  // de-textured surface (<= 0.035 mm near the region's edge) and below a pill over the patch it
  // stands on (pill_min_height_mm less a patch of up to 0.12 mm); docs/pilling.md §5.
  double split_prominence_mm = 0.1;
  // A pill's area is its dome's footprint above the local level of what it stands on (a fuzz
  // patch), the patch's part above the plane being fuzz; off: the cluster above the plane.
  bool pill_on_patch_base = true;

  // Heights at which the bearing ratio tp and the material ratio Smr(c) are taken, above the
  // leveled mean.
  double bearing_height_mm = 0.15;
  double smr_height_mm = 0.3;

  double overlay_grid_mm = 2.0;            // leveling-surface grid spacing in the overlay
  double min_extent_mm = 10.0;             // smaller maps cannot be leveled meaningfully

  void Check() const;
  void Describe(OptionSet& set);
};

}  // namespace fabricqa
