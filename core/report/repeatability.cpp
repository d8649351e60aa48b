#include "core/report/repeatability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/report/csv_report.h"
#include "core/report/result_fields.h"

namespace fabricqa {

double D2Constant(int n) {
  static constexpr double kD2[] = {1.128, 1.693, 2.059, 2.326, 2.534, 2.704, 2.847, 2.970, 3.078};
  return n >= 2 && n <= 10 ? kD2[n - 2] : std::nan("");
}

SpreadStats ComputeSpread(const std::string& name, const std::vector<double>& values) {
  SpreadStats s;
  s.name = name;
  std::vector<double> v;
  for (double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  s.n = static_cast<int>(v.size());
  if (v.empty()) {
    s.mean = s.sd = s.min = s.max = s.range = s.cv_percent = s.sd_from_range = s.repeatability_limit = std::nan("");
    return s;
  }
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  double squares = 0;
  for (double x : v) squares += (x - s.mean) * (x - s.mean);
  s.sd = s.n > 1 ? std::sqrt(squares / (s.n - 1)) : 0.0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  s.min = *lo;
  s.max = *hi;
  s.range = s.max - s.min;
  s.cv_percent = s.mean != 0 ? 100.0 * s.sd / std::abs(s.mean) : std::nan("");
  s.sd_from_range = s.range / D2Constant(s.n);
  s.repeatability_limit = 2.8 * s.sd;
  return s;
}

RepeatabilityStudy SummarizeRepeatability(const std::vector<ResultRow>& rows) {
  if (rows.size() < 2) {
    ThrowBadInput("a repeatability study needs at least 2 graded repetitions of the specimen; found " +
                  std::to_string(rows.size()));
  }
  RepeatabilityStudy study;
  study.specimen_code = rows.front().specimen.code;
  study.study = rows.front().capture.study;
  study.repetitions = static_cast<int>(rows.size());
  std::set<std::string> standards, features;
  for (const ResultRow& row : rows) {
    for (const GradeRecord& g : row.measurement.grades) standards.insert(g.standard);
    for (const auto& [name, value] : row.measurement.features) features.insert(name);
  }
  for (const std::string& standard : standards) {
    std::vector<double> grades, scores;
    for (const ResultRow& row : rows) {
      const GradeView view = GradeOf(row, standard);
      grades.push_back(view.present ? view.effective : std::nan(""));
      scores.push_back(view.score ? *view.score : std::nan(""));
    }
    study.grades.push_back(ComputeSpread(standard + " grade", grades));
    const SpreadStats score = ComputeSpread(standard + " continuous score", scores);
    if (score.n > 0) study.grades.push_back(score);
  }
  for (const std::string& name : features) {
    std::vector<double> values;
    for (const ResultRow& row : rows) {
      const auto it = row.measurement.features.find(name);
      values.push_back(it == row.measurement.features.end() ? std::nan("") : it->second);
    }
    study.features.push_back(ComputeSpread(name, values));
  }
  return study;
}

namespace {

std::string Number(double v) {
  if (!std::isfinite(v)) return {};
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

std::string RepeatabilityCsv(const RepeatabilityStudy& study) {
  std::string out =
      "quantity,n,mean,sd,min,max,range,cv_percent,sd_from_range,repeatability_limit\r\n";
  auto line = [&](const SpreadStats& s) {
    out += CsvQuote(s.name) + "," + std::to_string(s.n);
    for (double v : {s.mean, s.sd, s.min, s.max, s.range, s.cv_percent, s.sd_from_range, s.repeatability_limit}) {
      out += "," + Number(v);
    }
    out += "\r\n";
  };
  for (const auto& s : study.grades) line(s);
  for (const auto& s : study.features) line(s);
  return out;
}

void WriteRepeatabilityCsv(const std::string& path, const RepeatabilityStudy& study) {
  WriteFileAtomically(path, RepeatabilityCsv(study));
}

}  // namespace fabricqa
