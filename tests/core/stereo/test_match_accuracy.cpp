// Sub-pixel accuracy on pairs with exactly known disparity.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>

#include "core/stereo/evaluate.h"
#include "core/stereo/matcher.h"
#include "core/stereo/synthetic_pair.h"

namespace fabricqa::stereo {
namespace {

struct Outcome {
  double rms;
  double valid;
  MatchResult result;
};

// Slanted plane, random B-spline texture, 8-bit views with noise; the error is measured where
// both views see the plane.
Outcome RunPlane(const std::string& method, double vertical_px, std::uint64_t seed) {
  SyntheticPlaneSpec spec;
  spec.size = cv::Size(640, 480);
  spec.d0 = 20.3;
  spec.dx = 0.01;
  spec.dy = 0.005;
  spec.vertical_px = vertical_px;
  spec.seed = seed;
  const SyntheticPair p = MakeSlantedPlanePair(spec);
  MatchOptions o;
  o.method = method;
  MatchResult r = Match(p.left, p.right, 14, 36, o);
  cv::Mat mask(spec.size, CV_8U, cv::Scalar(255));
  mask.colRange(0, 40).setTo(0);
  const DisparityErrors e = EvaluateDisparity(r.disparity, p.disparity, mask, {0.5});
  return {e.rms, r.valid_fraction, std::move(r)};
}

TEST(MatchAccuracy, ProposedBeatsTheParabolaBaselineOnASlantedPlane) {
  const Outcome proposed = RunPlane("proposed", 0.0, 11);
  const Outcome parabola = RunPlane("parabola", 0.0, 11);
  const Outcome integer = RunPlane("integer", 0.0, 11);
  // Measured (640 x 480): proposed ~0.04 px, parabola ~0.13 px, integer ~0.31 px.
  EXPECT_LT(proposed.rms, 0.055);
  EXPECT_GT(parabola.rms, 0.10);
  EXPECT_GT(integer.rms, 0.25);
  EXPECT_GT(proposed.valid, 0.95);
}

TEST(MatchAccuracy, ToleratesOnePixelOfVerticalDisparity) {
  const Outcome shifted = RunPlane("proposed", 1.0, 12);
  EXPECT_LT(shifted.rms, 0.06);  // measured ~0.04 px
  EXPECT_GT(shifted.valid, 0.95);
  const double v = cv::mean(shifted.result.vertical_disparity)[0];
  EXPECT_NEAR(v, 1.0, 0.15);
  // Without the vertical search the same pair breaks down.
  const Outcome baseline = RunPlane("parabola", 1.0, 12);
  EXPECT_GT(baseline.rms, 0.5);
}

}  // namespace
}  // namespace fabricqa::stereo
