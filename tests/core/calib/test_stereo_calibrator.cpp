#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/stereo_calibrator.h"
#include "core/calib/synthetic_target.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

const std::string kRealDir = std::string(FABRICQA_SHARED_DIR) + "/data/calib/opencv-chessboard-stereo";

std::vector<std::string> RealFiles(const std::string& side) {
  std::vector<std::string> files;
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) files.push_back(kRealDir + cv::format("/%s%02d.jpg", side.c_str(), i));
  return files;
}

TargetSpec RealTarget() {
  TargetSpec s;
  s.cols = 9, s.rows = 6, s.spacing = 1;  // square size undocumented: units of one square
  return s;
}

// Detected once for all tests of this file (detection dominates their run time).
struct RealSet {
  std::vector<TargetDetection> left, right;
  std::vector<std::string> left_names, right_names;
};
const RealSet& Real() {
  static const RealSet set = [] {
    RealSet s;
    for (const auto& f : RealFiles("left")) {
      s.left.push_back(DetectTarget(cv::imread(f, cv::IMREAD_GRAYSCALE), RealTarget()));
      s.left_names.push_back(std::filesystem::path(f).filename().string());
    }
    for (const auto& f : RealFiles("right")) {
      s.right.push_back(DetectTarget(cv::imread(f, cv::IMREAD_GRAYSCALE), RealTarget()));
      s.right_names.push_back(std::filesystem::path(f).filename().string());
    }
    return s;
  }();
  return set;
}

