#include "core/report/result_fields.h"

#include "core/grade/grade_scale.h"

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

Json ParseStoredResult(const ResultRow& row) {
  if (row.measurement.result_json.empty()) return Json::MakeObject();
  return Json::Parse(row.measurement.result_json);
}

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
  return AverageTriplicate(GradeScale::kAstmPilling, specimen_grades).reported;
}

}  // namespace fabricqa
