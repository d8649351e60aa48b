// `fabricqa-cli match`: stereo matching of an already rectified pair (CONTRACTS.md).
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "app/cli/cli_command.h"
#include "core/common/error.h"
#include "core/common/image_io.h"
#include "core/common/log.h"
#include "core/common/pfm.h"
#include "core/stereo/matcher.h"

namespace fabricqa::cli {
namespace {

int ParseDisparity(const std::string& flag, const std::string& text) {
  const std::optional<long> v = ParseWholeNumber(text);
  if (!v) ThrowUsage("--" + flag + " expects a whole number of pixels, got '" + text + "'");
  if (*v < -100000 || *v > 100000) ThrowUsage("--" + flag + " is out of range: " + text);
  return static_cast<int>(*v);
}

int RunMatch(CliArgs& args) {
  const std::string left_path = args.Required("left");
  const std::string right_path = args.Required("right");
  const int min_d = ParseDisparity("min-disparity", args.Required("min-disparity"));
  const int max_d = ParseDisparity("max-disparity", args.Required("max-disparity"));
  const std::string out_path = args.Required("out");
  const std::string confidence_path = args.Optional("confidence", "");
  stereo::MatchOptions options;
  OptionSet set("match");
  options.Describe(set);
  args.Bind(set);
  args.RejectUnknown();
  options.Check();

  const cv::Mat left = ReadImage(left_path, cv::IMREAD_UNCHANGED);
  const cv::Mat right = ReadImage(right_path, cv::IMREAD_UNCHANGED);
  Json summary = Json::MakeObject();
  summary["image_size"] = std::vector<int>{left.cols, left.rows};
  summary["method"] = options.method;
  stereo::MatchResult result;
  try {
    result = stereo::Match(left, right, min_d, max_d, options,
                           [](double f, const std::string& stage) {
                             FQA_LOG_DEBUG << "match " << static_cast<int>(f * 100) << " % " << stage;
                           });
  } catch (const stereo::MatchFailure& e) {
    // valid_fraction is always reported, also when the measurement fails.
    summary["valid_fraction"] = e.valid_fraction();
    summary["error"] = std::string(e.what());
    PrintSummary(summary);
    throw;
  }
  WritePfm(out_path, result.disparity);
  if (!confidence_path.empty()) WritePfm(confidence_path, result.confidence);

  summary["valid_fraction"] = result.valid_fraction;
  summary["good_fraction"] = result.good_fraction;
  summary["disparity_found"] = std::vector<double>{result.min_found, result.max_found};
  summary["disparity_searched"] = std::vector<int>{min_d, max_d};
  summary["pyramid_levels"] = result.levels;
  summary["vertical_disparity_mean_px"] = cv::mean(result.vertical_disparity)[0];
  summary["timings_ms"] = TimingsJson(result.timings_ms);
  summary["disparity"] = out_path;
  if (!confidence_path.empty()) summary["confidence"] = confidence_path;
  PrintSummary(summary);
  return 0;
}

std::string Usage() {
  stereo::MatchOptions options;
  OptionSet set("match");
  options.Describe(set);
  return "--left L --right R --min-disparity A --max-disparity B --out D.pfm "
         "[--confidence C.pfm] [--method proposed|integer|parabola|gaussian] [options]\n\n"
         "Disparity of the LEFT image of an already rectified pair (Middlebury convention,\n"
         "x_right = x_left - d), float32 PFM, invalid pixels +inf. A..B is the search range in\n"
         "full-resolution pixels. --confidence writes a 0..1 PFM beside it.\n\noptions:\n" +
         set.HelpText();
}

}  // namespace

FABRICQA_CLI_COMMAND("match", "stereo matching of an already rectified pair", Usage(), RunMatch);

}  // namespace fabricqa::cli
