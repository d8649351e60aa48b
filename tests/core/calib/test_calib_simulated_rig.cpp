// Calibration of the simulated rig end to end, the way the wizard does it: the rig holds a target
// at a scripted sequence of poses, each camera renders full-resolution frames through the
// simulator (vignetting, gain and white-balance differences, noise, gamma), and our engine
// detects and calibrates on those images. Compared with the rig's exact calibration at 1/3 of the
// reference resolution (1296 x 864).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>

#include "core/calib/rectification.h"
#include "core/calib/stereo_calibrator.h"
#include "core/pipeline/simulated_rig.h"
#include "core/sim/target_scene.h"

namespace fabricqa {
namespace {

SimulatedRigOptions RigOptions() {
  SimulatedRigOptions o;
  o.rig.scale = 1.0 / 3;
  // Paper white at the flash's hot spot clips at exposure 1, and a circle target is mostly paper:
  // the detector then rejects it as over-exposed (> 50 % of the target saturated), as it should.
  o.rig.exposure = 0.8;
  // 2 x 2 exact samples per pixel: the anti-aliasing error stays below the noise at this scale
  // and the test stays within its time budget.
  o.render.target_supersampling = 2;
  return o;
}

struct Case {
  const char* name;
  TargetSpec spec;
  int views;
  double focal_tolerance, baseline_tolerance;  // relative
  // px on the test's own pixel grid: detection noise is about the same fraction of a pixel at
  // any resolution, so the principal point's uncertainty in pixels is too.
  double principal_point_tolerance_px;
};

TargetSpec Planar(TargetType type) {
  TargetSpec s = TargetSpec::DefaultFor(type);
  s.cols = 9, s.rows = 6, s.spacing = 15, s.diameter = 7;
  return s;
}

class SimulatedRigCalibration : public ::testing::TestWithParam<int> {};

const Case& CaseFor(int i) {
  static const Case cases[] = {
      // Chessboard corners on these renders are noisier (stereo RMS ~0.12 px against ~0.03 px for
      // circle centres): 8 views reach ~0.08 % in focal length and baseline and ~1.9 px in the
      // principal point, so the chessboard is held to 0.15 % and 3 px.
      {"chessboard", Planar(TargetType::kChessboard), 8, 1.5e-3, 1.5e-3, 3.0},
      {"circles", Planar(TargetType::kCircles), 5, 1e-3, 1e-3, 2.0},
      {"twoplane", TargetSpec::TwoPlaneReference(), 1, 1e-3, 1e-3, 2.0},
  };
  return cases[i];
}

TEST_P(SimulatedRigCalibration, RecoversTheRigFromRenderedViews) {
  const Case& c = CaseFor(GetParam());
  SimulatedRig rig(RigOptions());
  const sim::SimTargetSpec target = ToSimTarget(c.spec);
  const std::vector<sim::TargetPose> poses = rig.TargetPoseSequence(target, c.views, 5);
  rig.PlaceTarget(target, poses);
  std::vector<TargetDetection> left, right;
  std::vector<std::string> names;
  for (int v = 0; v < c.views; ++v) {
    if (v > 0) ASSERT_EQ(rig.NextTargetPose(), v);
    SimulatedFrameRequest request;
    request.full_resolution = true;
    request.sequence = v + 1;
    left.push_back(DetectTarget(rig.Frame(0, request), c.spec));
    right.push_back(DetectTarget(rig.Frame(1, request), c.spec));
    ASSERT_TRUE(left.back().quality.usable) << c.name << " view " << v << ": " << left.back().quality.reason;
    ASSERT_TRUE(right.back().quality.usable) << c.name << " view " << v << ": " << right.back().quality.reason;
    names.push_back("view" + std::to_string(v + 1));
  }
  const StereoCalibrationResult r = CalibrateStereo(left, right, names, names, c.spec, {});
  const StereoCalibration& e = r.calibration;
  const StereoCalibration truth = rig.Calibration();
  EXPECT_EQ(r.report.pair_names.size(), std::size_t(c.views));
  EXPECT_NEAR(e.K1(0, 0) / truth.K1(0, 0), 1.0, c.focal_tolerance);
  EXPECT_NEAR(e.K1(1, 1) / truth.K1(1, 1), 1.0, c.focal_tolerance);
  EXPECT_NEAR(e.K2(0, 0) / truth.K2(0, 0), 1.0, c.focal_tolerance);
  EXPECT_NEAR(e.K2(1, 1) / truth.K2(1, 1), 1.0, c.focal_tolerance);
  EXPECT_NEAR(e.baseline_mm() / truth.baseline_mm(), 1.0, c.baseline_tolerance);
  const double pp_tolerance = c.principal_point_tolerance_px;
  EXPECT_NEAR(e.K1(0, 2), truth.K1(0, 2), pp_tolerance);
  EXPECT_NEAR(e.K1(1, 2), truth.K1(1, 2), pp_tolerance);
  EXPECT_NEAR(e.K2(0, 2), truth.K2(0, 2), pp_tolerance);
  EXPECT_NEAR(e.K2(1, 2), truth.K2(1, 2), pp_tolerance);
  EXPECT_FALSE(r.report.cameras_swapped);

  // Vertical error the estimate leaves on EXACT projections of the target points (the virtual
  // cameras' own model), so detection noise does not hide a wrong rectification.
  const sim::VirtualRig cameras(RigOptions().rig);
  const StoredRectification rect = RectifyMatrices(e, 0);
  double sum = 0, worst = 0;
  int n = 0;
  for (const sim::TargetPose& pose : poses) {
    const sim::TargetScene scene(target, pose);
    std::vector<cv::Point2d> pl, pr, ul, ur;
    for (const cv::Vec3d& X : scene.WorldPoints()) {
      pl.push_back(cameras.left().Project(X));
      pr.push_back(cameras.right().Project(X));
    }
    cv::undistortPoints(pl, ul, e.K1, e.D1, rect.R1, rect.P1);
    cv::undistortPoints(pr, ur, e.K2, e.D2, rect.R2, rect.P2);
    for (std::size_t i = 0; i < ul.size(); ++i) {
      const double dy = ul[i].y - ur[i].y;
      sum += dy * dy, worst = std::max(worst, std::abs(dy)), ++n;
    }
  }
  const double true_rms = std::sqrt(sum / n);
  EXPECT_LT(true_rms, 0.1) << c.name;
  std::printf("[ %s ] focal error L %+.4f %%, R %+.4f %%, baseline error %+.4f %%, principal point error max %.3f px "
              "(at 1/3 scale), stereo RMS %.3f px, vertical error measured %.3f px, true %.4f px RMS / %.4f max\n",
              c.name, 100 * (e.K1(0, 0) / truth.K1(0, 0) - 1), 100 * (e.K2(0, 0) / truth.K2(0, 0) - 1),
              100 * (e.baseline_mm() / truth.baseline_mm() - 1),
              std::max({std::abs(e.K1(0, 2) - truth.K1(0, 2)), std::abs(e.K1(1, 2) - truth.K1(1, 2)),
                        std::abs(e.K2(0, 2) - truth.K2(0, 2)), std::abs(e.K2(1, 2) - truth.K2(1, 2))}),
              r.report.rms_stereo_px, r.report.vertical_error_rms_px, true_rms, worst);
}

INSTANTIATE_TEST_SUITE_P(Targets, SimulatedRigCalibration, ::testing::Values(0, 1, 2),
                         [](const auto& info) { return std::string(CaseFor(info.param).name); });

TEST(SimulatedRigTarget, PosesStepThroughTheSequenceAndSpecimenComesBack) {
  SimulatedRigOptions o = RigOptions();
  o.rig.scale = 1.0 / 8;
  SimulatedRig rig(o);
  EXPECT_FALSE(rig.targetPlaced());
  EXPECT_EQ(rig.NextTargetPose(), -1);
  const sim::SimTargetSpec target = ToSimTarget(Planar(TargetType::kChessboard));
  EXPECT_THROW(rig.PlaceTarget(target, {}), Error);
  rig.PlaceTarget(target, rig.TargetPoseSequence(target, 2, 3));
  EXPECT_TRUE(rig.targetPlaced());
  EXPECT_EQ(rig.targetPoseIndex(), 0);
  EXPECT_EQ(rig.NextTargetPose(), 1);
  EXPECT_EQ(rig.NextTargetPose(), 0);  // wraps around
  rig.Place(rig.placed());
  EXPECT_FALSE(rig.targetPlaced());
  TargetSpec charuco = TargetSpec::DefaultFor(TargetType::kCharuco);
  EXPECT_THROW(ToSimTarget(charuco), Error);
}

}  // namespace
}  // namespace fabricqa

