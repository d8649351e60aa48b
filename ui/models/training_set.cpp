#include "ui/models/training_set.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

#include "core/common/error.h"

namespace fabricqa::ui {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string RowName(const TrainingRow& row, std::size_t index) {
  return "row " + std::to_string(index + 1) + " ('" + row.specimen + "')";
}

std::string JoinList(const std::vector<std::string>& items, std::size_t limit = 5) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < limit; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > limit) out += " and " + std::to_string(items.size() - limit) + " more";
  return out;
}
}  // namespace

int TrainingRow::RatingCount() const {
  int n = 0;
  for (double r : ratings) n += std::isfinite(r) ? 1 : 0;
  return n;
}

double TrainingRow::MeanRating() const {
  double sum = 0;
  int n = 0;
  for (double r : ratings) {
    if (!std::isfinite(r)) continue;
    sum += r;
    ++n;
  }
  return n ? sum / n : kNaN;
}

bool IsSmoothnessScale(const std::string& scale) { return scale == "tm124"; }

GradeScale PillingScaleOf(const std::string& scale) {
  if (IsSmoothnessScale(scale)) ThrowUsage("the TM124 smoothness scale has no pilling classifier");
  return ParseGradeScale(scale);
}

std::string StoreFeaturePrefix(const std::string& scale) {
  return IsSmoothnessScale(scale) ? "wrinkle." : "pilling.";
}

TrainingRow RowFromResult(const ResultRow& result, const std::string& scale, const std::vector<std::string>& features) {
  TrainingRow row;
  row.specimen = result.specimen.code;
  row.measurement_id = result.measurement.id;
  row.source = "measurement " + std::to_string(result.measurement.id) + " (" + result.measurement.created_utc + ")";
  const std::string prefix = StoreFeaturePrefix(scale);
  for (const auto& name : features) {
    const auto it = result.measurement.features.find(prefix + name);
    row.features[name] = it == result.measurement.features.end() ? kNaN : it->second;
  }
  return row;
}

double ParseRating(const std::string& scale, const std::string& text) {
  if (IsSmoothnessScale(scale)) {
    try {
      std::size_t used = 0;
      const double v = std::stod(text, &used);
      if (used == text.size() && v >= 1.0 && v <= 5.0) return v;
    } catch (const std::exception&) {
    }
    ThrowBadInput("'" + text + "' is no TM124 rating: enter the replica grade an observer chose, 1 to 5 (e.g. 3.5)");
  }
  return ParseGrade(PillingScaleOf(scale), text);
}

std::string FormatRating(const std::string& scale, double value) {
  if (!std::isfinite(value)) return {};
  if (IsSmoothnessScale(scale)) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2g", value);
    return buffer;
  }
  return FormatGrade(PillingScaleOf(scale), value);
}

double RowLabel(const std::string& scale, const TrainingRow& row) {
  const double mean = row.MeanRating();
  if (!std::isfinite(mean) || IsSmoothnessScale(scale)) return mean;
  return PillingScaleOf(scale) == GradeScale::kCottonFuzzing ? std::round(mean) : RoundToHalfGrade(mean);
}

