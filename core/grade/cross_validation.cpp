#include "core/grade/cross_validation.h"

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "core/common/error.h"

namespace fabricqa {

void CrossValidationOptions::Check() const {
  CheckOption(folds >= 2 && folds <= 20, "folds", "in [2, 20]");
  CheckOption(repeats >= 1 && repeats <= 1000, "repeats", "in [1, 1000]");
}

CrossValidationReport EvaluateRepeatedCrossValidation(const FeatureTable& table, const GradeTrainOptions& train,
                                                      const CrossValidationOptions& options,
                                                      const std::function<void(double, const std::string&)>& progress,
                                                      const CancellationToken* cancel) {
  options.Check();
  train.Check();
  CrossValidationReport report;
  report.scale = train.scale;
  report.classes = TrainingClasses(train);
  report.projection = ProjectionMethodName(train.projection.method);
  report.folds = options.folds;
  report.repeats = options.repeats;
  report.specimens = static_cast<int>(table.size());
  const std::vector<int> labels = ClassLabels(table, train.scale, report.classes);
  const int classes = static_cast<int>(report.classes.size());
  std::vector<int> per_class(static_cast<std::size_t>(classes), 0);
  for (int l : labels) ++per_class[static_cast<std::size_t>(l)];
  for (int c = 0; c < classes; ++c) {
    if (per_class[static_cast<std::size_t>(c)] < options.folds) {
      ThrowBadInput((table.source.empty() ? std::string("the training set") : "'" + table.source + "'") + ": grade " +
                    FormatGrade(train.scale, report.classes[static_cast<std::size_t>(c)]) + " has " +
                    std::to_string(per_class[static_cast<std::size_t>(c)]) + " specimen(s), fewer than the " +
                    std::to_string(options.folds) + " cross-validation folds; add specimens or use fewer folds");
    }
  }
  report.per_class.assign(static_cast<std::size_t>(classes), {});
  report.confusion.assign(static_cast<std::size_t>(classes), std::vector<long long>(static_cast<std::size_t>(classes), 0));
  std::map<std::pair<int, int>, int> wrong;  // (specimen, predicted) -> times
  long long correct = 0, within_half = 0, within_one = 0;
  double abs_error = 0;
  for (int rep = 0; rep < options.repeats; ++rep) {
    const std::uint32_t split_seed = options.seed * 1000003u + static_cast<std::uint32_t>(rep);
    const std::vector<int> fold = StratifiedFolds(labels, classes, options.folds, split_seed);
    long long rep_correct = 0;
    for (int f = 0; f < options.folds; ++f) {
      if (cancel && cancel->cancelled()) throw JobCancelled();
      if (progress) {
        progress((rep * options.folds + f) / static_cast<double>(options.repeats * options.folds),
                 "repetition " + std::to_string(rep + 1) + ", fold " + std::to_string(f + 1));
      }
      std::vector<int> train_rows, test_rows;
      for (std::size_t i = 0; i < labels.size(); ++i) (fold[i] == f ? test_rows : train_rows).push_back(static_cast<int>(i));
      GradeTrainOptions fold_options = train;
      fold_options.probability = false;  // not needed to pick the class; 5x faster
      fold_options.seed = split_seed + static_cast<std::uint32_t>(f);
      const GradeModel model = GradeModel::Train(table.Subset(train_rows), fold_options);
      for (int i : test_rows) {
        const int truth = labels[static_cast<std::size_t>(i)];
        const int predicted = model.Predict(table.values[static_cast<std::size_t>(i)]).class_index;
        ++report.confusion[static_cast<std::size_t>(truth)][static_cast<std::size_t>(predicted)];
        ++report.predictions;
        const double err = std::abs(report.classes[static_cast<std::size_t>(truth)] -
                                    report.classes[static_cast<std::size_t>(predicted)]);
        abs_error += err;
        if (predicted == truth) {
          ++correct;
          ++rep_correct;
        } else {
          ++wrong[{i, predicted}];
        }
        within_half += err <= 0.5 + 1e-9 ? 1 : 0;
        within_one += err <= 1.0 + 1e-9 ? 1 : 0;
      }
    }
    report.repeat_accuracy.push_back(rep_correct / static_cast<double>(labels.size()));
  }
  const double n = static_cast<double>(report.predictions);
  report.accuracy = correct / n;
  report.within_half_grade = within_half / n;
  report.within_one_grade = within_one / n;
  report.mean_abs_error_grades = abs_error / n;
  double var = 0;
  for (double a : report.repeat_accuracy) var += (a - report.accuracy) * (a - report.accuracy);
  report.accuracy_sd = report.repeat_accuracy.size() > 1 ? std::sqrt(var / (report.repeat_accuracy.size() - 1)) : 0.0;
  for (int c = 0; c < classes; ++c) {
    ClassCounts& k = report.per_class[static_cast<std::size_t>(c)];
    for (int t = 0; t < classes; ++t) {
      for (int p = 0; p < classes; ++p) {
        const long long v = report.confusion[static_cast<std::size_t>(t)][static_cast<std::size_t>(p)];
        if (t == c && p == c) k.tp += v;
        else if (t == c) k.fn += v;
        else if (p == c) k.fp += v;
        else k.tn += v;
      }
    }
  }
  for (const auto& [key, times] : wrong) {
    const int i = key.first;
    report.misclassified.push_back(table.specimen_ids[static_cast<std::size_t>(i)] + ": " +
                                   FormatGrade(train.scale, report.classes[static_cast<std::size_t>(labels[static_cast<std::size_t>(i)])]) +
                                   " -> " + FormatGrade(train.scale, report.classes[static_cast<std::size_t>(key.second)]) +
                                   " (" + std::to_string(times) + "x)");
  }
  if (progress) progress(1.0, "done");
  return report;
}

Json CrossValidationReport::ToJson() const {
  Json j = Json::MakeObject();
  j["method"] = std::to_string(folds) + "-fold cross-validation repeated " + std::to_string(repeats) +
                " times, stratified random splits; projection " + projection + " + RBF SVM";
  j["scale"] = GetScale(scale).key;
  j["specimens"] = specimens;
  j["predictions"] = static_cast<double>(predictions);
  j["accuracy"] = accuracy;
  j["accuracy_sd_over_repeats"] = accuracy_sd;
  j["within_half_grade"] = within_half_grade;
  j["within_one_grade"] = within_one_grade;
  j["mean_abs_error_grades"] = mean_abs_error_grades;
  Json rows = Json::MakeArray();
  for (std::size_t c = 0; c < classes.size(); ++c) {
    Json r = Json::MakeObject();
    r["grade"] = FormatGrade(scale, classes[c]);
    r["FP"] = static_cast<double>(per_class[c].fp);
    r["FN"] = static_cast<double>(per_class[c].fn);
    r["TP"] = static_cast<double>(per_class[c].tp);
    r["TN"] = static_cast<double>(per_class[c].tn);
    rows.PushBack(std::move(r));
  }
  j["per_class"] = std::move(rows);
  Json confusion_rows = Json::MakeArray();
  for (const auto& row : confusion) {
    std::vector<double> r(row.begin(), row.end());
    confusion_rows.PushBack(Json(r));
  }
  j["confusion_true_by_predicted"] = std::move(confusion_rows);
  j["misclassified"] = misclassified;
  return j;
}

std::string CrossValidationReport::TableText() const {
  std::ostringstream out;
  out << folds << "-fold CV x " << repeats << " (" << projection << " + RBF SVM), " << specimens << " specimens\n";
  out << "| class | FP | FN | TP | TN |\n|---|---:|---:|---:|---:|\n";
  for (std::size_t c = 0; c < classes.size(); ++c) {
    out << "| " << FormatGrade(scale, classes[c]) << " | " << per_class[c].fp << " | " << per_class[c].fn << " | "
        << per_class[c].tp << " | " << per_class[c].tn << " |\n";
  }
  out << std::fixed << std::setprecision(1) << "accuracy " << 100 * accuracy << " % (sd over repeats "
      << 100 * accuracy_sd << " %), within half a grade " << 100 * within_half_grade << " %\n";
  return out.str();
}

}  // namespace fabricqa
