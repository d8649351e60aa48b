// The evaluator must reproduce the published Middlebury v2 scores of PatchMatch Stereo
// (alg117), listed in each pair's README, to the printed precision.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "core/common/image_io.h"
#include "core/stereo/evaluate.h"

namespace fabricqa::stereo {
namespace {

struct Published {
  double threshold;
  const char* nonocc;
  const char* all;
  const char* disc;
};

// Passes when `value` rounds to the printed number (as many decimals as printed).
void ExpectPrinted(double value, const std::string& printed, const std::string& what) {
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  const double unit = std::pow(10.0, -decimals);
  EXPECT_LE(std::abs(value - std::stod(printed)), 0.5 * unit + 1e-9)
      << what << ": computed " << value << ", published " << printed;
}

void CheckPair(const std::string& name, const std::vector<Published>& table) {
  const std::string dir = std::string(FABRICQA_SHARED_DIR) + "/data/stereo/" + name;
  const MiddleburyPair pair = LoadMiddleburyPair(dir);
  const cv::Mat result = DecodeGroundTruth(
      ReadImage(dir + "/reference_result_patchmatch_alg117.png", cv::IMREAD_UNCHANGED),
      pair.gt_scale, -1);  // a result has no "unknown" code
  std::vector<double> thresholds;
  for (const auto& p : table) thresholds.push_back(p.threshold);
  ASSERT_EQ(pair.masks.size(), 3u);
  for (const auto& [region, mask] : pair.masks) {
    const DisparityErrors e = EvaluateDisparity(result, pair.ground_truth, mask, thresholds);
    ASSERT_GT(e.pixels, 10000);
    for (size_t i = 0; i < table.size(); ++i) {
      const char* printed = region == "nonocc" ? table[i].nonocc
                            : region == "all"  ? table[i].all
                                               : table[i].disc;
      ExpectPrinted(e.bad_percent[i], printed,
                    name + " " + region + " bad>" + std::to_string(table[i].threshold));
    }
  }
}

TEST(MiddleburyEvaluator, ReproducesPatchMatchTsukuba) {
  CheckPair("middlebury-tsukuba", {{0.5, "15.0", "15.4", "20.3"},
                                   {0.75, "15.0", "15.4", "20.3"},
                                   {1.0, "2.09", "2.33", "9.31"},
                                   {1.5, "2.09", "2.33", "9.31"},
                                   {2.0, "1.77", "1.92", "7.85"}});
}

TEST(MiddleburyEvaluator, ReproducesPatchMatchVenus) {
  CheckPair("middlebury-venus", {{0.5, "1.0", "1.34", "7.75"},
                                 {0.75, "0.41", "0.64", "4.38"},
                                 {1.0, "0.21", "0.39", "2.62"},
                                 {1.5, "0.13", "0.24", "1.76"},
                                 {2.0, "0.12", "0.2", "1.72"}});
}

TEST(MiddleburyEvaluator, ReproducesPatchMatchTeddy) {
  CheckPair("middlebury-teddy", {{0.5, "5.66", "11.8", "16.5"},
                                 {0.75, "3.84", "9.48", "12.0"},
                                 {1.0, "2.99", "8.16", "9.62"},
                                 {1.5, "2.28", "6.56", "7.53"},
                                 {2.0, "1.8", "5.36", "5.99"}});
}

TEST(MiddleburyEvaluator, InvalidEstimatesCountAsBadAndDensifyPrefersTheBackground) {
  cv::Mat gt(1, 6, CV_32F, cv::Scalar(5.0f));
  gt.at<float>(0, 5) = NAN;  // unknown: not counted
  cv::Mat est = gt.clone();
  est.at<float>(0, 0) = INFINITY;
  est.at<float>(0, 1) = 6.0f;  // error 1: bad at 0.5, not at 1
  const DisparityErrors e = EvaluateDisparity(est, gt, cv::Mat(), {0.5, 1.0});
  EXPECT_EQ(e.pixels, 5);
  EXPECT_DOUBLE_EQ(e.BadPercent(0.5), 40.0);
  EXPECT_DOUBLE_EQ(e.BadPercent(1.0), 20.0);
  EXPECT_NEAR(e.rms, std::sqrt(1.0 / 4.0), 1e-12);

  cv::Mat holes = (cv::Mat_<float>(1, 5) << 9.0f, INFINITY, INFINITY, 4.0f, INFINITY);
  cv::Mat dense = DensifyForEvaluation(holes);
  EXPECT_EQ(dense.at<float>(0, 1), 4.0f);
  EXPECT_EQ(dense.at<float>(0, 2), 4.0f);
  EXPECT_EQ(dense.at<float>(0, 4), 4.0f);
}

}  // namespace
}  // namespace fabricqa::stereo
