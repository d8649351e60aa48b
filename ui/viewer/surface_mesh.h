#pragma once
// The height map as VTK geometry. World coordinates are (x, y, z) = (u, -v, h): u and v are
// the plane coordinates of core/surface/height_map.h (v runs down the photo), so flipping v
// keeps the frame right-handed with z = height up, and a camera above the specimen sees it the
// way the photo shows it. Vertical exaggeration is an actor scale on z, never baked in.
#include <cstdint>

#include <vtkSmartPointer.h>

#include "core/surface/height_map.h"

class vtkPolyData;
class vtkLookupTable;

namespace fabricqa::ui {

// World position of a height-map sample / plane point (exaggeration 1).
inline double WorldX(const HeightMap& map, double col) { return map.origin_mm.x + col * map.spacing_mm; }
inline double WorldY(const HeightMap& map, double row) { return -(map.origin_mm.y + row * map.spacing_mm); }

// Smallest sample stride whose mesh has at most max_triangles triangles.
int StrideForTriangleBudget(const HeightMap& map, std::int64_t max_triangles);

// A triangulated grid of every stride-th sample (the last row and column always included).
// A triangle is emitted only when its three corners are known. Point data: normals (from the
// grid's central differences, so no vtkPolyDataNormals pass), scalars "height_mm", and, when
// asked, texture coordinates that map the whole grid onto an image of the same extent.
// Built with 32-bit cell storage: a 2500 x 1700 grid fits with room to spare.
vtkSmartPointer<vtkPolyData> BuildSurfaceMesh(const HeightMap& map, int stride,
                                              bool texture_coordinates);

// Viridis (perceptually uniform, colour-blind safe), sampled into a lookup table. NaN: grey.
vtkSmartPointer<vtkLookupTable> MakeViridisLookupTable(int colours = 256);

}  // namespace fabricqa::ui
