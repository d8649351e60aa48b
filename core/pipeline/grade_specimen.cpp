#include "core/pipeline/grade_specimen.h"

#include <cmath>
#include <filesystem>
#include <memory>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/paths.h"
#include "core/common/stopwatch.h"
#include "core/common/version.h"
#include "core/grade/grading_resolution.h"
#include "core/grade/model_registry.h"
#include "core/pilling/measure_pilling.h"
#include "core/pipeline/report_images.h"
#include "core/wrinkle/wrinkle_measure.h"

namespace fabricqa {
namespace fs = std::filesystem;

void GradeOptions::Check() const {
  reconstruct.Check();
  wrinkle.Check();
  pilling.Check();
  CheckOption(pilling_standard == "ASTM D3512" || pilling_standard == "ASTM D4970" || pilling_standard == "ISO 12945",
              "pilling_standard", "ASTM D3512, ASTM D4970 or ISO 12945");
}

void GradeOptions::Describe(OptionSet& set) {
  reconstruct.Describe(set);
  wrinkle.Describe(set);
  pilling.Describe(set);
  set.Add("smoothness_model", &smoothness_model, "AATCC TM124 model file (empty: the active model)");
  set.Add("pilling_model", &pilling_model, "pilling grade model file (empty: the active model)");
  set.Add("pilling_standard", &pilling_standard, "standard the pilling grade is reported under",
          {"ASTM D3512", "ASTM D4970", "ISO 12945"});
  set.Add("fuzzing_model", &fuzzing_model,
          "Cotton Inc. fuzzing model file (empty: the active one if installed; none: no fuzzing grade)");
}

std::string DefaultPillingModelPath() { return (fs::path(ResourcesDir()) / "models" / "pilling_astm_v1.json").string(); }

GradeModels GradeModels::Load(const GradeOptions& options) {
  GradeModels m;
  // The lab's activated models unless the options name a file.
  const ModelRegistry registry;
  m.smoothness_path = options.smoothness_model.empty() ? registry.ActivePath("tm124") : options.smoothness_model;
  m.smoothness = ReadSmoothnessModel(m.smoothness_path);
  m.pilling_path = options.pilling_model.empty() ? registry.ActivePath("astm") : options.pilling_model;
  m.pilling = std::make_shared<const GradeModel>(GradeModel::Load(m.pilling_path));
  m.pilling_id = fs::path(m.pilling_path).stem().string();
  if (options.fuzzing_model != "none") {
    if (!options.fuzzing_model.empty()) {
      m.fuzzing_path = options.fuzzing_model;
    } else {
      // Optional: an installation without a fuzzing model grades pilling only.
      try {
        m.fuzzing_path = registry.ActivePath("fuzz");
      } catch (const Error& e) {
        FQA_LOG_INFO << "no fuzzing grade: " << e.what();
      }
    }
    if (!m.fuzzing_path.empty()) {
      m.fuzzing = std::make_shared<const GradeModel>(GradeModel::Load(m.fuzzing_path));
      if (m.fuzzing->scale() != GradeScale::kCottonFuzzing) {
        ThrowBadInput("fuzzing model '" + m.fuzzing_path + "' is a model of the " + GetScale(m.fuzzing->scale()).key +
                      " scale, not the Cotton Incorporated fuzzing scale (train one with train-pilling --scale fuzz)");
      }
      m.fuzzing_id = fs::path(m.fuzzing_path).stem().string();
    }
  }
  return m;
}

namespace {

Json Histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  std::vector<double> edges, counts(static_cast<std::size_t>(bins), 0.0);
  for (int i = 0; i <= bins; ++i) edges.push_back(lo + (hi - lo) * i / bins);
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    const int b = std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1);
    counts[static_cast<std::size_t>(b)] += 1;
  }
  Json j = Json::MakeObject();
  j["edges"] = edges;
  j["counts"] = counts;
  return j;
}

Json FromWrinkleHistogram(const WrinkleHistogram& h) {
  std::vector<double> edges, counts;
  for (std::size_t i = 0; i <= h.counts.size(); ++i) edges.push_back(h.min + h.bin_width() * static_cast<double>(i));
  for (int c : h.counts) counts.push_back(c);
  Json j = Json::MakeObject();
  j["edges"] = edges;
  j["counts"] = counts;
  return j;
}

