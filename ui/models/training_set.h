#pragma once
// The specimens an engineer refits a grade model from: measured features (from the results store
// or a feature CSV) and the observers' visual ratings. TM124 has three observers rate each
// specimen; their mean is the specimen's label. For the pilling and fuzzing scales the mean is
// rounded to a grade of the scale (half grades on ASTM / ISO, whole grades on the fuzzing scale).
// Plain C++ so that the window and its jobs share one definition of what a usable row is.
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/grade/feature_table.h"
#include "core/grade/grade_scale.h"
#include "core/store/records.h"
#include "core/wrinkle/smoothness_model.h"

namespace fabricqa::ui {

inline constexpr int kObserverCount = 3;

struct TrainingRow {
  std::string specimen;
  std::string source;               // "measurement 12", "file.csv"
  std::int64_t measurement_id = 0;  // 0: not from the store
  std::string texture;
  std::map<std::string, double> features;  // bare names ("amplitude_mm", "Rq_mm"); NaN = unknown
  std::vector<double> ratings = std::vector<double>(kObserverCount, std::numeric_limits<double>::quiet_NaN());

  int RatingCount() const;
  double MeanRating() const;  // NaN without ratings
};

struct TrainingSet {
  std::string scale;  // ModelRegistry key: "tm124", "astm", "fuzz"
  std::vector<std::string> feature_names;  // the columns shown and used
  std::vector<TrainingRow> rows;
};

bool IsSmoothnessScale(const std::string& scale);
GradeScale PillingScaleOf(const std::string& scale);  // "astm" / "fuzz"; throws Error(kUsage)

// "wrinkle." for TM124, "pilling." otherwise: where the results store keeps the features.
std::string StoreFeaturePrefix(const std::string& scale);
TrainingRow RowFromResult(const ResultRow& result, const std::string& scale, const std::vector<std::string>& features);

// A rating typed by the engineer: TM124 any value 1..5; pilling scales a grade of the scale
// ("4.5", "4-5", "F3"). Throws Error(kBadInput) saying what is accepted.
double ParseRating(const std::string& scale, const std::string& text);
std::string FormatRating(const std::string& scale, double value);
// The label a row trains with (mean rating, rounded on the pilling scales); NaN without ratings.
double RowLabel(const std::string& scale, const TrainingRow& row);

// TM124: id, amplitude_mm, sharpness, density_mm_per_cm2, rating_1..3 (ReadSmoothnessSpecimensCsv).
// Pilling: specimen, grade, texture, features (ReadFeatureTable); the grade is observer 1's rating.
std::vector<TrainingRow> ReadTrainingCsv(const std::string& path, const std::string& scale,
                                         const std::vector<std::string>& features);

// Rows ready for the core fitters. Throw Error(kBadInput) naming the rows without ratings or with
// a missing feature the model needs, and for too few rows.
std::vector<SmoothnessSpecimen> SmoothnessTrainingRows(const TrainingSet& set, const std::vector<std::string>& features);
// `folds`: the outer cross-validation's; every grade needs that many specimens, and there must be
// two grades at least.
FeatureTable PillingTrainingTable(const TrainingSet& set, int folds);

}  // namespace fabricqa::ui
