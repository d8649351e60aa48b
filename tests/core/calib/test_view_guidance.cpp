// The wizard's guidance as plain functions: ROS-style X / Y / size / skew of a detection, the
// progress bars over captured views, the coverage grid, the auto-capture gate and the hints.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <opencv2/calib3d.hpp>

#include "core/calib/calibration_store.h"
#include "core/calib/synthetic_target.h"
#include "core/calib/view_guidance.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

const cv::Size kImage(1200, 800);

// A 9 x 6 chessboard seen by a 1200 x 800 camera (f = 1000 px) at a pose; exact projections.
TargetDetection Projected(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  TargetSpec spec;
  spec.spacing = 20;
  const std::vector<cv::Point3f> obj = TargetObjectPoints(spec);
  const cv::Matx33d K(1000, 0, 599.5, 0, 1000, 399.5, 0, 0, 1);
  TargetDetection d;
  d.image_size = kImage;
  cv::projectPoints(obj, rvec, tvec, K, cv::noArray(), d.image_points);
  d.object_points = obj;
  for (int i = 0; i < static_cast<int>(obj.size()); ++i) d.ids.push_back(i);
  d.quality.usable = true;
  d.quality.points_found = static_cast<int>(obj.size());
  return d;
}

// The board's centre (80, 50) mm placed at (x, y, z) in the camera frame.
TargetDetection Board(double x, double y, double z, const cv::Vec3d& rvec = {0, 0, 0}) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  const cv::Vec3d t = cv::Vec3d(x, y, z) - R * cv::Vec3d(80, 50, 0);
  return Projected(rvec, t);
}

TEST(ViewParams, PositionSizeAndSkewFollowThePose) {
  const ViewParams centre = ComputeViewParams(Board(0, 0, 600));
  EXPECT_NEAR(centre.x, 0.5, 0.01);
  EXPECT_NEAR(centre.y, 0.5, 0.01);
  EXPECT_NEAR(centre.skew, 0, 1e-6);  // square on
  // 160 x 100 mm at 600 mm with f = 1000: 266.7 x 166.7 px -> sqrt(area / image area).
  EXPECT_NEAR(centre.size, std::sqrt(266.67 * 166.67 / (1200.0 * 800.0)), 0.005);

  const ViewParams left = ComputeViewParams(Board(-250, 0, 600));
  const ViewParams low = ComputeViewParams(Board(0, 150, 600));
  EXPECT_LT(left.x, 0.2);
  EXPECT_NEAR(left.y, 0.5, 0.01);
  EXPECT_GT(low.y, 0.8);
  const ViewParams near = ComputeViewParams(Board(0, 0, 300));
  EXPECT_NEAR(near.size / centre.size, 2.0, 0.01);

  // Tilting about the vertical axis turns the outer corner angle away from 90 deg.
  const ViewParams tilted = ComputeViewParams(Board(0, 0, 600, {0, 0.6, 0}));
  const ViewParams more = ComputeViewParams(Board(0, 0, 600, {0.5, 0.6, 0}));
  EXPECT_GT(more.skew, 0.05);
  EXPECT_GE(tilted.skew, 0.0);
  EXPECT_GT(more.skew, tilted.skew);

  TargetDetection none;
  none.image_size = kImage;
  const ViewParams zero = ComputeViewParams(none);
  EXPECT_EQ(zero.size, 0);
}

TEST(ViewParams, PartialViewsUseTheirExtremePoints) {
  TargetDetection d = Board(0, 0, 600);
  // Keep only every other point, ids kept: not a whole grid any more.
  TargetDetection partial = d;
  partial.image_points.clear(), partial.ids.clear(), partial.object_points.clear();
  for (std::size_t i = 0; i < d.ids.size(); i += 2) {
    partial.image_points.push_back(d.image_points[i]);
    partial.ids.push_back(d.ids[i]);
    partial.object_points.push_back(d.object_points[i]);
  }
  const ViewParams p = ComputeViewParams(partial), whole = ComputeViewParams(d);
  EXPECT_NEAR(p.x, whole.x, 0.03);
  EXPECT_NEAR(p.y, whole.y, 0.03);
  EXPECT_NEAR(p.size, whole.size, 0.03);
}

