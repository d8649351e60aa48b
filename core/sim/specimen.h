#pragma once
// A procedural fabric specimen with exact ground truth: the surface the simulated rig renders
// and the answer the wrinkle and pilling measurements are benchmarked against.
//
// World frame (mm): the table is the plane h = 0; x to the right and y down as seen from
// above (like the left photo), origin at the specimen centre. Heights h point up, towards the
// cameras. As a right-handed frame this is (x, y, w) with w = -h pointing into the table, the
// convention of HeightMap (core/surface/height_map.h).
//
// Height model, every term documented in docs/simulator.md:
//   h(x, y) = edge_taper * (thickness + lift + drape + tilt + relief + wrinkles + pills + fuzz)
// relief   yarn structure, |relief| <= relief_amplitude_mm (the texture's reference level)
// wrinkles circular-arc ridges/valleys, profile +-A cos(pi d / W)^p, fading over the last
//          quarter of their length at both ends
// pills    non-overlapping bumps H (1 - (r/R)^2)^2, H > relief amplitude
// fuzz     low bumps of the same shape: wide patches (fuzz_level 0) or fine fibre tufts whose
//          coverage rises with the fuzzing level (fuzz_level 1..6)
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/option_set.h"
#include "core/surface/height_map.h"

namespace fabricqa::sim {

// Texture names accepted by SpecimenSpec::texture.
const std::vector<std::string>& TextureNames();

struct SpecimenSpec {
  std::string texture = "plain_weave";  // plain_weave twill knit denim print solid_dark
  double wrinkle_severity = 0;          // 0 smooth .. 1 very wrinkled (AATCC SA-5 .. SA-1)
  double pilling_grade = 5;             // 5 none .. 1 very severe, half grades allowed
  // Cotton Incorporated fuzzing level: 0 = fuzz follows pilling_grade (a few wide, low patches);
  // 1 (fuzz with severe pilling) .. 6 (control) = fine fibre tufts whose coverage rises as the
  // level falls (docs/simulator.md). Pills still come from pilling_grade.
  int fuzz_level = 0;
  double tilt_deg = 0;                  // specimen tilted about its top edge (y = -height/2)
  double drape_mm = 0;                  // peak-to-peak of the smooth low-frequency lift
  cv::Size2d size_mm{254, 170};
  bool yarn_relief = true;  // false: a flat printed plate (the texture's colours, no relief)
  uint64_t seed = 1;  // 64 bits: not in Describe (OptionSet has no 64-bit type); callers bind it

  void Check() const;  // throws Error(kUsage) naming the field
  void Describe(OptionSet& set);
};

struct TruthPill {
  cv::Point2d center_mm;       // world x, y
  double height_mm = 0;        // peak above the local base surface (without relief)
  double radius_mm = 0;        // footprint radius where the bump meets the base surface
  double area_mm2 = 0;         // footprint where the bump rises above the reference level
  // Footprint where the bump rises above the yarn's highest crest (relief_crest_mm): what stands
  // out of the yarn structure, i.e. above the lowest plane that submerges it (METHOD.md §5.2).
  // The relief amplitude of area_mm2 bounds the relief but is not its crest: plain weave's
  // over-under checker peaks at 0.4 of it, twill at 0.87, knit at 0.8.
  double area_above_crest_mm2 = 0;
  double height_above_reference_mm = 0;  // height_mm - relief amplitude
  // The pill's top above the base surface (without relief) with the fuzz it stands on: the
  // highest point of pill + fuzz terms over the pill. Heights are summed, so a pill on a fuzz
  // patch is lifted by the fuzz; its top stands this high above the fabric, which is what a
  // height read from the leveled fabric level (METHOD.md §5.3) measures. height_mm is the bump's
  // own amplitude; both are equal where no fuzz lies under the pill.
  double top_above_base_mm = 0;
};

struct TruthFuzz {
  cv::Point2d center_mm;
  double height_mm = 0;
  double radius_mm = 0;
};

enum class WrinkleType { kRidge, kValley };
const char* WrinkleTypeName(WrinkleType type);

struct TruthWrinkle {
  std::vector<cv::Point2d> polyline_mm;  // crest (ridge) or trough (valley) line, ~1 mm steps
  WrinkleType type = WrinkleType::kRidge;
  double amplitude_mm = 0;     // height (ridge) or depth (valley) at mid-length
  double width_mm = 0;         // full base width: the profile is 0 beyond +-width/2
  double length_mm = 0;        // along the arc
  double profile_exponent = 2; // cos^p profile: 2 smooth wave .. 6 sharp crease
  // Arc geometry (exact): centre, radius, mid angle (rad), half angle (rad).
  cv::Point2d arc_center_mm;
  double arc_radius_mm = 0, arc_mid_rad = 0, arc_half_rad = 0;
};

struct AlbedoCaches;  // per-thread texture caches (specimen_albedo.cpp)

class Specimen {
 public:
  const SpecimenSpec& spec() const { return spec_; }

