#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/rectification.h"
#include "core/common/error.h"
#include "core/calib/synthetic_target.h"

namespace fabricqa {

TEST(Rectification, ExactRigRectifiesTargetPointsOntoTheSameRows) {
  const SyntheticRig rig = ReferenceRig(0.25);
  const StereoCalibration truth = rig.Truth();
  const Rectification r = ComputeRectification(truth, truth.image_size, 0);
  EXPECT_EQ(r.left_map1.type(), CV_16SC2);
  EXPECT_EQ(r.left_map2.type(), CV_16UC1);
  EXPECT_EQ(r.left_map1.size(), truth.image_size);
  EXPECT_NEAR(r.baseline_mm(), truth.baseline_mm(), 1e-6);
  // Points in front of the rig: same rectified row, positive disparity, Q gives them back.
  for (const cv::Vec3d& X : {cv::Vec3d(0, 0, 350), cv::Vec3d(-40, 25, 330), cv::Vec3d(50, -30, 380)}) {
    std::vector<cv::Point3d> p = {{X[0], X[1], X[2]}};
    std::vector<cv::Point2d> pl, pr;
    cv::projectPoints(p, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), truth.K1, truth.D1, pl);
    cv::Vec3d rv;
    cv::Rodrigues(truth.R, rv);
    cv::projectPoints(p, rv, truth.T, truth.K2, truth.D2, pr);
    std::vector<cv::Point2d> ul, ur;
    cv::undistortPoints(pl, ul, truth.K1, truth.D1, r.R1, r.P1);
    cv::undistortPoints(pr, ur, truth.K2, truth.D2, r.R2, r.P2);
    EXPECT_NEAR(ul[0].y, ur[0].y, 1e-6);
    const double d = ul[0].x - ur[0].x;  // raw, what a matcher sees
    EXPECT_GT(d + r.DisparityOffsetPx(), 0);  // f*b/Z: the right camera is at +x
    const cv::Vec4d h = r.Q * cv::Vec4d(ul[0].x, ul[0].y, d, 1);
    const cv::Vec3d Xr(h[0] / h[3], h[1] / h[3], h[2] / h[3]);
    EXPECT_NEAR(cv::norm(r.R1.t() * Xr - X), 0, 1e-6);
  }
}

TEST(Rectification, RectifiedToOriginalInvertsOriginalToRectified) {
  const StereoCalibration truth = ReferenceRig(0.25).Truth();
  const Rectification r = ComputeRectification(truth, truth.image_size, 0);
  for (const cv::Point2d& p : {cv::Point2d(10, 10), cv::Point2d(486, 324), cv::Point2d(960, 640)}) {
    const cv::Point2d back = r.RectifiedLeftToOriginal(r.OriginalLeftToRectified(p));
    EXPECT_NEAR(back.x, p.x, 1e-3);
    EXPECT_NEAR(back.y, p.y, 1e-3);
  }
  // The dense map agrees with the point function.
  const cv::Mat& map = r.OriginalLeftToRectifiedMap();
  ASSERT_EQ(map.size(), truth.image_size);
  ASSERT_EQ(map.type(), CV_32FC2);
  const cv::Point2d q = r.OriginalLeftToRectified({300, 200});
  EXPECT_NEAR(map.at<cv::Vec2f>(200, 300)[0], q.x, 1e-3);
  EXPECT_NEAR(map.at<cv::Vec2f>(200, 300)[1], q.y, 1e-3);
  // The remap tables agree with the exact inverse: rectified pixel -> original pixel.
  cv::Mat fx, fy;
  cv::convertMaps(r.left_map1, r.left_map2, fx, fy, CV_32FC1);
  const cv::Point2d orig = r.RectifiedLeftToOriginal({400, 300});
  EXPECT_NEAR(fx.at<float>(300, 400), orig.x, 0.05);  // fixed-point maps: 1/32 px
  EXPECT_NEAR(fy.at<float>(300, 400), orig.y, 0.05);
}

TEST(Rectification, MapsAreCachedPerCalibrationAndSize) {
  StereoCalibration truth = ReferenceRig(0.25).Truth();
  const Rectification a = ComputeRectification(truth, truth.image_size, 0);
  const Rectification b = ComputeRectification(truth, truth.image_size, 0);
  EXPECT_EQ(a.left_map1.data, b.left_map1.data);
  const Rectification half = ComputeRectification(truth, {truth.image_size.width / 2, truth.image_size.height / 2}, 0);
  EXPECT_EQ(half.left_map1.cols, truth.image_size.width / 2);
  EXPECT_NEAR(half.P1(0, 0), a.P1(0, 0) / 2, a.P1(0, 0) * 0.01);
  truth.T[0] -= 1;  // same id, other numbers: not the cached maps
  const Rectification c = ComputeRectification(truth, truth.image_size, 0);
  EXPECT_NE(a.left_map1.data, c.left_map1.data);
  EXPECT_THROW(ComputeRectification(truth, {333, 222}, 0), Error);
}

TEST(Rectification, RectifyPairRefusesOtherSizes) {
  const StereoCalibration truth = ReferenceRig(0.25).Truth();
  const Rectification r = ComputeRectification(truth, truth.image_size, 0);
  cv::Mat l(truth.image_size, CV_8U, cv::Scalar(100)), rr(truth.image_size, CV_8U, cv::Scalar(100)), lo, ro;
  r.RectifyPair(l, rr, lo, ro);
  EXPECT_EQ(lo.size(), truth.image_size);
  cv::Mat small(10, 10, CV_8U);
  EXPECT_THROW(r.RectifyPair(small, rr, lo, ro), Error);
}

