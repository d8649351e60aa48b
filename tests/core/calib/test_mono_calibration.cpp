#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/mono_calibration.h"
#include "core/calib/targets.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

const cv::Matx33d kK(2450, 0, 975.3, 0, 2450, 640.8, 0, 0, 1);
const cv::Matx<double, 1, 5> kD(-0.06, 0.1, 0.0004, -0.0003, 0);

// Exact projections of `views` target poses plus seeded Gaussian noise.
std::vector<TargetDetection> Project(const TargetSpec& spec, int views, double noise, std::uint64_t seed,
                                     const cv::Matx<double, 1, 5>& D = kD) {
  cv::RNG rng(seed);
  const auto obj = TargetObjectPoints(spec);
  std::vector<TargetDetection> out;
  for (int v = 0; v < views; ++v) {
    const cv::Vec3d rvec(0.4 * std::sin(v * 1.7), 0.4 * std::cos(v * 2.3), 0.2 * std::sin(v));
    const cv::Vec3d tvec(-60 + 10 * std::sin(v * 0.9), -40 + 8 * std::cos(v * 1.3), 350 + 20 * std::sin(v * 0.5));
    std::vector<cv::Point2f> px;
    cv::projectPoints(obj, rvec, tvec, kK, D, px);
    TargetDetection d;
    d.image_size = {1944, 1296};
    for (int i = 0; i < int(px.size()); ++i) {
      d.image_points.emplace_back(px[i].x + float(rng.gaussian(noise)), px[i].y + float(rng.gaussian(noise)));
      d.object_points.push_back(obj[i]);
      d.ids.push_back(i);
    }
    d.quality.usable = true;
    out.push_back(d);
  }
  return out;
}

std::vector<std::string> Names(int n) {
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) names.push_back("view" + std::to_string(i));
  return names;
}

TargetSpec Chessboard() {
  TargetSpec s;
  s.spacing = 15;
  return s;
}

}  // namespace

TEST(MonoCalibration, FullModelRecoversTheCameraWithStandardDeviations) {
  const auto views = Project(Chessboard(), 12, 0.05, 1);
  const MonoCalibration m = CalibrateCamera(views, Names(12), Chessboard(), {}, "left");
  EXPECT_NEAR(m.K(0, 0) / kK(0, 0), 1.0, 1e-3);
  EXPECT_NEAR(m.K(1, 1) / kK(1, 1), 1.0, 1e-3);
  EXPECT_NEAR(m.K(0, 2), kK(0, 2), 1.0);
  EXPECT_NEAR(m.K(1, 2), kK(1, 2), 1.0);
  EXPECT_NEAR(m.D(0), kD(0), 0.01);
  EXPECT_NEAR(m.rms_px, 0.05 * std::sqrt(2.0), 0.01);  // 2D RMS of 0.05 px per coordinate
  ASSERT_EQ(m.std_dev.size(), 9u);
  EXPECT_EQ(m.std_dev[0].first, "fx");
  for (const auto& [name, sigma] : m.std_dev) EXPECT_GT(sigma, 0) << name;
  // The truth lies within a few sigma.
  EXPECT_LT(std::abs(m.K(0, 0) - kK(0, 0)), 5 * m.std_dev[0].second);
  for (const auto& v : m.views) {
    EXPECT_TRUE(v.used);
    EXPECT_GT(v.rms_px, 0);
  }
}

TEST(MonoCalibration, ReducedModelHasSquarePixelsAndOnlyK1) {
  const cv::Matx<double, 1, 5> k1_only(-0.06, 0, 0, 0, 0);
  const auto views = Project(Chessboard(), 8, 0.05, 2, k1_only);
  MonoCalibrationOptions o;
  o.model = kModelReducedK1;
  const MonoCalibration m = CalibrateCamera(views, Names(8), Chessboard(), o, "left");
  EXPECT_DOUBLE_EQ(m.K(0, 0), m.K(1, 1));
  for (int i = 1; i < 5; ++i) EXPECT_EQ(m.D(i), 0.0);
  EXPECT_NEAR(m.D(0), -0.06, 0.005);
  EXPECT_NEAR(m.K(0, 0) / kK(0, 0), 1.0, 5e-4);
}

