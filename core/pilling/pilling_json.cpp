#include <cmath>

#include "core/common/error.h"
#include "core/pilling/pilling_result.h"

namespace fabricqa {
namespace {

struct FeatureField {
  const char* name;
  double (*get)(const PillingFeatures&);
};

const std::vector<FeatureField>& FeatureFields() {
  static const std::vector<FeatureField> fields = {
      {"Rq_mm", [](const PillingFeatures& f) { return f.Rq_mm; }},
      {"Sk", [](const PillingFeatures& f) { return f.Sk; }},
      {"tp", [](const PillingFeatures& f) { return f.tp; }},
      {"Np", [](const PillingFeatures& f) { return static_cast<double>(f.Np); }},
      {"Sa_mm2", [](const PillingFeatures& f) { return f.Sa_mm2; }},
      {"Ha_mm", [](const PillingFeatures& f) { return f.Ha_mm; }},
      {"Np_per_cm2", [](const PillingFeatures& f) { return f.Np_per_cm2; }},
      {"Sa_percent", [](const PillingFeatures& f) { return f.Sa_percent; }},
      {"Sq_mm", [](const PillingFeatures& f) { return f.Sq_mm; }},
      {"Ssk", [](const PillingFeatures& f) { return f.Ssk; }},
      {"Sku", [](const PillingFeatures& f) { return f.Sku; }},
      {"Sp_mm", [](const PillingFeatures& f) { return f.Sp_mm; }},
      {"Sv_mm", [](const PillingFeatures& f) { return f.Sv_mm; }},
      {"Sz_mm", [](const PillingFeatures& f) { return f.Sz_mm; }},
      {"Smr", [](const PillingFeatures& f) { return f.Smr; }},
      {"pill_count", [](const PillingFeatures& f) { return static_cast<double>(f.pill_count); }},
      {"fuzz_count", [](const PillingFeatures& f) { return static_cast<double>(f.fuzz_count); }},
      {"pills_per_cm2", [](const PillingFeatures& f) { return f.pills_per_cm2; }},
      {"fuzz_per_cm2", [](const PillingFeatures& f) { return f.fuzz_per_cm2; }},
      {"pill_mean_height_mm", [](const PillingFeatures& f) { return f.pill_mean_height_mm; }},
      {"pill_mean_area_mm2", [](const PillingFeatures& f) { return f.pill_mean_area_mm2; }},
      {"fuzz_coverage_percent", [](const PillingFeatures& f) { return f.fuzz_coverage_percent; }},
      {"fuzz_mean_height_mm", [](const PillingFeatures& f) { return f.fuzz_mean_height_mm; }},
      {"fuzz_p90_height_mm", [](const PillingFeatures& f) { return f.fuzz_p90_height_mm; }},
      {"fuzz_mean_area_mm2", [](const PillingFeatures& f) { return f.fuzz_mean_area_mm2; }},
  };
  return fields;
}

Json Point(double x, double y) { return Json(std::vector<double>{x, y}); }

}  // namespace

const char* ClusterKindName(ClusterKind kind) { return kind == ClusterKind::kPill ? "pill" : "fuzz"; }

const std::vector<std::string>& PillingFeatureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& f : FeatureFields()) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

double PillingFeatureValue(const PillingFeatures& features, const std::string& name) {
  for (const auto& f : FeatureFields()) {
    if (name == f.name) return f.get(features);
  }
  std::string known;
  for (const auto& f : FeatureFields()) known += std::string(known.empty() ? "" : ", ") + f.name;
  ThrowUsage("unknown pilling feature '" + name + "' (known: " + known + ")");
}

std::vector<double> PillingFeatureVector(const PillingFeatures& features, const std::vector<std::string>& names) {
  std::vector<double> v;
  v.reserve(names.size());
  for (const auto& n : names) v.push_back(PillingFeatureValue(features, n));
  return v;
}

