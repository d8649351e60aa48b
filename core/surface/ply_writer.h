#pragma once
#include <string>

#include "core/surface/height_map.h"

namespace fabricqa {

// Binary little-endian PLY of the height map as a triangle mesh in the left camera frame (mm),
// for MeshLab / CloudCompare: one vertex per `step`-th known cell (with its height as a
// "quality" property), two triangles per quad whose four corners are known. Written atomically.
void WriteHeightMapPly(const std::string& path, const HeightMap& map, int step = 2);

}  // namespace fabricqa
