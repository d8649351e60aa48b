#pragma once
// Calibration targets for the simulated rig: chessboard, symmetric and asymmetric circle grids
// and the reference two-plane circle target (CONTRACTS.md), held above the table at an exact
// pose. Point order and target frames are those of the `calibrate` command's targets, so the
// truth can be compared point by point.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/option_set.h"
#include "core/sim/scene.h"
#include "core/sim/virtual_rig.h"

namespace fabricqa::sim {

const std::vector<std::string>& SimTargetNames();  // chessboard circles acircles twoplane-circles

// Field names follow `calibrate`'s flags (--cols --rows --spacing --diameter --fold-offset).
struct SimTargetSpec {
  std::string type = "chessboard";
  int cols = 9, rows = 6;     // chessboard: inner corners; circles/acircles: OpenCV pattern
                              // size; twoplane-circles: per plane, along the fold x away from it
  double spacing = 15;        // mm: square side or circle pitch
  double diameter = 7;        // mm: circles
  double fold_offset = 6.5;   // mm: twoplane-circles, first row's centres from the fold

  // Defaults that fit the rig's ~227 x 185 mm common field of view with room to tilt.
  static SimTargetSpec DefaultFor(const std::string& type);
  void Check() const;
  void Describe(OptionSet& set);
  std::string Text() const;
  bool planar() const { return type != "twoplane-circles"; }
};

// Target frame -> world: X_world = R X_target + t. Planar targets lie in z = 0 facing -z (the
// cameras); two-plane: X along the fold, planes rising towards -Z at 45 deg.
struct TargetPose {
  cv::Matx33d R = cv::Matx33d::eye();
  cv::Vec3d t;
};

// Object points (mm, target frame), in the order OpenCV's detectors (and `calibrate`) give them.
// twoplane-circles: id = plane * cols * rows + row * cols + col, plane 0 towards +Y.
std::vector<cv::Point3d> SimTargetObjectPoints(const SimTargetSpec& spec);

class TargetScene : public Scene {
 public:
  TargetScene(const SimTargetSpec& spec, const TargetPose& pose, uint64_t seed = 1);
  std::string name() const override { return "calibration target"; }
  bool Intersect(const cv::Vec3d& o, const cv::Vec3d& d, SurfaceHit& hit) const override;
  cv::Vec3f Albedo(const SurfaceHit& hit, double footprint_mm) const override;
  bool exact_supersamples() const override { return true; }

  const SimTargetSpec& spec() const { return spec_; }
  const TargetPose& pose() const { return pose_; }
  // Object points in the world frame.
  std::vector<cv::Vec3d> WorldPoints() const;

 private:
  // Pattern reflectance at target-frame point p on plane `part`.
  float PatternAlbedo(const cv::Vec3d& p, int part) const;
  SimTargetSpec spec_;
  TargetPose pose_;
  cv::Rect2d board_;  // planar: board outline (x, y); two-plane: (x along the fold, distance from it)
  uint64_t table_seed_ = 1;
};

// Random poses at which the whole target (and a margin) is seen by both cameras: tilts up to
// ~30 deg (planar) or ~12 deg (two-plane), 20-80 mm above the table. Deterministic for a seed.
// Throws Error(kUsage) if the target is too large for the rig's common field of view.
std::vector<TargetPose> RandomTargetPoses(const VirtualRig& rig, const SimTargetSpec& spec, int views,
                                          uint64_t seed);
// True if every object point projects inside both images with margin_px to spare.
bool TargetVisible(const VirtualRig& rig, const SimTargetSpec& spec, const TargetPose& pose, double margin_px);

}  // namespace fabricqa::sim