Json PillingFeaturesJson(const PillingResult& result) {
  const PillingFeatures& f = result.features;
  Json j = Json::MakeObject();
  j["Rq_mm"] = f.Rq_mm;
  j["Sk"] = f.Sk;
  j["tp"] = f.tp;
  j["Np"] = f.Np;
  j["Sa_mm2"] = f.Sa_mm2;
  j["Ha_mm"] = f.Ha_mm;
  j["Np_per_cm2"] = f.Np_per_cm2;
  j["Sa_percent"] = f.Sa_percent;
  j["pill_count"] = f.pill_count;
  j["fuzz_count"] = f.fuzz_count;
  j["pills_per_cm2"] = f.pills_per_cm2;
  j["fuzz_per_cm2"] = f.fuzz_per_cm2;
  j["pill_mean_height_mm"] = f.pill_mean_height_mm;
  j["pill_mean_area_mm2"] = f.pill_mean_area_mm2;
  j["fuzz_coverage_percent"] = f.fuzz_coverage_percent;
  j["fuzz_mean_height_mm"] = f.fuzz_mean_height_mm;
  j["fuzz_p90_height_mm"] = f.fuzz_p90_height_mm;
  j["fuzz_mean_area_mm2"] = f.fuzz_mean_area_mm2;
  Json& iso = j["iso25178"];
  iso = Json::MakeObject();
  iso["Sq_mm"] = f.Sq_mm;
  iso["Ssk"] = f.Ssk;
  iso["Sku"] = f.Sku;
  iso["Sp_mm"] = f.Sp_mm;
  iso["Sv_mm"] = f.Sv_mm;
  iso["Sz_mm"] = f.Sz_mm;
  iso["Smr"] = f.Smr;
  j["reference_offset_mm"] = result.overlay.reference_offset_mm;
  j["reference_source"] = result.reference_source;
  j["texture_relief_mm"] = result.texture_relief_mm;
  j["texture_peaks"] = result.texture_peaks;
  j["texture_period_mm"] = result.texture_period_mm;
  j["analysed_area_cm2"] = result.analysed_area_cm2;
  Json& lev = j["leveling"];
  lev = Json::MakeObject();
  lev["control_points"] = std::vector<int>{result.leveling.spans_u + 3, result.leveling.spans_v + 3};
  lev["control_spacing_mm"] = std::vector<double>{result.leveling.control_spacing_u_mm, result.leveling.control_spacing_v_mm};
  lev["rational"] = !result.leveling.weights.empty() && cv::countNonZero(result.leveling.weights != 1.0) > 0;
  lev["fit_rms_mm"] = result.leveling.fit_rms_mm;
  lev["downweighted_fraction"] = result.leveling.downweighted_fraction;
  if (!result.warnings.empty()) j["warnings"] = result.warnings;
  return j;
}

Json FuzzingFeaturesJson(const PillingResult& result) {
  const PillingFeatures& f = result.features;
  Json j = Json::MakeObject();
  j["coverage_percent"] = f.fuzz_coverage_percent;
  j["clusters"] = f.fuzz_count;
  j["clusters_per_cm2"] = f.fuzz_per_cm2;
  j["mean_height_mm"] = f.fuzz_mean_height_mm;
  j["p90_height_mm"] = f.fuzz_p90_height_mm;
  j["mean_area_mm2"] = f.fuzz_mean_area_mm2;
  return j;
}

Json ClustersJson(const PillingResult& result, bool include_fuzz) {
  Json a = Json::MakeArray();
  for (const auto& c : result.clusters) {
    if (!include_fuzz && c.kind != ClusterKind::kPill) continue;
    Json p = Json::MakeObject();
    p["kind"] = ClusterKindName(c.kind);
    p["map_px"] = Point(c.center_px.x, c.center_px.y);
    p["center_mm"] = Point(c.center_mm.x, c.center_mm.y);
    p["left_camera_mm"] = std::vector<double>{c.center_left_mm[0], c.center_left_mm[1], c.center_left_mm[2]};
    p["area_mm2"] = c.area_mm2;
    p["height_mm"] = c.height_mm;
    p["height_above_reference_mm"] = c.height_above_reference_mm;
    a.PushBack(std::move(p));
  }
  return a;
}

Json PillingOverlayJson(const PillingResult& result) {
  const PillingOverlay& o = result.overlay;
  Json j = Json::MakeObject();
  j["format"] = "fabricqa pilling overlay 1";
  j["coordinates"] = "height-map samples (col, row); heights in mm of the leveled surface";
  j["reference_height_mm"] = o.reference_height_mm;
  j["reference_offset_mm"] = o.reference_offset_mm;
  j["fabric_level_mm"] = o.fabric_level_mm;
  j["leveled_mean_mm"] = o.leveled_mean_mm;
  Json outlines = Json::MakeArray();
  for (const auto& c : result.clusters) {
    Json item = Json::MakeObject();
    item["kind"] = ClusterKindName(c.kind);
    Json poly = Json::MakeArray();
    for (const auto& p : c.outline_px) poly.PushBack(Point(p.x, p.y));
    item["polygon_px"] = std::move(poly);
    outlines.PushBack(std::move(item));
  }
  j["outlines"] = std::move(outlines);
  Json& grid = j["leveling_grid"];
  grid = Json::MakeObject();
  grid["step_px"] = o.grid_step_px;
  grid["rows"] = o.leveling_grid_mm.rows;
  grid["cols"] = o.leveling_grid_mm.cols;
  Json values = Json::MakeArray();
  for (int r = 0; r < o.leveling_grid_mm.rows; ++r) {
    std::vector<double> row(static_cast<std::size_t>(o.leveling_grid_mm.cols));
    for (int c = 0; c < o.leveling_grid_mm.cols; ++c) row[static_cast<std::size_t>(c)] = o.leveling_grid_mm.at<float>(r, c);
    values.PushBack(Json(row));
  }
  grid["height_mm"] = std::move(values);
  return j;
}

}  // namespace fabricqa
