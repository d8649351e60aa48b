// Geometry of the surface stage on an exactly known rig and scene: a disparity map computed
// analytically from a plane with a bump must triangulate back onto that plane and bump.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <opencv2/calib3d.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/surface/base_plane.h"
#include "core/surface/height_resampler.h"
#include "core/surface/ply_writer.h"
#include "core/surface/triangulation.h"

namespace fabricqa {
namespace {

struct Rig {
  RectifiedGeometry g;
  cv::Matx33d K2, R;
  cv::Vec3d T;
  cv::Mat D2;
};

// A quarter-scale version of the reference rig: f ~ 1225 px, baseline 130 mm, 13 deg toe-in.
Rig MakeRig() {
  Rig rig;
  const cv::Size size(972, 648);
  rig.g.original_size = size;
  rig.g.K1 = cv::Matx33d(1225, 0, 485.5, 0, 1225, 323.5, 0, 0, 1);
  rig.K2 = cv::Matx33d(1230, 0, 487, 0, 1230, 322, 0, 0, 1);
  rig.g.D1 = (cv::Mat_<double>(1, 5) << -0.03, 0.02, 0, 0, 0);
  rig.D2 = (cv::Mat_<double>(1, 5) << -0.02, 0.01, 0, 0, 0);
  cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.002, -13.0 * CV_PI / 180, 0.001), Rm;
  cv::Rodrigues(rvec, Rm);
  rig.R = cv::Matx33d(Rm);
  // Right camera centre at (130, 0, 0) in the left frame, turned towards the left one.
  const cv::Vec3d C2(130, 0, 0);
  rig.T = -(rig.R * C2);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(cv::Mat(rig.g.K1), rig.g.D1, cv::Mat(rig.K2), rig.D2, size, cv::Mat(rig.R), cv::Mat(rig.T), R1, R2,
                    P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  rig.g.R1 = cv::Matx33d(R1);
  rig.g.P1 = cv::Matx34d(P1);
  rig.g.Q = cv::Matx44d(Q);
  rig.g.rectified_size = size;
  (void)P2;
  return rig;
}

// Scene: a plane at ~350 mm tilted 10 deg, with a 1 mm Gaussian bump; depth along a ray.
struct Scene {
  cv::Vec3d n{std::sin(10 * CV_PI / 180), 0, -std::cos(10 * CV_PI / 180)};  // towards camera
  double offset = 350 * std::cos(10 * CV_PI / 180);
  cv::Vec3d bump_centre{20, 10, 0};
  double bump_height = 1.0, bump_sigma = 6.0;

