#include "core/report/result_fields.h"

#include "core/grade/grade_scale.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fabricqa {
namespace {

const Json* Walk(const Json& root, const std::string& dotted) {
  const Json* node = &root;
  std::stringstream parts(dotted);
  std::string part;
  while (std::getline(parts, part, '.')) {
    node = node->Find(part);
    if (!node) return nullptr;
  }
  return node;
}

}  // namespace

std::optional<double> ResultNumber(const Json& result, const std::string& dotted_path) {
  const Json* node = Walk(result, dotted_path);
  if (!node || !node->is_number()) return std::nullopt;
  return node->AsDouble();
}

std::string ResultText(const Json& result, const std::string& dotted_path) {
  const Json* node = Walk(result, dotted_path);
  return node && node->is_string() ? node->AsString() : std::string();
}

std::vector<std::string> ResultWarnings(const Json& result) {
  std::vector<std::string> out;
  const Json* warnings = result.is_object() ? result.Find("warnings") : nullptr;
  if (!warnings || !warnings->is_array()) return out;
  for (const Json& w : warnings->AsArray()) {
    if (w.is_string() && !w.AsString().empty()) out.push_back(w.AsString());
  }
  return out;
}

Json ParseStoredResult(const ResultRow& row) {
  if (row.measurement.result_json.empty()) return Json::MakeObject();
  return Json::Parse(row.measurement.result_json);
}

std::string PillingStandardOf(const ResultRow& row) {
  for (const GradeRecord& g : row.measurement.grades) {
    if (g.standard != kSmoothnessStandard && !IsFuzzingStandard(g.standard)) return g.standard;
  }
  return kPillingStandard;
}

bool IsFuzzingStandard(const std::string& standard) { return standard == kFuzzingStandard; }

std::vector<double> GradesOfStandard(const std::string& standard) {
  if (standard == kSmoothnessStandard) return {1, 2, 3, 3.5, 4, 5};
  std::vector<double> grades;
  if (IsFuzzingStandard(standard)) grades = GetScale(GradeScale::kCottonFuzzing).grades;
  else if (standard == "ASTM D3512" || standard == "ASTM D4970" || standard == "ISO 12945") {
    grades = GetScale(GradeScale::kAstmPilling).grades;
  }
  std::sort(grades.begin(), grades.end());
  return grades;
}

GradeView FuzzingGradeOf(const ResultRow& row) {
  GradeView view = GradeOf(row, kFuzzingStandard);
  if (view.present) return view;
  const Json result = ParseStoredResult(row);
  if (const auto value = ResultNumber(result, "fuzzing.grade.value")) {
    view.present = true;
    view.measured = view.effective = *value;
    if (const auto confidence = ResultNumber(result, "fuzzing.grade.confidence"); confidence && *confidence > 0) {
      view.score = confidence;
    }
  }
  return view;
}

std::string FuzzingGradeText(double grade) { return FormatGrade(GradeScale::kCottonFuzzing, grade); }

GradeView GradeOf(const ResultRow& row, const std::string& standard) {
  GradeView view;
  for (const GradeRecord& g : row.measurement.grades) {
    if (g.standard != standard) continue;
    view.present = true;
    view.measured = view.effective = g.value;
    view.score = g.continuous_score;
    for (const OverrideRecord& o : row.overrides) {
      if (o.grade_id != g.id) continue;
      view.effective = o.new_value;
      view.override_reason = o.reason;
      view.override_who = o.who;
    }
    break;
  }
  return view;
}

double ReportedTestGrade(const std::string& standard, const std::vector<double>& specimen_grades) {
  if (specimen_grades.empty()) return std::nan("");
  if (standard == kSmoothnessStandard) {
    double sum = 0;
    for (double g : specimen_grades) sum += g;
    return std::round(10.0 * sum / static_cast<double>(specimen_grades.size())) / 10.0;
  }
  if (IsFuzzingStandard(standard)) return AverageTriplicate(GradeScale::kCottonFuzzing, specimen_grades).reported;
  return AverageTriplicate(GradeScale::kAstmPilling, specimen_grades).reported;
}

std::vector<TestGradeView> TestGradesOf(const std::vector<ResultRow>& rows) {
  std::vector<std::string> standards;
  for (const ResultRow& row : rows) {
    for (const GradeRecord& g : row.measurement.grades) {
      if (std::find(standards.begin(), standards.end(), g.standard) == standards.end()) standards.push_back(g.standard);
    }
  }
  std::stable_partition(standards.begin(), standards.end(),
                        [](const std::string& s) { return s == kSmoothnessStandard; });
  std::vector<TestGradeView> out;
  for (const std::string& standard : standards) {
    TestGradeView view;
    view.standard = standard;
    std::vector<double> values;
    for (const ResultRow& row : rows) {
      const GradeView g = GradeOf(row, standard);
      if (!g.present) continue;
      view.specimens.emplace_back(row.specimen.code, g.effective);
      values.push_back(g.effective);
    }
    double sum = 0;
    for (double v : values) sum += v;
    view.mean = values.empty() ? std::nan("") : sum / static_cast<double>(values.size());
    view.reported = ReportedTestGrade(standard, values);
    view.complete = values.size() >= kSpecimensPerTest;
    out.push_back(std::move(view));
  }
  return out;
}

}  // namespace fabricqa
