#pragma once
// The height map as VTK geometry. World coordinates are (x, y, z) = (u, -v, h): u and v are
// the plane coordinates of core/surface/height_map.h (v runs down the photo), so flipping v
// keeps the frame right-handed with z = height up, and a camera above the specimen sees it the
// way the photo shows it. Vertical exaggeration is an actor scale on z, never baked in.
#include <cstdint>
#include <vector>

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

// The same mesh as BuildSurfaceMesh, cut into bands of whole grid rows of at most about
// max_tile_triangles each (at least one grid row). Neighbouring bands share their border row of
// vertices with identical positions, normals and scalars, so together they draw exactly the
// single mesh. The viewer puts one band on screen per event-loop turn instead of all in one
// frame. map_rows, when given, receives each band's first and last map row.
std::vector<vtkSmartPointer<vtkPolyData>> BuildSurfaceMeshTiles(const HeightMap& map, int stride,
                                                                bool texture_coordinates,
                                                                std::int64_t max_tile_triangles,
                                                                std::vector<cv::Vec2i>* map_rows = nullptr);

// Every stride-th sample of the map rows map_rows[0]..map_rows[1] (both always included): the
// coarse mesh cut at a still band's rows, shown in its place until that band is on screen.
vtkSmartPointer<vtkPolyData> BuildSurfaceMeshRows(const HeightMap& map, int stride,
                                                  bool texture_coordinates, cv::Vec2i map_rows);

// Viridis (perceptually uniform, colour-blind safe), sampled into a lookup table. NaN: grey.
vtkSmartPointer<vtkLookupTable> MakeViridisLookupTable(int colours = 256);

}  // namespace fabricqa::ui
