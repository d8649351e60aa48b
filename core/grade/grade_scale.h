#pragma once
// The visual grade scales of the standards (METHOD.md §5.5): ASTM D3512 / D4970 / ISO 12945
// pilling 5 (no pilling) .. 1 (very severe), half grades allowed, and the Cotton Incorporated
// fuzzing scale F1 (fuzz with severe pilling) .. F6 (control).
#include <string>
#include <vector>

namespace fabricqa {

enum class GradeScale { kAstmPilling, kCottonFuzzing };

struct ScaleDefinition {
  GradeScale scale;
  std::string key;        // "astm" / "fuzz": the --scale value and the model file's "scale"
  std::string standard;   // what result.json names as "standard"
  std::vector<double> grades;        // every grade of the scale, best first
  std::vector<double> whole_grades;  // the subset without half grades
};

const ScaleDefinition& GetScale(GradeScale scale);
GradeScale ParseGradeScale(const std::string& key);  // "astm" | "fuzz"; throws Error(kUsage)

// "4.5" on the ASTM scale, "F3" on the fuzzing scale.
std::string FormatGrade(GradeScale scale, double grade);
// Accepts "4.5", "4-5" (the standards' notation for a half grade between 4 and 5) and "F3" / "3".
// Throws Error(kBadInput) for text that is no grade of the scale.
double ParseGrade(GradeScale scale, const std::string& text);

// Nearest half grade, halves rounded up (towards the better grade).
double RoundToHalfGrade(double value);

// The standards rate three specimens. Each specimen's grade and their mean; the reported grade is
// the mean rounded to the nearest half grade (ASTM D3512 / D4970, ISO 12945) or to the nearest
// whole grade (fuzzing scale, which has no half grades). With three half-grade ratings the mean is
// a multiple of 1/6, so no mean falls exactly between two reportable grades.
struct TriplicateGrade {
  std::vector<double> specimen_grades;
  double mean = 0;
  double reported = 0;
};
TriplicateGrade AverageTriplicate(GradeScale scale, const std::vector<double>& specimen_grades);

}  // namespace fabricqa
