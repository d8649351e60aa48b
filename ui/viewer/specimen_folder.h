#pragma once
// A graded specimen's output folder (core/pipeline: height.pfm + height.json, overlays.json,
// result.json, images/) turned into what the 3D viewer shows: the prepared surface, the
// wrinkle / pill / reference-plane / leveling / boundary overlays and the photo texture.
// Plain functions, callable on a worker thread (no widgets, no OpenGL).
#include <functional>
#include <string>
#include <vector>

#include <QImage>

#include "core/common/json.h"
#include "core/surface/height_map.h"
#include "ui/viewer/overlays.h"
#include "ui/viewer/surface_scene.h"

namespace fabricqa::ui {

struct LoadedSpecimen {
  std::string folder;
  PreparedSurface surface;
  SurfaceOverlays overlays;
  QImage texture;                   // the photo on the height map's grid; null when none
  std::vector<std::string> missing;  // optional parts that were absent (said in the status line)
};

// overlays.json (+ result.json for folders written before overlays.json carried pill heights)
// as viewer overlays. result may be null. Throws Error(kBadInput) for malformed entries.
SurfaceOverlays OverlaysFromResultJson(const Json& overlays, const Json* result, const HeightMap& map);

// The outline of the largest region of known heights (what the pipeline writes as
// overlays.json "specimen" "boundary_px" since it carries it).
std::vector<cv::Point2f> KnownRegionBoundary(const HeightMap& map);

// Reads the folder: height.pfm + height.json are required (Error(kBadInput) naming the file
// otherwise); overlays.json, result.json and images/surface_photo.jpg are used when present.
LoadedSpecimen LoadSpecimenFolder(const std::string& folder, const ViewerOptions& options,
                                  const std::function<void(double fraction, const std::string& stage)>& progress = {});

}  // namespace fabricqa::ui
