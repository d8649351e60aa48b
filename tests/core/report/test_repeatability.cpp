// Repeatability statistics on hand-computed numbers, the study summary over stored rows, its CSV
// (parses back) and PDF (pdftotext shows the table), and triplicate test grades.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/report/csv_report.h"
#include "core/report/repeatability.h"
#include "core/report/result_fields.h"

namespace fabricqa {
namespace fs = std::filesystem;
namespace {

std::string RunCommand(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe.get())) out.append(buffer, n);
  return out;
}

ResultRow Row(const std::string& code, double sa, double score, double pilling, double amplitude,
              std::int64_t first_grade_id) {
  ResultRow row;
  row.specimen.code = code;
  row.specimen.test_method = "AATCC TM124";
  row.capture.study = "RS-1";
  row.measurement.valid_fraction = 0.98;
  row.measurement.features = {{"wrinkle.amplitude_mm", amplitude}, {"pilling.Np", 4}};
  row.measurement.grades = {{first_grade_id, "AATCC TM124", sa, score, "m"},
                            {first_grade_id + 1, "ASTM D3512", pilling, {}, "p"}};
  return row;
}

}  // namespace

TEST(Repeatability, SpreadOfKnownNumbers) {
  // mean 5, squares 32 -> sd sqrt(32 / 7); range 7; d2(8) = 2.847.
  const SpreadStats s = ComputeSpread("x", {2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, 2.138089935, 1e-9);
  EXPECT_DOUBLE_EQ(s.min, 2);
  EXPECT_DOUBLE_EQ(s.max, 9);
  EXPECT_DOUBLE_EQ(s.range, 7);
  EXPECT_NEAR(s.cv_percent, 42.76179871, 1e-7);
  EXPECT_NEAR(s.sd_from_range, 7 / 2.847, 1e-12);
  EXPECT_NEAR(s.repeatability_limit, 2.8 * 2.138089935, 1e-8);
}

TEST(Repeatability, NanIsLeftOutAndEdgeCasesAreDefined) {
  const SpreadStats s = ComputeSpread("y", {1.0, std::nan(""), 3.0});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_NEAR(s.sd, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.sd_from_range, 2 / 1.128, 1e-12);
  const SpreadStats one = ComputeSpread("z", {4.0});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.sd, 0);
  EXPECT_TRUE(std::isnan(one.sd_from_range));
  const SpreadStats zero_mean = ComputeSpread("w", {-1, 1});
  EXPECT_TRUE(std::isnan(zero_mean.cv_percent));
  EXPECT_EQ(ComputeSpread("none", {std::nan("")}).n, 0);
  EXPECT_TRUE(std::isnan(D2Constant(11)));
  EXPECT_DOUBLE_EQ(D2Constant(5), 2.326);
}