  // Height above the table (mm) at world (x, y); 0 (the table) outside the specimen.
  double Height(double x_mm, double y_mm) const;
  // The terms of Height without the edge taper, for benchmarks that need them separately.
  double BaseHeight(double x_mm, double y_mm) const;     // thickness + lift + drape + tilt
  double ReliefHeight(double x_mm, double y_mm) const;   // yarn structure
  double WrinkleHeight(double x_mm, double y_mm) const;
  double SingleWrinkleHeight(std::size_t index, double x_mm, double y_mm) const;  // wrinkles()[index]
  double PillHeight(double x_mm, double y_mm) const;     // pills only
  double FuzzHeight(double x_mm, double y_mm) const;
  double EdgeTaper(double x_mm, double y_mm) const;      // 1 inside, 0 at and beyond the edge
  bool Contains(double x_mm, double y_mm) const;

  // RGB reflectance in [0, 1] (channel order R, G, B) at world (x, y); the table outside the
  // specimen. footprint_mm: the size of the area one sample stands for; texture detail finer
  // than that is faded to its mean (analytic prefiltering against aliasing). 0 = full detail.
  cv::Vec3f Albedo(double x_mm, double y_mm, double footprint_mm = 0) const;

  // Height at sample (col, row) = origin + (col, row) * spacing, for the whole grid; equal to
  // Height() at every sample, but computed per term over each feature's support only.
  cv::Mat RasterizeHeight(cv::Point2d origin_mm, double spacing_mm, cv::Size grid) const;

  double relief_amplitude_mm() const { return relief_amplitude_mm_; }  // pills' reference level
  double relief_crest_mm() const { return relief_crest_mm_; }  // the relief's highest point (0 without relief)
  double relief_period_mm() const { return relief_period_mm_; }
  double edge_zone_mm() const { return kEdgeZoneMm; }

  const std::vector<TruthPill>& pills() const { return pills_; }
  const std::vector<TruthFuzz>& fuzz() const { return fuzz_; }
  const std::vector<TruthWrinkle>& wrinkles() const { return wrinkles_; }

  static constexpr double kEdgeZoneMm = 2.0;  // the height ramps up over this rim
  static constexpr double kThicknessMm = 0.4;

 private:
  friend Specimen GenerateSpecimen(const SpecimenSpec& spec);
  double WrinkleTerm(const TruthWrinkle& w, double x, double y) const;
  double Relief(double u, double v) const;  // in texture coordinates

  SpecimenSpec spec_;
  int texture_ = 0;
  double relief_amplitude_mm_ = 0.06, relief_period_mm_ = 1.0, relief_crest_mm_ = 0.0;
  double texture_angle_rad_ = 0, texture_cos_ = 1, texture_sin_ = 0;
  cv::Point2d texture_shift_mm_;
  double lift_mm_ = 0;
  struct DrapeWave { double kx, ky, phase, amplitude; };
  std::vector<DrapeWave> drape_;
  double drape_offset_mm_ = 0;
  double tilt_slope_ = 0;
  std::vector<TruthPill> pills_;
  std::vector<double> pill_tone_;  // albedo factor per pill
  std::vector<TruthFuzz> fuzz_;
  std::vector<TruthWrinkle> wrinkles_;
  uint64_t albedo_seed_ = 0;
  // Pills and fuzz patches by 5 mm cell, so a point query visits only its neighbours.
  static constexpr double kCellMm = 5.0;
  int cells_x_ = 0, cells_y_ = 0;
  std::vector<std::vector<int>> pill_cells_, fuzz_cells_;
  const std::vector<int>* PillCell(double x, double y) const;
  const std::vector<int>* FuzzCell(double x, double y) const;
  cv::Vec3f FabricAlbedo(double u, double v, double footprint, AlbedoCaches& caches) const;
};

// The table around the specimen: a matte grey board with faint texture.
cv::Vec3f TableAlbedo(double x_mm, double y_mm, double footprint_mm, uint64_t seed);

// Deterministic for a spec (same spec and seed -> identical specimen). Throws Error(kUsage).
Specimen GenerateSpecimen(const SpecimenSpec& spec);

// Truth height map over the specimen rectangle (sample centres every spacing_mm, values from
// Height()). plane_to_left is the identity unless world_to_left (X_left = R (x, y, -h) + t) is
// given, e.g. by VirtualRig::world_to_left().
HeightMap SampleHeightMap(const Specimen& specimen, double spacing_mm);
HeightMap SampleHeightMap(const Specimen& specimen, double spacing_mm, const cv::Matx33d& world_to_left_R,
                          const cv::Vec3d& world_to_left_t);

}  // namespace fabricqa::sim
