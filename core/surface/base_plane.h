#pragma once
// The base plane the heights are measured from: the table / the fabric's mean plane, fitted
// robustly (RANSAC, then Tukey-reweighted least squares) so pills, wrinkles and stray points do
// not tilt it.
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "core/common/option_set.h"

namespace fabricqa {

struct PlaneFitOptions {
  double inlier_threshold_mm = 1.5;  // RANSAC: distance for a point to support a plane
  int ransac_iterations = 300;
  int max_samples = 60000;           // points drawn from the cloud for the fit
  int refine_iterations = 8;         // Tukey IRLS passes
  std::uint64_t seed = 7;

  void Check() const;
  void Describe(OptionSet& set);
};

struct Plane {
  cv::Vec3d normal;   // unit, pointing towards the cameras (normal . point < 0 side)
  double offset = 0;  // normal . X + offset = 0
  double rms_mm = 0;  // RMS distance of the inliers
  double inlier_fraction = 0;

  double SignedDistance(const cv::Vec3d& X) const { return normal.dot(X) + offset; }
};

// points: CV_32FC3 with NaN for unknown points (any size). Throws Error(kMeasurement) if there
// are too few points to fit.
Plane FitBasePlane(const cv::Mat& points, const PlaneFitOptions& options);

}  // namespace fabricqa
