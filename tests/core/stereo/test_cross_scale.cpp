// Cross-scale aggregation of the cost filter (core/stereo/cross_scale.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>

#include <opencv2/core.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include "core/stereo/cross_scale.h"
#include "core/stereo/evaluate.h"
#include "core/stereo/matcher.h"
#include "core/stereo/synthetic_pair.h"

namespace fabricqa::stereo {
namespace {

TEST(CrossScaleWeights, AreZhangEtAlsClosedForm) {
  // (I + L)^-1 of the chain of three scales, row 0: (5, 2, 1) / 8.
  const std::vector<float> w = CrossScaleWeights(2, 1.0);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(w[0], 0.625f, 1e-6f);
  EXPECT_NEAR(w[1], 0.25f, 1e-6f);
  EXPECT_NEAR(w[2], 0.125f, 1e-6f);
  for (int scales : {0, 1, 4, 6}) {
    for (double lambda : {0.0, 0.3, 4.0, 50.0}) {
      const std::vector<float> v = CrossScaleWeights(scales, lambda);
      EXPECT_NEAR(std::accumulate(v.begin(), v.end(), 0.0f), 1.0f, 1e-5f) << scales << " " << lambda;
      for (size_t i = 1; i < v.size(); ++i) EXPECT_LE(v[i], v[i - 1] + 1e-6f);  // finer weighs more
    }
  }
  const std::vector<float> only_fine = CrossScaleWeights(3, 0.0);
  EXPECT_FLOAT_EQ(only_fine[0], 1.0f);
  EXPECT_FLOAT_EQ(only_fine[3], 0.0f);
}

TEST(CrossScaleGuidedFilter, WithoutCoarseScalesIsTheGuidedFilter) {
  cv::Mat guide(61, 83, CV_32FC3), cost(61, 83, CV_32F);
  cv::RNG rng(3);
  rng.fill(guide, cv::RNG::UNIFORM, 0.0, 255.0);
  rng.fill(cost, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat expected, got;
  cv::ximgproc::createGuidedFilter(guide, 5, 100.0)->filter(cost, expected);
  CrossScaleGuidedFilter(guide, 5, 100.0, 0, 4.0).Filter(cost, got);
  EXPECT_EQ(cv::norm(expected, got, cv::NORM_INF), 0.0);
}

TEST(CrossScaleGuidedFilter, KeepsAConstantAndTheSizeOfOddImages) {
  cv::Mat guide(61, 83, CV_32F), cost(61, 83, CV_32F, cv::Scalar(0.37f)), out;
  cv::RNG(4).fill(guide, cv::RNG::UNIFORM, 0.0, 255.0);
  CrossScaleGuidedFilter filter(guide, 9, 100.0, 4, 4.0);  // scales down to 4 x 6 px
  filter.Filter(cost, out);
  ASSERT_EQ(out.size(), cost.size());
  double lo = 0, hi = 0;
  cv::minMaxLoc(out, &lo, &hi);
  EXPECT_NEAR(lo, 0.37, 1e-5);
  EXPECT_NEAR(hi, 0.37, 1e-5);
}

// A textured plane with a patch of one grey (no texture but the noise) 60 x 44 px, much wider
// than the guided filter's radius: inside it the full-resolution filtered cost is flat and the
// winner is noise; the coarser scales carry the plane around it in.
TEST(CostFilter, CoarserScalesCarryTheSurroundingsIntoARegionWithoutTexture) {
  SyntheticPlaneSpec spec;
  spec.size = cv::Size(240, 160);
  spec.d0 = 9.0;  // whole pixels, so that the patch lies at the same place in both views
  spec.dx = spec.dy = 0.0;
  spec.seed = 41;
  SyntheticPair pair = MakeSlantedPlanePair(spec);
  const cv::Rect patch(100, 58, 60, 44);
  cv::Mat noise(spec.size, CV_8U);
  cv::RNG rng(42);
  for (cv::Mat* view : {&pair.left, &pair.right}) {
    rng.fill(noise, cv::RNG::UNIFORM, 0, 3);
    const cv::Rect r = view == &pair.left ? patch : patch - cv::Point(9, 0);
    cv::Mat flat = noise(r) + 100;
    flat.copyTo((*view)(r));
  }
  cv::Mat on_patch(spec.size, CV_8U, cv::Scalar(0));
  on_patch(patch).setTo(255);
  MatchOptions fine_only, scales;
  fine_only.cost_filter_radius_px = scales.cost_filter_radius_px = 9;
  fine_only.cost_filter_scales = 0;
  ASSERT_EQ(scales.cost_filter_scales, 4);  // the option's default
  const DisparityErrors e0 = EvaluateDisparity(
      DensifyForEvaluation(Match(pair.left, pair.right, 0, 24, fine_only).disparity), pair.disparity, on_patch, {0.5, 1.0});
  const DisparityErrors e4 = EvaluateDisparity(
      DensifyForEvaluation(Match(pair.left, pair.right, 0, 24, scales).disparity), pair.disparity, on_patch, {0.5, 1.0});
  std::printf("untextured patch: bad>0.5 %.1f %% -> %.1f %%, bad>1 %.1f %% -> %.1f %%, RMS %.3f -> %.3f px\n",
              e0.bad_percent[0], e4.bad_percent[0], e0.bad_percent[1], e4.bad_percent[1], e0.rms, e4.rms);
  // Measured: RMS 0.190 -> 0.058 px (no pixel off by 0.5 px either way: the patch's edges and
  // the noise still give the full resolution a weak peak at the right disparity).
  EXPECT_LT(e4.rms, 0.5 * e0.rms);
  EXPECT_LT(e4.bad_percent[1], 0.5);
}

}  // namespace
}  // namespace fabricqa::stereo