// The covering framing (RectifyCovering): every pixel of both original images lands inside its
// rectified view, rows still agree, and Q (with the two principal points' offset) gives the
// points back. At alpha 0 the converged reference rig loses strips of both views.
TEST(Rectification, CoveringFramingKeepsEveryPixelOfBothImages) {
  const StereoCalibration truth = ReferenceRig(0.25).Truth();
  const Rectification alpha0 = ComputeRectification(truth, truth.image_size, 0);
  const Rectification r = ComputeRectification(truth, truth.image_size, 0, /*cover=*/true);
  EXPECT_TRUE(r.cover);
  EXPECT_EQ(r.left_map1.size(), r.rectified_size);
  EXPECT_GT(r.rectified_size.width, truth.image_size.width);
  EXPECT_LT(r.rectified_size.area(), 1.5 * truth.image_size.area());
  EXPECT_NEAR(r.focal_px(), 0.5 * (truth.K1(0, 0) + truth.K2(0, 0)), 0.01 * truth.K1(0, 0));
  std::vector<cv::Point2d> border;
  const double w = truth.image_size.width - 1, h = truth.image_size.height - 1;
  for (int i = 0; i <= 40; ++i) {
    const double t = i / 40.0;
    border.insert(border.end(), {{t * w, 0}, {t * w, h}, {0, t * h}, {w, t * h}});
  }
  const auto inside = [](const std::vector<cv::Point2d>& pts, cv::Size size) {
    int n = 0;
    for (const cv::Point2d& p : pts) n += p.x >= 0 && p.y >= 0 && p.x <= size.width - 1 && p.y <= size.height - 1;
    return n;
  };
  std::vector<cv::Point2d> l, rr, l0, r0;
  const cv::TermCriteria exact(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-9);
  cv::undistortPoints(border, l, truth.K1, truth.D1, r.R1, r.P1, exact);
  cv::undistortPoints(border, rr, truth.K2, truth.D2, r.R2, r.P2, exact);
  EXPECT_EQ(inside(l, r.rectified_size), int(border.size()));
  EXPECT_EQ(inside(rr, r.rectified_size), int(border.size()));
  cv::undistortPoints(border, l0, truth.K1, truth.D1, alpha0.R1, alpha0.P1);
  cv::undistortPoints(border, r0, truth.K2, truth.D2, alpha0.R2, alpha0.P2);
  EXPECT_LT(inside(l0, alpha0.rectified_size), int(border.size()));  // what the framing is for
  EXPECT_LT(inside(r0, alpha0.rectified_size), int(border.size()));
  for (const cv::Vec3d& X : {cv::Vec3d(0, 0, 350), cv::Vec3d(-60, 40, 330), cv::Vec3d(70, -45, 380)}) {
    std::vector<cv::Point3d> p = {{X[0], X[1], X[2]}};
    std::vector<cv::Point2d> pl, pr, ul, ur;
    cv::projectPoints(p, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), truth.K1, truth.D1, pl);
    cv::Vec3d rv;
    cv::Rodrigues(truth.R, rv);
    cv::projectPoints(p, rv, truth.T, truth.K2, truth.D2, pr);
    cv::undistortPoints(pl, ul, truth.K1, truth.D1, r.R1, r.P1);
    cv::undistortPoints(pr, ur, truth.K2, truth.D2, r.R2, r.P2);
    EXPECT_NEAR(ul[0].y, ur[0].y, 1e-6);
    const double d = ul[0].x - ur[0].x;
    const cv::Vec4d q = r.Q * cv::Vec4d(ul[0].x, ul[0].y, d, 1);
    EXPECT_NEAR(cv::norm(r.R1.t() * cv::Vec3d(q[0] / q[3], q[1] / q[3], q[2] / q[3]) - X), 0, 1e-6);
  }
  // The masks of what shows each image: about the image's area, less than the wider view's.
  const double left_shown = cv::countNonZero(r.left_inside), right_shown = cv::countNonZero(r.right_inside);
  EXPECT_GT(left_shown, 0.9 * truth.image_size.area());
  EXPECT_LT(left_shown, 0.98 * r.rectified_size.area());
  EXPECT_GT(right_shown, 0.9 * truth.image_size.area());
  EXPECT_LT(right_shown, 0.98 * r.rectified_size.area());
  EXPECT_EQ(r.left_inside.at<uchar>(r.rectified_size.height / 2, r.rectified_size.width / 2), 255);
  // The remap tables are those of the wider view, and the way back to the original grid holds.
  cv::Mat fx, fy;
  cv::convertMaps(r.left_map1, r.left_map2, fx, fy, CV_32FC1);
  const cv::Point2d orig = r.RectifiedLeftToOriginal({500, 300});
  EXPECT_NEAR(fx.at<float>(300, 500), orig.x, 0.05);
  EXPECT_NEAR(fy.at<float>(300, 500), orig.y, 0.05);
  const cv::Point2d back = r.RectifiedLeftToOriginal(r.OriginalLeftToRectified({5, 640}));
  EXPECT_NEAR(back.x, 5, 1e-3);
  EXPECT_NEAR(back.y, 640, 1e-3);
}

}  // namespace fabricqa
