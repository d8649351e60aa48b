#include "ui/viewer/overlay_geometry.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "ui/viewer/surface_mesh.h"
#include "ui/viewer/surface_probe.h"

namespace fabricqa::ui {

namespace {

// Bilinear over the known corners only: outlines traced along the edge of the known region
// (the specimen boundary, a pill at the border) run on samples whose outer neighbours are
// unknown, and plain bilinear sampling would drop them.
double DrapeHeight(const HeightMap& map, double col, double row) {
  const double h = SampleHeight(map, col, row);
  if (std::isfinite(h) || map.empty() || !(col >= 0.0) || !(row >= 0.0) || col > map.cols() - 1 ||
      row > map.rows() - 1) {
    return h;
  }
  const int c0 = std::min(static_cast<int>(col), map.cols() - 1);
  const int r0 = std::min(static_cast<int>(row), map.rows() - 1);
  const double fc = col - c0, fr = row - r0;
  double sum = 0.0, weight = 0.0;
  for (int dr = 0; dr < 2; ++dr) {
    for (int dc = 0; dc < 2; ++dc) {
      const double w = (dr ? fr : 1 - fr) * (dc ? fc : 1 - fc);
      const int r = std::min(r0 + dr, map.rows() - 1), c = std::min(c0 + dc, map.cols() - 1);
      const float v = map.height_mm.at<float>(r, c);
      if (w > 1e-9 && std::isfinite(v)) {
        sum += w * v;
        weight += w;
      }
    }
  }
  return weight > 0.25 ? sum / weight : std::nan("");
}

}  // namespace

vtkSmartPointer<vtkPolyData> BuildDrapedLines(const HeightMap& map,
                                              const std::vector<PixelPolyline>& lines,
                                              double lift_mm) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> run;
  auto flush = [&] {
    if (run.size() >= 2) {
      cells->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
    }
    run.clear();
  };
  auto add = [&](double col, double row) {
    const double h = DrapeHeight(map, col, row);
    if (!std::isfinite(h)) {
      flush();
      return;
    }
    run.push_back(points->InsertNextPoint(WorldX(map, col), WorldY(map, row), h + lift_mm));
  };
  for (const PixelPolyline& line : lines) {
    const size_t n = line.points_px.size();
    if (n < 2) {
      continue;
    }
    const size_t segments = line.closed ? n : n - 1;
    for (size_t i = 0; i < segments; ++i) {
      const cv::Point2f a = line.points_px[i];
      const cv::Point2f b = line.points_px[(i + 1) % n];
      const int steps = std::max(1, static_cast<int>(std::ceil(cv::norm(b - a))));
      for (int k = (i == 0 ? 0 : 1); k <= steps; ++k) {
        const double f = static_cast<double>(k) / steps;
        add(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y));
      }
    }
    flush();
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(cells);
  return data;
}

vtkSmartPointer<vtkPolyData> BuildFlatPlane(const HeightMap& map, double height_mm) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  const double x0 = WorldX(map, 0), x1 = WorldX(map, map.cols() - 1);
  const double y0 = WorldY(map, 0), y1 = WorldY(map, map.rows() - 1);
  points->InsertNextPoint(x0, y1, height_mm);
  points->InsertNextPoint(x1, y1, height_mm);
  points->InsertNextPoint(x1, y0, height_mm);
  points->InsertNextPoint(x0, y0, height_mm);
  auto quad = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType ids[4] = {0, 1, 2, 3};
  quad->InsertNextCell(4, ids);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(quad);
  return data;
}

vtkSmartPointer<vtkPolyData> BuildLevelingMesh(const HeightMap& map, const LevelingSurface& leveling,
                                               double offset_mm) {
  HeightMap coarse;
  leveling.height_mm.convertTo(coarse.height_mm, CV_32F);
  coarse.height_mm += static_cast<float>(offset_mm);
  coarse.spacing_mm = leveling.step_px * map.spacing_mm;
  coarse.origin_mm = map.PlanePoint(leveling.origin_px.x, leveling.origin_px.y);
  vtkSmartPointer<vtkPolyData> mesh = BuildSurfaceMesh(coarse, 1, false);
  return mesh;
}

int PillAt(const std::vector<PillOverlay>& pills, const cv::Point2d& pixel) {
  for (size_t i = 0; i < pills.size(); ++i) {
    const std::vector<cv::Point2f>& outline = pills[i].outline_px;
    if (outline.size() >= 3 &&
        cv::pointPolygonTest(outline, cv::Point2f(static_cast<float>(pixel.x),
                                                  static_cast<float>(pixel.y)),
                             false) >= 0) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace fabricqa::ui
