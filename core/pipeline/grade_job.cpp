#include "core/pipeline/grade_job.h"

#include <filesystem>
#include <future>
#include <tuple>

#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_file.h"
#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/image_io.h"
#include "core/common/sha256.h"
#include "core/common/stopwatch.h"
#include "core/common/version.h"
#include "core/grade/grade_scale.h"
#include "core/pilling/measure_pilling.h"
#include "core/report/csv_report.h"
#include "core/store/results_store.h"
#include "core/wrinkle/wrinkle_measure.h"

namespace fabricqa {
namespace fs = std::filesystem;

GradeJob::GradeJob(GradeJobInput input, GradeOptions options, std::shared_ptr<const GradeModels> models)
    : input_(std::move(input)), options_(std::move(options)), models_(std::move(models)) {
  options_.Check();
  if (!models_) throw Error(ErrorKind::kInternal, "GradeJob needs its grade models");
  if ((!input_.pdf_path.empty() || !input_.csv_path.empty()) && input_.db_path.empty()) {
    ThrowUsage("a report needs the results database (--db): it is made from the stored result");
  }
}

std::vector<JobStage> GradeJob::Stages() {
  // Weights: roughly the share of the time each stage takes on a full-resolution pair.
  std::vector<JobStage> stages;
  stages.push_back({"rectify", 1, [this](JobContext&) { Rectify(); }});
  stages.push_back({"match", 6, [this](JobContext& ctx) {
                      Match([&](double f, const std::string& s) { ctx.Progress(f, s); }, ctx.token().get());
                    }});
  stages.push_back({"surface", 1.5, [this](JobContext&) { Surface(); }});
  stages.push_back({"wrinkles", 1, [this](JobContext& ctx) {
                      Wrinkles([&](double f, const std::string& s) { ctx.Progress(f, s); }, ctx.token().get());
                    }});
  stages.push_back({"pills", 1, [this](JobContext& ctx) {
                      Pills([&](double f, const std::string& s) { ctx.Progress(f, s); }, ctx.token().get());
                    }});
  stages.push_back({"grade", 0.5, [this](JobContext&) { Grade(); }});
  if (!input_.db_path.empty()) stages.push_back({"store", 0.3, [this](JobContext&) { Store(); }});
  if (!input_.pdf_path.empty() || !input_.csv_path.empty()) {
    stages.push_back({"report", 0.5, [this](JobContext&) { Report(); }});
  }
  return stages;
}

void GradeJob::RunAll(const StageProgress& progress, const CancellationToken* cancel) {
  const auto stages = Stages();
  double total = 0, done = 0;
  for (const auto& s : stages) total += s.weight;
  auto token = std::make_shared<CancellationToken>();
  std::any unused_result;
  for (const auto& s : stages) {
    const double weight = s.weight;
    JobContext ctx(token,
                   [&](double f, const std::string& message) {
                     if (cancel && cancel->cancelled()) token->Cancel();
                     if (progress) progress((done + f * weight) / total, s.label + (message.empty() ? "" : ": " + message));
                   },
                   &unused_result);
    if (cancel && cancel->cancelled()) throw JobCancelled();
    if (progress) progress(done / total, s.label);
    s.run(ctx);
    done += weight;
  }
  if (progress) progress(1.0, "done");
}

void GradeJob::Rectify() {
  Stopwatch watch;
  // The maps while the pair is decoded, unless the capture made them already (then it is a
  // lookup in the rectification cache).
  std::future<void> prepared = std::async(std::launch::async, [this] {
    PrepareRectification(input_.calibration, options_.reconstruct);
  });
  cv::Mat right;
  std::tie(left_, right) = ReadImagePair(input_.left_path, input_.right_path, cv::IMREAD_COLOR);
  prepared.get();
  output_.reconstruction.timings_ms.emplace_back("read_images", watch.ElapsedMs());
  ReconstructRectify(left_, right, input_.calibration, options_.reconstruct, output_.reconstruction, right_rectified_);
}

void GradeJob::Match(const StageProgress& progress, const CancellationToken* cancel) {
  ReconstructMatch(right_rectified_, options_.reconstruct, output_.reconstruction, progress, cancel);
  right_rectified_.release();
  StartWritingDisparity(writes_, input_.out_dir, output_.reconstruction);
}

void GradeJob::Surface() {
  ReconstructSurface(input_.calibration, options_.reconstruct, output_.reconstruction);
  StartWritingSurface(writes_, input_.out_dir, output_.reconstruction, options_.reconstruct.mesh_step);
}

void GradeJob::Wrinkles(const StageProgress& progress, const CancellationToken* cancel) {
  Stopwatch watch;
  output_.measurement.wrinkles = MeasureWrinkles(output_.reconstruction.height, options_.wrinkle, progress, cancel);
  output_.measurement.timings_ms.emplace_back("wrinkles", watch.ElapsedMs());
}

void GradeJob::Pills(const StageProgress& progress, const CancellationToken* cancel) {
  Stopwatch watch;
  output_.measurement.pilling = MeasurePilling(output_.reconstruction.height, options_.pilling, progress, cancel);
  output_.measurement.timings_ms.emplace_back("pills", watch.ElapsedMs());
}

void GradeJob::Grade() {
  Stopwatch watch;
  if (!input_.db_path.empty() && input_.regrade_capture_id == 0 && !input_hashes_.valid()) {
    input_hashes_ = std::async(std::launch::async, [left = input_.left_path, right = input_.right_path] {
      return std::pair{Sha256OfFile(left), Sha256OfFile(right)};
    });
  }
  SpecimenMeasurement& m = output_.measurement;
  GradeAndAssemble(output_.reconstruction.height, input_.calibration, left_.size(), *models_, options_, m);
  StartWritingReportImages(writes_, input_.out_dir, left_, output_.reconstruction.height, m, &input_.calibration);
  m.result["valid_fraction"] = output_.reconstruction.valid_fraction;
  for (const auto& [stage, ms] : output_.reconstruction.timings_ms) m.result["timings_ms"][stage] = ms;
  m.result["timings_ms"]["grade"] = watch.ElapsedMs();
  // result.json names every file of the result: it is written once they all are.
  Stopwatch files_watch;
  writes_.Wait();
  m.result["timings_ms"]["files_wait"] = files_watch.ElapsedMs();
  m.result["inputs"]["left"] = input_.left_path;
  m.result["inputs"]["right"] = input_.right_path;
  m.result["inputs"]["calibration"] = input_.calibration_path;
  WriteMeasurement(input_.out_dir, m);

  Json& s = output_.summary;
  s = ReconstructionSummary(output_.reconstruction);
  s["wrinkle"] = m.result.At("wrinkle");
  s["pilling"] = m.result.At("pilling");
  s["pill_count"] = static_cast<int>(m.result.At("pills").size());
  s["specimen_area_cm2"] = m.result.At("specimen_area_cm2");
  s["timings_ms"] = m.result.At("timings_ms");
  s["out"] = input_.out_dir;
  s["result"] = (fs::path(input_.out_dir) / "result.json").string();
}

void GradeJob::Store() {
  Stopwatch watch;
  auto store = ResultsStore::Open(input_.db_path);
  SpecimenRecord specimen = input_.specimen;
  if (specimen.code.empty()) ThrowUsage("storing a result needs a specimen ID");
  const StereoCalibration& c = input_.calibration;
  if (!c.meta.id.empty()) {
    CalibrationRecord record;
    record.id = c.meta.id;
    record.created_utc = c.meta.created_utc;
    record.file_path = input_.calibration_path;
    if (!input_.calibration_path.empty() && fs::exists(input_.calibration_path)) {
      record.yaml = ReadFileBytes(input_.calibration_path);
    }
    record.rms_px = c.rms;
    record.baseline_mm = c.baseline_mm();
    record.left_serial = c.meta.left_serial;
    record.right_serial = c.meta.right_serial;
    store->AddCalibration(record);
  }
  MeasurementRecord measurement;
  measurement.software_version = std::string(kVersion) + " (" + kGitRevision + ")";
  measurement.valid_fraction = output_.reconstruction.valid_fraction;
  measurement.result_json = output_.measurement.result.Dump();
  for (const auto& [name, value] : FlatFeatures(output_.measurement.result)) measurement.features[name] = value;
  const SpecimenMeasurement& m = output_.measurement;
  measurement.grades.push_back({0, kSmoothnessStandard, m.smoothness.grade, m.smoothness.score, models_->smoothness.name});
  measurement.grades.push_back({0, options_.pilling_standard, m.pilling_grade.grade,
                                m.pilling_grade.confidence > 0 ? std::optional<double>(m.pilling_grade.confidence)
                                                               : std::nullopt,
                                models_->pilling_id});
  if (models_->fuzzing) {
    // Stored like the pilling grade, so the history, the reports and overrides see it.
    measurement.grades.push_back({0, GetScale(GradeScale::kCottonFuzzing).standard, m.fuzzing_grade.grade,
                                  m.fuzzing_grade.confidence > 0 ? std::optional<double>(m.fuzzing_grade.confidence)
                                                                 : std::nullopt,
                                  models_->fuzzing_id});
  }
  if (input_.regrade_capture_id > 0) {
    measurement.capture_id = input_.regrade_capture_id;
    output_.measurement_id = store->AddRegrade(measurement);
  } else {
    std::int64_t specimen_id = 0;
    if (!input_.study.empty()) {
      if (const auto existing = store->FindSpecimen(specimen.code)) specimen_id = existing->id;
    }
    if (specimen_id == 0) specimen_id = store->AddSpecimen(specimen);
    if (!input_.test_code.empty()) {
      const auto test = store->TestOfSpecimen(specimen_id);
      if (!test || test->code != input_.test_code) store->AddSpecimenToTest(input_.test_code, specimen_id);
    }
    CaptureRecord capture;
    capture.specimen_id = specimen_id;
    capture.captured_utc = input_.captured_utc;
    capture.left_path = fs::absolute(input_.left_path).string();
    capture.right_path = fs::absolute(input_.right_path).string();
    if (input_hashes_.valid()) {
      std::tie(capture.left_sha256, capture.right_sha256) = input_hashes_.get();
    } else {
      capture.left_sha256 = Sha256OfFile(input_.left_path);
      capture.right_sha256 = Sha256OfFile(input_.right_path);
    }
    capture.calibration_id = c.meta.id;
    capture.sidecar_json = input_.sidecar_json;
    capture.complete = input_.pair_complete;
    capture.study = input_.study;
    measurement.capture_id = store->AddCapture(capture);
    output_.measurement_id = store->AddMeasurement(measurement);
  }
  output_.summary["db"] = input_.db_path;
  output_.summary["measurement_id"] = static_cast<long long>(output_.measurement_id);
  output_.summary["timings_ms"]["store"] = watch.ElapsedMs();
}

GradeJobInput RegradeJobInput(const std::string& db_path, std::int64_t capture_id, const std::string& out_dir) {
  auto store = ResultsStore::Open(db_path, SqliteDb::Mode::kReadOnly);
  const auto capture = store->GetCapture(capture_id);
  if (!capture) ThrowBadInput("capture " + std::to_string(capture_id) + " is not in '" + db_path + "'");
  const auto specimen = store->GetSpecimen(capture->specimen_id);
  if (!specimen) ThrowBadInput("the specimen of capture " + std::to_string(capture_id) + " is missing in '" + db_path + "'");
  for (const auto& [path, sha] : {std::pair{capture->left_path, capture->left_sha256},
                                  std::pair{capture->right_path, capture->right_sha256}}) {
    if (!fs::exists(path)) {
      ThrowBadInput("the image '" + path + "' of specimen '" + specimen->code +
                    "' is gone; it cannot be re-graded (restore the session folder)");
    }
    if (Sha256OfFile(path) != sha) {
      ThrowBadInput("the image '" + path + "' of specimen '" + specimen->code +
                    "' changed since it was captured (SHA-256 differs); it is not re-graded");
    }
  }
  GradeJobInput input;
  input.left_path = capture->left_path;
  input.right_path = capture->right_path;
  input.out_dir = out_dir;
  input.db_path = db_path;
  input.specimen = *specimen;
  input.captured_utc = capture->captured_utc;
  input.sidecar_json = capture->sidecar_json;
  input.pair_complete = capture->complete;
  input.regrade_capture_id = capture_id;
  input.study = capture->study;
  std::optional<CalibrationRecord> calibration;
  if (!capture->calibration_id.empty()) calibration = store->GetCalibration(capture->calibration_id);
  const fs::path beside = fs::path(capture->left_path).parent_path() / "calib.yaml";
  if (calibration && !calibration->file_path.empty() && fs::exists(calibration->file_path)) {
    input.calibration_path = calibration->file_path;
  } else if (calibration && !calibration->yaml.empty()) {
    fs::create_directories(out_dir);
    input.calibration_path = (fs::path(out_dir) / "calib.yaml").string();
    WriteFileAtomically(input.calibration_path, calibration->yaml);
  } else if (fs::exists(beside)) {
    input.calibration_path = beside.string();
  } else {
    ThrowBadInput("the calibration of specimen '" + specimen->code + "' (" +
                  (capture->calibration_id.empty() ? std::string("none recorded") : capture->calibration_id) +
                  ") is not stored and no calib.yaml is next to its images; it cannot be re-graded");
  }
  input.calibration = ReadCalibration(input.calibration_path);
  return input;
}

void GradeJob::Report() {
  auto store = ResultsStore::Open(input_.db_path, SqliteDb::Mode::kReadOnly);
  ResultQuery query;
  query.specimen_code = input_.specimen.code;
  const auto rows = store->Query(query);
  if (rows.empty()) throw Error(ErrorKind::kInternal, "the stored result of '" + input_.specimen.code + "' was not found");
  if (!input_.pdf_path.empty()) {
    std::optional<ReportCalibration> calibration;
    if (const auto c = store->GetCalibration(rows.front().capture.calibration_id)) {
      calibration = ReportCalibration{c->id, c->created_utc, c->rms_px};
    }
    WriteSpecimenReport(input_.pdf_path, rows, calibration, input_.report);
    output_.summary["pdf"] = input_.pdf_path;
  }
  if (!input_.csv_path.empty()) {
    WriteResultsCsv(input_.csv_path, rows);
    output_.summary["csv"] = input_.csv_path;
  }
}

}  // namespace fabricqa
