#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/stereo/bspline.h"
#include "core/stereo/phase1.h"

namespace fabricqa::stereo {
namespace {

TEST(Bspline, PrefilterInvertsEvaluation) {
  cv::Mat d(57, 83, CV_32F);
  cv::RNG rng(3);
  rng.fill(d, cv::RNG::UNIFORM, 0.0, 50.0);
  cv::Mat w = d.clone();
  BsplinePrefilter(w);
  cv::Mat back;
  BsplineEvaluate(w, back);
  EXPECT_LT(cv::norm(back - d, cv::NORM_INF), 1e-4);
  // Control vertices of random data are not the data itself: the test would pass trivially
  // for an identity prefilter otherwise.
  EXPECT_GT(cv::norm(w - d, cv::NORM_INF), 1.0);
}

TEST(Bspline, SubdivisionKeepsTheSurface) {
  cv::Mat d(40, 50, CV_32F);
  cv::RNG rng(4);
  rng.fill(d, cv::RNG::UNIFORM, 0.0, 10.0);
  cv::Mat w = d.clone();
  BsplinePrefilter(w);
  cv::Mat fine_w = BsplineSubdivide(w, cv::Size(100, 80));
  cv::Mat fine;
  BsplineEvaluate(fine_w, fine);
  // Even fine samples sit on the coarse knots and must reproduce the coarse map exactly
  // (away from the mirrored borders).
  double worst = 0.0;
  for (int y = 2; y < 38; ++y) {
    for (int x = 2; x < 48; ++x) {
      worst = std::max(worst, double(std::abs(fine.at<float>(2 * y, 2 * x) - d.at<float>(y, x))));
    }
  }
  EXPECT_LT(worst, 1e-4);
  // Odd samples lie between the knots: on a linear ramp they are the midpoints.
  cv::Mat ramp(20, 30, CV_32F);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x) ramp.at<float>(y, x) = 0.5f * x + 0.25f * y;
  cv::Mat rw = ramp.clone();
  BsplinePrefilter(rw);
  cv::Mat rf;
  BsplineEvaluate(BsplineSubdivide(rw, cv::Size(60, 40)), rf);
  EXPECT_NEAR(rf.at<float>(21, 31), 0.5f * 15.5f + 0.25f * 10.5f, 1e-3);
}

// The fused step between pyramid levels is the subdivision, scaled, then evaluated, borders
// included, for even and odd fine sizes.
TEST(Bspline, UpsampleIsSubdivisionThenEvaluation) {
  cv::Mat w(23, 31, CV_32F);
  cv::RNG rng(5);
  rng.fill(w, cv::RNG::UNIFORM, -20.0, 20.0);
  for (const cv::Size fine : {cv::Size(62, 46), cv::Size(61, 45), cv::Size(62, 45)}) {
    cv::Mat expected;
    cv::Mat sub = BsplineSubdivide(w, fine) * 2.0;
    BsplineEvaluate(sub, expected);
    const cv::Mat got = BsplineUpsample(w, fine, 2.0f);
    ASSERT_EQ(got.size(), fine);
    EXPECT_LT(cv::norm(got - expected, cv::NORM_INF), 1e-4) << fine;
  }
}

TEST(PeakFit, GaussianRecoversAnExactGaussian) {
  const float mu = 0.3f, k = 1.7f, rho0 = 0.93f;
  auto g = [&](float t) { return rho0 * std::exp(-(t - mu) * (t - mu) / k); };
  const PeakFit fit = FitGaussian(g(-1), g(0), g(1));
  EXPECT_NEAR(fit.offset, mu, 1e-5);
  EXPECT_NEAR(fit.inv_k, 1.0f / k, 1e-5);
  EXPECT_NEAR(fit.rho0, rho0, 1e-5);
}

TEST(PeakFit, ParabolaAndIntegerBaselines) {
  // Costs (1 - rho)^2 exactly quadratic in t around 0.25 -> the parabola finds 0.25.
  auto rho_of_cost = [](float c) { return 1.0f - std::sqrt(c); };
  auto cost = [](float t) { return 0.1f + 0.5f * (t - 0.25f) * (t - 0.25f); };
  const float rm = rho_of_cost(cost(-1)), r0 = rho_of_cost(cost(0)), rp = rho_of_cost(cost(1));
  EXPECT_NEAR(SubpixelOffset(SubpixelMethod::kParabola, rm, r0, rp), 0.25f, 1e-5);
  EXPECT_EQ(SubpixelOffset(SubpixelMethod::kInteger, rm, r0, rp), 0.0f);
}

}  // namespace
}  // namespace fabricqa::stereo