// The outline of the largest connected region of known heights, simplified to half a sample:
// where the viewer draws the specimen's edge.
Json SpecimenBoundaryJson(const HeightMap& height) {
  Json points = Json::MakeArray();
  if (height.empty()) return points;
  cv::Mat known = (height.height_mm == height.height_mm);  // NaN != NaN
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(known, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  const std::vector<cv::Point>* largest = nullptr;
  double largest_area = 0;
  for (const auto& c : contours) {
    const double area = cv::contourArea(c);
    if (area > largest_area) largest_area = area, largest = &c;
  }
  if (!largest) return points;
  std::vector<cv::Point> simplified;
  cv::approxPolyDP(*largest, simplified, 0.5, true);
  for (const cv::Point& p : simplified) points.PushBack(std::vector<double>{double(p.x), double(p.y)});
  return points;
}

}  // namespace

SpecimenMeasurement MeasureSpecimen(const HeightMap& height, const StereoCalibration& calibration_in,
                                    cv::Size left_size, const GradeModels& models, const GradeOptions& options,
                                    const StageProgress& progress, const CancellationToken* cancel) {
  options.Check();
  const auto report = [&](double f, const std::string& stage) {
    if (cancel && cancel->cancelled()) throw JobCancelled();
    if (progress) progress(f, stage);
  };
  SpecimenMeasurement m;
  Stopwatch watch;
  report(0.0, "wrinkles");
  m.wrinkles = MeasureWrinkles(height, options.wrinkle,
                               [&](double f, const std::string& s) { report(0.4 * f, "wrinkles: " + s); }, cancel);
  m.timings_ms.emplace_back("wrinkles", watch.ElapsedMs());

  watch.Restart();
  report(0.4, "pills");
  m.pilling = MeasurePilling(height, options.pilling,
                             [&](double f, const std::string& s) { report(0.4 + 0.5 * f, "pills: " + s); }, cancel);
  m.timings_ms.emplace_back("pills", watch.ElapsedMs());

  watch.Restart();
  report(0.9, "grade");
  GradeAndAssemble(height, calibration_in, left_size, models, options, m);
  m.timings_ms.emplace_back("grade", watch.ElapsedMs());
  report(1.0, "grade");
  return m;
}

