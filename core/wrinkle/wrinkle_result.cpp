#include "core/wrinkle/wrinkle_result.h"

#include <algorithm>
#include <cmath>

namespace fabricqa {

const char* WrinkleTypeName(WrinkleType type) { return type == WrinkleType::kRidge ? "ridge" : "valley"; }

void WrinkleHistogram::Add(double value) {
  if (counts.empty() || !std::isfinite(value)) return;
  const int n = static_cast<int>(counts.size());
  const int bin = static_cast<int>(std::floor((value - min) / bin_width()));
  counts[std::clamp(bin, 0, n - 1)]++;
}

Json WrinkleHistogram::ToJson() const {
  Json j = Json::MakeObject();
  j["min"] = min;
  j["max"] = max;
  j["bin_width"] = bin_width();
  j["counts"] = counts;
  return j;
}

Json WrinkleFeaturesJson(const WrinkleResult& r) {
  Json j = Json::MakeObject();
  j["amplitude_mm"] = r.amplitude_mm;
  j["sharpness"] = r.sharpness;  // null when there is no wrinkle
  j["density_mm_per_cm2"] = r.density_mm_per_cm2;
  j["wrinkle_count"] = static_cast<int>(r.wrinkles.size());
  j["ridge_count"] = r.ridge_count;
  j["valley_count"] = r.valley_count;
  j["total_length_mm"] = r.total_length_mm;
  j["specimen_area_cm2"] = r.specimen_area_cm2;
  j["analysis_spacing_mm"] = r.analysis_spacing_mm;
  j["noise_mm"] = r.noise_mm;
  Json& hist = j["histograms"];
  hist = Json::MakeObject();
  hist["amplitude_mm"] = r.amplitude_histogram.ToJson();
  hist["sharpness"] = r.sharpness_histogram.ToJson();
  return j;
}

namespace {

Json PointsJson(const std::vector<cv::Point2d>& pts, const std::vector<double>* heights) {
  Json a = Json::MakeArray();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::vector<double> p{std::round(pts[i].x * 100) / 100, std::round(pts[i].y * 100) / 100};
    if (heights) p.push_back(std::round((*heights)[i] * 1000) / 1000);
    a.PushBack(Json(p));
  }
  return a;
}

}  // namespace

Json WrinkleResultJson(const WrinkleResult& r) {
  Json j = WrinkleFeaturesJson(r);
  Json timings = Json::MakeObject();
  for (const auto& [name, ms] : r.timings_ms) timings[name] = ms;
  j["timings_ms"] = timings;
  Json list = Json::MakeArray();
  for (const Wrinkle& w : r.wrinkles) {
    Json o = Json::MakeObject();
    o["id"] = w.id;
    o["type"] = WrinkleTypeName(w.type);
    o["length_mm"] = w.length_mm;
    o["orientation_deg"] = w.orientation_deg;
    o["amplitude_mm"] = w.mean_amplitude_mm;
    o["sharpness"] = w.mean_sharpness;
    o["profile_count"] = w.profile_count;
    o["points_px"] = PointsJson(w.points_px, nullptr);
    o["points_mm"] = PointsJson(w.points_mm, nullptr);
    list.PushBack(std::move(o));
  }
  j["wrinkles"] = std::move(list);
  return j;
}

Json WrinkleOverlayJson(const WrinkleResult& r) {
  Json j = Json::MakeObject();
  j["format"] = "fabricqa wrinkle overlay 1";
  j["coordinates"] = "points: [col, row, height_mm] in the height map's pixel grid (height null if unknown)";
  Json list = Json::MakeArray();
  for (const Wrinkle& w : r.wrinkles) {
    Json o = Json::MakeObject();
    o["type"] = WrinkleTypeName(w.type);
    o["amplitude_mm"] = w.mean_amplitude_mm;
    o["points"] = PointsJson(w.points_px, &w.heights_mm);
    list.PushBack(std::move(o));
  }
  j["polylines"] = std::move(list);
  return j;
}

}  // namespace fabricqa
