// `fabricqa-cli report`: the manager's export, headless. PDF summary (or one specimen's / one
// test's report) plus the CSV of the same selection.
#include "app/cli/cli_command.h"
#include "core/common/error.h"
#include "core/report/csv_report.h"
#include "core/report/pdf_report.h"
#include "core/report/repeatability.h"
#include "core/store/results_store.h"

namespace fabricqa::cli {
namespace {

int RunReport(CliArgs& args) {
  ResultQuery query;
  const std::string db_path = args.Optional("db", ResultsStore::DefaultPath());
  query.from_date = args.Optional("from", "");
  query.to_date = args.Optional("to", "");
  query.lot = args.Optional("lot", "");
  query.test_method = args.Optional("method", "");
  query.specimen_code = args.Optional("specimen", "");
  const std::string test_code = args.Optional("test", "");
  const std::string study = args.Optional("study", "");
  const std::string pdf = args.Optional("pdf", "");
  const std::string csv = args.Optional("csv", "");
  ReportOptions options;
  OptionSet set("report");
  options.Describe(set);
  args.Bind(set);
  args.RejectUnknown();
  options.Check();
  for (const std::string* date : {&query.from_date, &query.to_date}) {
    if (!date->empty() && (date->size() < 10 || (*date)[4] != '-' || (*date)[7] != '-')) {
      ThrowUsage("dates are ISO 8601 (YYYY-MM-DD), got '" + *date + "'");
    }
  }
  if (pdf.empty() && csv.empty()) ThrowUsage("'report' needs --pdf P.pdf and/or --csv C.csv");

  auto store = ResultsStore::Open(db_path, SqliteDb::Mode::kReadOnly);
  if (!study.empty()) {
    // A repeatability study: the spread of every grade and feature over its repetitions.
    ResultQuery one;
    one.study = study;
    const auto repetitions = store->Query(one);
    if (repetitions.empty()) ThrowBadInput("repeatability study '" + study + "' is not in '" + db_path + "'");
    const RepeatabilityStudy result = SummarizeRepeatability(repetitions);
    Json summary = Json::MakeObject();
    summary["study"] = study;
    summary["specimen"] = result.specimen_code;
    summary["repetitions"] = result.repetitions;
    for (const SpreadStats& s : result.grades) {
      Json& g = summary["grades"][s.name];
      g["mean"] = s.mean;
      g["sd"] = s.sd;
      g["range"] = s.range;
    }
    if (!pdf.empty()) {
      WriteRepeatabilityReport(pdf, result, repetitions, options);
      summary["pdf"] = pdf;
    }
    if (!csv.empty()) {
      WriteRepeatabilityCsv(csv, result);
      summary["csv"] = csv;
    }
    PrintSummary(summary);
    return 0;
  }
  std::vector<ResultRow> rows;
  std::string selection;
  if (!test_code.empty()) {
    if (!store->GetTest(test_code)) ThrowBadInput("test '" + test_code + "' is not in '" + db_path + "'");
    ResultQuery of_test;
    of_test.test_code = test_code;
    rows = store->Query(of_test);  // one batched query, in the test's specimen order
    selection = "test " + test_code;
  } else {
    rows = store->Query(query);
    selection = query.specimen_code.empty() ? "" : "specimen " + query.specimen_code + " ";
    if (!query.lot.empty()) selection += "lot " + query.lot + " ";
    if (!query.test_method.empty()) selection += query.test_method + " ";
    selection += "from " + (query.from_date.empty() ? std::string("the beginning") : query.from_date) + " to " +
                 (query.to_date.empty() ? std::string("today") : query.to_date);
  }
  if (rows.empty()) ThrowBadInput("no graded specimens match " + selection + " in '" + db_path + "'");

  Json summary = Json::MakeObject();
  summary["selection"] = selection;
  summary["specimens"] = static_cast<int>(rows.size());
  if (!pdf.empty()) {
    if (!test_code.empty() || !query.specimen_code.empty()) {
      std::optional<ReportCalibration> calibration;
      if (const auto c = store->GetCalibration(rows.front().capture.calibration_id)) {
        calibration = ReportCalibration{c->id, c->created_utc, c->rms_px};
      }
      WriteSpecimenReport(pdf, rows, calibration, options);
    } else {
      WriteSummaryReport(pdf, rows, selection, options);
    }
    summary["pdf"] = pdf;
  }
  if (!csv.empty()) {
    WriteResultsCsv(csv, rows);
    summary["csv"] = csv;
  }
  PrintSummary(summary);
  return 0;
}

}  // namespace

FABRICQA_CLI_COMMAND("report", "PDF / CSV reports from stored results",
                     "--db DB [--from YYYY-MM-DD] [--to YYYY-MM-DD] [--lot L] [--method M] [--specimen ID | --test ID |\n"
                     "       --study ID]\n"
                     "       --pdf P.pdf --csv C.csv [--lab-name NAME] [--paper A4|Letter] ...\n\n"
                     "Without --specimen/--test: a summary report of every graded specimen in the selection.\n"
                     "With --specimen ID: that specimen's test report; with --test ID: the triplicate's report;\n"
                     "with --study ID: the repeatability study's spread (gauge R&R-style table; CSV columns\n"
                     "quantity, n, mean, sd, min, max, range, cv_percent, sd_from_range, repeatability_limit).\n"
                     "The CSV columns are documented in docs/csv.md. An empty selection is bad input (exit 3).",
                     RunReport);

}  // namespace fabricqa::cli
