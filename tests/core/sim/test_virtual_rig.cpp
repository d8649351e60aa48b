#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/calib3d.hpp>

#include "core/common/error.h"
#include "core/sim/procedural_noise.h"
#include "core/sim/virtual_rig.h"

namespace fabricqa::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(VirtualRig, ReferenceGeometryOfMethodSection1) {
  const VirtualRig rig(RigSpec{});
  EXPECT_EQ(rig.image_size(), cv::Size(3888, 2592));
  const StereoCalibration c = rig.Calibration();
  c.Validate("simulated rig");
  EXPECT_NEAR(c.baseline_mm(), 130, 1e-9);
  EXPECT_NEAR(c.K1(0, 0), 28 / 0.0057, 0.01 * 4912);
  // Total toe-in: the angle between the optical axes.
  const cv::Vec3d axis_left = rig.left().R.t() * cv::Vec3d(0, 0, 1), axis_right = rig.right().R.t() * cv::Vec3d(0, 0, 1);
  EXPECT_NEAR(std::acos(axis_left.dot(axis_right)) * 180 / kPi, 13, 0.6);
  // Working distance: each camera centre to the table along its axis.
  for (int i = 0; i < 2; ++i) {
    const VirtualCamera& cam = rig.camera(i);
    const cv::Vec3d o = cam.center_world(), a = cam.R.t() * cv::Vec3d(0, 0, 1);
    EXPECT_NEAR(-o[2] / a[2], 350, 2.0);
    EXPECT_GT(std::abs(cam.D(0)), 0.01) << "distortion on by default";
  }
  EXPECT_LT(rig.left().center_world()[0], 0) << "left camera on the left";
}

TEST(VirtualRig, CalibrationReproducesTheCamerasProjections) {
  const VirtualRig rig(RigSpec{});
  const StereoCalibration c = rig.Calibration();
  SimRng rng(5);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const cv::Vec3d world(rng.Uniform(-100, 100), rng.Uniform(-70, 70), -rng.Uniform(0, 40));
    const cv::Vec3d xl = rig.left().ToCamera(world);
    std::vector<cv::Point3d> obj{cv::Point3d(xl[0], xl[1], xl[2])};
    std::vector<cv::Point2d> pl, pr;
    // OpenCV with the file's numbers: left at the origin, right through X_r = R X_l + T.
    cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(c.K1), cv::Mat(c.D1), pl);
    cv::Mat rvec;
    cv::Rodrigues(cv::Mat(c.R), rvec);
    cv::projectPoints(obj, rvec, cv::Mat(c.T), cv::Mat(c.K2), cv::Mat(c.D2), pr);
    worst = std::max(worst, cv::norm(pl[0] - rig.left().Project(world)));
    worst = std::max(worst, cv::norm(pr[0] - rig.right().Project(world)));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(VirtualRig, PixelRaysInvertTheProjection) {
  RigSpec spec;
  spec.scale = 0.5;
  const VirtualRig rig(spec);
  SimRng rng(9);
  double worst = 0;
  for (int i = 0; i < 200; ++i) {
    const VirtualCamera& cam = rig.camera(i % 2);
    const double u = rng.Uniform(0, cam.image_size.width - 1), v = rng.Uniform(0, cam.image_size.height - 1);
    const cv::Vec3d p = cam.center_world() + 300.0 * cam.PixelRayWorld(u, v);
    worst = std::max(worst, cv::norm(cam.Project(p) - cv::Point2d(u, v)));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(VirtualRig, DownscaledRigIsTheExactDownscaleOfTheFullOne) {
  RigSpec spec;
  const StereoCalibration full = VirtualRig(spec).Calibration();
  spec.scale = 0.25;
  const StereoCalibration quarter = VirtualRig(spec).Calibration();
  EXPECT_EQ(quarter.image_size, cv::Size(972, 648));
  const StereoCalibration expected = full.ForImageSize(quarter.image_size);
  EXPECT_LT(cv::norm(expected.K1 - quarter.K1), 1e-9);
  EXPECT_LT(cv::norm(expected.K2 - quarter.K2), 1e-9);
  EXPECT_LT(cv::norm(expected.R - quarter.R), 1e-12);
  EXPECT_LT(cv::norm(expected.T - quarter.T), 1e-9);
}

TEST(VirtualRig, SeedMovesTheMountingErrorsOnly) {
  RigSpec a, b;
  b.seed = 2;
  const StereoCalibration ca = VirtualRig(a).Calibration(), cb = VirtualRig(b).Calibration();
  EXPECT_GT(cv::norm(ca.R - cb.R), 1e-5);
  EXPECT_NEAR(ca.baseline_mm(), cb.baseline_mm(), 1e-9);
  const StereoCalibration again = VirtualRig(a).Calibration();
  EXPECT_EQ(cv::norm(ca.R - again.R), 0.0);
}

TEST(VirtualRig, BadSpecsAreRejected) {
  for (double scale : {0.0, 0.3, 1.5, 0.2}) {  // 1/5 does not divide 3888
    RigSpec s;
    s.scale = scale;
    try {
      VirtualRig rig(s);
      FAIL() << "accepted scale " << scale;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage);
      EXPECT_NE(std::string(e.what()).find("scale"), std::string::npos);
    }
  }
  RigSpec s;
  s.noise_sigma = -1;
  EXPECT_THROW(VirtualRig{s}, Error);
  RigSpec third;
  third.scale = 1.0 / 3;
  EXPECT_EQ(VirtualRig(third).image_size(), cv::Size(1296, 864));
}

}  // namespace
}  // namespace fabricqa::sim