std::vector<TrainingRow> ReadTrainingCsv(const std::string& path, const std::string& scale,
                                         const std::vector<std::string>& features) {
  std::vector<TrainingRow> rows;
  const std::string file = std::filesystem::path(path).filename().string();
  if (IsSmoothnessScale(scale)) {
    for (const SmoothnessSpecimen& s : ReadSmoothnessSpecimensCsv(path)) {
      TrainingRow row;
      row.specimen = s.id;
      row.source = file;
      for (const auto& name : features) row.features[name] = SmoothnessFeatureValue(s.features, name);
      if (s.ratings.size() > static_cast<std::size_t>(kObserverCount)) {
        ThrowBadInput("'" + path + "': specimen '" + s.id + "' has " + std::to_string(s.ratings.size()) +
                      " ratings; TM124 has three observers");
      }
      for (std::size_t k = 0; k < s.ratings.size(); ++k) row.ratings[k] = s.ratings[k];
      rows.push_back(std::move(row));
    }
    return rows;
  }
  const GradeScale grade_scale = PillingScaleOf(scale);
  const FeatureTable table = ReadFeatureTable(path).Select(features);
  const std::vector<double> grades = table.Grades(grade_scale);
  for (std::size_t i = 0; i < table.size(); ++i) {
    TrainingRow row;
    row.specimen = table.specimen_ids[i];
    row.source = file;
    row.texture = table.textures[i];
    for (std::size_t k = 0; k < features.size(); ++k) row.features[features[k]] = table.values[i][k];
    row.ratings[0] = grades[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

namespace {
// Rows without ratings or with a needed feature missing, named in one message.
void CheckRows(const TrainingSet& set, const std::vector<std::string>& features) {
  if (set.rows.empty()) ThrowBadInput("the training set is empty: add rated specimens from the history or a CSV");
  std::vector<std::string> unrated, incomplete;
  for (std::size_t i = 0; i < set.rows.size(); ++i) {
    const TrainingRow& row = set.rows[i];
    if (row.RatingCount() == 0) unrated.push_back(RowName(row, i));
    for (const auto& f : features) {
      const auto it = row.features.find(f);
      if (it == row.features.end() || !std::isfinite(it->second)) {
        incomplete.push_back(RowName(row, i) + " " + f);
        break;
      }
    }
  }
  if (!unrated.empty()) {
    ThrowBadInput(std::to_string(unrated.size()) + " specimen(s) have no rating: " + JoinList(unrated) +
                  ". Enter the observers' ratings or remove the rows.");
  }
  if (!incomplete.empty()) {
    ThrowBadInput(std::to_string(incomplete.size()) + " specimen(s) lack a feature the model uses: " +
                  JoinList(incomplete) + ". Remove them or import rows that have it.");
  }
}
}  // namespace

std::vector<SmoothnessSpecimen> SmoothnessTrainingRows(const TrainingSet& set, const std::vector<std::string>& features) {
  CheckRows(set, features);
  std::vector<SmoothnessSpecimen> out;
  for (const TrainingRow& row : set.rows) {
    SmoothnessSpecimen s;
    s.id = row.specimen;
    const auto value = [&](const char* name) {
      const auto it = row.features.find(name);
      return it == row.features.end() ? kNaN : it->second;
    };
    s.features.amplitude_mm = value("amplitude_mm");
    s.features.sharpness = value("sharpness");
    s.features.density_mm_per_cm2 = value("density_mm_per_cm2");
    for (double r : row.ratings) {
      if (std::isfinite(r)) s.ratings.push_back(r);
    }
    out.push_back(std::move(s));
  }
  const std::size_t needed = features.size() + 2;
  if (out.size() < needed) {
    ThrowBadInput("a TM124 model with " + std::to_string(features.size()) + " feature(s) needs at least " +
                  std::to_string(needed) + " rated specimens for a leave-one-out error; the set has " +
                  std::to_string(out.size()));
  }
  return out;
}

FeatureTable PillingTrainingTable(const TrainingSet& set, int folds) {
  const GradeScale scale = PillingScaleOf(set.scale);
  CheckRows(set, set.feature_names);
  FeatureTable table;
  table.feature_names = set.feature_names;
  table.source = "Grade models window (" + std::to_string(set.rows.size()) + " specimens)";
  std::map<double, int> per_grade;
  for (const TrainingRow& row : set.rows) {
    const double label = RowLabel(set.scale, row);
    table.specimen_ids.push_back(row.specimen);
    table.textures.push_back(row.texture);
    table.grade_labels.push_back(FormatGrade(scale, label));
    std::vector<double> values;
    for (const auto& f : set.feature_names) values.push_back(row.features.at(f));
    table.values.push_back(std::move(values));
    ++per_grade[label];
  }
  if (static_cast<int>(table.size()) < folds) {
    ThrowBadInput("the training set has " + std::to_string(table.size()) + " specimens, fewer than the " +
                  std::to_string(folds) + " cross-validation folds");
  }
  if (per_grade.size() < 2) {
    ThrowBadInput("every specimen has grade " + FormatGrade(scale, per_grade.begin()->first) +
                  ": a classifier needs specimens of two grades at least (all grades of the scale for a model "
                  "that can give them)");
  }
  std::vector<std::string> thin;
  for (const auto& [grade, count] : per_grade) {
    if (count < folds) thin.push_back(FormatGrade(scale, grade) + " (" + std::to_string(count) + ")");
  }
  if (!thin.empty()) {
    ThrowBadInput("grades with fewer specimens than the " + std::to_string(folds) +
                  " cross-validation folds: " + JoinList(thin, 9) + ". Add specimens of those grades.");
  }
  return table;
}

}  // namespace fabricqa::ui
