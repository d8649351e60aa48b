#pragma once
// Grading one captured pair as a job: rectify, match, surface, wrinkles, pills, grade, store
// (and report). The pair's files are on disk before the job starts; every stage is a plain
// function on the job's state, so the GUI's queue and fabricqa-cli run the same code.
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "core/calib/stereo_calibration.h"
#include "core/jobs/job.h"
#include "core/pipeline/background_writes.h"
#include "core/pipeline/grade_specimen.h"
#include "core/pipeline/reconstruct.h"
#include "core/report/pdf_report.h"
#include "core/store/records.h"

namespace fabricqa {

struct GradeJobInput {
  std::string left_path, right_path;  // the captured (or imported) pair, already on disk
  StereoCalibration calibration;
  std::string calibration_path;
  std::string out_dir;                // reconstruction, result.json, images
  std::string db_path;                // results database; empty = do not store
  SpecimenRecord specimen;            // stored with the result; code must be unused
  std::string captured_utc;
  std::string sidecar_json;
  bool pair_complete = true;
  std::string pdf_path, csv_path;     // the single-specimen report (needs db_path)
  ReportOptions report;
  // Re-grading a stored capture: the new measurement is attached to it (ResultsStore::AddRegrade)
  // and the specimen and capture are not stored again.
  std::int64_t regrade_capture_id = 0;
  // A repetition of a repeatability study: the specimen may be stored already (it is the same
  // piece of fabric every time); the capture is marked with the study.
  std::string study;
  // The triplicate test the specimen is captured into (it must exist); empty = none.
  std::string test_code;
};

// The input that re-grades stored capture `capture_id` of `db_path`: its pair (checked against the
// stored SHA-256, so a changed file is refused rather than graded as the old capture), its
// calibration (the file recorded, else the stored calib.yaml written into out_dir) and its
// specimen. Error(kBadInput) naming what is missing.
GradeJobInput RegradeJobInput(const std::string& db_path, std::int64_t capture_id, const std::string& out_dir);

struct GradeJobOutput {
  Reconstruction reconstruction;
  SpecimenMeasurement measurement;
  std::int64_t measurement_id = 0;
  Json summary;  // what the CLI prints
};

class GradeJob {
 public:
  GradeJob(GradeJobInput input, GradeOptions options, std::shared_ptr<const GradeModels> models);

  // The job's stages in order; they share this object (keep it alive while the job runs).
  std::vector<JobStage> Stages();
  // All stages synchronously (fabricqa-cli). Throws what a stage throws.
  void RunAll(const StageProgress& progress = {}, const CancellationToken* cancel = nullptr);

  const GradeJobInput& input() const { return input_; }
  const GradeJobOutput& output() const { return output_; }

 private:
  void Rectify();
  void Match(const StageProgress& progress, const CancellationToken* cancel);
  void Surface();
  void Wrinkles(const StageProgress& progress, const CancellationToken* cancel);
  void Pills(const StageProgress& progress, const CancellationToken* cancel);
  void Grade();
  void Store();
  void Report();

  GradeJobInput input_;
  GradeOptions options_;
  std::shared_ptr<const GradeModels> models_;
  cv::Mat left_, right_rectified_;
  GradeJobOutput output_;
  // The input images' SHA-256 for the store, hashed while the grade stage waits for its files.
  std::future<std::pair<std::string, std::string>> input_hashes_;
  // The output files, written while the later stages run; the grade stage waits for all of them
  // before result.json. Last member: destroyed (waited for) first.
  BackgroundWrites writes_;
};

}  // namespace fabricqa
