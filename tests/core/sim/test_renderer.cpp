#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/sim/procedural_noise.h"
#include "core/sim/renderer.h"
#include "core/sim/simulation.h"
#include "core/sim/target_scene.h"

namespace fabricqa::sim {
namespace {

// A white plate 5 mm above the table with one black dot: where the dot lands in each image
// tests the renderer's geometry against the calibration it writes.
class DotScene : public Scene {
 public:
  DotScene(cv::Point2d centre, double radius) : centre_(centre), radius_(radius) {}
  std::string name() const override { return "dot"; }
  bool Intersect(const cv::Vec3d& o, const cv::Vec3d& d, SurfaceHit& hit) const override {
    const double s = (-kHeight - o[2]) / d[2];
    hit.distance = s;
    hit.point = o + s * d;
    hit.normal = {0, 0, -1};
    hit.surface = 1;
    return true;
  }
  cv::Vec3f Albedo(const SurfaceHit& hit, double) const override {
    const double r = std::hypot(hit.point[0] - centre_.x, hit.point[1] - centre_.y);
    return r < radius_ ? cv::Vec3f(0.05f, 0.05f, 0.05f) : cv::Vec3f(0.8f, 0.8f, 0.8f);
  }
  bool exact_supersamples() const override { return true; }
  cv::Vec3d world() const { return {centre_.x, centre_.y, -kHeight}; }

 private:
  static constexpr double kHeight = 5.0;
  cv::Point2d centre_;
  double radius_;
};

RigSpec QuietRig(double scale) {
  RigSpec s;
  s.scale = scale;
  s.noise_sigma = 0;
  s.vignetting = 0;
  return s;
}

TEST(Renderer, ADotLandsWhereTheCalibrationProjectsIt) {
  const VirtualRig rig(QuietRig(0.125));
  RenderOptions options;
  options.target_supersampling = 6;
  const Renderer renderer(rig, options);
  const StereoCalibration calib = rig.Calibration();
  cv::Mat rvec;
  cv::Rodrigues(cv::Mat(calib.R), rvec);
  // The plate without the dot: its shading is subtracted, so only the ink weighs the centroid.
  const cv::Mat plain[2] = {renderer.RenderRadiance(DotScene({0, 0}, 0), 0), renderer.RenderRadiance(DotScene({0, 0}, 0), 1)};
  for (const cv::Point2d where : {cv::Point2d(0, 0), cv::Point2d(-70, 45), cv::Point2d(60, -50)}) {
    const DotScene scene(where, 2.0);
    const cv::Vec3d X = rig.left().ToCamera(scene.world());
    std::vector<cv::Point3d> obj{cv::Point3d(X[0], X[1], X[2])};
    std::vector<cv::Point2d> pl, pr;
    cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(calib.K1), cv::Mat(calib.D1), pl);
    cv::projectPoints(obj, rvec, cv::Mat(calib.T), cv::Mat(calib.K2), cv::Mat(calib.D2), pr);
    for (int c = 0; c < 2; ++c) {
      cv::Mat ink;
      cv::subtract(plain[c], renderer.RenderRadiance(scene, c), ink);
      cv::cvtColor(ink, ink, cv::COLOR_RGB2GRAY);
      const cv::Point2d expected = c == 0 ? pl[0] : pr[0];
      const cv::Rect box(static_cast<int>(expected.x) - 8, static_cast<int>(expected.y) - 8, 17, 17);
      const cv::Moments m = cv::moments(ink(box));
      const cv::Point2d found(box.x + m.m10 / m.m00, box.y + m.m01 / m.m00);
      EXPECT_LT(cv::norm(found - expected), 0.02) << "camera " << c << " dot at " << where;
    }
  }
}

TEST(Renderer, DepthTruthTriangulatesFromBothViews) {
  const VirtualRig rig(QuietRig(0.125));
  const Renderer renderer(rig);
  SimulationSpec spec;
  spec.specimen.pilling_grade = 2;
  spec.specimen.wrinkle_severity = 0.5;
  const auto scene = BuildSpecimenScene(spec, rig);
  cv::Mat xyz;
  renderer.RenderRadiance(*scene, 0, &xyz);
  const StereoCalibration calib = rig.Calibration();
  cv::Mat rvec;
  cv::Rodrigues(cv::Mat(calib.R), rvec);
  const cv::Matx34d P1 = cv::Matx34d::eye();
  cv::Matx34d P2;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) P2(r, c) = calib.R(r, c);
    P2(r, 3) = calib.T[r];
  }
  int checked = 0, nan = 0;
  double worst_ray = 0, worst_xyz = 0, worst_height = 0;
  for (int v = 5; v < xyz.rows - 5; v += 13) {
    for (int u = 5; u < xyz.cols - 5; u += 11) {
      const cv::Vec3f p = xyz.at<cv::Vec3f>(v, u);
      if (!std::isfinite(p[0])) {
        ++nan;
        continue;
      }
      std::vector<cv::Point3d> obj{cv::Point3d(p[0], p[1], p[2])};
      std::vector<cv::Point2d> pl, pr;
      cv::projectPoints(obj, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(calib.K1), cv::Mat(calib.D1), pl);
      cv::projectPoints(obj, rvec, cv::Mat(calib.T), cv::Mat(calib.K2), cv::Mat(calib.D2), pr);
      worst_ray = std::max(worst_ray, cv::norm(pl[0] - cv::Point2d(u, v)));
      // Triangulate the pixel and its exact correspondence back to the point.
      std::vector<cv::Point2d> ul, ur;
      cv::undistortPoints(std::vector<cv::Point2d>{cv::Point2d(u, v)}, ul, cv::Mat(calib.K1), cv::Mat(calib.D1),
                          cv::noArray(), cv::noArray(), cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-12));
      cv::undistortPoints(pr, ur, cv::Mat(calib.K2), cv::Mat(calib.D2), cv::noArray(), cv::noArray(),
                          cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-12));
      cv::Mat X4;
      cv::triangulatePoints(cv::Mat(P1), cv::Mat(P2), cv::Mat(ul), cv::Mat(ur), X4);
      X4.convertTo(X4, CV_64F);
      const cv::Vec3d X(X4.at<double>(0) / X4.at<double>(3), X4.at<double>(1) / X4.at<double>(3),
                        X4.at<double>(2) / X4.at<double>(3));
      worst_xyz = std::max(worst_xyz, cv::norm(X - cv::Vec3d(p[0], p[1], p[2])));
      // The point is on the specimen's surface.
      const cv::Vec3d w = rig.left().R.t() * (cv::Vec3d(p[0], p[1], p[2]) - rig.left().t);
      worst_height = std::max(worst_height, std::abs(-w[2] - scene->specimen().Height(w[0], w[1])));
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(nan, 100) << "the table around the specimen has no depth truth";
  EXPECT_LT(worst_ray, 2e-3) << "px";
  EXPECT_LT(worst_xyz, 2e-3) << "mm";
  EXPECT_LT(worst_height, scene->interpolation_max_mm() + 0.01) << "mm";
}

