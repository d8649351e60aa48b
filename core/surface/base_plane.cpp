#include "core/surface/base_plane.h"

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "core/common/error.h"

namespace fabricqa {

void PlaneFitOptions::Check() const {
  CheckOption(inlier_threshold_mm > 0 && inlier_threshold_mm < 100, "inlier_threshold_mm", "in (0, 100)");
  CheckOption(ransac_iterations >= 1, "ransac_iterations", "at least 1");
  CheckOption(max_samples >= 100, "max_samples", "at least 100");
  CheckOption(refine_iterations >= 0, "refine_iterations", "non-negative");
}

void PlaneFitOptions::Describe(OptionSet& set) {
  set.Add("plane_inlier_threshold_mm", &inlier_threshold_mm, "RANSAC inlier distance of the base-plane fit (mm)", 0.01, 100);
  set.Add("plane_ransac_iterations", &ransac_iterations, "RANSAC iterations of the base-plane fit", 1, 100000);
  set.Add("plane_max_samples", &max_samples, "points used for the base-plane fit", 100, 10000000);
  set.Add("plane_refine_iterations", &refine_iterations, "robust reweighting passes of the base-plane fit", 0, 100);
}

namespace {

// Weighted total least squares plane through points (smallest eigenvector of the covariance).
Plane FitWeighted(const std::vector<cv::Vec3d>& pts, const std::vector<double>& w) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    mean += w[i] * Eigen::Vector3d(pts[i][0], pts[i][1], pts[i][2]);
    wsum += w[i];
  }
  Plane plane;
  if (wsum <= 0) return plane;
  mean /= wsum;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(pts[i][0], pts[i][1], pts[i][2]) - mean;
    cov += w[i] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d n = eig.eigenvectors().col(0);
  // Towards the cameras: the camera centre (origin) is on the positive side.
  if (n.dot(mean) > 0) n = -n;
  plane.normal = cv::Vec3d(n.x(), n.y(), n.z());
  plane.offset = -n.dot(mean);
  return plane;
}

}  // namespace

Plane FitBasePlane(const cv::Mat& points, const PlaneFitOptions& options) {
  options.Check();
  if (points.type() != CV_32FC3) ThrowBadInput("base-plane fit needs CV_32FC3 points");
  std::vector<cv::Vec3d> all;
  std::size_t finite = 0;
  for (int r = 0; r < points.rows; ++r) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    for (int c = 0; c < points.cols; ++c) finite += std::isfinite(p[c][2]) ? 1 : 0;
  }
  if (finite < 100) {
    ThrowMeasurement("only " + std::to_string(finite) +
                     " surface points were reconstructed: too few to fit the base plane (is the specimen in view and textured?)");
  }
  // Evenly strided subsample: deterministic and spread over the whole view.
  const std::size_t stride = std::max<std::size_t>(1, finite / static_cast<std::size_t>(options.max_samples));
  std::size_t k = 0;
  all.reserve(finite / stride + 1);
  for (int r = 0; r < points.rows; ++r) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    for (int c = 0; c < points.cols; ++c) {
      if (!std::isfinite(p[c][2])) continue;
      if (k++ % stride == 0) all.emplace_back(p[c][0], p[c][1], p[c][2]);
    }
  }

  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  std::size_t best_support = 0;
  Plane best;
  for (int it = 0; it < options.ransac_iterations; ++it) {
    const cv::Vec3d a = all[pick(rng)], b = all[pick(rng)], c = all[pick(rng)];
    cv::Vec3d n = (b - a).cross(c - a);
    const double len = cv::norm(n);
    if (len < 1e-9) continue;
    n /= len;
    const double off = -n.dot(a);
    std::size_t support = 0;
    for (const auto& p : all) support += std::abs(n.dot(p) + off) < options.inlier_threshold_mm ? 1 : 0;
    if (support > best_support) {
      best_support = support;
      best.normal = n;
      best.offset = off;
    }
  }
  if (best_support < 3) ThrowMeasurement("no base plane found in the reconstructed points");

  // Tukey biweight refinement with a scale that shrinks to the data's own spread.
  std::vector<double> w(all.size());
  double scale = options.inlier_threshold_mm;
  Plane plane = best;
  for (int it = 0; it <= options.refine_iterations; ++it) {
    for (std::size_t i = 0; i < all.size(); ++i) {
      const double u = plane.SignedDistance(all[i]) / (scale * 2.0);
      w[i] = std::abs(u) < 1 ? (1 - u * u) * (1 - u * u) : 0;
    }
    plane = FitWeighted(all, w);
    std::vector<double> residuals;
    residuals.reserve(all.size());
    for (const auto& p : all) residuals.push_back(std::abs(plane.SignedDistance(p)));
    std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
    const double mad = residuals[residuals.size() / 2] * 1.4826;
    scale = std::clamp(2.5 * mad, 0.02, options.inlier_threshold_mm);
  }
  double sq = 0;
  std::size_t inliers = 0;
  for (const auto& p : all) {
    const double d = plane.SignedDistance(p);
    if (std::abs(d) < options.inlier_threshold_mm) {
      sq += d * d;
      ++inliers;
    }
  }
  plane.rms_mm = inliers ? std::sqrt(sq / inliers) : 0;
  plane.inlier_fraction = static_cast<double>(inliers) / all.size();
  return plane;
}

}  // namespace fabricqa