TEST(GuidanceProgress, SpansOfTheCapturedViewsAgainstRosRanges) {
  EXPECT_EQ(ComputeProgress({}).Min(), 0);
  std::vector<ViewParams> v(2);
  v[0] = {0.1, 0.5, 0.2, 0.0};
  v[1] = {0.45, 0.5, 0.4, 0.5};
  const GuidanceProgress p = ComputeProgress(v);
  EXPECT_NEAR(p.x, 0.35 / 0.7, 1e-9);
  EXPECT_NEAR(p.y, 0, 1e-9);
  EXPECT_NEAR(p.size, 0.5, 1e-9);
  EXPECT_NEAR(p.skew, 1, 1e-9);
  EXPECT_NEAR(p.Min(), 0, 1e-9);
  v.push_back({0.95, 1.0, 0.9, 0.2});
  EXPECT_NEAR(ComputeProgress(v).x, 1, 1e-9);  // clamped
}

TEST(CoverageGrid, CountsCellsAndFindsTheLargestGap) {
  CoverageGrid g(4, 2, {400, 200});
  EXPECT_EQ(g.counts.size(), 8u);
  EXPECT_EQ(g.CellOf({0, 0}), 0);
  EXPECT_EQ(g.CellOf({399.9f, 199.9f}), 7);
  EXPECT_EQ(g.CellOf({-1, 5}), -1);
  EXPECT_EQ(g.CellOf({400, 5}), -1);
  // Nothing yet: start in the middle.
  const cv::Point2f start = g.LargestGapCentre();
  EXPECT_NEAR(start.x, 150, 1e-3);  // one of the two centre cells (ties: the first)
  const std::vector<cv::Point2f> left_column = {{10, 10}, {20, 150}, {30, 40}};
  EXPECT_EQ(g.NewCells(left_column), 2);
  g.Add(left_column);
  EXPECT_EQ(g.counts[0], 2);
  EXPECT_EQ(g.counts[4], 1);
  EXPECT_EQ(g.NewCells(left_column), 0);
  EXPECT_NEAR(g.CoveredFraction(), 0.25, 1e-9);
  const cv::Point2f gap = g.LargestGapCentre();
  EXPECT_NEAR(gap.x, 350, 1e-3);  // the right column is farthest from what is covered
  for (int i = 0; i < 8; ++i) g.counts[i] = 1;
  EXPECT_EQ(g.LargestGapCentre().x, -1);
  EXPECT_NEAR(g.CoveredFraction(), 1, 1e-9);
}

TEST(AutoCaptureGate, CapturesOnlyAStillNewView) {
  GuidanceOptions o;
  o.still_frames = 3;
  AutoCaptureGate gate(o);
  std::vector<ViewParams> captured;
  CoverageGrid cl(8, 6, kImage), cr(8, 6, kImage);
  // Moving target: never captured.
  for (int i = 0; i < 5; ++i) {
    const TargetDetection d = Board(-100 + 30 * i, 0, 600);
    EXPECT_FALSE(gate.Update(d, d, captured, cl, cr)) << i;
  }
  // Held still (sub-pixel jitter): captured on the third still frame.
  const TargetDetection a = Board(0, 0, 600), b = Board(0.3, 0, 600);
  EXPECT_FALSE(gate.Update(a, a, captured, cl, cr));
  EXPECT_FALSE(gate.Update(b, b, captured, cl, cr));
  EXPECT_TRUE(gate.Update(a, a, captured, cl, cr));
  EXPECT_TRUE(gate.still());
  gate.Captured();
  captured.push_back(ComputeViewParams(a));
  cl.Add(a.image_points), cr.Add(a.image_points);
  // Same pose again, still: not new, not captured.
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(gate.Update(a, a, captured, cl, cr)) << i;
  // Not found in one camera: the still run restarts.
  TargetDetection lost = a;
  lost.quality.usable = false;
  EXPECT_FALSE(gate.Update(a, lost, captured, cl, cr));
  EXPECT_FALSE(gate.still());
  // A different pose, still: captured.
  const TargetDetection c = Board(-200, 100, 500, {0.3, 0.4, 0});
  EXPECT_FALSE(gate.Update(c, c, captured, cl, cr));
  EXPECT_FALSE(gate.Update(c, c, captured, cl, cr));
  EXPECT_TRUE(gate.Update(c, c, captured, cl, cr));
}

TEST(MeanPointMotion, MatchesPointsById) {
  const TargetDetection a = Board(0, 0, 600), b = Board(6, 0, 600);
  EXPECT_NEAR(MeanPointMotion(a, a), 0, 1e-9);
  EXPECT_NEAR(MeanPointMotion(a, b), 10, 0.05);  // 6 mm at 600 mm, f = 1000
  TargetDetection none;
  EXPECT_GT(MeanPointMotion(a, none), 1e6);
}

