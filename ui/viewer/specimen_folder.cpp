#include "ui/viewer/specimen_folder.h"

#include <cmath>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"

namespace fabricqa::ui {

namespace fs = std::filesystem;

namespace {

cv::Point2f PointOf(const Json& value, const std::string& where) {
  if (!value.is_array() || value.size() < 2 || !value[0].is_number() || !value[1].is_number()) {
    ThrowBadInput("3D viewer: " + where + " has a point that is not [col, row]");
  }
  return {static_cast<float>(value[0].AsDouble()), static_cast<float>(value[1].AsDouble())};
}

std::vector<cv::Point2f> PolylineOf(const Json& value, const std::string& where) {
  std::vector<cv::Point2f> points;
  if (!value.is_array()) {
    ThrowBadInput("3D viewer: " + where + " is not a list of points");
  }
  points.reserve(value.size());
  for (const Json& p : value.AsArray()) {
    points.push_back(PointOf(p, where));
  }
  return points;
}

void ReadWrinkles(const Json& overlays, SurfaceOverlays& out) {
  const Json* wrinkles = overlays.Find("wrinkles");
  const Json* lines = wrinkles ? wrinkles->Find("polylines") : nullptr;
  if (!lines || !lines->is_array()) {
    return;
  }
  for (const Json& line : lines->AsArray()) {
    WrinkleLine w;
    w.type = line.GetString("type", "ridge") == "valley" ? WrinkleLineType::kValley : WrinkleLineType::kRidge;
    w.points_px = PolylineOf(line.At("points"), "overlays.json wrinkles");
    if (w.points_px.size() >= 2) {
      out.wrinkle_lines.push_back(std::move(w));
    }
  }
}

// Since the pipeline pairs them itself: overlays.json "pills" (outline, centre, height).
// Before: the "pill" outlines of "pilling" and result.json's "pills" list the same clusters in
// the same order (both are the pills of the height-ordered cluster list).
void ReadPills(const Json& overlays, const Json* result, SurfaceOverlays& out) {
  if (const Json* pills = overlays.Find("pills"); pills && pills->is_array()) {
    for (const Json& p : pills->AsArray()) {
      PillOverlay pill;
      pill.id = static_cast<int>(p.GetDouble("id", static_cast<double>(out.pills.size() + 1)));
      pill.outline_px = PolylineOf(p.At("outline_px"), "overlays.json pills");
      pill.centre_px = PointOf(p.At("map_px"), "overlays.json pills");
      pill.height_mm = p.GetDouble("height_mm", std::nan(""));
      out.pills.push_back(std::move(pill));
    }
    return;
  }
  const Json* pilling = overlays.Find("pilling");
  const Json* outlines = pilling ? pilling->Find("outlines") : nullptr;
  const Json* listed = result ? result->Find("pills") : nullptr;
  if (!outlines || !outlines->is_array()) {
    return;
  }
  std::size_t k = 0;
  for (const Json& o : outlines->AsArray()) {
    if (o.GetString("kind", "") != "pill") {
      continue;
    }
    PillOverlay pill;
    pill.id = static_cast<int>(k + 1);
    pill.outline_px = PolylineOf(o.At("polygon_px"), "overlays.json pilling outlines");
    if (listed && listed->is_array() && k < listed->size()) {
      const Json& r = (*listed)[k];
      pill.height_mm = r.GetDouble("height_mm", std::nan(""));
      pill.centre_px = PointOf(r.At("map_px"), "result.json pills");
    } else {
      pill.height_mm = std::nan("");
      cv::Point2f sum(0, 0);
      for (const cv::Point2f& q : pill.outline_px) sum += q;
      pill.centre_px = pill.outline_px.empty() ? sum : sum * (1.0f / pill.outline_px.size());
    }
    ++k;
    out.pills.push_back(std::move(pill));
  }
}

void ReadPlanes(const Json& overlays, SurfaceOverlays& out) {
  const Json* pilling = overlays.Find("pilling");
  if (!pilling) {
    return;
  }
  if (const Json* grid = pilling->Find("leveling_grid"); grid && grid->is_object()) {
    const Json& values = grid->At("height_mm");
    const int rows = static_cast<int>(grid->GetDouble("rows", static_cast<double>(values.size())));
    const int cols = static_cast<int>(grid->GetDouble("cols", rows > 0 ? static_cast<double>(values[0].size()) : 0.0));
    if (rows > 0 && cols > 0) {
      if (!values.is_array() || static_cast<int>(values.size()) != rows) {
        ThrowBadInput("3D viewer: overlays.json leveling_grid has not 'rows' rows");
      }
      cv::Mat heights(rows, cols, CV_32FC1);
      for (int r = 0; r < rows; ++r) {
        const Json& row = values[static_cast<std::size_t>(r)];
        if (!row.is_array() || static_cast<int>(row.size()) != cols) {
          ThrowBadInput("3D viewer: overlays.json leveling_grid row " + std::to_string(r) + " has not 'cols' values");
        }
        for (int c = 0; c < cols; ++c) {
          heights.at<float>(r, c) = static_cast<float>(row[static_cast<std::size_t>(c)].AsDouble());  // null: NaN
        }
      }
      out.leveling.height_mm = heights;
      out.leveling.origin_px = {0.0f, 0.0f};
      out.leveling.step_px = static_cast<float>(grid->GetDouble("step_px", 1.0));
    }
  }
  // The pilling stage's reference plane lies reference_height_mm above the leveling surface.
  if (const Json* z = pilling->Find("reference_height_mm"); z && z->is_number()) {
    out.reference_plane = ReferencePlane{z->AsDouble(), !out.leveling.empty()};
  }
}

}  // namespace

std::vector<cv::Point2f> KnownRegionBoundary(const HeightMap& map) {
  std::vector<cv::Point2f> boundary;
  if (map.empty()) {
    return boundary;
  }
  const cv::Mat known = (map.height_mm == map.height_mm);  // NaN != NaN
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(known, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  const std::vector<cv::Point>* largest = nullptr;
  double largest_area = 0;
  for (const auto& c : contours) {
    const double area = cv::contourArea(c);
    if (area > largest_area) {
      largest_area = area;
      largest = &c;
    }
  }
  if (largest != nullptr) {
    std::vector<cv::Point> simplified;
    cv::approxPolyDP(*largest, simplified, 0.5, true);
    for (const cv::Point& p : simplified) boundary.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  }
  return boundary;
}

SurfaceOverlays OverlaysFromResultJson(const Json& overlays, const Json* result, const HeightMap& map) {
  SurfaceOverlays out;
  if (const Json* size = overlays.Find("height_map") ? overlays.At("height_map").Find("size") : nullptr;
      size && size->is_array() && size->size() == 2 &&
      (static_cast<int>((*size)[0].AsDouble()) != map.cols() || static_cast<int>((*size)[1].AsDouble()) != map.rows())) {
    ThrowBadInput("3D viewer: overlays.json was written for a " + std::to_string(static_cast<int>((*size)[0].AsDouble())) +
                  " x " + std::to_string(static_cast<int>((*size)[1].AsDouble())) + " height map, height.pfm is " +
                  std::to_string(map.cols()) + " x " + std::to_string(map.rows()) + "; grade the specimen again");
  }
  ReadWrinkles(overlays, out);
  ReadPills(overlays, result, out);
  ReadPlanes(overlays, out);
  if (const Json* specimen = overlays.Find("specimen"); specimen && specimen->Find("boundary_px")) {
    out.boundary_px = PolylineOf(specimen->At("boundary_px"), "overlays.json specimen boundary_px");
  } else {
    out.boundary_px = KnownRegionBoundary(map);
  }
  return out;
}

LoadedSpecimen LoadSpecimenFolder(const std::string& folder, const ViewerOptions& options,
                                  const std::function<void(double, const std::string&)>& progress) {
  const auto report = [&](double f, const char* stage) {
    if (progress) progress(f, stage);
  };
  const fs::path dir(folder);
  LoadedSpecimen loaded;
  loaded.folder = folder;
  report(0.0, "height map");
  HeightMap map = ReadHeightMap((dir / "height.pfm").string(), (dir / "height.json").string());

  report(0.3, "overlays");
  std::error_code ec;
  if (fs::exists(dir / "overlays.json", ec)) {
    const Json overlays = Json::ReadFile((dir / "overlays.json").string());
    Json result;
    const bool has_result = fs::exists(dir / "result.json", ec);
    if (has_result) result = Json::ReadFile((dir / "result.json").string());
    loaded.overlays = OverlaysFromResultJson(overlays, has_result ? &result : nullptr, map);
  } else {
    loaded.missing.push_back("overlays.json");
    loaded.overlays.boundary_px = KnownRegionBoundary(map);
  }

  report(0.4, "photo");
  const fs::path photo = dir / "images" / "surface_photo.jpg";
  if (fs::exists(photo, ec)) {
    const cv::Mat bgr = cv::imread(photo.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) {
      ThrowBadInput("3D viewer: '" + photo.string() + "' is not a readable image");
    }
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    loaded.texture = QImage(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step), QImage::Format_RGB888).copy();
  } else {
    loaded.missing.push_back("images/surface_photo.jpg");
  }

  report(0.5, "meshes");
  loaded.surface = PrepareSurface(std::move(map), options);
  report(1.0, "meshes");
  return loaded;
}

}  // namespace fabricqa::ui
