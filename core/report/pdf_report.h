#pragma once
// Test reports in the layout of an AATCC test report: lab, report number and dates, test method
// and options, specimen description, conditions, grades (measured, observers', overrides with
// reasons), the images and features, histograms, the calibration used, software and model
// versions, signature lines. A4 or Letter.
#include <optional>
#include <string>
#include <vector>

#include "core/common/option_set.h"
#include "core/store/records.h"

namespace fabricqa {

struct ReportOptions {
  std::string lab_name = "FabricQA laboratory";
  std::string lab_address;
  std::string logo_path;     // PNG/JPEG, optional
  std::string report_number; // empty = derived from the date and the first specimen
  std::string paper = "A4";  // "A4" or "Letter"
  std::string conditions = "Specimens conditioned at 21 +/- 1 C and 65 +/- 2 % RH before evaluation.";

  void Check() const;
  void Describe(OptionSet& set);
};

// What the report says about the calibration (from the results store).
struct ReportCalibration {
  std::string id, created_utc;
  double rms_px = -1;
};

// One specimen, or a triplicate test (rows of the same test, whose average grade the report
// states, rounded to the nearest half grade).
void WriteSpecimenReport(const std::string& path, const std::vector<ResultRow>& specimens,
                         const std::optional<ReportCalibration>& calibration, const ReportOptions& options);

// The manager's summary over a selection (date range / lot / method): one line per specimen,
// per-lot means, counts per grade. Throws Error(kBadInput) for an empty selection, naming it.
void WriteSummaryReport(const std::string& path, const std::vector<ResultRow>& rows,
                        const std::string& selection_description, const ReportOptions& options);

}  // namespace fabricqa
