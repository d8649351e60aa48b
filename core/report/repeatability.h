#pragma once
// A repeatability study: the same specimen captured N times, re-placed on the table between
// captures, graded each time. Reports the spread of every feature and grade as the repeatability
// part of a gauge R&R table (one part, one operator, N trials): mean, standard deviation (n - 1),
// range, CV %, the range-based estimate R / d2 of the repeatability SD and the repeatability
// limit r = 2.8 s (ISO 5725-2: two results differ by less than r with 95 % probability).
#include <string>
#include <vector>

#include "core/report/pdf_report.h"
#include "core/store/records.h"

namespace fabricqa {

struct SpreadStats {
  std::string name;         // "AATCC TM124 grade", "wrinkle.amplitude_mm" ...
  int n = 0;                // finite values used
  double mean = 0, sd = 0;  // sd: sample standard deviation (n - 1); 0 for n = 1
  double min = 0, max = 0, range = 0;
  double cv_percent = 0;        // 100 sd / |mean|; NaN when the mean is 0
  double sd_from_range = 0;     // R / d2(n), d2 for n = 2..10 (NaN outside)
  double repeatability_limit = 0;  // 2.8 sd
};

// NaN values (a feature a repetition could not measure) are left out and n says how many were
// used. No finite value -> n = 0 and NaN statistics.
SpreadStats ComputeSpread(const std::string& name, const std::vector<double>& values);

// d2 of the range of n normal samples (AIAG MSA table); NaN outside 2..10.
double D2Constant(int n);

struct RepeatabilityStudy {
  std::string specimen_code, study;
  int repetitions = 0;
  std::vector<SpreadStats> grades;    // the effective grade and continuous score of each standard
  std::vector<SpreadStats> features;  // every stored feature, in name order
};

// The rows are the study's repetitions (one measurement each). Fewer than 2 -> Error(kBadInput).
RepeatabilityStudy SummarizeRepeatability(const std::vector<ResultRow>& rows);

// CSV: one row per quantity; columns quantity, n, mean, sd, min, max, range, cv_percent,
// sd_from_range, repeatability_limit. UTF-8, CRLF.
std::string RepeatabilityCsv(const RepeatabilityStudy& study);
void WriteRepeatabilityCsv(const std::string& path, const RepeatabilityStudy& study);

// PDF: the specimen, the repetitions (grade per capture) and the gauge R&R-style table.
void WriteRepeatabilityReport(const std::string& path, const RepeatabilityStudy& study,
                              const std::vector<ResultRow>& rows, const ReportOptions& options);

}  // namespace fabricqa
