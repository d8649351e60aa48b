// Segment-based plane fitting of the cost-filter option (core/stereo/segment_planes.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/stereo/evaluate.h"
#include "core/stereo/matcher.h"
#include "tests/core/stereo/band_limited_texture.h"
#include "core/stereo/pixel_cost.h"
#include "core/stereo/segment_planes.h"

namespace fabricqa::stereo {
namespace {

using test::BandLimitedTexture;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// Two regions (left and right half), each on its own slanted plane; the estimates carry
// 0.2 px of seeded noise, 10 % of them are gross errors (+3 px) and 5 % failed the check (NaN).
TEST(SegmentPlanes, TheEstimatesOnARegionsPlaneTakeItsValueAndTheRestStay) {
  const cv::Size size(120, 80);
  cv::Mat labels(size, CV_32S), truth(size, CV_32F), estimate(size, CV_32F);
  cv::RNG rng(7);
  cv::Mat gross(size, CV_8U, cv::Scalar(0));
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const bool right = x >= size.width / 2;
      labels.at<int>(y, x) = right ? 1 : 0;
      const float d = right ? 20.0f + 0.05f * x - 0.02f * y : 8.0f - 0.03f * x + 0.04f * y;
      truth.at<float>(y, x) = d;
      float e = d + static_cast<float>(rng.gaussian(0.2));
      const double u = rng.uniform(0.0, 1.0);
      if (u < 0.10) {
        e = d + 3.0f;
        gross.at<uchar>(y, x) = 255;
      } else if (u < 0.15) {
        e = kNan;
      }
      estimate.at<float>(y, x) = e;
    }
  }
  const cv::Mat before = estimate.clone();
  SegmentPlaneParams params;
  params.min_area_px = 100;
  const int layers = FitPlanesToSegments(labels, estimate, 0.0f, 64.0f, params);
  EXPECT_EQ(layers, 2);  // the planes differ: the regions stay apart
  double sq_before = 0.0, sq_after = 0.0;
  int n = 0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const float b = before.at<float>(y, x), a = estimate.at<float>(y, x);
      if (!std::isfinite(b)) {
        EXPECT_FALSE(std::isfinite(a)) << "a left-right failure was filled at " << x << ", " << y;
      } else if (gross.at<uchar>(y, x)) {
        EXPECT_EQ(a, b) << "an estimate off the plane was changed at " << x << ", " << y;
      } else if (std::abs(b - truth.at<float>(y, x)) < 0.4f) {
        sq_before += std::pow(b - truth.at<float>(y, x), 2);
        sq_after += std::pow(a - truth.at<float>(y, x), 2);
        ++n;
      }
    }
  }
  const double rms_before = std::sqrt(sq_before / n), rms_after = std::sqrt(sq_after / n);
  EXPECT_GT(rms_before, 0.15);
  EXPECT_LT(rms_after, 0.02) << "before " << rms_before;
}

// Neighbouring regions on one plane are one layer: a region with only a few reliable estimates
// (an untextured patch) takes the plane fitted to its neighbour's many.
TEST(SegmentPlanes, ARegionWithFewReliableEstimatesJoinsItsNeighboursLayer) {
  const cv::Size size(100, 60);
  cv::Mat labels(size, CV_32S), estimate(size, CV_32F, cv::Scalar(kNan));
  cv::RNG rng(11);
  auto plane = [](int x, int y) { return 12.0f + 0.04f * x + 0.01f * y; };
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const bool patch = x >= 70;
      labels.at<int>(y, x) = patch ? 1 : 0;
      // The patch: 1 estimate in 40 survived the check (too few for a plane of its own).
      if (!patch || rng.uniform(0.0, 1.0) < 0.025) {
        estimate.at<float>(y, x) = plane(x, y) + static_cast<float>(rng.gaussian(0.15));
      }
    }
  }
  SegmentPlaneParams params;
  params.min_area_px = 100;
  cv::Mat alone = estimate.clone();
  SegmentPlaneParams strict = params;
  strict.layer_fraction = 1.0;
  strict.layer_min_points = 1000000;  // no region joins another
  FitPlanesToSegments(labels, alone, 0.0f, 64.0f, strict);
  EXPECT_EQ(FitPlanesToSegments(labels, estimate, 0.0f, 64.0f, params), 1);
  double sq_alone = 0.0, sq_layer = 0.0;
  int n = 0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 70; x < size.width; ++x) {
      if (!std::isfinite(estimate.at<float>(y, x))) continue;
      sq_alone += std::pow(alone.at<float>(y, x) - plane(x, y), 2);
      sq_layer += std::pow(estimate.at<float>(y, x) - plane(x, y), 2);
      ++n;
    }
  }
  ASSERT_GT(n, 10);
  EXPECT_GT(std::sqrt(sq_alone / n), 0.08);
  EXPECT_LT(std::sqrt(sq_layer / n), 0.03);
}

