// Bad input, bad options and untextured pairs fail with the right error kinds.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>

#include "core/common/error.h"
#include "core/common/option_set.h"
#include "core/jobs/job.h"
#include "core/stereo/matcher.h"
#include "core/stereo/synthetic_pair.h"

namespace fabricqa::stereo {
namespace {

ErrorKind KindOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no fabricqa::Error thrown";
  return ErrorKind::kInternal;
}

SyntheticPair SmallPair() {
  SyntheticPlaneSpec spec;
  spec.size = cv::Size(160, 120);
  spec.d0 = 6.0;
  spec.dx = 0.01;
  spec.dy = 0.0;
  return MakeSlantedPlanePair(spec);
}

TEST(MatchContract, PairsOfDifferentSizeAreBadInput) {
  const SyntheticPair p = SmallPair();
  cv::Mat smaller = p.right(cv::Rect(0, 0, 150, 120)).clone();
  EXPECT_EQ(KindOf([&] { Match(p.left, smaller, 0, 16); }), ErrorKind::kBadInput);
  cv::Mat colour;
  cv::merge(std::vector<cv::Mat>{p.right, p.right, p.right}, colour);
  EXPECT_EQ(KindOf([&] { Match(p.left, colour, 0, 16); }), ErrorKind::kBadInput);
  EXPECT_EQ(KindOf([&] { Match(cv::Mat(), p.right, 0, 16); }), ErrorKind::kBadInput);
}

TEST(MatchContract, InvalidRangesAndOptionsAreUsageErrors) {
  const SyntheticPair p = SmallPair();
  EXPECT_EQ(KindOf([&] { Match(p.left, p.right, 20, 10); }), ErrorKind::kUsage);
  EXPECT_EQ(KindOf([&] { Match(p.left, p.right, 0, 500); }), ErrorKind::kUsage);
  EXPECT_EQ(KindOf([&] { Match(p.left, p.right, -200, 10); }), ErrorKind::kUsage);
  MatchOptions bad;
  bad.window_px = 4;
  EXPECT_EQ(KindOf([&] { Match(p.left, p.right, 0, 16, bad); }), ErrorKind::kUsage);
  MatchOptions o;
  OptionSet set;
  o.Describe(set);
  EXPECT_EQ(KindOf([&] { set.Set("method", "sgbm"); }), ErrorKind::kUsage);
  set.Set("method", "parabola");
  EXPECT_EQ(o.subpixel_method(), SubpixelMethod::kParabola);
  set.Set("window-px", "7");
  EXPECT_EQ(o.window_px, 7);
}

TEST(MatchContract, BlankAndSaturatedImagesHaveNoTexture) {
  cv::Mat grey(120, 160, CV_8U, cv::Scalar(90));
  cv::Mat white(120, 160, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const cv::Mat& img : {grey, white}) {
    try {
      Match(img, img.clone(), 0, 16);
      ADD_FAILURE() << "a blank pair must not match";
    } catch (const MatchFailure& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
      EXPECT_EQ(std::string(e.what()).rfind("no texture to match", 0), 0u) << e.what();
      EXPECT_EQ(e.valid_fraction(), 0.0);
    }
  }
}

TEST(MatchContract, UntexturedRegionsAndTheLeftBorderAreInvalid) {
  SyntheticPair p = SmallPair();
  // A blank band (the table beyond the specimen): no disparity may be invented there.
  p.left(cv::Rect(100, 0, 60, 120)).setTo(128);
  p.right(cv::Rect(90, 0, 70, 120)).setTo(128);
  const MatchResult r = Match(p.left, p.right, 0, 16);
  int inside_blank_valid = 0, left_border_valid = 0;
  for (int y = 0; y < 120; ++y) {
    for (int x = 125; x < 160; ++x) inside_blank_valid += std::isfinite(r.disparity.at<float>(y, x));
    for (int x = 0; x < 4; ++x) left_border_valid += std::isfinite(r.disparity.at<float>(y, x));
  }
  EXPECT_EQ(inside_blank_valid, 0);
  EXPECT_EQ(left_border_valid, 0);  // x - d < 0: the right camera does not see these pixels
  EXPECT_GT(r.valid_fraction, 0.5);
  EXPECT_LT(r.valid_fraction, 0.85);
  double lo, hi;
  cv::minMaxLoc(r.confidence, &lo, &hi);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
}

TEST(MatchContract, CancellationStopsTheMatch) {
  const SyntheticPair p = SmallPair();
  CancellationToken token;
  token.Cancel();
  EXPECT_EQ(KindOf([&] { Match(p.left, p.right, 0, 16, {}, {}, &token); }), ErrorKind::kCancelled);
}

TEST(MatchContract, ReportsProgressAndTimings) {
  const SyntheticPair p = SmallPair();
  double last = -1.0;
  bool monotonic = true;
  const MatchResult r = Match(p.left, p.right, 0, 16, {}, [&](double f, const std::string&) {
    monotonic = monotonic && f >= last;
    last = f;
  });
  EXPECT_TRUE(monotonic);
  EXPECT_DOUBLE_EQ(last, 1.0);
  ASSERT_FALSE(r.timings_ms.empty());
  EXPECT_EQ(r.timings_ms.back().first, "total");
  EXPECT_EQ(r.disparity.type(), CV_32F);
  EXPECT_EQ(r.good_match.type(), CV_8U);
}

}  // namespace
}  // namespace fabricqa::stereo
