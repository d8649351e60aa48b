#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <filesystem>
#include <memory>
#include <regex>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/grade/grade_scale.h"
#include "core/report/csv_report.h"
#include "core/report/pdf_report.h"
#include "core/report/result_fields.h"
#include "core/store/results_store.h"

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

fs::path Dir() {
  const fs::path dir = fs::temp_directory_path() / "fqa_report_tests";
  fs::create_directories(dir);
  return dir;
}

// A graded specimen as the pipeline stores it, with report images on disk.
std::vector<ResultRow> MakeRows(ResultsStore& store, int count) {
  cv::Mat photo(300, 450, CV_8UC3);
  cv::randu(photo, 60, 200);
  cv::imwrite((Dir() / "photo.jpg").string(), photo);
  cv::Mat range(300, 450, CV_8UC3);
  for (int r = 0; r < range.rows; ++r) range.row(r).setTo(cv::Scalar(r % 255, 100, 255 - r % 255));
  cv::imwrite((Dir() / "range.png").string(), range);
  for (int i = 0; i < count; ++i) {
    SpecimenRecord s;
    s.code = "SP-" + std::to_string(i + 1);
    s.lot = "LOT-7";
    s.description = "white plain-weave cotton, \"easy care\"";
    s.fibre_content = "100 % cotton";
    s.test_method = "AATCC TM124";
    s.cycles = "5 home launderings";
    s.operator_name = "Jürgen";
    CaptureRecord c;
    c.specimen_id = store.AddSpecimen(s);
    c.left_path = "/x/l.png";
    c.right_path = "/x/r.png";
    c.left_sha256 = std::string(64, 'c');
    c.right_sha256 = std::string(64, 'd');
    c.calibration_id = "";
    MeasurementRecord m;
    m.capture_id = store.AddCapture(c);
    m.software_version = "0.1.0 (test)";
    m.valid_fraction = 0.991;
    Json result = Json::MakeObject();
    result["wrinkle"]["amplitude_mm"] = 0.64 + 0.1 * i;
    result["wrinkle"]["sharpness"] = 0.509;
    result["wrinkle"]["density_mm_per_cm2"] = 0.16;
    result["pilling"]["Rq_mm"] = 0.052;
    result["pilling"]["Sk"] = 1.2;
    result["pilling"]["tp"] = 0.031;
    result["pilling"]["Np"] = 17;
    result["pilling"]["Sa_mm2"] = 55.5;
    result["pilling"]["Ha_mm"] = 0.41;
    result["specimen_area_cm2"] = 420.0;
    result["artifacts"]["photo"] = (Dir() / "photo.jpg").string();
    result["artifacts"]["range_map"] = (Dir() / "range.png").string();
    result["histograms"]["wrinkle_amplitude_mm"]["edges"] = std::vector<double>{0, 0.5, 1, 1.5};
    result["histograms"]["wrinkle_amplitude_mm"]["counts"] = std::vector<double>{3, 9, 2};
    result["observer_ratings"]["AATCC TM124"] = std::vector<double>{3.5, 3.5, 3};
    m.result_json = result.Dump();
    m.grades = {{0, "AATCC TM124", 3.5 - 0.5 * i, 3.45 - 0.5 * i, "smoothness_tm124_v1"},
                {0, "ASTM D3512", 4, {}, "pilling_astm_v1"}};
    store.AddMeasurement(m);
  }
  auto rows = store.Query({});
  store.OverrideGrade(rows[0].measurement.grades[0].id, 3.0, "supervisor", "edge curl seen under the lamp");
  return store.Query({});
}

}  // namespace

