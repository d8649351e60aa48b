#pragma once
// How well a reconstruction matches the simulated specimen it was rendered from.

#include <cmath>

#include <opencv2/core.hpp>

#include "core/sim/specimen.h"
#include "core/sim/virtual_rig.h"

namespace fabricqa::sim {

struct SurfaceScore {
  double rms_mm = NAN, median_abs_mm = NAN, p95_abs_mm = NAN;
  double valid = 0;  // share of the scored pixels that have a reconstructed point
  // Share of the specimen pixels of the left image (off the rim) that the right camera sees too,
  // i.e. that are scored: the ceiling of what a reconstruction can cover.
  double right_visible = 0;
};

// Heights of the reconstructed points (CV_32FC3, left camera frame, original left grid) against
// the specimen's height function: each point goes into the world frame and its height above the
// table is compared with the specimen there. Scored are the pixels where the truth (`truth_xyz`,
// the renderer's per-pixel XYZ) says both cameras see the specimen, 3 mm inside its edge zone.
// `error_map` (optional, CV_32F): the signed error per pixel, +inf on holes, NaN elsewhere.
SurfaceScore ScoreSurfaceAgainstTruth(const cv::Mat& xyz, const cv::Mat& truth_xyz, const Specimen& specimen,
                                      const VirtualRig& rig, cv::Mat* error_map = nullptr);

}  // namespace fabricqa::sim
