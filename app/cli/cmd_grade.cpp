// `fabricqa-cli grade`: the full measurement of one pair (CONTRACTS.md): surface, wrinkles,
// pills, grades, stored in the results database, optionally with the specimen's PDF / CSV report.
#include <algorithm>
#include <filesystem>

#include "app/cli/cli_command.h"
#include "app/cli/specimen_flags.h"
#include "core/calib/stereo_calibration.h"
#include "core/common/clock.h"
#include "core/common/log.h"
#include "core/pipeline/grade_job.h"
#include "core/store/results_store.h"

namespace fabricqa::cli {
namespace {

int RunGrade(CliArgs& args) {
  GradeJobInput input;
  input.left_path = args.Required("left");
  input.right_path = args.Required("right");
  input.calibration_path = args.Required("calib");
  input.out_dir = args.Required("out");
  input.db_path = args.Optional("db", ResultsStore::DefaultPath());
  if (args.Flag("no-db")) input.db_path.clear();
  input.pdf_path = args.Optional("pdf", "");
  input.csv_path = args.Optional("csv", "");
  const std::string standard = args.Optional("standard", "");
  std::string stamp = UtcNowIso8601();
  stamp.erase(std::remove_if(stamp.begin(), stamp.end(), [](char c) { return c == '-' || c == ':' || c == '.'; }),
              stamp.end());
  input.specimen = SpecimenFromFlags(args, "CLI-" + stamp);
  GradeOptions options;
  OptionSet set("grade");
  options.Describe(set);
  input.report.Describe(set);
  args.Bind(set);
  args.RejectUnknown();
  if (!standard.empty()) {
    if (standard == "AATCC TM124") input.specimen.test_method = standard;
    else options.pilling_standard = standard, input.specimen.test_method = standard;
  }
  options.Check();

  input.calibration = ReadCalibration(input.calibration_path);
  input.captured_utc = UtcNowIso8601();
  auto models = std::make_shared<const GradeModels>(GradeModels::Load(options));
  GradeJob job(std::move(input), options, models);
  job.RunAll([](double f, const std::string& stage) {
    FQA_LOG_INFO << "grade " << static_cast<int>(100 * f) << " % " << stage;
  });
  PrintSummary(job.output().summary);
  return 0;
}

}  // namespace

FABRICQA_CLI_COMMAND(
    "grade", "full measurement: surface, wrinkles, pills, grades, stored",
    std::string("--left L --right R --calib calib.yaml --out DIR [--standard S] [--db DB | --no-db]\n"
                "       [--pdf P.pdf] [--csv C.csv] [specimen fields] [options]\n\n"
                "Writes what `reconstruct` writes plus DIR/result.json (wrinkle and pilling features and grades,\n"
                "pills with left_px on the original left image), DIR/overlays.json and DIR/images/. Stores the\n"
                "result in the results database (default: the user's database). --standard: \"AATCC TM124\",\n"
                "\"ASTM D3512\", \"ASTM D4970\" or \"ISO 12945\" (the test method of the specimen).\n") +
        kSpecimenFlagsHelp,
    RunGrade);

}  // namespace fabricqa::cli
