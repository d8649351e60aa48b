#pragma once
// What the measurement stages hand the 3D viewer to draw on top of the surface. Plain data, in
// height-map pixel coordinates (x = column, y = row, fractional allowed) so that the wrinkle
// and pilling modules need no knowledge of the viewer's geometry.
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace fabricqa::ui {

enum class WrinkleLineType { kRidge, kValley };

struct WrinkleLine {
  WrinkleLineType type = WrinkleLineType::kRidge;
  std::vector<cv::Point2f> points_px;  // an open polyline
};

struct PillOverlay {
  int id = 0;
  std::vector<cv::Point2f> outline_px;  // closed polygon (last point joins the first)
  cv::Point2f centre_px;
  double height_mm = 0.0;  // peak height above the reference plane, as the pilling stage reports
};

// The smooth surface subtracted before pills are found (METHOD.md 5.1), evaluated on a coarse
// grid: sample (i, j) of height_mm lies at pixel (origin_px.x + j * step_px, origin_px.y + i * step_px).
struct LevelingSurface {
  cv::Mat height_mm;  // CV_32FC1, NaN allowed
  cv::Point2f origin_px{0.0f, 0.0f};
  float step_px = 1.0f;
  bool empty() const { return height_mm.empty(); }
};

// The plane above which everything is a fibre cluster (METHOD.md 5.2).
struct ReferencePlane {
  double height_mm = 0.0;
  // True: the plane lies height_mm above the leveling surface (the pilling stage's convention),
  // drawn as the leveling surface raised by height_mm. False: a flat plane at height_mm in the
  // height map's frame.
  bool above_leveling = false;
};

struct SurfaceOverlays {
  std::vector<WrinkleLine> wrinkle_lines;
  std::vector<PillOverlay> pills;
  std::optional<ReferencePlane> reference_plane;
  LevelingSurface leveling;
  std::vector<cv::Point2f> boundary_px;  // closed polygon; empty = none
};

enum class OverlayKind { kRidges, kValleys, kPills, kReferencePlane, kLeveling, kBoundary };

}  // namespace fabricqa::ui