void GradeAndAssemble(const HeightMap& height, const StereoCalibration& calibration_in, cv::Size left_size,
                      const GradeModels& models, const GradeOptions& options, SpecimenMeasurement& m) {
  m.smoothness = GradeSmoothness(models.smoothness, SmoothnessFeaturesOf(m.wrinkles));
  m.pilling_grade = models.pilling->Predict(PillingFeatureVector(m.pilling.features, models.pilling->feature_names()));

  // result.json, CONTRACTS.md layout plus our fields.
  Json& r = m.result;
  r = Json::MakeObject();
  Json wrinkle = WrinkleFeaturesJson(m.wrinkles);
  wrinkle["grade"]["standard"] = kSmoothnessStandard;
  wrinkle["grade"]["value"] = m.smoothness.grade;
  wrinkle["grade"]["score"] = m.smoothness.score;
  wrinkle["grade"]["model"] = models.smoothness.name;
  r["wrinkle"] = wrinkle;
  Json pilling = PillingFeaturesJson(m.pilling);
  pilling["grade"]["standard"] = options.pilling_standard;
  pilling["grade"]["value"] = m.pilling_grade.grade;
  pilling["grade"]["label"] = m.pilling_grade.label;
  pilling["grade"]["confidence"] = m.pilling_grade.confidence;
  pilling["grade"]["scale"] = GetScale(models.pilling->scale()).key;
  pilling["grade"]["model"] = models.pilling_id;
  r["pilling"] = pilling;
  if (models.fuzzing) {
    // Not in CONTRACTS.md's minimum; an extra top-level object (docs/pilling.md §8).
    m.fuzzing_grade = models.fuzzing->Predict(PillingFeatureVector(m.pilling.features, models.fuzzing->feature_names()));
    r["fuzzing"] = FuzzingFeaturesJson(m.pilling);
    Json& grade = r["fuzzing"]["grade"];
    grade["standard"] = GetScale(GradeScale::kCottonFuzzing).standard;
    grade["value"] = m.fuzzing_grade.grade;
    grade["label"] = m.fuzzing_grade.label;
    grade["confidence"] = m.fuzzing_grade.confidence;
    grade["scale"] = GetScale(GradeScale::kCottonFuzzing).key;
    grade["model"] = models.fuzzing_id;
  }

  // Pills at the ORIGINAL left pixel grid: their 3D centres projected through the left camera.
  const StereoCalibration calibration = calibration_in.ForImageSize(left_size);
  std::vector<cv::Point3d> centres;
  std::vector<const FibreCluster*> pills;
  for (const FibreCluster& c : m.pilling.clusters) {
    if (c.kind != ClusterKind::kPill) continue;
    pills.push_back(&c);
    centres.emplace_back(c.center_left_mm[0], c.center_left_mm[1], c.center_left_mm[2]);
  }
  std::vector<cv::Point2d> pixels;
  if (!centres.empty()) {
    cv::projectPoints(centres, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(calibration.K1),
                      cv::Mat(calibration.D1), pixels);
  }
  Json pill_list = Json::MakeArray();
  std::vector<double> pill_heights;
  for (std::size_t i = 0; i < pills.size(); ++i) {
    const FibreCluster& c = *pills[i];
    Json p = Json::MakeObject();
    p["left_px"] = std::vector<double>{pixels[i].x, pixels[i].y};
    p["area_mm2"] = c.area_mm2;
    p["height_mm"] = c.height_mm;
    p["height_above_reference_mm"] = c.height_above_reference_mm;
    p["center_mm"] = std::vector<double>{c.center_mm.x, c.center_mm.y};
    p["map_px"] = std::vector<double>{c.center_px.x, c.center_px.y};
    p["left_camera_mm"] = std::vector<double>{c.center_left_mm[0], c.center_left_mm[1], c.center_left_mm[2]};
    pill_list.PushBack(p);
    pill_heights.push_back(c.height_mm);
  }
  r["pills"] = pill_list;
  r["specimen_area_cm2"] = m.wrinkles.specimen_area_cm2;
  r["height_valid_fraction"] = height.valid_fraction();
  // Not in CONTRACTS.md's minimum: why the grades may not be trusted (an empty array when none).
  const std::vector<std::string> warnings = GradingResolutionWarnings(height.spacing_mm);
  for (const std::string& w : warnings) FQA_LOG_WARNING << "grade: " << w;
  r["warnings"] = warnings;
  Json& histograms = r["histograms"];
  histograms["wrinkle_amplitude_mm"] = FromWrinkleHistogram(m.wrinkles.amplitude_histogram);
  histograms["wrinkle_sharpness"] = FromWrinkleHistogram(m.wrinkles.sharpness_histogram);
  histograms["pill_height_mm"] = Histogram(pill_heights, 0, 2.0, 20);
  r["software"] = std::string("FabricQA ") + kVersion + " (" + kGitRevision + ")";
  r["models"]["smoothness"] = models.smoothness_path;
  r["models"]["pilling"] = models.pilling_path;
  if (models.fuzzing) r["models"]["fuzzing"] = models.fuzzing_path;
  Json& timings = r["timings_ms"];
  timings = Json::MakeObject();
  for (const auto& [k, v] : m.wrinkles.timings_ms) timings["wrinkles." + k] = v;
  for (const auto& [k, v] : m.pilling.timings_ms) timings["pills." + k] = v;
  for (const auto& [k, v] : m.timings_ms) timings[k] = v;

  m.overlays = Json::MakeObject();
  m.overlays["height_map"]["size"] = std::vector<int>{height.cols(), height.rows()};
  m.overlays["height_map"]["spacing_mm"] = height.spacing_mm;
  m.overlays["wrinkles"] = WrinkleOverlayJson(m.wrinkles);
  m.overlays["pilling"] = PillingOverlayJson(m.pilling);
  // The viewer labels each pill with the height result.json reports; the outlines above are
  // every cluster (fuzz too) without heights, so pair them here rather than by list order.
  Json viewer_pills = Json::MakeArray();
  for (std::size_t i = 0; i < pills.size(); ++i) {
    Json p = Json::MakeObject();
    p["id"] = static_cast<int>(i + 1);
    p["map_px"] = std::vector<double>{pills[i]->center_px.x, pills[i]->center_px.y};
    p["height_mm"] = pills[i]->height_mm;
    Json outline = Json::MakeArray();
    for (const cv::Point2f& q : pills[i]->outline_px) outline.PushBack(std::vector<double>{q.x, q.y});
    p["outline_px"] = std::move(outline);
    viewer_pills.PushBack(std::move(p));
  }
  m.overlays["pills"] = std::move(viewer_pills);
  m.overlays["specimen"]["boundary_px"] = SpecimenBoundaryJson(height);
}

