#include "core/grade/grade_model.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/common/atomic_file.h"
#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/version.h"

namespace fabricqa {
namespace {

Eigen::MatrixXd FeatureMatrix(const FeatureTable& table) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(table.size()), static_cast<Eigen::Index>(table.feature_names.size()));
  for (std::size_t i = 0; i < table.size(); ++i) {
    for (std::size_t k = 0; k < table.feature_names.size(); ++k) {
      x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = table.values[i][k];
    }
  }
  return x;
}

std::string TableName(const FeatureTable& table) {
  return table.source.empty() ? std::string("the training set") : "training set '" + table.source + "'";
}

}  // namespace

const std::vector<std::string>& DefaultPillingModelFeatures() {
  static const std::vector<std::string> names = {"Rq_mm", "Sk", "tp", "pills_per_cm2", "Sa_percent",
                                                  "pill_mean_height_mm"};
  return names;
}

const std::vector<std::string>& DefaultFuzzingModelFeatures() {
  static const std::vector<std::string> names = {"fuzz_coverage_percent", "fuzz_per_cm2", "fuzz_mean_height_mm",
                                                  "fuzz_p90_height_mm", "pills_per_cm2", "pill_mean_height_mm"};
  return names;
}

const std::vector<std::string>& DefaultModelFeatures(GradeScale scale) {
  return scale == GradeScale::kCottonFuzzing ? DefaultFuzzingModelFeatures() : DefaultPillingModelFeatures();
}

void GradeTrainOptions::Check() const {
  projection.Check();
  grid.Check();
}

std::vector<double> TrainingClasses(const GradeTrainOptions& options) {
  const ScaleDefinition& def = GetScale(options.scale);
  return options.whole_grades_only ? def.whole_grades : def.grades;
}

std::vector<int> ClassLabels(const FeatureTable& table, GradeScale scale, const std::vector<double>& classes) {
  const std::vector<double> grades = table.Grades(scale);
  std::vector<int> labels(grades.size(), -1);
  for (std::size_t i = 0; i < grades.size(); ++i) {
    for (std::size_t c = 0; c < classes.size(); ++c) {
      if (std::abs(grades[i] - classes[c]) < 1e-9) labels[i] = static_cast<int>(c);
    }
    if (labels[i] < 0) {
      ThrowBadInput(TableName(table) + ": specimen '" + table.specimen_ids[i] + "' has grade " +
                    FormatGrade(scale, grades[i]) +
                    ", which is not one of the classes trained (half grades need the full scale, not --whole-grades)");
    }
  }
  for (std::size_t c = 0; c < classes.size(); ++c) {
    if (std::find(labels.begin(), labels.end(), static_cast<int>(c)) == labels.end()) {
      std::string all;
      for (double g : classes) all += (all.empty() ? "" : ", ") + FormatGrade(scale, g);
      ThrowBadInput(TableName(table) + " has no specimen of grade " + FormatGrade(scale, classes[c]) + "; the " +
                    GetScale(scale).standard + " model needs specimens of every grade (" + all +
                    "): add specimens of that grade" +
                    (scale == GradeScale::kAstmPilling ? " or train whole grades only (--whole-grades)" : ""));
    }
  }
  return labels;
}