TEST(MonoCalibration, OutlierViewIsDroppedWithItsReasonAndTheRestRecalibrated) {
  auto views = Project(Chessboard(), 10, 0.05, 3);
  auto bad = Project(Chessboard(), 10, 2.5, 99);
  views[4] = bad[4];
  const MonoCalibration m = CalibrateCamera(views, Names(10), Chessboard(), {}, "right");
  EXPECT_FALSE(m.views[4].used);
  EXPECT_NE(m.views[4].rejected_reason.find("outlier"), std::string::npos) << m.views[4].rejected_reason;
  EXPECT_GT(m.views[4].rms_px, 1.0);
  for (int v = 0; v < 10; ++v)
    if (v != 4) EXPECT_TRUE(m.views[v].used) << v;
  EXPECT_LT(m.rms_px, 0.07);
  EXPECT_GE(m.rounds, 2);
}

TEST(MonoCalibration, TooFewUsableViewsIsAMeasurementErrorListingTheReasons) {
  auto views = Project(Chessboard(), 3, 0.05, 4);
  views[1].quality.usable = false;
  views[1].quality.reason = "blurred: target edges are 12.0 px wide";
  views[2].quality.usable = false;
  views[2].quality.reason = "chessboard not found";
  try {
    CalibrateCamera(views, Names(3), Chessboard(), {}, "left");
    FAIL() << "one view must not be enough for a planar target";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
    const std::string m = e.what();
    EXPECT_NE(m.find("left camera"), std::string::npos) << m;
    EXPECT_NE(m.find("view1: blurred"), std::string::npos) << m;
    EXPECT_NE(m.find("view2: chessboard not found"), std::string::npos) << m;
  }
}

TEST(MonoCalibration, TwoPlaneTargetCalibratesFromOneView) {
  const TargetSpec spec = TargetSpec::TwoPlaneReference();
  cv::RNG rng(5);
  const auto obj = TargetObjectPoints(spec);
  std::vector<cv::Point2f> px;
  const cv::Vec3d rvec(0.1, -0.12, 0.03), tvec(4, -3, 350);
  cv::projectPoints(obj, rvec, tvec, kK, kD, px);
  TargetDetection d;
  d.image_size = {1944, 1296};
  d.object_points = obj;
  for (int i = 0; i < int(px.size()); ++i) {
    d.image_points.emplace_back(px[i].x + float(rng.gaussian(0.02)), px[i].y + float(rng.gaussian(0.02)));
    d.ids.push_back(i);
  }
  d.quality.usable = true;
  MonoCalibrationOptions o;
  o.model = kModelReducedK1;           // one view: the thesis' model
  o.correct_circle_bias = false;       // exact centre projections here, no ellipse bias
  const MonoCalibration m = CalibrateCamera({d}, {"single"}, spec, o, "left");
  EXPECT_NEAR(m.K(0, 0) / kK(0, 0), 1.0, 2e-3);
  EXPECT_NEAR(m.K(0, 2), kK(0, 2), 5.0);
  EXPECT_LT(m.rms_px, 0.05);
}

TEST(CircleCentreBias, MatchesTheCentreOfTheProjectedCircle) {
  // Project many points of a tilted circle, fit an ellipse: its centre minus the projected centre
  // is the bias, independently of the conic algebra.
  const cv::Matx<double, 1, 5> no_distortion = cv::Matx<double, 1, 5>::zeros();
  const cv::Vec3d rvec(0.6, -0.4, 0.2), tvec(-30, 20, 300);
  const cv::Point3d centre(10, 5, 0);
  const double r = 3.5;
  std::vector<cv::Point3d> rim;
  for (int k = 0; k < 720; ++k) {
    const double t = 2 * CV_PI * k / 720;
    rim.emplace_back(centre.x + r * std::cos(t), centre.y + r * std::sin(t), 0);
  }
  std::vector<cv::Point2d> px;
  cv::projectPoints(rim, rvec, tvec, kK, no_distortion, px);
  std::vector<cv::Point2f> pxf(px.begin(), px.end());
  const cv::RotatedRect e = cv::fitEllipse(pxf);
  std::vector<cv::Point2d> c;
  cv::projectPoints(std::vector<cv::Point3d>{centre}, rvec, tvec, kK, no_distortion, c);
  const cv::Point2d bias = CircleCentreBias(kK, no_distortion, rvec, tvec, centre, {0, 0, 1}, r);
  EXPECT_GT(cv::norm(bias), 0.05);  // not negligible at this tilt
  EXPECT_NEAR(bias.x, e.center.x - c[0].x, 2e-3);
  EXPECT_NEAR(bias.y, e.center.y - c[0].y, 2e-3);
}

}  // namespace fabricqa