TEST(Repeatability, StudyOverRowsUsesEffectiveGradesAndEveryFeature) {
  std::vector<ResultRow> rows = {Row("REP", 3.0, 3.1, 4, 0.30, 1), Row("REP", 3.5, 3.4, 4, 0.26, 3),
                                 Row("REP", 3.0, 3.0, 3.5, 0.31, 5)};
  // An override of repetition 2's grade counts, as on every report.
  rows[1].overrides.push_back({1, 3, "ann", "2026-01-01T00:00:00Z", 3.5, 4.0, "re-rated"});
  const RepeatabilityStudy study = SummarizeRepeatability(rows);
  EXPECT_EQ(study.specimen_code, "REP");
  EXPECT_EQ(study.study, "RS-1");
  EXPECT_EQ(study.repetitions, 3);
  ASSERT_EQ(study.grades.size(), 3u);  // SA grade, SA score, pilling grade (no pilling score)
  EXPECT_EQ(study.grades[0].name, "AATCC TM124 grade");
  EXPECT_NEAR(study.grades[0].mean, 10.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(study.grades[0].range, 1.0);
  EXPECT_EQ(study.grades[1].name, "AATCC TM124 continuous score");
  EXPECT_NEAR(study.grades[1].mean, 9.5 / 3, 1e-12);
  EXPECT_EQ(study.grades[2].name, "ASTM D3512 grade");
  EXPECT_NEAR(study.grades[2].sd, std::sqrt(0.25 / 3), 1e-12);
  ASSERT_EQ(study.features.size(), 2u);
  EXPECT_EQ(study.features[1].name, "wrinkle.amplitude_mm");
  EXPECT_NEAR(study.features[1].mean, 0.29, 1e-12);
  EXPECT_NEAR(study.features[1].range, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(study.features[0].sd, 0);  // pilling.Np 4, 4, 4

  EXPECT_THROW(SummarizeRepeatability({rows[0]}), Error);

  const auto csv = ParseCsv(RepeatabilityCsv(study));
  ASSERT_EQ(csv.size(), 1u + 3u + 2u);
  EXPECT_EQ(csv[0][0], "quantity");
  EXPECT_EQ(csv[0].size(), 10u);
  EXPECT_EQ(csv[5][0], "wrinkle.amplitude_mm");
  EXPECT_EQ(csv[5][1], "3");
  EXPECT_NEAR(std::stod(csv[5][2]), 0.29, 1e-6);
  EXPECT_NEAR(std::stod(csv[5][6]), 0.05, 1e-6);

  const fs::path dir = fs::temp_directory_path() / "fqa_repeatability_tests";
  fs::create_directories(dir);
  const std::string pdf = (dir / "study.pdf").string();
  WriteRepeatabilityReport(pdf, study, rows, ReportOptions{});
  const std::string text = RunCommand("pdftotext -layout '" + pdf + "' -");
  for (const char* required : {"Repeatability Study", "REP", "RS-1", "AATCC TM124 grade", "wrinkle.amplitude_mm",
                               "0.2900", "R/d2", "Tested by"}) {
    EXPECT_NE(text.find(required), std::string::npos) << required << "\n" << text;
  }
}

TEST(Repeatability, TriplicateTestGradesPerStandard) {
  std::vector<ResultRow> rows = {Row("T-1", 3.0, 3.0, 4.0, 0.3, 1), Row("T-2", 3.0, 3.0, 3.5, 0.3, 3),
                                 Row("T-3", 2.5, 2.5, 3.5, 0.3, 5)};
  auto views = TestGradesOf(rows);
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].standard, "AATCC TM124");
  EXPECT_DOUBLE_EQ(views[0].reported, 2.8);  // 8.5 / 3 = 2.83 -> nearest tenth
  EXPECT_TRUE(views[0].complete);
  ASSERT_EQ(views[0].specimens.size(), 3u);
  EXPECT_EQ(views[0].specimens[2].first, "T-3");
  EXPECT_EQ(views[1].standard, "ASTM D3512");
  EXPECT_DOUBLE_EQ(views[1].reported, 3.5);  // 11 / 3 = 3.67 -> nearest half
  rows.pop_back();
  views = TestGradesOf(rows);
  EXPECT_FALSE(views[0].complete);
  EXPECT_DOUBLE_EQ(views[0].reported, 3.0);
}

}  // namespace fabricqa

namespace fabricqa {

// A specimen tested to ISO 12945 has its pilling grade under that standard: the CSV's pilling
// columns and the test grade carry it (they once looked only for ASTM D3512).
TEST(Repeatability, PillingGradeUnderTheSpecimensOwnStandard) {
  ResultRow row;
  row.specimen.code = "ISO-1";
  row.specimen.test_method = "ISO 12945";
  row.measurement.grades = {{1, "AATCC TM124", 3.0, 3.1, "m"}, {2, "ISO 12945", 4.5, {}, "p"}};
  EXPECT_EQ(PillingStandardOf(row), "ISO 12945");
  const auto csv = ParseCsv(ResultsCsv({row}));
  ASSERT_EQ(csv.size(), 2u);
  std::size_t measured = 0, reported = 0;
  for (std::size_t i = 0; i < csv[0].size(); ++i) {
    if (csv[0][i] == "pilling_grade_measured") measured = i;
    if (csv[0][i] == "pilling_grade") reported = i;
  }
  ASSERT_GT(measured, 0u);
  ASSERT_GT(reported, 0u);
  EXPECT_EQ(csv[1][measured], "4.5");
  EXPECT_EQ(csv[1][reported], "4.5");
  ResultRow none;
  EXPECT_EQ(PillingStandardOf(none), kPillingStandard);
}

}  // namespace fabricqa