namespace fabricqa {
namespace {

// At the rig's default exposure the paper of a circle target clips under the flash; the circles
// stay dark, so the views are good (over-exposure is judged on the circles, not the paper).
TEST(SimulatedRigCalibrationViews, CircleTargetAtDefaultExposureIsUsable) {
  SimulatedRigOptions o;
  o.rig.scale = 0.25;
  o.render.target_supersampling = 1;
  ASSERT_DOUBLE_EQ(o.rig.exposure, SimulatedRigOptions{}.rig.exposure);
  SimulatedRig rig(o);
  for (const TargetSpec& spec : {Planar(TargetType::kCircles), TargetSpec::TwoPlaneReference()}) {
    const sim::SimTargetSpec target = ToSimTarget(spec);
    rig.PlaceTarget(target, rig.TargetPoseSequence(target, 1, 3));
    SimulatedFrameRequest request;
    request.full_resolution = true;
    request.sequence = 1;
    for (int camera = 0; camera < 2; ++camera) {
      const cv::Mat frame = rig.Frame(camera, request);
      const TargetDetection d = DetectTarget(frame, spec);
      EXPECT_TRUE(d.quality.usable) << spec.Text() << " camera " << camera << ": " << d.quality.reason;
      EXPECT_LT(d.quality.overexposed_fraction, 0.5);
    }
  }
}

}  // namespace
}  // namespace fabricqa
