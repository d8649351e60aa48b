#pragma once
// Reading the measured values of a stored result (its result.json, CONTRACTS.md layout) for
// reports, so the PDF and the CSV show the same numbers.
#include <optional>
#include <string>
#include <vector>

#include "core/common/json.h"
#include "core/store/records.h"
#include "core/wrinkle/smoothness_model.h"

namespace fabricqa {

// "wrinkle.amplitude_mm", "pilling.Rq_mm", "specimen_area_cm2" ...: a dotted path into
// result.json; nullopt when absent or not a number.
std::optional<double> ResultNumber(const Json& result, const std::string& dotted_path);
std::string ResultText(const Json& result, const std::string& dotted_path);
Json ParseStoredResult(const ResultRow& row);  // {} when the stored JSON is empty
// result.json's "warnings" (e.g. a height map too coarse for the grades); empty when none, also
// for results stored before the array existed.
std::vector<std::string> ResultWarnings(const Json& result);

// The grade of `standard` (measured and effective after overrides), empty when not graded.
struct GradeView {
  bool present = false;
  double measured = 0, effective = 0;
  std::optional<double> score;
  std::string override_reason, override_who;
};
GradeView GradeOf(const ResultRow& row, const std::string& standard);

inline constexpr const char* kPillingStandard = "ASTM D3512";
// The standard the row's pilling grade is stored under (ASTM D3512, ASTM D4970 or ISO 12945 as the
// specimen's method asks); kPillingStandard when the row has no pilling grade.
std::string PillingStandardOf(const ResultRow& row);

// The Cotton Incorporated fuzzing grade (F1..F6, 1 = most fuzz) is stored under the scale's
// standard name (GetScale(GradeScale::kCottonFuzzing).standard), when a fuzzing model graded it.
inline constexpr const char* kFuzzingStandard = "Cotton Incorporated fuzzing scale";
bool IsFuzzingStandard(const std::string& standard);
// The stored fuzzing grade; for a row stored before the grade had its own record, the measured
// value of result.json's "fuzzing.grade" (no override possible). present = false when not graded.
GradeView FuzzingGradeOf(const ResultRow& row);
// "F3".
std::string FuzzingGradeText(double grade);

// Every grade an observer (or an override) may give under `standard`, worst first: AATCC TM124
// the six replicas 1, 2, 3, 3.5, 4, 5; the pilling scales 1 .. 5 in half grades; the fuzzing scale
// 1 .. 6. Empty for a standard this program does not grade.
std::vector<double> GradesOfStandard(const std::string& standard);

// A test's grade from its specimens' grades, as the standard reports it: AATCC TM124 the mean to
// the nearest tenth (GradeTriplicate), the pilling scales the mean to the nearest half grade, the
// fuzzing scale to the nearest whole grade (AverageTriplicate).
double ReportedTestGrade(const std::string& standard, const std::vector<double>& specimen_grades);

// A triplicate test's grade under one standard: each specimen's effective grade (in the order of
// `rows`, specimens without that grade left out) and the reported test grade.
struct TestGradeView {
  std::string standard;
  std::vector<std::pair<std::string, double>> specimens;  // specimen ID, effective grade
  double mean = 0;
  double reported = 0;  // ReportedTestGrade; NaN without specimens
  bool complete = false;  // all kSpecimensPerTest specimens graded
};
// One view per standard graded in `rows` (smoothness first).
std::vector<TestGradeView> TestGradesOf(const std::vector<ResultRow>& rows);

}  // namespace fabricqa
