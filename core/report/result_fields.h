#pragma once
// Reading the measured values of a stored result (its result.json, CONTRACTS.md layout) for
// reports, so the PDF and the CSV show the same numbers.
#include <optional>
#include <string>

#include "core/common/json.h"
#include "core/store/records.h"

namespace fabricqa {

// "wrinkle.amplitude_mm", "pilling.Rq_mm", "specimen_area_cm2" ...: a dotted path into
// result.json; nullopt when absent or not a number.
std::optional<double> ResultNumber(const Json& result, const std::string& dotted_path);
std::string ResultText(const Json& result, const std::string& dotted_path);
Json ParseStoredResult(const ResultRow& row);  // {} when the stored JSON is empty

// The grade of `standard` (measured and effective after overrides), empty when not graded.
struct GradeView {
  bool present = false;
  double measured = 0, effective = 0;
  std::optional<double> score;
  std::string override_reason, override_who;
};
GradeView GradeOf(const ResultRow& row, const std::string& standard);

// Standards' display names.
inline constexpr const char* kSmoothnessStandard = "AATCC TM124";
inline constexpr const char* kPillingStandard = "ASTM D3512";

// Rounds an average of replicate ratings to the reporting resolution of the standards
// (nearest half grade; .25 and .75 round up, towards the better grade, as the rating scales
// are read "no worse than").
double RoundToHalfGrade(double average);

}  // namespace fabricqa
