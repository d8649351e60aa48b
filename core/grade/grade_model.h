#pragma once
// A trained grade classifier (METHOD.md §5.6): standardized features -> LDA (or PCA / kernel PCA)
// to at most 3 dimensions -> RBF SVM. Stored as a versioned JSON file with everything needed to
// predict and to know where it came from: scale, classes, feature names, scaling, projection,
// the libsvm model text, training provenance and cross-validation results.
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/json.h"
#include "core/grade/feature_table.h"
#include "core/grade/grade_scale.h"
#include "core/grade/projection.h"
#include "core/grade/svm_classifier.h"

namespace fabricqa {

inline constexpr const char* kGradeModelFormat = "fabricqa grade model";
inline constexpr int kGradeModelFormatVersion = 1;

// The features the default pilling models use: the thesis' six (Rq, Sk, tp, Np, Sa, Ha) with the
// count and the area normalized by the analysed area, so that a model transfers between specimen
// sizes, and the count and mean height taken over pills only: low fuzz clusters poking through the
// reference plane vary a lot between specimens of one grade (benchmarked: docs/benchmarks.md).
const std::vector<std::string>& DefaultPillingModelFeatures();
// The features the default fuzzing (Cotton Incorporated F1..F6) model uses: how much of the
// surface the fuzz covers, how dense and how high it stands, and the pills that the worst two
// levels add (docs/pilling.md §8).
const std::vector<std::string>& DefaultFuzzingModelFeatures();
// The default features of a scale's model.
const std::vector<std::string>& DefaultModelFeatures(GradeScale scale);

struct GradeTrainOptions {
  GradeScale scale = GradeScale::kAstmPilling;
  bool whole_grades_only = false;  // ASTM: classes 5, 4, 3, 2, 1 only
  ProjectionOptions projection;
  SvmGridOptions grid;
  bool probability = true;         // libsvm probability estimates in the final model
  std::uint32_t seed = 1;
  void Check() const;
};

struct GradePrediction {
  double grade = 0;
  std::string label;                 // "4.5", "F3"
  int class_index = -1;
  std::vector<double> probabilities; // per class, empty without a probability model
  double confidence = 0;             // probability of the predicted class (0 when unknown)
};

class GradeModel {
 public:
  // Throws Error(kBadInput) for a training set that cannot make a model: a grade of the scale
  // without specimens, a grade with fewer specimens than the inner folds, unknown grade labels.
  static GradeModel Train(const FeatureTable& table, const GradeTrainOptions& options);

  // features in feature_names() order.
  GradePrediction Predict(const std::vector<double>& features) const;

  GradeScale scale() const { return scale_; }
  const std::vector<double>& classes() const { return classes_; }
  const std::vector<std::string>& feature_names() const { return feature_names_; }
  const Projection& projection() const { return projection_; }
  SvmParameters svm_parameters() const { return svm_.parameters(); }
  const SvmGridSearch& grid_search() const { return grid_search_; }
  Json& provenance() { return provenance_; }
  const Json& provenance() const { return provenance_; }
  Json& cross_validation() { return cross_validation_; }
  const Json& cross_validation() const { return cross_validation_; }

  Json ToJson() const;
  // `where` names the file in messages. Throws Error(kBadInput) for a corrupt file or another
  // format version.
  static GradeModel FromJson(const Json& j, const std::string& where);
  void Save(const std::string& path) const;  // atomic
  static GradeModel Load(const std::string& path);

 private:
  GradeScale scale_ = GradeScale::kAstmPilling;
  std::vector<double> classes_;
  std::vector<std::string> feature_names_;
  Projection projection_;
  SvmClassifier svm_;
  SvmGridSearch grid_search_;
  Json provenance_ = Json::MakeObject();
  Json cross_validation_;
};

// Class index of every specimen for the given class list; throws Error(kBadInput) naming a
// missing grade or a specimen whose grade is not a class.
std::vector<int> ClassLabels(const FeatureTable& table, GradeScale scale, const std::vector<double>& classes);
std::vector<double> TrainingClasses(const GradeTrainOptions& options);

// The model the application grades with. Loading a new file either succeeds completely or
// leaves the current model active (and throws the reason).
class ActiveGradeModel {
 public:
  std::shared_ptr<const GradeModel> current() const;
  std::string current_path() const;
  void Load(const std::string& path);
  void Replace(GradeModel model, const std::string& path);

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const GradeModel> model_;
  std::string path_;
};

}  // namespace fabricqa
