#include "ui/viewer/surface_mesh.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>

#include "core/common/error.h"
#include "ui/viewer/surface_probe.h"

namespace fabricqa::ui {

namespace {

// Sample indices along one axis: 0, s, 2s, ... and always the last sample.
std::vector<int> StridedIndices(int count, int stride) {
  std::vector<int> indices;
  if (count <= 0) {
    return indices;
  }
  for (int i = 0; i < count - 1; i += stride) {
    indices.push_back(i);
  }
  indices.push_back(count - 1);
  return indices;
}

}  // namespace

int StrideForTriangleBudget(const HeightMap& map, std::int64_t max_triangles) {
  const std::int64_t cells = std::int64_t{std::max(0, map.cols() - 1)} * std::max(0, map.rows() - 1);
  if (max_triangles <= 0 || cells == 0) {
    return 1;
  }
  int stride = std::max(1, static_cast<int>(std::floor(std::sqrt(2.0 * cells / max_triangles))));
  while ((std::int64_t{(map.cols() - 2) / stride + 1} * ((map.rows() - 2) / stride + 1) * 2) >
         max_triangles) {
    ++stride;
  }
  return stride;
}

namespace {

// The grid rows first_row..last_row (strided indices) of the mesh of every stride-th sample.
// Normals look past the first and last row into the whole grid, so neighbouring bands have
// identical border vertices (no crack, no lighting seam).
vtkSmartPointer<vtkPolyData> BuildGridBand(const HeightMap& map, const std::vector<int>& cols,
                                           const std::vector<int>& all_rows, int first_row,
                                           int last_row, const HeightRange& range,
                                           bool texture_coordinates) {
  const int nx = static_cast<int>(cols.size());
  const int ny = last_row - first_row + 1;
  const int grid_rows = static_cast<int>(all_rows.size());
  const vtkIdType point_count = vtkIdType{nx} * ny;
  // Unknown samples get a point too (grid indexing stays trivial) but no triangle; keep them
  // inside the known height range so they never widen the bounds.
  const float fill = range.valid ? static_cast<float>(range.min_mm) : 0.0f;

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(point_count);
  float* xyz = static_cast<float*>(points->GetVoidPointer(0));
  auto scalars = vtkSmartPointer<vtkFloatArray>::New();
  scalars->SetName("height_mm");
  scalars->SetNumberOfTuples(point_count);
  float* heights = scalars->GetPointer(0);
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(point_count);
  float* nxyz = normals->GetPointer(0);
  vtkSmartPointer<vtkFloatArray> tcoords;
  float* st = nullptr;
  if (texture_coordinates) {
    tcoords = vtkSmartPointer<vtkFloatArray>::New();
    tcoords->SetName("TCoords");
    tcoords->SetNumberOfComponents(2);
    tcoords->SetNumberOfTuples(point_count);
    st = tcoords->GetPointer(0);
  }

  // gy: row of the whole grid; the band's points start at first_row.
  const std::vector<int>& rows = all_rows;
  auto height_at = [&](int gx, int gy) { return map.height_mm.at<float>(rows[gy], cols[gx]); };
  cv::parallel_for_(cv::Range(first_row, last_row + 1), [&](const cv::Range& span) {
    for (int gy = span.start; gy < span.end; ++gy) {
      const int r = rows[gy];
      const float y = static_cast<float>(WorldY(map, r));
      for (int gx = 0; gx < nx; ++gx) {
        const vtkIdType id = vtkIdType{gy - first_row} * nx + gx;
        const int c = cols[gx];
        const float h = height_at(gx, gy);
        const bool known = std::isfinite(h);
        xyz[3 * id + 0] = static_cast<float>(WorldX(map, c));
        xyz[3 * id + 1] = y;
        xyz[3 * id + 2] = known ? h : fill;
        heights[id] = known ? h : fill;
        // Central differences where both neighbours are known, one-sided otherwise.
        auto slope = [&](int a_x, int a_y, int b_x, int b_y, double distance_mm) -> double {
          const float ha = height_at(a_x, a_y);
          const float hb = height_at(b_x, b_y);
          if (std::isfinite(ha) && std::isfinite(hb) && distance_mm > 0) {
            return (hb - ha) / distance_mm;
          }
          return 0.0;
        };
        double dh_du = 0.0, dh_dv = 0.0;
        if (known) {
          const int left = std::max(gx - 1, 0), right = std::min(gx + 1, nx - 1);
          const int up = std::max(gy - 1, 0), down = std::min(gy + 1, grid_rows - 1);
          dh_du = slope(left, gy, right, gy, (cols[right] - cols[left]) * map.spacing_mm);
          if (dh_du == 0.0 && left != gx) dh_du = slope(left, gy, gx, gy, (c - cols[left]) * map.spacing_mm);
          if (dh_du == 0.0 && right != gx) dh_du = slope(gx, gy, right, gy, (cols[right] - c) * map.spacing_mm);
          dh_dv = slope(gx, up, gx, down, (rows[down] - rows[up]) * map.spacing_mm);
          if (dh_dv == 0.0 && up != gy) dh_dv = slope(gx, up, gx, gy, (r - rows[up]) * map.spacing_mm);
          if (dh_dv == 0.0 && down != gy) dh_dv = slope(gx, gy, gx, down, (rows[down] - r) * map.spacing_mm);
        }
        // Surface z = h(x, y) with y = -v: normal ~ (-dh/dx, -dh/dy, 1) = (-dh/du, dh/dv, 1).
        const double norm = std::sqrt(dh_du * dh_du + dh_dv * dh_dv + 1.0);
        nxyz[3 * id + 0] = static_cast<float>(-dh_du / norm);
        nxyz[3 * id + 1] = static_cast<float>(dh_dv / norm);
        nxyz[3 * id + 2] = static_cast<float>(1.0 / norm);
        if (st != nullptr) {
          st[2 * id + 0] = static_cast<float>((c + 0.5) / map.cols());
          st[2 * id + 1] = static_cast<float>((r + 0.5) / map.rows());
        }
      }
    }
  });

  // Two passes over the cell rows: count, then fill at prefix-summed offsets, both parallel.
  const int cell_rows = std::max(0, ny - 1);
  std::vector<std::int32_t> row_triangles(static_cast<size_t>(cell_rows) + 1, 0);
  // Here gy counts the band's cell rows; its points are grid rows first_row + gy.
  auto known_at = [&](int gx, int gy) { return std::isfinite(height_at(gx, first_row + gy)); };
  cv::parallel_for_(cv::Range(0, cell_rows), [&](const cv::Range& span) {
    for (int gy = span.start; gy < span.end; ++gy) {
      std::int32_t count = 0;
      for (int gx = 0; gx + 1 < nx; ++gx) {
        const bool k00 = known_at(gx, gy), k10 = known_at(gx + 1, gy);
        const bool k01 = known_at(gx, gy + 1), k11 = known_at(gx + 1, gy + 1);
        count += (k00 && k01 && k10) ? 1 : 0;
        count += (k10 && k01 && k11) ? 1 : 0;
      }
      row_triangles[gy + 1] = count;
    }
  });
  for (int gy = 0; gy < cell_rows; ++gy) {
    row_triangles[gy + 1] += row_triangles[gy];
  }
  const std::int32_t triangle_count = row_triangles[cell_rows];

  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(vtkIdType{triangle_count} + 1);
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfValues(vtkIdType{triangle_count} * 3);
  std::int32_t* offset_values = offsets->GetPointer(0);
  std::int32_t* corner_values = connectivity->GetPointer(0);
  cv::parallel_for_(cv::Range(0, cell_rows), [&](const cv::Range& span) {
    for (int gy = span.start; gy < span.end; ++gy) {
      std::int32_t t = row_triangles[gy];
      for (int gx = 0; gx + 1 < nx; ++gx) {
        const std::int32_t p00 = gy * nx + gx, p10 = p00 + 1;
        const std::int32_t p01 = p00 + nx, p11 = p01 + 1;
        const bool k00 = known_at(gx, gy), k10 = known_at(gx + 1, gy);
        const bool k01 = known_at(gx, gy + 1), k11 = known_at(gx + 1, gy + 1);
        // Counter-clockwise seen from +z (y = -v flips the row direction).
        if (k00 && k01 && k10) {
          offset_values[t] = 3 * t;
          corner_values[3 * t + 0] = p00;
          corner_values[3 * t + 1] = p01;
          corner_values[3 * t + 2] = p10;
          ++t;
        }
        if (k10 && k01 && k11) {
          offset_values[t] = 3 * t;
          corner_values[3 * t + 0] = p10;
          corner_values[3 * t + 1] = p01;
          corner_values[3 * t + 2] = p11;
          ++t;
        }
      }
    }
  });
  offset_values[triangle_count] = 3 * triangle_count;
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  triangles->SetData(offsets, connectivity);

  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  mesh->GetPointData()->SetScalars(scalars);
  mesh->GetPointData()->SetNormals(normals);
  if (tcoords) {
    mesh->GetPointData()->SetTCoords(tcoords);
  }
  return mesh;
}

void CheckHeightMap(const HeightMap& map) {
  if (map.empty() || map.height_mm.type() != CV_32FC1) {
    ThrowBadInput("3D viewer: the height map is empty or not CV_32FC1");
  }
}

}  // namespace

vtkSmartPointer<vtkPolyData> BuildSurfaceMesh(const HeightMap& map, int stride,
                                              bool texture_coordinates) {
  CheckHeightMap(map);
  stride = std::max(1, stride);
  const std::vector<int> cols = StridedIndices(map.cols(), stride);
  const std::vector<int> rows = StridedIndices(map.rows(), stride);
  return BuildGridBand(map, cols, rows, 0, static_cast<int>(rows.size()) - 1, ComputeHeightRange(map),
                       texture_coordinates);
}

std::vector<vtkSmartPointer<vtkPolyData>> BuildSurfaceMeshTiles(const HeightMap& map, int stride,
                                                                bool texture_coordinates,
                                                                std::int64_t max_tile_triangles,
                                                                std::vector<cv::Vec2i>* map_rows) {
  CheckHeightMap(map);
  stride = std::max(1, stride);
  const std::vector<int> cols = StridedIndices(map.cols(), stride);
  const std::vector<int> rows = StridedIndices(map.rows(), stride);
  const HeightRange range = ComputeHeightRange(map);
  const int cell_rows = std::max(1, static_cast<int>(rows.size()) - 1);
  const std::int64_t row_triangles = 2 * std::int64_t{std::max(1, static_cast<int>(cols.size()) - 1)};
  const std::int64_t per_tile = std::max<std::int64_t>(max_tile_triangles, row_triangles);
  const int tiles = static_cast<int>(std::min<std::int64_t>(
      cell_rows, (row_triangles * cell_rows + per_tile - 1) / per_tile));
  std::vector<vtkSmartPointer<vtkPolyData>> bands;
  bands.reserve(static_cast<size_t>(tiles));
  for (int t = 0; t < tiles; ++t) {
    // Bands of (nearly) equal height; band t's last grid row is band t+1's first.
    const int first = static_cast<int>(std::int64_t{cell_rows} * t / tiles);
    const int last = std::min(static_cast<int>(std::int64_t{cell_rows} * (t + 1) / tiles),
                              static_cast<int>(rows.size()) - 1);
    bands.push_back(BuildGridBand(map, cols, rows, first, last, range, texture_coordinates));
    if (map_rows != nullptr) {
      map_rows->push_back({rows[static_cast<size_t>(first)], rows[static_cast<size_t>(last)]});
    }
  }
  return bands;
}

vtkSmartPointer<vtkPolyData> BuildSurfaceMeshRows(const HeightMap& map, int stride,
                                                  bool texture_coordinates, cv::Vec2i map_rows) {
  CheckHeightMap(map);
  stride = std::max(1, stride);
  const int first = std::clamp(map_rows[0], 0, map.rows() - 1);
  const int last = std::clamp(map_rows[1], first, map.rows() - 1);
  std::vector<int> rows;
  for (int r = first; r < last; r += stride) {
    rows.push_back(r);
  }
  rows.push_back(last);
  return BuildGridBand(map, StridedIndices(map.cols(), stride), rows, 0, static_cast<int>(rows.size()) - 1,
                       ComputeHeightRange(map), texture_coordinates);
}

vtkSmartPointer<vtkLookupTable> MakeViridisLookupTable(int colours) {
  // matplotlib's viridis at nine evenly spaced stops; linear interpolation between them stays
  // within a few 1/255 of the 256-entry table.
  static constexpr unsigned char kStops[9][3] = {
      {68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
      {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  colours = std::max(2, colours);
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(colours);
  for (int i = 0; i < colours; ++i) {
    const double f = 8.0 * i / (colours - 1);
    const int k = std::min(7, static_cast<int>(f));
    const double w = f - k;
    double rgb[3];
    for (int ch = 0; ch < 3; ++ch) {
      rgb[ch] = ((1 - w) * kStops[k][ch] + w * kStops[k + 1][ch]) / 255.0;
    }
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->SetNanColor(0.5, 0.5, 0.5, 1.0);
  table->SetUseBelowRangeColor(false);
  table->SetUseAboveRangeColor(false);
  table->Build();
  return table;
}

}  // namespace fabricqa::ui
