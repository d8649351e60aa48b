#pragma once
// The thesis' evaluation (§5.2.2, Table 5.2): k-fold cross-validation (k = 3) repeated with
// random stratified splits (10 times), each fold training a complete model (projection, SVM
// parameter search, SVM) on the other folds. Per class the TP / FP / FN / TN counts are summed
// over all repetitions.
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/json.h"
#include "core/grade/feature_table.h"
#include "core/grade/grade_model.h"
#include "core/jobs/job.h"

namespace fabricqa {

struct CrossValidationOptions {
  int folds = 3;
  int repeats = 10;
  std::uint32_t seed = 1;
  void Check() const;
};

struct ClassCounts {
  long long tp = 0, fp = 0, fn = 0, tn = 0;
};

struct CrossValidationReport {
  GradeScale scale = GradeScale::kAstmPilling;
  std::vector<double> classes;
  std::string projection;
  int folds = 0, repeats = 0, specimens = 0;
  long long predictions = 0;
  std::vector<ClassCounts> per_class;
  std::vector<std::vector<long long>> confusion;  // [true class][predicted class], summed
  double accuracy = 0;
  double within_half_grade = 0;   // |predicted - true| <= 0.5 grade
  double within_one_grade = 0;
  double mean_abs_error_grades = 0;
  std::vector<double> repeat_accuracy;  // one per repetition: the spread is the uncertainty
  double accuracy_sd = 0;
  std::vector<std::string> misclassified;  // "specimen: true -> predicted (n times)"

  Json ToJson() const;
  std::string TableText() const;  // Table 5.2 layout, then the confusion matrix
};

// Throws Error(kBadInput) when a grade has no specimens or fewer specimens than folds.
CrossValidationReport EvaluateRepeatedCrossValidation(const FeatureTable& table, const GradeTrainOptions& train,
                                                      const CrossValidationOptions& options,
                                                      const std::function<void(double, const std::string&)>& progress = {},
                                                      const CancellationToken* cancel = nullptr);

}  // namespace fabricqa
