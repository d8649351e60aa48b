// `fabricqa-cli reconstruct`: a raw pair + calib.yaml -> xyz_left.pfm, disparity.pfm, height map,
// surface.ply (CONTRACTS.md).
#include <future>

#include <opencv2/imgcodecs.hpp>

#include "app/cli/cli_command.h"
#include "core/calib/stereo_calibration.h"
#include "core/common/image_io.h"
#include "core/common/log.h"
#include "core/pipeline/reconstruct.h"
#include "core/stereo/matcher.h"

namespace fabricqa::cli {
namespace {

int RunReconstruct(CliArgs& args) {
  const std::string left_path = args.Required("left");
  const std::string right_path = args.Required("right");
  const std::string calib_path = args.Required("calib");
  const std::string out = args.Required("out");
  ReconstructOptions options;
  OptionSet set("reconstruct");
  options.Describe(set);
  args.Bind(set);
  args.RejectUnknown();
  options.Check();

  const StereoCalibration calibration = ReadCalibration(calib_path);
  // The rectification maps depend on the calibration only: made while the images are decoded.
  std::future<void> prepared = std::async(std::launch::async, [&] { PrepareRectification(calibration, options); });
  const auto [left, right] = ReadImagePair(left_path, right_path, cv::IMREAD_COLOR);
  prepared.get();
  Reconstruction rec;
  try {
    rec = ReconstructIntoFolder(left, right, calibration, options, out, [](double f, const std::string& stage) {
      FQA_LOG_DEBUG << "reconstruct " << static_cast<int>(100 * f) << " % " << stage;
    });
  } catch (const stereo::MatchFailure& e) {
    // valid_fraction is always reported, also when the measurement fails (as `match` does).
    Json summary = Json::MakeObject();
    summary["valid_fraction"] = e.valid_fraction();
    summary["image_size"] = std::vector<int>{left.cols, left.rows};
    summary["error"] = std::string(e.what());
    PrintSummary(summary);
    throw;
  }
  Json summary = ReconstructionSummary(rec);
  summary["out"] = out;
  PrintSummary(summary);
  return 0;
}

}  // namespace

FABRICQA_CLI_COMMAND("reconstruct", "3D surface from a raw (unrectified) pair",
                     "--left L --right R --calib calib.yaml --out DIR [options]\n\n"
                     "Writes DIR/xyz_left.pfm (X Y Z per ORIGINAL left pixel, mm, NaN unknown), disparity.pfm\n"
                     "(rectified left view, +inf invalid), height.pfm + height.json (heights above the fitted base\n"
                     "plane on a regular grid) and surface.ply. Options: every matcher, plane-fit and height-map\n"
                     "parameter (see docs/cli.md), e.g. --min-depth-mm 250 --max-depth-mm 480 --height-spacing-mm 0.1.",
                     RunReconstruct);

}  // namespace fabricqa::cli
