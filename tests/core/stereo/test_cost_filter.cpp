// The cost-volume filtering option (core/stereo/cost_filter.h) on a scene with depth steps and a
// thin object, which the coarse-to-fine default blurs or loses.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/stereo/evaluate.h"
#include "core/stereo/matcher.h"
#include "core/stereo/synthetic_pair.h"
#include "tests/core/stereo/band_limited_texture.h"

namespace fabricqa::stereo {
namespace {

using test::BandLimitedTexture;

struct StepScene {
  cv::Mat left, right;  // CV_8U
  cv::Mat disparity;    // CV_32F, left view
  cv::Mat visible;      // CV_8U, 255 = seen by both views
  cv::Mat near_edge;    // CV_8U, 255 = visible and within 6 px of a depth step
};

// Three fronto-parallel layers at integer disparities (so both views sample the textures
// exactly): a background at 6 px, a block at 16 px and a bar 5 px wide at 13 px, each with its
// own texture and brightness (objects differ in colour; the edge-aware filter relies on it);
// 1 grey level of noise per view.
StepScene MakeStepScene() {
  const cv::Size size(320, 240);
  const cv::Rect block(120, 60, 90, 110), bar(60, 20, 5, 200);
  const int d_back = 6, d_block = 16, d_bar = 13;
  const cv::Mat back = BandLimitedTexture(size, 1, 80.0, 25.0), front = BandLimitedTexture(size, 2, 150.0, 25.0),
                thin = BandLimitedTexture(size, 3, 200.0, 20.0);
  StepScene s;
  s.disparity.create(size, CV_32F);
  cv::Mat left(size, CV_32F), right(size, CV_32F);
  // Layer of a left pixel (front to back) and the right view by painting back to front.
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const cv::Point p(x, y);
      if (block.contains(p)) {
        left.at<float>(y, x) = front.at<float>(y, x);
        s.disparity.at<float>(y, x) = static_cast<float>(d_block);
      } else if (bar.contains(p)) {
        left.at<float>(y, x) = thin.at<float>(y, x);
        s.disparity.at<float>(y, x) = static_cast<float>(d_bar);
      } else {
        left.at<float>(y, x) = back.at<float>(y, x);
        s.disparity.at<float>(y, x) = static_cast<float>(d_back);
      }
    }
  }
  for (int y = 0; y < size.height; ++y) {
    for (int xr = 0; xr < size.width; ++xr) {
      float v = back.at<float>(y, std::min(xr + d_back, size.width - 1));
      const int xb = xr + d_bar, xf = xr + d_block;
      if (xb < size.width && bar.contains(cv::Point(xb, y))) v = thin.at<float>(y, xb);
      if (xf < size.width && block.contains(cv::Point(xf, y))) v = front.at<float>(y, xf);
      right.at<float>(y, xr) = v;
    }
  }
  // A left pixel is visible when its right-view position shows the same layer point.
  s.visible.create(size, CV_8U);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const float d = s.disparity.at<float>(y, x);
      const int xr = x - static_cast<int>(d);
      bool vis = xr >= 0 && x < size.width - 8;
      if (vis) {
        const int xb = xr + d_bar, xf = xr + d_block;
        const bool block_in_front = xf < size.width && block.contains(cv::Point(xf, y));
        const bool bar_in_front = xb < size.width && bar.contains(cv::Point(xb, y));
        if (d == d_back) vis = !block_in_front && !bar_in_front;
        if (d == d_bar) vis = !block_in_front;
      }
      s.visible.at<uchar>(y, x) = vis ? 255 : 0;
    }
  }
  cv::RNG rng(4);
  cv::Mat noise(size, CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat(left + noise).convertTo(s.left, CV_8U);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat(right + noise).convertTo(s.right, CV_8U);
  cv::Mat gx, gy, step;
  cv::Sobel(s.disparity, gx, CV_32F, 1, 0);
  cv::Sobel(s.disparity, gy, CV_32F, 0, 1);
  step = (cv::abs(gx) + cv::abs(gy)) > 0.5f;
  cv::dilate(step, s.near_edge, cv::Mat::ones(13, 13, CV_8U));
  s.near_edge &= s.visible;
  return s;
}