std::string TempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("fqa_stereo_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace

TEST(StereoCalibrationReal, OpenCvChessboardSetCalibratesAtLeastAsWellAsTheReference) {
  const StereoCalibrationResult r =
      CalibrateStereo(Real().left, Real().right, Real().left_names, Real().right_names, RealTarget(), {});
  // All 13 pairs detected and used.
  EXPECT_EQ(r.report.pair_names.size(), 13u);
  for (const auto& v : r.left.views) EXPECT_TRUE(v.used) << v.name << ": " << v.rejected_reason;
  for (const auto& v : r.right.views) EXPECT_TRUE(v.used) << v.name << ": " << v.rejected_reason;
  // README reference (OpenCV 4.6 sample pipeline): calibrateCamera 0.408 / 0.458 px, stereo
  // 0.634 px with the sample's flags; T = (-3.343, 0.047, 0.004) squares.
  EXPECT_LT(r.report.rms_left_px, 0.408);
  EXPECT_LT(r.report.rms_right_px, 0.458);
  EXPECT_LT(r.report.rms_stereo_px, 0.634);
  EXPECT_GT(r.report.rms_stereo_px, 0.05);  // real corners are not that good
  EXPECT_NEAR(r.calibration.T[0], -3.343, 0.05);
  EXPECT_NEAR(r.calibration.T[1], 0.047, 0.03);
  EXPECT_NEAR(r.calibration.T[2], 0.004, 0.05);
  EXPECT_NEAR(r.calibration.K1(0, 0), 534.0, 534.0 * 0.01);
  EXPECT_NEAR(r.calibration.D1(0), -0.26, 0.05);
  EXPECT_FALSE(r.report.cameras_swapped);
  EXPECT_GT(r.report.median_disparity_px, 0);
  EXPECT_LT(r.report.vertical_error_rms_px, 0.3);
  EXPECT_GE(r.report.vertical_error_max_px, r.report.vertical_error_rms_px);
  EXPECT_EQ(r.report.coverage_left.size(), 48u);
  EXPECT_GT(r.report.coverage_fraction_left, 0.5);
  const Json s = r.SummaryJson();
  for (const char* key : {"rms_left", "rms_right", "rms_stereo", "views_used", "views_rejected", "baseline_mm",
                          "rectified_vertical_error_px"}) {
    EXPECT_TRUE(s.Contains(key)) << key;
  }
  EXPECT_EQ(s.At("views_used").AsInt(), 13);
  EXPECT_NE(r.calibration.meta.id.find("calib-"), std::string::npos);
  EXPECT_EQ(r.calibration.meta.views.size(), 13u);

  // The file carries rectification and reads back identically.
  const std::string dir = TempDir("real");
  WriteCalibration(dir + "/calib.yaml", r.calibration);
  const StereoCalibration back = ReadCalibration(dir + "/calib.yaml");
  ASSERT_TRUE(back.rectification.valid);
  EXPECT_LT(cv::norm(cv::Mat(back.rectification.P2), cv::Mat(r.calibration.rectification.P2)), 1e-9);
  EXPECT_LT(cv::norm(cv::Mat(back.rectification.Q), cv::Mat(r.calibration.rectification.Q)), 1e-9);
  EXPECT_EQ(back.rectification.roi1, r.calibration.rectification.roi1);
  EXPECT_EQ(back.meta.views, r.calibration.meta.views);
  EXPECT_NEAR(back.meta.rectified_vertical_error_px, r.report.vertical_error_rms_px, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(StereoCalibrationReal, SwappedCamerasAreDetected) {
  try {
    CalibrateStereo(Real().right, Real().left, Real().right_names, Real().left_names, RealTarget(), {});
    FAIL() << "swapped cameras must be refused by default";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
    EXPECT_NE(std::string(e.what()).find("swap"), std::string::npos) << e.what();
  }
  CalibrationOptions allow;
  allow.allow_swapped = true;
  const StereoCalibrationResult r =
      CalibrateStereo(Real().right, Real().left, Real().right_names, Real().left_names, RealTarget(), allow);
  EXPECT_TRUE(r.report.cameras_swapped);
  EXPECT_GT(r.calibration.T[0], 0);
  EXPECT_TRUE(r.SummaryJson().At("cameras_swapped").AsBool());
}

TEST(StereoCalibrationBadInput, CountsSizesAndCorruptFilesAreBadInput) {
  auto left = RealFiles("left"), right = RealFiles("right");
  right.pop_back();
  try {
    CalibrateStereoFromFiles(left, right, RealTarget(), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("13 left, 12 right"), std::string::npos) << e.what();
  }
  const std::string dir = TempDir("bad");
  // A corrupt image, named in the message.
  WriteFileAtomically(dir + "/right14.jpg", "not a jpeg at all");
  right.push_back(dir + "/right14.jpg");
  try {
    CalibrateStereoFromFiles(left, right, RealTarget(), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("right14.jpg"), std::string::npos) << e.what();
  }
  // An image of another size.
  cv::Mat big;
  cv::resize(cv::imread(RealFiles("right").back(), cv::IMREAD_GRAYSCALE), big, {800, 600});
  cv::imwrite(dir + "/right14.png", big);
  right.back() = dir + "/right14.png";
  try {
    CalibrateStereoFromFiles(left, right, RealTarget(), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("different sizes"), std::string::npos) << e.what();
  }
  // Too few usable views: only two pairs show the target.
  const cv::Mat blank(480, 640, CV_8U, cv::Scalar(120));
  std::vector<std::string> l2, r2;
  for (int i = 0; i < 4; ++i) {
    l2.push_back(i < 2 ? RealFiles("left")[i] : dir + cv::format("/blank_l%d.png", i));
    r2.push_back(i < 2 ? RealFiles("right")[i] : dir + cv::format("/blank_r%d.png", i));
    if (i >= 2) cv::imwrite(l2.back(), blank), cv::imwrite(r2.back(), blank);
  }
  try {
    CalibrateStereoFromFiles(l2, r2, RealTarget(), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
    const std::string m = e.what();
    EXPECT_NE(m.find("need at least 3"), std::string::npos) << m;
    EXPECT_NE(m.find("blank_l2.png: chessboard with 9 x 6 inner corners not found"), std::string::npos) << m;
  }
  std::filesystem::remove_all(dir);
}

TEST(CalibrationWarnings, AgeAndSerials) {
  StereoCalibration c;
  c.meta.id = "calib-x";
  c.meta.created_utc = "2026-01-01T00:00:00.000Z";
  c.meta.left_serial = "L1";
  c.meta.right_serial = "R1";
  std::tm tm{};
  tm.tm_year = 126, tm.tm_mon = 0, tm.tm_mday = 20;
  const auto jan20 = std::chrono::system_clock::from_time_t(timegm(&tm));
  EXPECT_TRUE(CalibrationWarnings(c, jan20, std::chrono::hours(24 * 30), "L1", "R1").empty());
  const auto w = CalibrationWarnings(c, jan20, std::chrono::hours(24 * 7), "L1", "R9");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("19 days old"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("right camera (serial R9)"), std::string::npos) << w[1];
}

// Synthetic rig at half the reference resolution: rendered, anti-aliased images of each target,
// detected and calibrated like real views.
class SyntheticRigCalibration : public ::testing::TestWithParam<TargetType> {};

TEST_P(SyntheticRigCalibration, RecoversFocalBaselineAndPrincipalPoint) {
  const TargetType type = GetParam();
  TargetSpec spec = TargetSpec::DefaultFor(type);
  if (type == TargetType::kChessboard) spec.spacing = 15;
  if (type == TargetType::kCircles) spec.cols = 9, spec.rows = 6, spec.spacing = 15, spec.diameter = 7;
  const SyntheticRig rig = ReferenceRig(0.5);
  const StereoCalibration truth = rig.Truth();
  SyntheticImageOptions o;
  o.noise_sigma = 1.0;
  o.blur_sigma_px = 0.6;
  const int n = type == TargetType::kTwoPlaneCircles ? 4 : 10;
  const std::vector<SyntheticView> views = RenderCalibrationViews(rig, spec, n, o);
  ASSERT_EQ(int(views.size()), n);
  std::vector<TargetDetection> left, right;
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) {
    left.push_back(DetectTarget(views[i].left, spec));
    right.push_back(DetectTarget(views[i].right, spec));
    names.push_back("v" + std::to_string(i));
  }
  const StereoCalibrationResult r = CalibrateStereo(left, right, names, names, spec, {});
  const StereoCalibration& c = r.calibration;
  EXPECT_EQ(r.report.pair_names.size(), std::size_t(n));
  EXPECT_NEAR(c.K1(0, 0) / truth.K1(0, 0), 1.0, 1e-3);
  EXPECT_NEAR(c.K1(1, 1) / truth.K1(1, 1), 1.0, 1e-3);
  EXPECT_NEAR(c.K2(0, 0) / truth.K2(0, 0), 1.0, 1e-3);
  EXPECT_NEAR(c.baseline_mm() / truth.baseline_mm(), 1.0, 1e-3);
  EXPECT_NEAR(c.K1(0, 2), truth.K1(0, 2), 2.0);
  EXPECT_NEAR(c.K1(1, 2), truth.K1(1, 2), 2.0);
  EXPECT_NEAR(c.K2(0, 2), truth.K2(0, 2), 2.0);
  EXPECT_NEAR(c.K2(1, 2), truth.K2(1, 2), 2.0);
  double true_rms, true_max;
  TrueRectifiedVerticalError(c, rig, spec, views, true_rms, true_max);
  EXPECT_LT(true_rms, 0.1);
  EXPECT_LT(r.report.vertical_error_rms_px, 0.15);  // includes the detection noise of both views
  EXPECT_LT(r.report.rms_stereo_px, 0.15);
  EXPECT_FALSE(r.report.cameras_swapped);
}

INSTANTIATE_TEST_SUITE_P(Targets, SyntheticRigCalibration,
                         ::testing::Values(TargetType::kChessboard, TargetType::kCircles, TargetType::kTwoPlaneCircles),
                         [](const auto& info) {
                           std::string n = TargetTypeName(info.param);
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

}  // namespace fabricqa
