#pragma once
// VTK geometry for the overlays of overlays.h, in the world frame of surface_mesh.h.
#include <vector>

#include <opencv2/core.hpp>
#include <vtkSmartPointer.h>

#include "core/surface/height_map.h"
#include "ui/viewer/overlays.h"

class vtkPolyData;

namespace fabricqa::ui {

struct PixelPolyline {
  std::vector<cv::Point2f> points_px;
  bool closed = false;
};

// Polylines laid onto the surface: every segment is resampled at about one height-map pixel so
// the line follows the relief, and lifted by lift_mm so it is not hidden inside the surface.
// Where the surface is unknown the line is interrupted.
vtkSmartPointer<vtkPolyData> BuildDrapedLines(const HeightMap& map,
                                              const std::vector<PixelPolyline>& lines,
                                              double lift_mm);

// A flat rectangle over the map's extent at height_mm.
vtkSmartPointer<vtkPolyData> BuildFlatPlane(const HeightMap& map, double height_mm);

// The leveling surface as a mesh (optionally raised by offset_mm), over the same world frame.
vtkSmartPointer<vtkPolyData> BuildLevelingMesh(const HeightMap& map, const LevelingSurface& leveling,
                                               double offset_mm);

// Index of the pill whose outline contains the pixel, or -1.
int PillAt(const std::vector<PillOverlay>& pills, const cv::Point2d& pixel);

}  // namespace fabricqa::ui