TEST(Renderer, ChessboardCornersAreFoundAtTheirTruePositions) {
  const VirtualRig rig(QuietRig(1.0 / 3));
  const Renderer renderer(rig);
  const SimTargetSpec target = SimTargetSpec::DefaultFor("chessboard");
  const std::vector<TargetPose> poses = RandomTargetPoses(rig, target, 1, 11);
  const TargetScene scene(target, poses[0]);
  const cv::Mat image = renderer.ApplySensor(renderer.RenderRadiance(scene, 0), 0, 1);
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> corners;
  ASSERT_TRUE(cv::findChessboardCornersSB(grey, cv::Size(target.cols, target.rows), corners, cv::CALIB_CB_ACCURACY));
  std::vector<cv::Point2d> truth;
  for (const cv::Vec3d& p : scene.WorldPoints()) truth.push_back(rig.left().Project(p));
  // The detector may start from either end of the board: match each corner to its nearest truth.
  double sum2 = 0, worst = 0;
  for (const cv::Point2f& c : corners) {
    double best = 1e9;
    for (const cv::Point2d& t : truth) best = std::min(best, cv::norm(cv::Point2d(c) - t));
    sum2 += best * best;
    worst = std::max(worst, best);
  }
  EXPECT_LT(std::sqrt(sum2 / corners.size()), 0.1) << "px RMS";
  EXPECT_LT(worst, 0.25) << "px";
}

