// `fabricqa-cli capture-grade`: the operator's Capture & Grade without the GUI. On the simulated
// rig (the default device) it places a simulated specimen, captures the pair, grades it, stores
// the result and writes the specimen's report.
#include <algorithm>
#include <filesystem>

#include "app/cli/cli_command.h"
#include "app/cli/specimen_flags.h"
#include "core/calib/calibration_check.h"
#include "core/calib/calibration_store.h"
#include "core/calib/stereo_calibration.h"
#include "core/camera/rig_setup.h"
#include "core/common/clock.h"
#include "core/common/log.h"
#include "core/common/paths.h"
#include "core/pipeline/capture_and_grade.h"
#include "core/pipeline/simulated_rig.h"
#include "core/store/results_store.h"

namespace fabricqa::cli {
namespace {

std::string Stamp() {
  std::string s = UtcNowIso8601();
  s.erase(std::remove_if(s.begin(), s.end(), [](char c) { return c == '-' || c == ':' || c == '.'; }), s.end());
  return s;
}

int RunCaptureGrade(CliArgs& args) {
  namespace fs = std::filesystem;
  const std::string device = args.Optional("device", "simulated");
  const std::string stamp = Stamp();
  const std::string session = args.Optional("out", (fs::path(SessionsDir()) / ("session_" + stamp)).string());
  const std::string calib_path_arg = args.Optional("calib", "");
  // The cameras' left/right pairing is the rig's, not the session's: the same file as `capture`
  // and the GUI (empty: DefaultRigAssignmentPath()), so a swap made in one holds in the others.
  const std::string rig_file = args.Optional("rig-file", "");
  CaptureAndGradeRequest request;
  request.session_dir = session;
  request.grade.db_path = args.Optional("db", ResultsStore::DefaultPath());
  request.grade.pdf_path = args.Optional("pdf", (fs::path(session) / "report.pdf").string());
  request.grade.csv_path = args.Optional("csv", (fs::path(session) / "report.csv").string());
  request.grade.specimen = SpecimenFromFlags(args, "SIM-" + stamp);
  SimulatedRigOptions sim_options;
  sim_options.rig.scale = 0.5;
  OptionSet sim_set("simulated rig");
  sim_options.rig.Describe(sim_set);
  sim::SpecimenSpec specimen;
  specimen.wrinkle_severity = 0.45;
  specimen.pilling_grade = 3.5;
  OptionSet specimen_set("simulated specimen");
  specimen.Describe(specimen_set);
  const std::string seed = args.Optional("seed", "1");
  GradeOptions options;
  OptionSet set("grade");
  options.Describe(set);
  request.grade.report.Describe(set);
  CalibrationCheckOptions check_options;
  check_options.Describe(set);
  args.Bind(set);
  args.Bind(sim_set);
  args.Bind(specimen_set);
  args.RejectUnknown();
  try {
    specimen.seed = std::stoull(seed);
  } catch (const std::exception&) {
    ThrowUsage("--seed expects a whole number, got '" + seed + "'");
  }
  options.Check();
  check_options.Check();

  std::unique_ptr<SimulatedRig> simulated;
  std::shared_ptr<CameraDevice> a, b;
  if (device == "simulated") {
    simulated = std::make_unique<SimulatedRig>(sim_options);
    simulated->Place(specimen);
    a = simulated->left_device();
    b = simulated->right_device();
  } else {
    std::tie(a, b) = CreateRigDevices(device);
  }
  StereoRig rig(a, b, rig_file);
  // The same rule as the GUI's Capture & Grade: the active stored calibration of these cameras
  // (checked for age, serials and image size), the simulated rig's exact one when none is stored;
  // --calib names the file instead.
  const CaptureCalibration chosen =
      ChooseRigCalibration(rig, simulated.get(), DefaultCalibrationsDir(), calib_path_arg, check_options);
  if (chosen.check.refused()) ThrowBadInput(chosen.check.refusal);
  if (!chosen.check.note.empty()) FQA_LOG_INFO << chosen.check.note;
  for (const std::string& warning : chosen.check.warnings) FQA_LOG_WARNING << "calibration: " << warning;
  request.calibration = chosen.calibration;
  request.calibration_path = chosen.path;
  if (request.calibration_path.empty()) {
    // The exact calibration of the simulated rig, next to the pair it belongs to.
    fs::create_directories(session);
    request.calibration_path = (fs::path(session) / "calib.yaml").string();
    WriteCalibration(request.calibration_path, request.calibration);
  }
  auto models = std::make_shared<const GradeModels>(GradeModels::Load(options));
  const CaptureAndGradeResult result = CaptureAndGrade(rig, request, options, models, [](double f, const std::string& s) {
    FQA_LOG_INFO << "capture & grade " << static_cast<int>(100 * f) << " % " << s;
  });
  Json summary = result.job->output().summary;
  summary["session"] = session;
  summary["left"] = result.capture.left.path;
  summary["right"] = result.capture.right.path;
  summary["trigger_skew_ms"] = result.capture.skew_ms;
  summary["specimen_id"] = request.grade.specimen.code;
  summary["calibration_id"] = request.calibration.meta.id;
  summary["calibration"] = request.calibration_path;
  summary["rig_file"] = rig.assignment_path();
  if (!chosen.check.warnings.empty()) summary["calibration_warnings"] = chosen.check.warnings;
  if (simulated) summary["simulated"] = true;
  PrintSummary(summary);
  return 0;
}

}  // namespace

FABRICQA_CLI_COMMAND(
    "capture-grade", "Capture & Grade: capture a pair, grade it, store it, report",
    std::string("[--device simulated|gphoto2|folder:PATH] [--calib calib.yaml] [--out SESSION_DIR] [--db DB]\n"
                "       [--pdf P.pdf] [--csv C.csv] [--rig-file PATH] [specimen fields] [simulated specimen options]\n"
                "       [options]\n\n"
                "The simulated rig (default) places a simulated specimen (--texture, --wrinkle-severity,\n"
                "--pilling-grade, --seed) and captures it at --scale (default 0.5).\n"
                "The calibration is the active one saved by Tools > Calibrate the Rig / calibrate for these\n"
                "cameras (warned when older than --max-calibration-age-days or made with other serials; a real\n"
                "rig without one is refused); the simulated rig without one uses its exact calibration.\n"
                "--calib calib.yaml uses that file instead.\n"
                "The pair's files and sidecar are written to the session folder before anything is computed.\n"
                "--rig-file: which serial is left/right (default: <config dir>/rig.json, as for capture and the GUI).\n") +
        kSpecimenFlagsHelp,
    RunCaptureGrade);

}  // namespace fabricqa::cli