GradeModel GradeModel::Train(const FeatureTable& table, const GradeTrainOptions& options) {
  options.Check();
  if (table.size() == 0) ThrowBadInput(TableName(table) + " has no specimens");
  GradeModel model;
  model.scale_ = options.scale;
  model.classes_ = TrainingClasses(options);
  model.feature_names_ = table.feature_names;
  const std::vector<int> labels = ClassLabels(table, options.scale, model.classes_);
  const int classes = static_cast<int>(model.classes_.size());
  std::vector<int> per_class(static_cast<std::size_t>(classes), 0);
  for (int l : labels) ++per_class[static_cast<std::size_t>(l)];
  for (int c = 0; c < classes; ++c) {
    if (per_class[static_cast<std::size_t>(c)] < 2) {
      ThrowBadInput(TableName(table) + ": grade " + FormatGrade(options.scale, model.classes_[static_cast<std::size_t>(c)]) +
                    " has only 1 specimen; the SVM's inner cross-validation needs at least 2 per grade");
    }
  }
  const Eigen::MatrixXd x = FeatureMatrix(table);
  model.projection_ = FitProjection(x, labels, classes, options.projection);
  const Eigen::MatrixXd z = model.projection_.Apply(x);
  model.grid_search_ = SelectSvmParameters(z, labels, classes, options.grid, options.seed);
  model.svm_ = SvmClassifier::Train(z, labels, model.grid_search_.best, options.probability, options.seed);

  Json& p = model.provenance_;
  p["created_utc"] = UtcNowIso8601();
  p["fabricqa_version"] = std::string(kVersion) + " (" + kGitRevision + ")";
  p["source"] = table.source;
  p["specimens"] = static_cast<int>(table.size());
  Json& counts = p["specimens_per_grade"];
  counts = Json::MakeObject();
  for (int c = 0; c < classes; ++c) {
    counts[FormatGrade(options.scale, model.classes_[static_cast<std::size_t>(c)])] = per_class[static_cast<std::size_t>(c)];
  }
  std::set<std::string> textures(table.textures.begin(), table.textures.end());
  textures.erase("");
  p["textures"] = std::vector<std::string>(textures.begin(), textures.end());
  p["seed"] = static_cast<double>(options.seed);
  p["whole_grades_only"] = options.whole_grades_only;
  p["lda_regularization"] = options.projection.lda_regularization;
  return model;
}

GradePrediction GradeModel::Predict(const std::vector<double>& features) const {
  if (features.size() != feature_names_.size()) {
    ThrowUsage("the grade model expects " + std::to_string(feature_names_.size()) + " features, got " +
               std::to_string(features.size()));
  }
  for (std::size_t k = 0; k < features.size(); ++k) {
    if (!std::isfinite(features[k])) ThrowMeasurement("feature '" + feature_names_[k] + "' is not finite; cannot grade");
  }
  Eigen::MatrixXd x(1, static_cast<Eigen::Index>(features.size()));
  for (std::size_t k = 0; k < features.size(); ++k) x(0, static_cast<Eigen::Index>(k)) = features[k];
  const Eigen::VectorXd z = projection_.Apply(x).row(0).transpose();
  GradePrediction out;
  out.class_index = std::clamp(svm_.Predict(z), 0, static_cast<int>(classes_.size()) - 1);
  out.grade = classes_[static_cast<std::size_t>(out.class_index)];
  out.label = FormatGrade(scale_, out.grade);
  out.probabilities = svm_.Probabilities(z, static_cast<int>(classes_.size()));
  if (!out.probabilities.empty()) out.confidence = out.probabilities[static_cast<std::size_t>(out.class_index)];
  return out;
}

Json GradeModel::ToJson() const {
  const ScaleDefinition& def = GetScale(scale_);
  Json j = Json::MakeObject();
  j["format"] = kGradeModelFormat;
  j["format_version"] = kGradeModelFormatVersion;
  j["scale"] = def.key;
  j["standard"] = def.standard;
  j["classes"] = classes_;
  std::vector<std::string> labels;
  for (double g : classes_) labels.push_back(FormatGrade(scale_, g));
  j["class_labels"] = labels;
  j["features"] = feature_names_;
  j["projection"] = projection_.ToJson();
  Json& svm = j["svm"];
  svm = Json::MakeObject();
  svm["type"] = "libsvm C-SVC, RBF kernel";
  svm["C"] = svm_.parameters().C;
  svm["gamma"] = svm_.parameters().gamma;
  svm["probability"] = svm_.has_probability();
  svm["support_vectors"] = svm_.support_vectors();
  svm["inner_cv_folds"] = grid_search_.inner_folds;
  svm["inner_cv_accuracy"] = grid_search_.best_accuracy;
  svm["libsvm_model"] = svm_.ToText();
  j["training"] = provenance_;
  j["cross_validation"] = cross_validation_;
  return j;
}