TEST(CostFilter, KeepsDepthStepsAndThinObjectsTheCoarseToFineMethodBlurs) {
  const StepScene scene = MakeStepScene();
  ASSERT_GT(cv::countNonZero(scene.near_edge), 3000);
  MatchOptions coarse_to_fine;
  MatchOptions filtered;
  filtered.cost_filter_radius_px = 9;
  filtered.cost_filter_cost = "ncc";  // measured with it; the per-pixel cost: see below
  const MatchResult a = Match(scene.left, scene.right, 0, 23, coarse_to_fine);
  const MatchResult b = Match(scene.left, scene.right, 0, 23, filtered);
  const cv::Mat da = DensifyForEvaluation(a.disparity), db = DensifyForEvaluation(b.disparity);
  const DisparityErrors edge_a = EvaluateDisparity(da, scene.disparity, scene.near_edge, {0.5, 2.0});
  const DisparityErrors edge_b = EvaluateDisparity(db, scene.disparity, scene.near_edge, {0.5, 2.0});
  const DisparityErrors all_b = EvaluateDisparity(db, scene.disparity, scene.visible, {0.5});
  RecordProperty("edge_bad05_default", std::to_string(edge_a.bad_percent[0]));
  RecordProperty("edge_bad05_cost_filter", std::to_string(edge_b.bad_percent[0]));
  std::printf("near the steps: bad>0.5 %.2f %% -> %.2f %%, bad>2 %.2f %% -> %.2f %%, RMS %.3f -> "
              "%.3f px; visible: bad>0.5 %.2f %%, RMS %.3f px\n",
              edge_a.bad_percent[0], edge_b.bad_percent[0], edge_a.bad_percent[1],
              edge_b.bad_percent[1], edge_a.rms, edge_b.rms, all_b.bad_percent[0], all_b.rms);
  // Measured: bad>0.5 near the steps 67.0 % -> 1.1 %, RMS 3.11 -> 0.97 px; over everything
  // visible 0.12 % bad, RMS 0.33 px.
  EXPECT_GT(edge_a.bad_percent[0], 30.0);  // the default blurs the steps and loses the bar
  EXPECT_LT(edge_b.bad_percent[0], 5.0);
  EXPECT_LT(edge_b.rms, 0.5 * edge_a.rms);
  EXPECT_LT(all_b.bad_percent[0], 1.0);
}

TEST(CostFilter, TheWeightedMedianRemovesFalseWinners) {
  const StepScene scene = MakeStepScene();
  MatchOptions with, without;
  with.cost_filter_radius_px = without.cost_filter_radius_px = 9;
  with.cost_filter_cost = without.cost_filter_cost = "ncc";
  // The single-scale volume: with the coarser scales few false winners are left on this scene
  // for the median to remove (measured 0.07 % without it, 0.11 % with it).
  with.cost_filter_scales = without.cost_filter_scales = 0;
  without.cost_filter_median_radius_px = 0;
  ASSERT_GT(with.cost_filter_median_radius_px, 0);  // on by default with the option
  const MatchResult a = Match(scene.left, scene.right, 0, 23, without);
  const MatchResult b = Match(scene.left, scene.right, 0, 23, with);
  const DisparityErrors ea =
      EvaluateDisparity(DensifyForEvaluation(a.disparity), scene.disparity, scene.visible, {0.5});
  const DisparityErrors eb =
      EvaluateDisparity(DensifyForEvaluation(b.disparity), scene.disparity, scene.visible, {0.5});
  std::printf("visible: bad>0.5 %.3f %% -> %.3f %% with the median\n", ea.bad_percent[0],
              eb.bad_percent[0]);
  // Measured: 0.21 % -> 0.12 % (the NCC cost; about half the false winners gone).
  EXPECT_LT(eb.bad_percent[0], 0.8 * ea.bad_percent[0]);
}

// A bar 5 px wide of one grey (no texture but the noise) in front of a textured background, the
// situation of Tsukuba's lamp arm: every 5 x 5 window on the bar is dominated by the background's
// texture, so the window NCC matches the background there; the per-pixel cost (Hosni et al.)
// leaves the support to the edge-aware filter, which keeps to the bar.
struct BarScene {
  cv::Mat left, right;  // CV_8U
  cv::Mat truth;        // CV_32F
  cv::Mat on_bar;       // CV_8U
};

BarScene MakeBarScene() {
  const cv::Size size(200, 120);
  const cv::Rect bar(90, 10, 5, 100);
  const int d_back = 4, d_bar = 12;
  const cv::Mat back = BandLimitedTexture(size, 21, 110.0, 25.0);
  BarScene scene;
  cv::Mat left(size, CV_32F), right(size, CV_32F);
  scene.truth = cv::Mat(size, CV_32F, cv::Scalar(d_back));
  scene.truth(bar).setTo(d_bar);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      left.at<float>(y, x) = bar.contains(cv::Point(x, y)) ? 60.0f : back.at<float>(y, x);
      const bool on_bar = bar.contains(cv::Point(x + d_bar, y));
      right.at<float>(y, x) = on_bar ? 60.0f : back.at<float>(y, std::min(x + d_back, size.width - 1));
    }
  }
  cv::RNG rng(22);
  cv::Mat noise(size, CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat(left + noise).convertTo(scene.left, CV_8U);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat(right + noise).convertTo(scene.right, CV_8U);
  scene.on_bar = cv::Mat(size, CV_8U, cv::Scalar(0));
  scene.on_bar(bar).setTo(255);
  return scene;
}

double BadOnBar(const BarScene& scene, const MatchOptions& options) {
  const MatchResult r = Match(scene.left, scene.right, 0, 19, options);
  return EvaluateDisparity(DensifyForEvaluation(r.disparity), scene.truth, scene.on_bar, {1.0}).bad_percent[0];
}