void WriteReportImages(const std::string& dir, const cv::Mat& left_image, const HeightMap& height,
                       SpecimenMeasurement& m, const StereoCalibration* calibration) {
  BackgroundWrites writes;
  StartWritingReportImages(writes, dir, left_image, height, m, calibration);
  writes.Wait();
}

void StartWritingReportImages(BackgroundWrites& writes, const std::string& dir, const cv::Mat& left_image,
                              const HeightMap& height_in, SpecimenMeasurement& m,
                              const StereoCalibration* calibration) {
  const fs::path images = fs::path(dir) / "images";
  std::error_code ec;
  fs::create_directories(images, ec);
  if (ec) ThrowBadInput("cannot create '" + images.string() + "': " + ec.message());
  const auto artifact = [&](const std::string& name) {
    const std::string path = (images / name).string();
    m.result["artifacts"][fs::path(name).stem().string()] = fs::absolute(path).string();
    return path;
  };
  // Drawing and encoding is most of the work (range_map.png alone is ~6 MB at full resolution):
  // each picture on its own thread, from data that stays as it is while they run.
  const auto height = std::make_shared<const HeightMap>(height_in);
  const auto wrinkles = std::make_shared<const WrinkleResult>(m.wrinkles);
  const auto pilling = std::make_shared<const PillingResult>(m.pilling);
  writes.Start([path = artifact("photo.jpg"), left_image] {
    cv::Mat photo = left_image;
    if (photo.cols > 1600) cv::resize(photo, photo, {}, 1600.0 / photo.cols, 1600.0 / photo.cols, cv::INTER_AREA);
    WriteImageAtomically(path, photo);
  });
  writes.Start([path = artifact("range_map.png"), height] { WriteImageAtomically(path, RangeMapImage(*height)); });
  writes.Start([path = artifact("wrinkle_map.png"), height, wrinkles] {
    WriteImageAtomically(path, WrinkleMapImage(*height, *wrinkles));
  });
  writes.Start([path = artifact("pill_map.png"), height, pilling] {
    WriteImageAtomically(path, PillMapImage(*height, *pilling));
  });
  if (calibration) {
    writes.Start([path = artifact("surface_photo.jpg"), left_image, height, calibration = *calibration] {
      WriteImageAtomically(path, SurfacePhotoImage(left_image, *height, calibration));
    });
  }
}

void WriteMeasurement(const std::string& dir, const SpecimenMeasurement& m) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  WriteFileAtomically((fs::path(dir) / "result.json").string(), m.result.Dump(2) + "\n");
  WriteFileAtomically((fs::path(dir) / "overlays.json").string(), m.overlays.Dump() + "\n");
}

std::vector<std::pair<std::string, double>> FlatFeatures(const Json& result) {
  std::vector<std::pair<std::string, double>> out;
  for (const char* section : {"wrinkle", "pilling"}) {
    const Json* s = result.Find(section);
    if (!s || !s->is_object()) continue;
    for (const auto& [key, value] : s->AsObject()) {
      if (value.is_number()) out.emplace_back(std::string(section) + "." + key, value.AsDouble());
    }
  }
  if (const Json* a = result.Find("specimen_area_cm2"); a && a->is_number()) out.emplace_back("specimen_area_cm2", a->AsDouble());
  return out;
}

}  // namespace fabricqa
