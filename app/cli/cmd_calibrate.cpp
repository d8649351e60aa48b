// `fabricqa-cli calibrate`: both cameras and the pair from target views (CONTRACTS.md). The
// output calib.yaml is written only when the whole calibration succeeded, atomically, so the
// calibration that was active stays active on any failure.
#include <glob.h>

#include <algorithm>
#include <filesystem>

#include "app/cli/cli_command.h"
#include "core/calib/stereo_calibrator.h"
#include "core/calib/target_pdf.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/log.h"

namespace fabricqa::cli {
namespace {

std::vector<std::string> ExpandGlob(const std::string& pattern, const std::string& flag) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), GLOB_TILDE | GLOB_BRACE, nullptr, &g);
  std::vector<std::string> files;
  if (rc == 0) {
    for (std::size_t i = 0; i < g.gl_pathc; ++i) {
      if (std::filesystem::is_regular_file(g.gl_pathv[i])) files.emplace_back(g.gl_pathv[i]);
    }
  }
  globfree(&g);
  if (files.empty()) {
    ThrowBadInput("no image files match --" + flag + " '" + pattern +
                  "' (quote the pattern so the shell does not expand it)");
  }
  std::sort(files.begin(), files.end());
  return files;
}

int RunCalibrate(CliArgs& args) {
  const TargetType type = ParseTargetType(args.Required("target"));
  TargetSpec spec = TargetSpec::DefaultFor(type);
  OptionSet target_set("target");
  spec.Describe(target_set);
  args.Bind(target_set);
  CalibrationOptions options;
  OptionSet calib_set("calibration");
  options.Describe(calib_set);
  args.Bind(calib_set);
  const std::string pdf = args.Optional("target-pdf", "");
  const std::string paper = args.Optional("paper", "a4");
  if (!pdf.empty()) {
    // Only the printable target: no images needed.
    args.RejectUnknown();
    spec.Check();
    WriteTargetPdf(pdf, spec, ParsePaperSize(paper));
    Json summary = Json::MakeObject();
    summary["target_pdf"] = pdf;
    summary["paper"] = paper;
    summary["target"] = spec.Text();
    PrintSummary(summary);
    return 0;
  }
  const std::string left = args.Required("left");
  const std::string right = args.Required("right");
  const std::string out = args.Required("out");
  const std::string report = args.Optional("report", "");
  args.RejectUnknown();
  spec.Check();
  options.Check();
  const std::vector<std::string> left_files = ExpandGlob(left, "left");
  const std::vector<std::string> right_files = ExpandGlob(right, "right");
  FQA_LOG_INFO << "calibrating from " << left_files.size() << " left and " << right_files.size() << " right images, "
               << spec.Text();
  int last_percent = -10;
  const StereoCalibrationResult result = CalibrateStereoFromFiles(
      left_files, right_files, spec, options, [&](double f, const std::string& stage) {
        const int percent = int(100 * f);
        if (percent >= last_percent + 10) {
          last_percent = percent;
          FQA_LOG_INFO << percent << " % " << stage;
        }
      });
  Json summary = result.SummaryJson();
  if (!report.empty()) WriteFileAtomically(report, summary.Dump(2) + "\n");
  WriteCalibration(out, result.calibration);
  summary["out"] = out;
  PrintSummary(summary);
  return 0;
}

}  // namespace

FABRICQA_CLI_COMMAND(
    "calibrate", "calibrate both cameras and the pair from target views",
    " --left GLOB --right GLOB --target T [target options] --out calib.yaml [options]\n\n"
    "Targets (lengths in mm):\n"
    "  chessboard        --cols --rows (inner corners) --spacing (square)\n"
    "  circles, acircles --cols --rows (OpenCV pattern size) --spacing (pitch) --diameter\n"
    "  twoplane-circles  the reference V target: --cols 9 --rows 6 --spacing 15 --diameter 7 --fold-offset 6.5\n"
    "  charuco           --cols --rows (squares) --spacing (square) --marker --dictionary\n"
    "Left and right images pair up in sorted file-name order. Views where the target is not found,\n"
    "blurred or over-exposed, and outlier views, are dropped and listed in views_rejected.\n"
    "Other options: --model full5|k1_fx=fy, --reject-outliers, --outlier-factor, --outlier-min-rms-px,\n"
    "--min-views, --correct-circle-bias, --refine-jointly, --rectify-alpha, --max-edge-width-px,\n"
    "--max-overexposed-fraction, --circle-centre ellipse|moments|blob, --left-serial, --right-serial,\n"
    "--allow-swapped, --report FILE.json (the full quality report).\n"
    "--target-pdf FILE.pdf [--paper a4|letter]: only write the printable target at 1:1 scale.\n"
    "Output: calib.yaml (CONTRACTS.md keys plus rectification and metadata) and a JSON summary with\n"
    "rms_left, rms_right, rms_stereo (px), views_used, views_rejected, baseline_mm,\n"
    "rectified_vertical_error_px, cameras_swapped. Exit 3 for unreadable, corrupt or inconsistent\n"
    "images (sizes, counts), 4 when too few views are usable or the cameras are swapped.",
    RunCalibrate);

}  // namespace fabricqa::cli
