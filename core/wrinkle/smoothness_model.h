#pragma once
// AATCC TM124 smoothness appearance from wrinkle features. The model is data, not code: a
// versioned JSON file with the features it uses, its coefficients, the training set it was fitted
// on and how well it fits (R^2 per feature and combined, leave-one-out error in grade units).
// The default one (resources/models/smoothness_tm124_v1.json) is fitted on METHOD.md's
// Table 5.1; labs refit it from their own rated specimens.
#include <string>
#include <utility>
#include <vector>

#include "core/common/json.h"
#include "core/wrinkle/wrinkle_result.h"

namespace fabricqa {

inline constexpr int kSmoothnessModelFormatVersion = 1;
inline constexpr const char* kSmoothnessModelFormat = "fabricqa smoothness model";
inline constexpr const char* kSmoothnessStandard = "AATCC TM124";

struct SmoothnessFeatures {
  double amplitude_mm = 0;
  double sharpness = 0;  // NaN when there is no wrinkle
  double density_mm_per_cm2 = 0;
  int wrinkle_count = -1;  // -1: unknown (training rows); 0: a measured specimen without wrinkles
};
SmoothnessFeatures SmoothnessFeaturesOf(const WrinkleResult& result);
// "amplitude_mm", "sharpness", "density_mm_per_cm2".
const std::vector<std::string>& SmoothnessFeatureNames();
double SmoothnessFeatureValue(const SmoothnessFeatures& features, const std::string& name);

// One rated specimen: its measured features and the observers' ratings (TM124: three observers,
// each assigning the nearest replica or a midway grade).
struct SmoothnessSpecimen {
  std::string id;
  SmoothnessFeatures features;
  std::vector<double> ratings;
  double MeanRating() const;
};

struct SmoothnessFitStatistics {
  int specimen_count = 0;
  double r2 = 0;                  // combined model, on the training set
  double rmse = 0;                // grade units, on the training set
  double loo_rmse = 0;            // leave-one-out (each specimen predicted by a model fitted without it)
  double loo_max_abs_error = 0;
  std::vector<std::pair<std::string, double>> r2_per_feature;  // single-feature linear fits
  std::vector<double> loo_residuals;  // rating - prediction, per specimen
};

struct SmoothnessModel {
  int format_version = kSmoothnessModelFormatVersion;
  std::string name;
  std::string standard = kSmoothnessStandard;
  std::vector<std::string> features;
  double intercept = 5;
  std::vector<double> coefficients;  // one per feature
  SmoothnessFitStatistics fit;
  std::vector<SmoothnessSpecimen> training_set;
  std::string training_source;  // where the training set came from
  std::string created;          // ISO 8601 UTC
  std::string reproduce;        // command that recreates this file
  std::string notes;            // why these features, known limits

  // Continuous score on the 1..5 scale (clamped). A specimen in which no wrinkle was found is
  // SA-5 by the replicas' definition ("very smooth"), whatever the intercept says.
  double Score(const SmoothnessFeatures& features) const;
};

struct SmoothnessGrade {
  double score = 5;  // continuous
  double grade = 5;  // nearest replica: 1, 2, 3, 3.5, 4, 5
};
SmoothnessGrade GradeSmoothness(const SmoothnessModel& model, const SmoothnessFeatures& features);
// {"standard": "AATCC TM124", "value": grade, "score": .., "model": name}: the "grade" object of
// result.json's "wrinkle" (CONTRACTS.md).
Json SmoothnessGradeJson(const SmoothnessModel& model, const SmoothnessGrade& grade);
// Nearest of the six TM124 replicas (1, 2, 3, 3.5, 4, 5).
double NearestReplicaGrade(double score);

// Ordinary least squares rating ~ intercept + sum c_i feature_i, with R^2 per feature and
// leave-one-out error. Throws Error(kBadInput) when there are too few specimens (features + 2),
// a feature is unknown or missing (NaN) in a row, or a rating lies outside 1..5.
SmoothnessModel FitSmoothnessModel(const std::vector<SmoothnessSpecimen>& specimens,
                                   const std::vector<std::string>& features, const std::string& name,
                                   const std::string& training_source);

// Fit statistics for display before a model is activated: R^2, LOO error, per-feature R^2.
Json SmoothnessFitJson(const SmoothnessModel& model);

// The ten specimens of METHOD.md Table 5.1 (thesis Table 5.1; one visual rating each).
std::vector<SmoothnessSpecimen> ThesisTable51Specimens();

// CSV with a header row: id, amplitude_mm, sharpness, density_mm_per_cm2, then one or more
// rating columns (rating_1, rating_2, rating_3 ...). '#' lines are comments; an empty feature
// cell is unknown (allowed only for features the model does not use).
std::vector<SmoothnessSpecimen> ReadSmoothnessSpecimensCsv(const std::string& path);

Json SmoothnessModelToJson(const SmoothnessModel& model);
// Throws Error(kBadInput) naming `source` for another format or version, missing fields,
// coefficients that do not match the features, or an unknown feature.
SmoothnessModel SmoothnessModelFromJson(const Json& json, const std::string& source);
SmoothnessModel ReadSmoothnessModel(const std::string& path);
void WriteSmoothnessModel(const std::string& path, const SmoothnessModel& model);

// resources/models/smoothness_tm124_v1.json.
std::string DefaultSmoothnessModelPath();
// The model in use: the user's activated model (UserConfigDir()/models/smoothness_tm124.json)
// if there is one, else the default.
std::string ActiveSmoothnessModelPath();
// Makes `model` the active one. The previously active file is kept next to it, renamed with a
// timestamp; returns that file's path (empty if there was none).
std::string ActivateSmoothnessModel(const SmoothnessModel& model);

// TM124 triplicate: each of the three specimens is graded; the ratings are averaged and the
// average is reported to the nearest tenth of a grade. That is our reading of TM124's report
// clause (the observations on the three specimens are averaged; the thesis is silent). With one
// instrument "observer", the observations are the three replica grades.
struct TriplicateSmoothness {
  std::vector<SmoothnessGrade> specimens;
  double mean_grade = 0;      // average of the specimens' replica grades
  double reported_grade = 0;  // mean_grade rounded to 0.1
  double mean_score = 0;      // average of the continuous scores (for information)
};
TriplicateSmoothness GradeTriplicate(const SmoothnessModel& model, const std::vector<SmoothnessFeatures>& specimens);

}  // namespace fabricqa
