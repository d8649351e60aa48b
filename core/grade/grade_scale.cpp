#include "core/grade/grade_scale.h"

#include <cmath>
#include <sstream>

#include "core/common/error.h"

namespace fabricqa {

const ScaleDefinition& GetScale(GradeScale scale) {
  static const ScaleDefinition astm{GradeScale::kAstmPilling, "astm", "ASTM D3512",
                                    {5, 4.5, 4, 3.5, 3, 2.5, 2, 1.5, 1}, {5, 4, 3, 2, 1}};
  static const ScaleDefinition fuzz{GradeScale::kCottonFuzzing, "fuzz", "Cotton Incorporated fuzzing scale",
                                    {6, 5, 4, 3, 2, 1}, {6, 5, 4, 3, 2, 1}};
  return scale == GradeScale::kAstmPilling ? astm : fuzz;
}

GradeScale ParseGradeScale(const std::string& key) {
  if (key == "astm" || key == "iso" || key == "pilling") return GradeScale::kAstmPilling;
  if (key == "fuzz" || key == "fuzzing" || key == "cotton") return GradeScale::kCottonFuzzing;
  ThrowUsage("unknown grade scale '" + key + "': use 'astm' (ASTM D3512 / D4970 / ISO 12945 pilling 5..1) or "
             "'fuzz' (Cotton Incorporated fuzzing F1..F6)");
}

std::string FormatGrade(GradeScale scale, double grade) {
  if (scale == GradeScale::kCottonFuzzing) return "F" + std::to_string(static_cast<int>(std::lround(grade)));
  std::ostringstream out;
  out << RoundToHalfGrade(grade);
  return out.str();
}

double ParseGrade(GradeScale scale, const std::string& text) {
  std::string t;
  for (char ch : text) {
    if (!std::isspace(static_cast<unsigned char>(ch))) t += ch;
  }
  const ScaleDefinition& def = GetScale(scale);
  auto fail = [&]() -> double {
    std::string grades;
    for (double g : def.grades) grades += (grades.empty() ? "" : ", ") + FormatGrade(scale, g);
    ThrowBadInput("'" + text + "' is not a grade of the " + def.standard + " scale (" + grades + ")");
  };
  if (t.empty()) return fail();
  if (scale == GradeScale::kCottonFuzzing && (t[0] == 'F' || t[0] == 'f')) t = t.substr(1);
  double value = 0;
  try {
    std::size_t used = 0;
    if (auto dash = t.find('-'); dash != std::string::npos && dash > 0) {
      // "4-5": between 4 and 5.
      const double a = std::stod(t.substr(0, dash), &used);
      const double b = std::stod(t.substr(dash + 1));
      if (std::abs(std::abs(a - b) - 1.0) > 1e-9) return fail();
      value = 0.5 * (a + b);
    } else {
      value = std::stod(t, &used);
      if (used != t.size()) return fail();
    }
  } catch (const std::exception&) {
    return fail();
  }
  for (double g : def.grades) {
    if (std::abs(g - value) < 1e-9) return g;
  }
  return fail();
}

double RoundToHalfGrade(double value) { return std::floor(value * 2.0 + 0.5) / 2.0; }

TriplicateGrade AverageTriplicate(GradeScale scale, const std::vector<double>& specimen_grades) {
  if (specimen_grades.empty()) ThrowUsage("a triplicate grade needs at least one specimen grade");
  TriplicateGrade t;
  t.specimen_grades = specimen_grades;
  for (double g : specimen_grades) t.mean += g;
  t.mean /= static_cast<double>(specimen_grades.size());
  t.reported = scale == GradeScale::kCottonFuzzing ? std::floor(t.mean + 0.5) : RoundToHalfGrade(t.mean);
  return t;
}

}  // namespace fabricqa