GradeModel GradeModel::FromJson(const Json& j, const std::string& where) {
  const std::string what = "grade model '" + where + "'";
  if (!j.is_object() || j.GetString("format", "") != kGradeModelFormat) {
    ThrowBadInput(what + " is not a FabricQA grade model (no \"format\": \"" + kGradeModelFormat + "\")");
  }
  const Json* version = j.Find("format_version");
  if (!version || !version->is_number()) ThrowBadInput(what + " has no format_version");
  if (version->AsInt() != kGradeModelFormatVersion) {
    ThrowBadInput(what + " is format version " + std::to_string(version->AsInt()) + "; this FabricQA reads version " +
                  std::to_string(kGradeModelFormatVersion) + " (retrain it with 'fabricqa-cli train-pilling')");
  }
  GradeModel model;
  try {
    model.scale_ = ParseGradeScale(j.At("scale").AsString());
    for (const auto& c : j.At("classes").AsArray()) model.classes_.push_back(c.AsDouble());
    for (const auto& f : j.At("features").AsArray()) model.feature_names_.push_back(f.AsString());
    if (model.classes_.size() < 2) ThrowBadInput("fewer than 2 classes");
    for (double c : model.classes_) ParseGrade(model.scale_, FormatGrade(model.scale_, c));
    if (model.feature_names_.empty()) ThrowBadInput("no features");
    model.projection_ = Projection::FromJson(j.At("projection"));
    if (model.projection_.input_dims() != static_cast<int>(model.feature_names_.size())) {
      ThrowBadInput("the projection takes " + std::to_string(model.projection_.input_dims()) + " features, the model lists " +
                    std::to_string(model.feature_names_.size()));
    }
    const Json& svm = j.At("svm");
    model.svm_ = SvmClassifier::FromText(svm.At("libsvm_model").AsString(),
                                         {svm.At("C").AsDouble(), svm.At("gamma").AsDouble()});
    model.grid_search_.best = model.svm_.parameters();
    model.grid_search_.best_accuracy = svm.GetDouble("inner_cv_accuracy", 0);
    model.grid_search_.inner_folds = static_cast<int>(svm.GetDouble("inner_cv_folds", 0));
    if (const Json* t = j.Find("training")) model.provenance_ = *t;
    if (const Json* cv = j.Find("cross_validation")) model.cross_validation_ = *cv;
    // A model that cannot predict is corrupt: try it once on the feature means.
    std::vector<double> probe(model.projection_.mean.data(), model.projection_.mean.data() + model.projection_.mean.size());
    const int index = model.svm_.Predict(model.projection_.Apply(Eigen::Map<Eigen::RowVectorXd>(probe.data(), 1,
                                                                static_cast<Eigen::Index>(probe.size())))
                                             .row(0)
                                             .transpose());
    if (index < 0 || index >= static_cast<int>(model.classes_.size())) ThrowBadInput("the SVM predicts an unknown class");
  } catch (const Error& e) {
    ThrowBadInput(what + " is corrupt: " + e.what());
  }
  return model;
}

void GradeModel::Save(const std::string& path) const { WriteFileAtomically(path, ToJson().Dump(1) + "\n"); }

GradeModel GradeModel::Load(const std::string& path) { return FromJson(Json::ReadFile(path), path); }

std::shared_ptr<const GradeModel> ActiveGradeModel::current() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return model_;
}

std::string ActiveGradeModel::current_path() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return path_;
}

void ActiveGradeModel::Load(const std::string& path) {
  auto loaded = std::make_shared<const GradeModel>(GradeModel::Load(path));  // throws: nothing changes
  std::lock_guard<std::mutex> lock(mutex_);
  model_ = std::move(loaded);
  path_ = path;
}

void ActiveGradeModel::Replace(GradeModel model, const std::string& path) {
  auto m = std::make_shared<const GradeModel>(std::move(model));
  std::lock_guard<std::mutex> lock(mutex_);
  model_ = std::move(m);
  path_ = path;
}

}  // namespace fabricqa