// A piecewise-planar scene: a slanted background plane with a patch of little texture (2 grey
// levels against 25) painted on it, and a slanted block in front; sub-pixel disparities, the
// right view resampled from the left textures, 1 grey level of seeded noise per view.
struct PlanarScene {
  cv::Mat left, right, disparity;  // CV_8U, CV_8U, CV_32F (left view)
  cv::Rect patch;
};

PlanarScene MakePlanarScene() {
  const cv::Size size(240, 180);
  PlanarScene s;
  s.patch = cv::Rect(30, 40, 70, 90);
  const cv::Rect block(140, 50, 70, 80);
  auto back_d = [](double x, double y) { return 8.3 + 0.02 * x + 0.01 * y; };
  auto block_d = [](double x, double y) { return 17.6 + 0.015 * x - 0.01 * y; };
  cv::Mat back = BandLimitedTexture(size, 21, 90.0, 25.0);
  const cv::Mat flat = BandLimitedTexture(size, 22, 150.0, 2.0), front = BandLimitedTexture(size, 23, 170.0, 25.0);
  flat(s.patch).copyTo(back(s.patch));
  cv::Mat left(size, CV_32F), right(size, CV_32F);
  s.disparity.create(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const bool in_block = block.contains(cv::Point(x, y));
      left.at<float>(y, x) = in_block ? front.at<float>(y, x) : back.at<float>(y, x);
      s.disparity.at<float>(y, x) = static_cast<float>(in_block ? block_d(x, y) : back_d(x, y));
    }
  }
  auto sample = [&](const cv::Mat& t, double x, int y) {
    const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, size.width - 2);
    const double f = std::clamp(x - x0, 0.0, 1.0);
    return static_cast<float>((1.0 - f) * t.at<float>(y, x0) + f * t.at<float>(y, x0 + 1));
  };
  for (int y = 0; y < size.height; ++y) {
    for (int xr = 0; xr < size.width; ++xr) {
      // The left column that lands on xr, for d = a x + b y + c: x = (xr + b y + c) / (1 - a).
      const double xf = (xr + 17.6 - 0.01 * y) / (1.0 - 0.015);
      const double xb = (xr + 8.3 + 0.01 * y) / (1.0 - 0.02);
      right.at<float>(y, xr) = block.contains(cv::Point(static_cast<int>(std::lround(xf)), y))
                                   ? sample(front, xf, y)
                                   : sample(back, xb, y);
    }
  }
  cv::RNG rng(24);
  cv::Mat noise(size, CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  left += noise;
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  right += noise;
  left.convertTo(s.left, CV_8U);
  right.convertTo(s.right, CV_8U);
  return s;
}