TEST(Reports, SpecimenPdfPrintsTheResultWarningsUnderTheGrades) {
  const std::string db = (Dir() / "warnings.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(db + s);
  auto store = ResultsStore::Open(db);
  MeasurementRecord m = MakeRows(*store, 1)[0].measurement;
  Json result = Json::Parse(m.result_json);
  EXPECT_TRUE(ResultWarnings(result).empty());  // stored before results carried warnings
  const std::string coarse =
      "height map spacing 0.40 mm per sample is coarser than the 0.25 mm the grades need: the grades are not reliable";
  result["warnings"] = std::vector<std::string>{coarse};
  m.result_json = result.Dump();
  for (auto& g : m.grades) g.id = 0;
  store->AddRegrade(m);
  const auto rows = store->Query({});
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(ResultWarnings(ParseStoredResult(rows[0])), std::vector<std::string>{coarse});
  if (RunCommand("command -v pdftotext").empty()) GTEST_SKIP() << "poppler-utils missing";
  const std::string pdf = (Dir() / "warnings.pdf").string();
  WriteSpecimenReport(pdf, rows, ReportCalibration{"calib-7", "2026-11-30T10:00:00Z", 0.21}, ReportOptions{});
  const std::string text = RunCommand("pdftotext -layout '" + pdf + "' -");
  const std::size_t warning = text.find("WARNING, specimen SP-1");
  ASSERT_NE(warning, std::string::npos) << text;
  EXPECT_NE(text.find("0.40 mm per sample", warning), std::string::npos) << text;
  EXPECT_NE(text.find("not reliable", warning), std::string::npos) << text;
  // Under the grade table, before the measurements.
  EXPECT_LT(text.find("Reported"), warning);
  EXPECT_GT(text.find("Measurements - specimen SP-1"), warning);
}

TEST(Reports, SpecimenPdfHasTheRequiredFieldsAndNonBlankPages) {
  if (RunCommand("command -v pdftotext").empty()) GTEST_SKIP() << "poppler-utils missing";
  const std::string db = (Dir() / "report.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(db + s);
  auto store = ResultsStore::Open(db);
  const auto rows = MakeRows(*store, 3);
  ReportOptions options;
  options.lab_name = "Acme Textile Lab";
  options.report_number = "R-2026-0042";
  const std::string pdf = (Dir() / "specimen.pdf").string();
  WriteSpecimenReport(pdf, rows, ReportCalibration{"calib-7", "2026-11-30T10:00:00Z", 0.21}, options);
  const std::string text = RunCommand("pdftotext -layout '" + pdf + "' -");
  for (const char* required :
       {"Acme Textile Lab", "R-2026-0042", "AATCC TM124", "SP-1", "LOT-7", "100 % cotton", "5 home launderings",
        "Jürgen", "conditioned", "edge curl seen under the lamp", "3.5, 3.5, 3", "calib-7", "0.210 px",
        "FabricQA", "smoothness_tm124_v1", "Tested by", "Test grade", "Wrinkle amplitude", "0.640 mm"}) {
    EXPECT_NE(text.find(required), std::string::npos) << "missing '" << required << "' in\n" << text;
  }
  // Triplicate: TM124 grades 3.0 (override), 3.0, 2.5 -> average 2.83 -> reported to the tenth.
  EXPECT_NE(text.find("2.83"), std::string::npos) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("AATCC TM124 +3 +2\\.83 +2\\.8\\s"))) << text;
  const std::string pages = (Dir() / "page").string();
  RunCommand("pdftoppm -r 30 -png '" + pdf + "' '" + pages + "'");
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(Dir())) {
    if (entry.path().filename().string().rfind("page", 0) != 0) continue;
    const cv::Mat page = cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(page.empty());
    cv::Scalar mean, stddev;
    cv::meanStdDev(page, mean, stddev);
    EXPECT_GT(stddev[0], 5.0) << entry.path() << " looks blank";
    ++checked;
    fs::remove(entry.path());
  }
  EXPECT_GE(checked, 1);
  for (const char* paper : {"Letter"}) {
    options.paper = paper;
    WriteSpecimenReport(pdf, {rows[0]}, std::nullopt, options);
    EXPECT_NE(RunCommand("pdfinfo '" + pdf + "'").find("612 x 792"), std::string::npos);
  }
}

