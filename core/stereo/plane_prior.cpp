#include "core/stereo/plane_prior.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

struct Sample {
  float x, y, d;
};

bool SolvePlane(const std::vector<Sample>& s, const std::vector<int>& idx, DisparityPlane& p) {
  cv::Matx33d A = cv::Matx33d::zeros();
  cv::Vec3d rhs(0, 0, 0);
  for (int i : idx) {
    const cv::Vec3d v(s[i].x, s[i].y, 1.0);
    A += v * v.t();
    rhs += v * static_cast<double>(s[i].d);
  }
  cv::Vec3d sol;
  if (!cv::solve(A, rhs, sol, cv::DECOMP_CHOLESKY)) return false;
  p = {sol[0], sol[1], sol[2]};
  return true;
}

}  // namespace

bool FitDisparityPlane(const cv::Mat& disparity, const cv::Mat& good, double tol, double min_share,
                       DisparityPlane& plane, double* inlier_share) {
  std::vector<Sample> samples;
  for (int y = 0; y < disparity.rows; ++y) {
    const float* d = disparity.ptr<float>(y);
    const uchar* g = good.ptr<uchar>(y);
    for (int x = 0; x < disparity.cols; ++x) {
      if (g[x] && std::isfinite(d[x])) samples.push_back({float(x), float(y), d[x]});
    }
  }
  if (inlier_share) *inlier_share = 0;
  const int n = static_cast<int>(samples.size());
  if (n < 30) return false;
  cv::RNG rng(0x5eed);
  auto count_inliers = [&](const DisparityPlane& p, std::vector<int>* idx) {
    int count = 0;
    for (int i = 0; i < n; ++i) {
      const Sample& s = samples[i];
      if (std::abs(p.a * s.x + p.b * s.y + p.c - s.d) <= tol) {
        ++count;
        if (idx) idx->push_back(i);
      }
    }
    return count;
  };
  DisparityPlane best;
  int best_count = -1;
  for (int it = 0; it < 300; ++it) {
    const Sample& p0 = samples[rng.uniform(0, n)];
    const Sample& p1 = samples[rng.uniform(0, n)];
    const Sample& p2 = samples[rng.uniform(0, n)];
    // Plane through three points: solve [x y 1] (a b c)' = d.
    const cv::Matx33d M(p0.x, p0.y, 1, p1.x, p1.y, 1, p2.x, p2.y, 1);
    const double det = cv::determinant(M);
    if (std::abs(det) < 1.0) continue;  // (nearly) collinear
    const cv::Vec3d sol = M.inv() * cv::Vec3d(p0.d, p1.d, p2.d);
    const DisparityPlane candidate{sol[0], sol[1], sol[2]};
    const int count = count_inliers(candidate, nullptr);
    if (count > best_count) {
      best_count = count;
      best = candidate;
    }
  }
  if (best_count < 3) return false;
  // Two least-squares rounds on the inliers (the second with the refined plane's inliers).
  for (int round = 0; round < 2; ++round) {
    std::vector<int> idx;
    count_inliers(best, &idx);
    if (idx.size() < 3 || !SolvePlane(samples, idx, best)) return false;
  }
  const double share = static_cast<double>(count_inliers(best, nullptr)) / n;
  if (inlier_share) *inlier_share = share;
  if (share < min_share) return false;
  plane = best;
  return true;
}

void MaskOutsidePlaneBand(const DisparityPlane& plane, double half_width, int shift, cv::Mat& rho) {
  ParallelRows(rho.rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* r = rho.ptr<float>(y);
      const double base = plane.b * y + plane.c - shift;
      for (int x = 0; x < rho.cols; ++x) {
        if (std::abs(plane.a * x + base) > half_width) r[x] = -2.0f;
      }
    }
  });
}

void ClampToPlaneBand(const DisparityPlane& plane, double half_width, cv::Mat& disparity, cv::Mat good) {
  const float hw = static_cast<float>(half_width);
  ParallelRows(disparity.rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* d = disparity.ptr<float>(y);
      uchar* g = good.empty() ? nullptr : good.ptr<uchar>(y);
      for (int x = 0; x < disparity.cols; ++x) {
        const float p = plane.At(x, y);
        const float c = std::clamp(d[x], p - hw, p + hw);
        if (c != d[x]) {
          d[x] = c;
          if (g) g[x] = 0;
        }
      }
    }
  });
}

}  // namespace fabricqa::stereo