TEST(SegmentPlanes, TheCostFilterOnAPatchOfLittleTextureComesCloserToItsPlane) {
  const PlanarScene s = MakePlanarScene();
  MatchOptions o;
  o.cost_filter_radius_px = 9;
  const MatchResult plain = Match(s.left, s.right, 0, 31, o);
  o.cost_filter_segment_min_area_px = 100;
  const MatchResult planes = Match(s.left, s.right, 0, 31, o);
  cv::Mat mask(s.left.size(), CV_8U, cv::Scalar(0));
  mask(s.patch).setTo(255);
  const DisparityErrors e0 =
      EvaluateDisparity(DensifyForEvaluation(plain.disparity), s.disparity, mask, {0.5, 1.0});
  const DisparityErrors e1 =
      EvaluateDisparity(DensifyForEvaluation(planes.disparity), s.disparity, mask, {0.5, 1.0});
  // Measured: RMS on the patch 0.088 -> 0.006 px, over the image 0.222 -> 0.211 px.
  EXPECT_GT(e0.rms, 0.05);
  EXPECT_LT(e1.rms, 0.03);
  EXPECT_LE(e1.bad_percent[0], e0.bad_percent[0]);
  cv::Mat all(s.left.size(), CV_8U, cv::Scalar(255));
  const DisparityErrors a0 =
      EvaluateDisparity(DensifyForEvaluation(plain.disparity), s.disparity, all, {0.5, 1.0});
  const DisparityErrors a1 =
      EvaluateDisparity(DensifyForEvaluation(planes.disparity), s.disparity, all, {0.5, 1.0});
  EXPECT_LE(a1.rms, a0.rms + 0.005);
  EXPECT_LE(a1.bad_percent[0], a0.bad_percent[0] + 0.1);
}

// A region whose estimates are off by 0.8 px as a whole (as the filtered winner places a dark
// patch): its own plane fits them, but the per-pixel cost of the two views says its neighbour's
// plane is the right one, and the region takes it.
TEST(SegmentPlanes, ARegionPlacedOffAsAWholeTakesTheNeighboursPlaneTheCostPrefers) {
  const cv::Size size(160, 100);
  auto plane = [](double x, double y) { return 10.2 + 0.02 * x + 0.01 * y; };
  const cv::Mat tex = BandLimitedTexture(size, 31, 120.0, 25.0);
  cv::Mat left = tex.clone(), right(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    for (int xr = 0; xr < size.width; ++xr) {
      // d = a x + b y + c at the left column x = (xr + b y + c) / (1 - a).
      const double x = std::clamp((xr + 10.2 + 0.01 * y) / (1.0 - 0.02), 0.0, size.width - 1.001);
      const int x0 = static_cast<int>(x);
      const double f = x - x0;
      right.at<float>(y, xr) =
          static_cast<float>((1.0 - f) * tex.at<float>(y, x0) + f * tex.at<float>(y, x0 + 1));
    }
  }
  const PixelCostView lv = PreparePixelCostView(left, left), rv = PreparePixelCostView(right, right);
  cv::Mat labels(size, CV_32S), estimate(size, CV_32F);
  cv::RNG rng(32);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const bool off = x >= 100;
      labels.at<int>(y, x) = off ? 1 : 0;
      estimate.at<float>(y, x) =
          static_cast<float>(plane(x, y) + (off ? 0.8 : 0.0) + rng.gaussian(0.05));
    }
  }
  SegmentPlaneParams params;
  params.min_area_px = 100;
  cv::Mat without = estimate.clone();
  FitPlanesToSegments(labels, without, 0.0f, 40.0f, params);
  FitPlanesToSegments(labels, estimate, 0.0f, 40.0f, params, &lv, &rv);
  double e_without = 0.0, e_with = 0.0;
  int n = 0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 100; x < size.width - 12; ++x) {  // the right view ends ~12 px before
      e_without += std::abs(without.at<float>(y, x) - plane(x, y));
      e_with += std::abs(estimate.at<float>(y, x) - plane(x, y));
      ++n;
    }
  }
  EXPECT_GT(e_without / n, 0.7);
  EXPECT_LT(e_with / n, 0.05);
}

TEST(SegmentPlanes, OptionsAreChecked) {
  MatchOptions o;
  o.cost_filter_segment_min_area_px = -1;
  EXPECT_THROW(o.Check(), std::exception);
  o.cost_filter_segment_min_area_px = 100;
  o.cost_filter_plane_inlier_px = 0.0;
  EXPECT_THROW(o.Check(), std::exception);
  SegmentPlaneParams p;
  p.layer_fraction = 0.0;
  EXPECT_THROW(p.Check(), std::invalid_argument);
}

}  // namespace
}  // namespace fabricqa::stereo