TEST(GuidanceHints, SayWhatIsMissing) {
  CoverageGrid g(8, 6, kImage);
  auto has = [](const std::vector<GuidanceHint>& h, GuidanceHint x) {
    return std::find(h.begin(), h.end(), x) != h.end();
  };
  EXPECT_TRUE(has(ComputeHints(false, true, false, {}, g, true), GuidanceHint::kShowTarget));
  EXPECT_TRUE(has(ComputeHints(true, true, false, {}, g, true), GuidanceHint::kHoldStill));
  // Views all square on, small, in the left part of the image: tilt, closer, go right.
  std::vector<ViewParams> captured;
  for (int i = 0; i < 3; ++i) {
    const TargetDetection d = Board(-250, -100 + 100 * i, 700);
    captured.push_back(ComputeViewParams(d));
    g.Add(d.image_points);
  }
  const std::vector<GuidanceHint> h = ComputeHints(true, true, true, captured, g, true);
  EXPECT_TRUE(has(h, GuidanceHint::kTiltMore));
  EXPECT_TRUE(has(h, GuidanceHint::kMoveCloser));
  EXPECT_TRUE(has(h, GuidanceHint::kMoveRight)) << GuidanceHintCode(h.back());
  EXPECT_FALSE(has(h, GuidanceHint::kEnoughViews));
  // Two-plane target: one view that covers the image is enough.
  CoverageGrid full(8, 6, kImage);
  for (int& c : full.counts) c = 1;
  EXPECT_TRUE(has(ComputeHints(true, true, true, {captured[0]}, full, false), GuidanceHint::kEnoughViews));
  EXPECT_FALSE(has(ComputeHints(true, true, true, {captured[0]}, full, true), GuidanceHint::kEnoughViews));
}

TEST(DetectOnPreview, PointsComeBackOnTheFrameGrid) {
  const SyntheticRig rig = ReferenceRig(0.25);
  TargetSpec spec;
  spec.spacing = 15;
  SyntheticImageOptions o;
  o.supersample = 4;
  const std::vector<SyntheticView> views = RenderCalibrationViews(rig, spec, 1, o);
  const TargetDetection full = DetectTarget(views[0].left, spec);
  const TargetDetection small = DetectOnPreview(views[0].left, spec, 480);
  ASSERT_TRUE(full.quality.usable) << full.quality.reason;
  ASSERT_TRUE(small.quality.usable) << small.quality.reason;
  EXPECT_EQ(small.image_size, views[0].left.size());
  EXPECT_LT(MeanPointMotion(full, small), 0.5);  // detection at half size, within half a pixel
}

TEST(CalibrationStore, SavesVersionsAndKeepsTheActiveOneOnFailure) {
  const std::string dir = (std::filesystem::temp_directory_path() / "fabricqa_test_calib_store").string();
  std::filesystem::remove_all(dir);
  EXPECT_EQ(ActiveCalibrationId(dir), "");
  EXPECT_FALSE(ReadActiveCalibration(dir).has_value());
  StereoCalibration a = ReferenceRig(0.25).Truth();
  a.meta.id = "calib-20260101T000000-aaaa";
  SaveAndActivateCalibration(dir, a);
  EXPECT_EQ(ActiveCalibrationId(dir), a.meta.id);
  StereoCalibration b = a;
  b.meta.id = "calib-20260102T000000-bbbb";
  b.T[0] += 1;
  SaveAndActivateCalibration(dir, b);
  EXPECT_EQ(ActiveCalibrationId(dir), b.meta.id);
  EXPECT_NEAR(ReadActiveCalibration(dir)->T[0], b.T[0], 1e-9);
  // A broken calibration (R not a rotation) is refused; b stays active, a stays stored.
  StereoCalibration bad = b;
  bad.meta.id = "calib-20260103T000000-cccc";
  bad.R = cv::Matx33d(2, 0, 0, 0, 1, 0, 0, 0, 1);
  EXPECT_THROW(SaveAndActivateCalibration(dir, bad), Error);
  StereoCalibration unnamed = b;
  unnamed.meta.id = "../x";
  EXPECT_THROW(SaveAndActivateCalibration(dir, unnamed), Error);
  EXPECT_EQ(ActiveCalibrationId(dir), b.meta.id);
  const std::vector<std::string> ids = ListCalibrationIds(dir);
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids[0], a.meta.id);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fabricqa
