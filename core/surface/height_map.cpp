#include "core/surface/height_map.h"

#include <cmath>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/common/pfm.h"

namespace fabricqa {

double HeightMap::valid_fraction() const {
  if (height_mm.empty()) return 0.0;
  std::size_t valid = 0;
  for (int r = 0; r < height_mm.rows; ++r) {
    const float* p = height_mm.ptr<float>(r);
    for (int c = 0; c < height_mm.cols; ++c) valid += std::isfinite(p[c]) ? 1 : 0;
  }
  return static_cast<double>(valid) / static_cast<double>(height_mm.total());
}

void WriteHeightMap(const std::string& pfm_path, const std::string& json_path, const HeightMap& map) {
  if (map.height_mm.empty() || map.height_mm.type() != CV_32FC1) {
    ThrowBadInput("height map for '" + pfm_path + "' must be a non-empty float32 map");
  }
  Json j = Json::MakeObject();
  j["format"] = "fabricqa height map 1";
  j["width"] = map.cols();
  j["height"] = map.rows();
  j["spacing_mm"] = map.spacing_mm;
  j["origin_mm"] = std::vector<double>{map.origin_mm.x, map.origin_mm.y};
  j["units"] = "mm above the base plane; NaN = unknown";
  Json& pose = j["plane_to_left"];
  pose["R"] = std::vector<double>(map.plane_to_left_R.val, map.plane_to_left_R.val + 9);
  pose["t"] = std::vector<double>{map.plane_to_left_t[0], map.plane_to_left_t[1], map.plane_to_left_t[2]};
  pose["convention"] =
      "X_left = R * (u, v, -h) + t; row-major R; u right, v down, w = u x v into the table, h = -w; mm";
  WritePfm(pfm_path, map.height_mm);
  WriteFileAtomically(json_path, j.Dump(2) + "\n");
}

HeightMap ReadHeightMap(const std::string& pfm_path, const std::string& json_path) {
  HeightMap map;
  map.height_mm = ReadPfm(pfm_path);
  if (map.height_mm.channels() != 1) ThrowBadInput("'" + pfm_path + "' must be a 1-channel PFM height map");
  const Json j = Json::ReadFile(json_path);
  try {
    map.spacing_mm = j.At("spacing_mm").AsDouble();
    map.origin_mm = {j.At("origin_mm")[0].AsDouble(), j.At("origin_mm")[1].AsDouble()};
    const Json& R = j.At("plane_to_left").At("R");
    const Json& t = j.At("plane_to_left").At("t");
    for (int i = 0; i < 9; ++i) map.plane_to_left_R.val[i] = R[i].AsDouble();
    for (int i = 0; i < 3; ++i) map.plane_to_left_t[i] = t[i].AsDouble();
  } catch (const Error& e) {
    ThrowBadInput("'" + json_path + "' is not a valid height.json: " + e.what());
  }
  if (!(map.spacing_mm > 0)) ThrowBadInput("'" + json_path + "': spacing_mm must be positive");
  if (j.Contains("width") && (j.At("width").AsInt() != map.cols() || j.At("height").AsInt() != map.rows())) {
    ThrowBadInput("'" + json_path + "' describes a different size than '" + pfm_path + "'");
  }
  return map;
}

}  // namespace fabricqa