TEST(CostFilter, ThePerPixelCostKeepsAThinBarOfLittleTexture) {
  const BarScene scene = MakeBarScene();
  MatchOptions ncc, per_pixel;
  ncc.cost_filter_radius_px = per_pixel.cost_filter_radius_px = 9;
  ncc.cost_filter_cost = "ncc";
  ASSERT_EQ(per_pixel.cost_filter_cost, "ad_gradient");  // the option's default
  const double a = BadOnBar(scene, ncc), b = BadOnBar(scene, per_pixel);
  std::printf("on the bar: bad>1 %.1f %% (window NCC) -> %.1f %% (per-pixel cost)\n", a, b);
  // Measured: 79.6 % -> 23.0 % (what remains is the bar's ends and edge columns).
  EXPECT_GT(a, 50.0);
  EXPECT_LT(b, 35.0);
  EXPECT_LT(b, 0.5 * a);
}

// The coarser scales do not resolve a bar 5 px wide and, blended in everywhere, take it for the
// background; where the full resolution is sure of its winner, that winner is kept.
TEST(CostFilter, TheFullResolutionWinnerKeepsTheThinBarFromTheCoarseScales) {
  const BarScene scene = MakeBarScene();
  MatchOptions gated, blended, single_scale;
  gated.cost_filter_radius_px = blended.cost_filter_radius_px = single_scale.cost_filter_radius_px = 9;
  ASSERT_GT(gated.cost_filter_scales, 0);  // on by default with the option
  blended.cost_filter_fine_margin = 1.0;   // never sure: the blend everywhere
  single_scale.cost_filter_scales = 0;
  const double g = BadOnBar(scene, gated), b = BadOnBar(scene, blended), s = BadOnBar(scene, single_scale);
  std::printf("on the bar: bad>1 %.1f %% blended, %.1f %% with the full-resolution winner kept, "
              "%.1f %% single scale\n", b, g, s);
  // Measured: 100 %, 23.0 %, 20.4 %.
  EXPECT_GT(b, 80.0);
  EXPECT_LT(g, 30.0);
  EXPECT_LT(g, s + 5.0);
}

TEST(CostFilter, SubPixelPassesRefineWithTheVolumesOwnCost) {
  // A slanted plane: the winner of the integer volume is up to half a pixel off; the passes
  // fit the same per-pixel similarity around the estimate and must bring it closer, and they
  // must not undo the thin bar the per-pixel cost keeps.
  SyntheticPlaneSpec spec;
  spec.size = cv::Size(240, 160);
  spec.d0 = 8.3;
  spec.dx = 0.013;
  spec.dy = 0.007;
  spec.seed = 31;
  const SyntheticPair plane = MakeSlantedPlanePair(spec);
  cv::Mat inner(spec.size, CV_8U, cv::Scalar(0));
  inner(cv::Rect(30, 10, spec.size.width - 40, spec.size.height - 20)).setTo(255);
  MatchOptions none, passes;
  none.cost_filter_radius_px = passes.cost_filter_radius_px = 9;
  none.cost_filter_refine_passes = 0;
  ASSERT_EQ(passes.cost_filter_refine_passes, 2);  // the option's default
  const DisparityErrors e0 = EvaluateDisparity(
      DensifyForEvaluation(Match(plane.left, plane.right, 0, 24, none).disparity), plane.disparity, inner, {0.5});
  const DisparityErrors e2 = EvaluateDisparity(
      DensifyForEvaluation(Match(plane.left, plane.right, 0, 24, passes).disparity), plane.disparity, inner, {0.5});
  std::printf("slanted plane, per-pixel cost: RMS %.4f px without passes, %.4f px with two\n", e0.rms, e2.rms);
  // Measured 0.132 -> 0.106 (without the coarser scales: 0.156 -> 0.114).
  EXPECT_LT(e2.rms, 0.85 * e0.rms);
  EXPECT_LT(e2.rms, 0.115);
}

TEST(CostFilter, RejectsAnUnknownCostAndMedianRadius) {
  MatchOptions o;
  o.cost_filter_cost = "sad";
  EXPECT_ANY_THROW(o.Check());
  o = MatchOptions{};
  o.cost_filter_median_radius_px = -1;
  EXPECT_ANY_THROW(o.Check());
  EXPECT_NO_THROW(MatchOptions{}.Check());
}

TEST(CostFilter, MarksTheOccludedStripInvalid) {
  const StepScene scene = MakeStepScene();
  MatchOptions o;
  o.cost_filter_radius_px = 9;
  const MatchResult r = Match(scene.left, scene.right, 0, 23, o);
  // Just left of the block (10 px = its disparity minus the background's) the right view sees
  // the block instead of the background. Invalid pixels are +inf.
  const cv::Mat strip = r.disparity(cv::Rect(110, 70, 10, 90));
  const cv::Mat finite = strip < 1e30f;
  EXPECT_LT(cv::countNonZero(finite), static_cast<int>(strip.total() / 3));
  // ... and the default does not know it (it interpolates across).
  const MatchResult d = Match(scene.left, scene.right, 0, 23, MatchOptions{});
  EXPECT_GT(cv::countNonZero(d.disparity(cv::Rect(110, 70, 10, 90)) < 1e30f),
            static_cast<int>(strip.total() * 2 / 3));
}

}  // namespace
}  // namespace fabricqa::stereo