TEST(Renderer, SameSeedSameImagesOtherSeedOtherNoise) {
  RigSpec spec;
  spec.scale = 0.125;
  const VirtualRig rig(spec);
  const Renderer renderer(rig);
  SimulationSpec sim;
  sim.specimen.pilling_grade = 3;
  const auto scene = BuildSpecimenScene(sim, rig);
  const RenderedPair a = renderer.RenderPair(*scene, 4), b = renderer.RenderPair(*scene, 4), c = renderer.RenderPair(*scene, 5);
  EXPECT_EQ(cv::norm(a.left.image, b.left.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.right.image, b.right.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.left.image, c.left.image, cv::NORM_L1), 0.0);
  // Noise is the only difference between the two seeds: about sigma per value.
  cv::Mat diff;
  cv::absdiff(a.left.image, c.left.image, diff);
  EXPECT_LT(cv::mean(diff)[0], 3.0);
  // The right camera has more gain: brighter on average.
  EXPECT_GT(cv::mean(a.right.image)[1], cv::mean(a.left.image)[1]);
}

TEST(Renderer, TexturesKeepContrastAtPreviewScale) {
  RigSpec spec;
  spec.scale = 0.25;
  spec.noise_sigma = 0;
  const VirtualRig rig(spec);
  const Renderer renderer(rig);
  for (const std::string& texture : {std::string("plain_weave"), std::string("solid_dark")}) {
    SimulationSpec sim;
    sim.specimen.texture = texture;
    const auto scene = BuildSpecimenScene(sim, rig);
    const cv::Mat image = renderer.ApplySensor(renderer.RenderRadiance(*scene, 0), 0, 1);
    cv::Mat grey;
    cv::cvtColor(image(cv::Rect(400, 250, 200, 150)), grey, cv::COLOR_BGR2GRAY);
    cv::Scalar mean, sd;
    cv::meanStdDev(grey, mean, sd);
    EXPECT_GT(sd[0], 2.0) << texture << ": grey-level spread over the specimen";
    if (texture == "solid_dark") {
      EXPECT_LT(mean[0], 110) << "dark fabric";
    }
  }
}

TEST(HeightField, FirstHitAgreesWithABruteForceMarch) {
  // A rough grid (noise at every sample): the worst case for skipping and stepping.
  SimRng rng(21);
  cv::Mat h(120, 140, CV_32F, cv::Scalar(0));
  for (int r = 4; r < h.rows - 4; ++r)
    for (int c = 4; c < h.cols - 4; ++c) h.at<float>(r, c) = static_cast<float>(0.5 + 0.4 * rng.Uniform() + 0.3 * std::sin(c * 0.3));
  const HeightField field(h, {-7, -6}, 0.1);
  int hits = 0;
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const cv::Vec3d o(rng.Uniform(-20, 20), rng.Uniform(-20, 20), -50);
    cv::Vec3d target(rng.Uniform(-6, 6), rng.Uniform(-5, 5), 0);
    cv::Vec3d d = target - o;
    d /= cv::norm(d);
    const double s = field.Intersect(o, d);
    ASSERT_GT(s, 0);
    // Brute force: tiny fixed steps from far above.
    double brute = -1;
    for (double t = 0; t < 80; t += 0.0005) {
      const cv::Vec3d p = o + t * d;
      if (-p[2] <= field.Height(p[0], p[1])) {
        brute = t;
        break;
      }
    }
    ASSERT_GT(brute, 0);
    worst = std::max(worst, std::abs(s - brute));
    hits += std::abs(-(o + s * d)[2] - field.Height((o + s * d)[0], (o + s * d)[1])) < 1e-4 ? 1 : 0;
  }
  EXPECT_LT(worst, 0.002) << "mm along the ray";
  EXPECT_EQ(hits, 400);
}

TEST(Renderer, BadOptionsAreRejected) {
  RenderOptions o;
  o.supersampling = 0;
  EXPECT_THROW(o.Check(), Error);
  SimulationSpec s;
  s.scene = "forest";
  try {
    s.Check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_NE(std::string(e.what()).find("scene"), std::string::npos);
  }
  SimulationSpec c;
  c.scene = "calib";
  c.views = 0;
  EXPECT_THROW(c.Check(), Error);
  SimTargetSpec t = SimTargetSpec::DefaultFor("circles");
  t.diameter = 14;  // circles would touch
  EXPECT_THROW(t.Check(), Error);
  SimTargetSpec big = SimTargetSpec::DefaultFor("chessboard");
  big.spacing = 40;  // 400 mm board: larger than the field of view
  EXPECT_THROW(RandomTargetPoses(VirtualRig(QuietRig(0.125)), big, 1, 1), Error);
}

}  // namespace
}  // namespace fabricqa::sim