  double Height(const cv::Vec3d& X) const {
    const cv::Vec3d onplane = X - n * (n.dot(X) + offset);
    const double r2 = cv::norm(onplane - Project(bump_centre), cv::NORM_L2SQR);
    return bump_height * std::exp(-r2 / (2 * bump_sigma * bump_sigma));
  }
  cv::Vec3d Project(cv::Vec3d p) const {
    p[2] = (-offset - n[0] * p[0] - n[1] * p[1]) / n[2];
    return p;
  }
  // First intersection of the ray t * dir (camera at origin) with the bumpy surface.
  cv::Vec3d Intersect(const cv::Vec3d& dir) const {
    double t = -offset / n.dot(dir);
    for (int i = 0; i < 50; ++i) {
      const cv::Vec3d X = t * dir;
      const double f = n.dot(X) + offset - Height(X);  // signed distance above the bump surface
      t -= f / n.dot(dir);
    }
    return t * dir;
  }
};

}  // namespace

TEST(Triangulation, AnalyticDisparityTriangulatesOntoTheSurface) {
  const Rig rig = MakeRig();
  const Scene scene;
  // Disparity in the rectified view: intersect each rectified pixel's ray with the surface.
  const cv::Size size = rig.g.rectified_size;
  cv::Mat disparity(size, CV_32F);
  const double f = rig.g.P1(0, 0), cx = rig.g.P1(0, 2), cy = rig.g.P1(1, 2);
  const double baseline = 1.0 / rig.g.Q(3, 2);  // Q(3,2) = -1/Tx; |Tx| = baseline
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const cv::Vec3d dir_rect((x - cx) / f, (y - cy) / f, 1);
      const cv::Vec3d dir_left = rig.g.R1.t() * dir_rect;
      const cv::Vec3d X = scene.Intersect(dir_left);
      const double Z_rect = (rig.g.R1 * X)[2];
      disparity.at<float>(y, x) = static_cast<float>(f * std::abs(baseline) / Z_rect);
    }
  }
  disparity.at<float>(100, 100) = INFINITY;

  const cv::Mat xyz = TriangulateRectified(disparity, rig.g);
  EXPECT_TRUE(std::isnan(xyz.at<cv::Vec3f>(100, 100)[0]));
  double worst = 0;
  for (int y = 5; y < size.height; y += 37) {
    for (int x = 5; x < size.width; x += 41) {
      const cv::Vec3f p = xyz.at<cv::Vec3f>(y, x);
      if (!std::isfinite(p[0])) continue;
      const cv::Vec3d X(p[0], p[1], p[2]);
      worst = std::max(worst, std::abs(scene.n.dot(X) + scene.offset - scene.Height(X)));
    }
  }
  EXPECT_LT(worst, 1e-3) << "mm off the analytic surface";

  // On the original (distorted) left grid: each pixel's ray must hit its xyz point.
  const cv::Mat o2r = OriginalToRectifiedMap(rig.g, 8);
  const cv::Mat xyz_orig = XyzAtOriginalLeftGrid(disparity, rig.g, o2r);
  double worst_ray = 0;
  for (int y = 3; y < size.height - 3; y += 29) {
    for (int x = 3; x < size.width - 3; x += 31) {
      const cv::Vec3f p = xyz_orig.at<cv::Vec3f>(y, x);
      if (!std::isfinite(p[0])) continue;
      std::vector<cv::Point3f> obj{cv::Point3f(p[0], p[1], p[2])};
      std::vector<cv::Point2f> img;
      cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(rig.g.K1), rig.g.D1, img);
      worst_ray = std::max(worst_ray, std::hypot(double(img[0].x) - x, double(img[0].y) - y));
    }
  }
  EXPECT_LT(worst_ray, 0.02) << "px between a pixel and the projection of its 3D point";

  // Base plane: the bump must not tilt it; heights come back in mm.
  PlaneFitOptions plane_options;
  const Plane plane = FitBasePlane(xyz, plane_options);
  EXPECT_GT(std::abs(plane.normal.dot(scene.n)), 0.99999);
  EXPECT_GT(plane.normal.dot(scene.n), 0);  // towards the camera
  EXPECT_NEAR(plane.offset, scene.offset, 0.05);

  HeightMapOptions hm_options;
  const HeightMap map = ResampleHeightMap(xyz, plane, 0.5, hm_options);
  EXPECT_GT(map.valid_fraction(), 0.95);
  // The peak of the height map is the bump's height, at the bump's position.
  double max_h = -1;
  cv::Point max_at;
  for (int r = 0; r < map.rows(); ++r)
    for (int c = 0; c < map.cols(); ++c) {
      const float h = map.height_mm.at<float>(r, c);
      if (std::isfinite(h) && h > max_h) {
        max_h = h;
        max_at = {c, r};
      }
    }
  EXPECT_NEAR(max_h, scene.bump_height, 0.02);
  const cv::Vec3d peak = map.ToLeftCamera(max_at.x, max_at.y, max_h);
  const cv::Vec3d expected_peak = scene.Project(scene.bump_centre) + scene.n * scene.bump_height;
  EXPECT_LT(cv::norm(peak - expected_peak), 0.6) << "mm between the found and true bump top";
  // The map reads like the photo: u grows with image x, v with image y.
  EXPECT_GT(map.plane_to_left_R(0, 0), 0.9);
  EXPECT_GT(map.plane_to_left_R(1, 1), 0.9);
  EXPECT_NEAR(cv::determinant(map.plane_to_left_R), 1.0, 1e-9);

  const std::string ply = (std::filesystem::temp_directory_path() / "fqa_surface.ply").string();
  WriteHeightMapPly(ply, map, 2);
  const std::string bytes = ReadFileBytes(ply);
  ASSERT_EQ(bytes.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(bytes.find("element face"), std::string::npos);
}

TEST(BasePlane, TooFewPointsIsAMeasurementError) {
  cv::Mat few(10, 10, CV_32FC3, cv::Scalar(NAN, NAN, NAN));
  try {
    FitBasePlane(few, PlaneFitOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
  }
}

TEST(HeightResampler, DefaultSpacingFollowsTheImageScale) {
  EXPECT_NEAR(DefaultSpacingMm(4900, 350), 0.1, 1e-12);
  EXPECT_NEAR(DefaultSpacingMm(2450, 350), 0.2, 1e-12);
}

}  // namespace fabricqa
