#pragma once
// Measurements the viewer takes on the full-resolution height map, independent of what mesh
// is on screen: bilinear height at a plane point, where a view ray meets the surface, and the
// height profile along a line.
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "core/surface/height_map.h"

namespace fabricqa::ui {

// Finite heights only; NaN-only maps give {0, 0} and valid = false.
struct HeightRange {
  double min_mm = 0.0;
  double max_mm = 0.0;
  bool valid = false;
};
HeightRange ComputeHeightRange(const HeightMap& map);
// Robust colour range: the given lower and upper quantiles (0..1) of the finite heights.
HeightRange ComputeHeightQuantiles(const HeightMap& map, double lower, double upper);

// Bilinear height at a fractional sample position (col, row); NaN outside the grid or when a
// neighbouring sample is unknown.
double SampleHeight(const HeightMap& map, double col, double row);
// The same at plane coordinates (u, v) in mm.
double SampleHeightAtPlane(const HeightMap& map, const cv::Point2d& uv_mm);

struct SurfacePoint {
  cv::Point2d uv_mm;     // plane coordinates
  cv::Point2d pixel;     // fractional (col, row) in the height map
  double height_mm = 0;  // bilinear height of the full-resolution map there
};

// First intersection of the ray origin + t * direction (t >= 0) with the surface, both given in
// plane coordinates (u, v, h) in mm. Unknown samples are holes the ray passes through.
std::optional<SurfacePoint> IntersectRay(const HeightMap& map, const HeightRange& range,
                                         const cv::Vec3d& origin, const cv::Vec3d& direction);

struct HeightProfile {
  cv::Point2d start_uv_mm;
  cv::Point2d end_uv_mm;
  std::vector<double> distance_mm;  // along the line from start
  std::vector<double> height_mm;    // NaN where the surface is unknown
  // Wrinkle amplitude on the profile (METHOD.md 4.7): max - min of the known heights.
  double amplitude_mm = 0.0;
  int known_samples = 0;
  bool empty() const { return distance_mm.empty(); }
};

// Samples every step_mm (default: the map's spacing) from start to end, bilinear. At most
// max_samples samples; the step grows for longer lines.
HeightProfile SampleProfile(const HeightMap& map, const cv::Point2d& start_uv_mm,
                            const cv::Point2d& end_uv_mm, double step_mm = 0.0,
                            int max_samples = 20000);

}  // namespace fabricqa::ui