TEST(Reports, CsvParsesBackToTheStoredValues) {
  const std::string db = (Dir() / "csv.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(db + s);
  auto store = ResultsStore::Open(db);
  const auto rows = MakeRows(*store, 2);
  const std::string path = (Dir() / "results.csv").string();
  WriteResultsCsv(path, rows);
  const auto table = ParseCsv(ReadFileBytes(path));
  ASSERT_EQ(table.size(), 3u);
  const auto& header = table[0];
  ASSERT_EQ(header.size(), ResultCsvColumns().size());
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  EXPECT_EQ(table[1][column("specimen_id")], "SP-1");
  EXPECT_EQ(table[1][column("description")], "white plain-weave cotton, \"easy care\"");
  EXPECT_EQ(table[1][column("operator")], "Jürgen");
  EXPECT_DOUBLE_EQ(std::stod(table[2][column("wrinkle_amplitude_mm")]), 0.74);
  EXPECT_EQ(table[1][column("smoothness_grade_measured")], "3.5");
  EXPECT_EQ(table[1][column("smoothness_grade")], "3.0");
  EXPECT_EQ(table[1][column("override_reason")], "edge curl seen under the lamp");
  EXPECT_EQ(table[2][column("override_reason")], "");
  EXPECT_DOUBLE_EQ(std::stod(table[1][column("pilling_Np")]), 17);
  EXPECT_EQ(table[1][column("left_sha256")], std::string(64, 'c'));
}

TEST(Reports, EmptySelectionIsAClearError) {
  try {
    WriteSummaryReport((Dir() / "empty.pdf").string(), {}, "lot X from 2030-01-01", ReportOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lot X from 2030-01-01"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(Dir() / "empty.pdf"));
}

TEST(Reports, SummaryListsEverySpecimenAndLotMeans) {
  if (RunCommand("command -v pdftotext").empty()) GTEST_SKIP() << "poppler-utils missing";
  const std::string db = (Dir() / "summary.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(db + s);
  auto store = ResultsStore::Open(db);
  const auto rows = MakeRows(*store, 3);
  const std::string pdf = (Dir() / "summary.pdf").string();
  WriteSummaryReport(pdf, rows, "lot LOT-7", ReportOptions{});
  const std::string text = RunCommand("pdftotext -layout '" + pdf + "' -");
  for (const char* required : {"Summary Report", "SP-1", "SP-2", "SP-3", "LOT-7", "2.83", "Grade distribution"}) {
    EXPECT_NE(text.find(required), std::string::npos) << required << "\n" << text;
  }
}

TEST(Reports, TestReportHasEveryOneOfItsSpecimens) {
  // What `fabricqa-cli report --test` writes: the test's rows from one query, in the test's order
  // (here not the order they were graded in), each in the PDF and one CSV row each.
  if (RunCommand("command -v pdftotext").empty()) GTEST_SKIP() << "poppler-utils missing";
  const std::string db = (Dir() / "test_report.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(db + s);
  auto store = ResultsStore::Open(db);
  MakeRows(*store, 4);  // SP-4 is not in the test
  store->AddTest({0, "T-77", "AATCC TM124", "", {}});
  for (const char* code : {"SP-3", "SP-1", "SP-2"}) store->AddSpecimenToTest("T-77", store->FindSpecimen(code)->id);
  ResultQuery query;
  query.test_code = "T-77";
  const auto rows = store->Query(query);
  ASSERT_EQ(rows.size(), 3u);

  const std::string csv = (Dir() / "test_report.csv").string();
  WriteResultsCsv(csv, rows);
  const auto table = ParseCsv(ReadFileBytes(csv));
  ASSERT_EQ(table.size(), 4u);
  std::vector<std::string> codes;
  for (std::size_t r = 1; r < table.size(); ++r) codes.push_back(table[r][0]);
  EXPECT_EQ(codes, (std::vector<std::string>{"SP-3", "SP-1", "SP-2"}));

  const std::string pdf = (Dir() / "test_report.pdf").string();
  WriteSpecimenReport(pdf, rows, std::nullopt, ReportOptions{});
  const std::string text = RunCommand("pdftotext -layout '" + pdf + "' -");
  for (const char* code : {"SP-1", "SP-2", "SP-3"}) {
    EXPECT_NE(text.find(code), std::string::npos) << "missing " << code << " in\n" << text;
  }
  EXPECT_EQ(text.find("SP-4"), std::string::npos) << text;
  // TM124 grades 3.0 (override), 3.0, 2.5 -> the test grade 2.8.
  EXPECT_TRUE(std::regex_search(text, std::regex("AATCC TM124 +3 +2\\.83 +2\\.8\\s"))) << text;
}

TEST(Reports, FuzzingGradeIsInTheCsvAndThePdf) {
  EXPECT_EQ(std::string(kFuzzingStandard), GetScale(GradeScale::kCottonFuzzing).standard);
  const std::string db = (Dir() / "fuzzing.sqlite").string();
  for (const char* s : {"", "-wal", "-shm"}) fs::remove(db + s);
  auto store = ResultsStore::Open(db);
  MakeRows(*store, 3);
  // SP-1, SP-2: graded with a fuzzing model as the pipeline stores it (a grade record after the
  // pilling grade); SP-3: stored before the grade had a record, only in result.json.
  const auto add_fuzz = [&](const std::string& code, double grade) {
    ResultQuery q;
    q.specimen_code = code;
    const ResultRow row = store->Query(q).at(0);
    MeasurementRecord m = row.measurement;
    m.grades.push_back({0, kFuzzingStandard, grade, 0.8, "fuzzing_cotton_v1"});
    for (auto& g : m.grades) g.id = 0;
    store->AddRegrade(m);
  };
  add_fuzz("SP-1", 3);
  add_fuzz("SP-2", 4);
  {
    ResultQuery q;
    q.specimen_code = "SP-3";
    MeasurementRecord m = store->Query(q).at(0).measurement;
    Json result = Json::Parse(m.result_json);
    result["fuzzing"]["grade"]["value"] = 5.0;
    result["fuzzing"]["grade"]["standard"] = kFuzzingStandard;
    m.result_json = result.Dump();
    for (auto& g : m.grades) g.id = 0;
    store->AddRegrade(m);
  }
  auto rows = store->Query({});
  ASSERT_EQ(rows.size(), 3u);
  const ResultRow* sp2 = nullptr;
  for (const auto& r : rows) {
    if (r.specimen.code == "SP-2") sp2 = &r;
  }
  ASSERT_TRUE(sp2);
  for (const auto& g : sp2->measurement.grades) {
    if (g.standard == kFuzzingStandard) store->OverrideGrade(g.id, 2, "supervisor", "fuzz under the lamp");
  }
  rows = store->Query({});
  for (const auto& r : rows) EXPECT_EQ(PillingStandardOf(r), "ASTM D3512") << r.specimen.code;

  const std::string csv = (Dir() / "fuzzing.csv").string();
  WriteResultsCsv(csv, rows);
  const auto table = ParseCsv(ReadFileBytes(csv));
  ASSERT_EQ(table.size(), 4u);
  const auto& header = table[0];
  ASSERT_EQ(header.size(), ResultCsvColumns().size());
  // Appended: every earlier column keeps its position.
  EXPECT_EQ(header[32], "software_version");
  EXPECT_EQ(header[33], "fuzzing_grade_measured");
  EXPECT_EQ(header[34], "fuzzing_grade");
  std::map<std::string, std::pair<std::string, std::string>> fuzz;
  for (std::size_t r = 1; r < table.size(); ++r) {
    ASSERT_EQ(table[r].size(), header.size());
    fuzz[table[r][0]] = {table[r][33], table[r][34]};
  }
  EXPECT_EQ(fuzz["SP-1"], std::make_pair(std::string("3"), std::string("3")));
  EXPECT_EQ(fuzz["SP-2"], std::make_pair(std::string("4"), std::string("2")));
  EXPECT_EQ(fuzz["SP-3"], std::make_pair(std::string("5"), std::string("5")));

  // A triplicate's fuzzing grade: the mean to the nearest whole grade, F2, F3, F5 -> 3.33 -> F3.
  EXPECT_DOUBLE_EQ(ReportedTestGrade(kFuzzingStandard, {2, 3, 5}), 3.0);
  EXPECT_DOUBLE_EQ(ReportedTestGrade(kFuzzingStandard, {3, 4, 4}), 4.0);
  if (RunCommand("command -v pdftotext").empty()) GTEST_SKIP() << "poppler-utils missing";
  const std::string pdf = (Dir() / "fuzzing.pdf").string();
  WriteSpecimenReport(pdf, rows, std::nullopt, ReportOptions{});
  const std::string text = RunCommand("pdftotext -layout '" + pdf + "' -");
  EXPECT_TRUE(std::regex_search(text, std::regex("SP-1 +Cotton Inc\\. fuzzing +F3"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("SP-2 +Cotton Inc\\. fuzzing +F4 .* F2 "))) << text;
  EXPECT_NE(text.find("fuzz under the lamp"), std::string::npos) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("Cotton Inc\\. fuzzing +3 +3\\.33 +F3"))) << text;
  const std::string summary = (Dir() / "fuzzing_summary.pdf").string();
  WriteSummaryReport(summary, rows, "lot LOT-7", ReportOptions{});
  const std::string summary_text = RunCommand("pdftotext -layout '" + summary + "' -");
  EXPECT_NE(summary_text.find("Fuzzing"), std::string::npos) << summary_text;
  EXPECT_TRUE(std::regex_search(summary_text, std::regex("SP-2 .* F2\\*"))) << summary_text;
}

TEST(Reports, TestGradesAreRoundedAsEachStandardReports) {
  EXPECT_DOUBLE_EQ(ReportedTestGrade("AATCC TM124", {3.0, 3.0, 2.5}), 2.8);
  EXPECT_DOUBLE_EQ(ReportedTestGrade("ASTM D3512", {3.0, 3.0, 2.5}), 3.0);
  EXPECT_DOUBLE_EQ(ReportedTestGrade("ASTM D3512", {4.0, 3.5, 3.5}), 3.5);
}

}  // namespace fabricqa

namespace fabricqa {

TEST(Reports, EveryCsvColumnIsDocumented) {
  const std::string doc = ReadFileBytes(std::string(FABRICQA_SOURCE_DIR) + "/docs/csv.md");
  int index = 1;
  for (const CsvColumn& c : ResultCsvColumns()) {
    EXPECT_NE(doc.find("| " + std::to_string(index) + " | `" + c.name + "` |"), std::string::npos)
        << "docs/csv.md does not document column " << index << " '" << c.name << "'";
    ++index;
  }
}

}  // namespace fabricqa
