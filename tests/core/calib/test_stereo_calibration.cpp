#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/calib3d.hpp>

#include "core/calib/stereo_calibration.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

StereoCalibration Reference() {
  StereoCalibration c;
  c.image_size = {3888, 2592};
  c.K1 = cv::Matx33d(4900, 0, 1943.5, 0, 4900, 1295.5, 0, 0, 1);
  c.K2 = cv::Matx33d(4910, 0, 1950.0, 0, 4910, 1290.0, 0, 0, 1);
  c.D1 = {-0.05, 0.01, 0, 0, 0};
  cv::Matx31d rvec(0, -0.1134, 0);
  cv::Mat R;
  cv::Rodrigues(cv::Mat(rvec), R);
  c.R = cv::Matx33d(R);
  c.T = {-130, 0.5, 8};
  c.rms = 0.21;
  c.meta.id = "test-1";
  c.meta.left_serial = "L123";
  c.meta.per_view_rms_left = {0.2, 0.3};
  return c;
}

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

}  // namespace

TEST(StereoCalibration, RoundTripsThroughYamlWithContractKeys) {
  const StereoCalibration c = Reference();
  WriteCalibration(Temp("fqa_calib.yaml"), c);
  const StereoCalibration back = ReadCalibration(Temp("fqa_calib.yaml"));
  EXPECT_EQ(back.image_size, c.image_size);
  EXPECT_LT(cv::norm(cv::Mat(back.K1), cv::Mat(c.K1)), 1e-9);
  EXPECT_LT(cv::norm(cv::Mat(back.R), cv::Mat(c.R)), 1e-12);
  EXPECT_LT(cv::norm(back.T - c.T), 1e-12);
  EXPECT_DOUBLE_EQ(back.rms, 0.21);
  EXPECT_EQ(back.meta.left_serial, "L123");
  EXPECT_EQ(back.meta.per_view_rms_left.size(), 2u);
  // Plain FileStorage readers see the contract's keys.
  cv::FileStorage fs(Temp("fqa_calib.yaml"), cv::FileStorage::READ);
  EXPECT_EQ(static_cast<int>(fs["image_width"]), 3888);
  cv::Mat D1;
  fs["D1"] >> D1;
  EXPECT_EQ(D1.total(), 5u);
}

TEST(StereoCalibration, IntegerDownscaleKeepsPixelCentres) {
  const StereoCalibration c = Reference();
  const StereoCalibration half = c.ForImageSize({1944, 1296});
  EXPECT_DOUBLE_EQ(half.K1(0, 0), 2450);
  EXPECT_DOUBLE_EQ(half.K1(0, 2), (1943.5 + 0.5) / 2 - 0.5);
  EXPECT_THROW(c.ForImageSize({1000, 700}), Error);
  EXPECT_THROW(c.ForImageSize({1944, 864}), Error);  // different factors per axis
}

TEST(StereoCalibration, CorruptOrIncompleteFilesNameTheProblem) {
  const std::string path = Temp("fqa_bad_calib.yaml");
  std::ofstream(path) << "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n";
  try {
    ReadCalibration(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("K1"), std::string::npos);
  }
  std::ofstream(path) << "this is: [not yaml";
  EXPECT_THROW(ReadCalibration(path), Error);
  EXPECT_THROW(ReadCalibration(Temp("fqa_missing_calib.yaml")), Error);
  StereoCalibration bad = Reference();
  bad.R = cv::Matx33d(1, 2, 3, 4, 5, 6, 7, 8, 9);
  EXPECT_THROW(WriteCalibration(path, bad), Error);
}

}  // namespace fabricqa
