#pragma once
// From the height map to the specimen's grades: wrinkles and the AATCC TM124 smoothness grade,
// pills and the pilling grade, assembled into result.json (CONTRACTS.md) with the pills' centres
// on the ORIGINAL left image and the pictures a report shows.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/stereo_calibration.h"
#include "core/common/json.h"
#include "core/common/option_set.h"
#include "core/grade/grade_model.h"
#include "core/jobs/job.h"
#include "core/pipeline/background_writes.h"
#include "core/pilling/pilling_options.h"
#include "core/pilling/pilling_result.h"
#include "core/pipeline/reconstruct.h"
#include "core/surface/height_map.h"
#include "core/wrinkle/smoothness_model.h"
#include "core/wrinkle/wrinkle_options.h"
#include "core/wrinkle/wrinkle_result.h"

namespace fabricqa {

struct GradeOptions {
  ReconstructOptions reconstruct;
  WrinkleOptions wrinkle;
  PillingOptions pilling;
  std::string smoothness_model;  // empty: the active model (ModelRegistry, scale "tm124")
  std::string pilling_model;     // empty: the active model (ModelRegistry, scale "astm")
  std::string pilling_standard = "ASTM D3512";  // the name result.json gives the pilling grade
  // Cotton Incorporated fuzzing F1..F6. Empty: the active model (ModelRegistry, scale "fuzz"), and
  // no fuzzing grade when none is installed; "none": no fuzzing grade.
  std::string fuzzing_model;

  void Check() const;
  void Describe(OptionSet& set);
};

std::string DefaultPillingModelPath();

// The grade models, loaded once and shared by every specimen a session grades.
struct GradeModels {
  SmoothnessModel smoothness;
  std::string smoothness_path;
  std::shared_ptr<const GradeModel> pilling;
  std::string pilling_path;
  std::string pilling_id;  // file stem, e.g. "pilling_astm_v1"
  std::shared_ptr<const GradeModel> fuzzing;  // null: no fuzzing grade (none installed or "none")
  std::string fuzzing_path;
  std::string fuzzing_id;

  // Throws Error(kBadInput) naming the file for a missing, corrupt or other-version model.
  static GradeModels Load(const GradeOptions& options);
};

struct SpecimenMeasurement {
  WrinkleResult wrinkles;
  SmoothnessGrade smoothness;
  PillingResult pilling;
  GradePrediction pilling_grade;
  GradePrediction fuzzing_grade;  // class_index -1 when there is no fuzzing model
  Json result;    // result.json
  Json overlays;  // overlays.json: wrinkle polylines, pill outlines (with heights), reference plane,
                  // leveling grid, specimen boundary
  std::vector<std::pair<std::string, double>> timings_ms;
};

// The last stage of MeasureSpecimen, for callers that run wrinkles and pills as stages of their
// own: fills m.smoothness, m.pilling_grade, m.result and m.overlays from m.wrinkles and m.pilling.
void GradeAndAssemble(const HeightMap& height, const StereoCalibration& calibration, cv::Size left_size,
                      const GradeModels& models, const GradeOptions& options, SpecimenMeasurement& m);

// calibration: the one the images were taken with (for the pills' left_px); left_size: the
// original left image's size.
SpecimenMeasurement MeasureSpecimen(const HeightMap& height, const StereoCalibration& calibration,
                                    cv::Size left_size, const GradeModels& models, const GradeOptions& options,
                                    const StageProgress& progress = {}, const CancellationToken* cancel = nullptr);

// The pictures for reports and the results panel, written into dir/images; their paths go into
// result["artifacts"]. The photo is the original left image, reduced.
// With the calibration the images were taken with, also images/surface_photo.jpg: the photo on
// the height map's grid, which the 3D viewer drapes over the surface.
void WriteReportImages(const std::string& dir, const cv::Mat& left_image, const HeightMap& height,
                       SpecimenMeasurement& measurement, const StereoCalibration* calibration = nullptr);
// The same pictures drawn, encoded and written on `writes` (each on its own thread; not waited
// for); the artifacts are entered in measurement.result at once. The wrinkles and pills are
// copied; left_image and the height map are shared: do not change them afterwards.
void StartWritingReportImages(BackgroundWrites& writes, const std::string& dir, const cv::Mat& left_image,
                              const HeightMap& height, SpecimenMeasurement& measurement,
                              const StereoCalibration* calibration = nullptr);

// result.json and overlays.json into dir (atomic).
void WriteMeasurement(const std::string& dir, const SpecimenMeasurement& measurement);

// The flat feature list the results store keeps for queries ("wrinkle.amplitude_mm", ...).
std::vector<std::pair<std::string, double>> FlatFeatures(const Json& result);

}  // namespace fabricqa
