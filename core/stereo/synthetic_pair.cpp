#include "core/stereo/synthetic_pair.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

inline void BsplineWeights(float t, float* w) {
  const float s = 1.0f - t;
  w[0] = s * s * s / 6.0f;
  w[1] = (3.0f * t * t * t - 6.0f * t * t + 4.0f) / 6.0f;
  w[2] = (-3.0f * t * t * t + 3.0f * t * t + 3.0f * t + 1.0f) / 6.0f;
  w[3] = t * t * t / 6.0f;
}

// Texture value at continuous (x, y) in image coordinates; coefficients carry a margin.
float Texture(const cv::Mat& c, int margin, double x, double y) {
  const double cx = x + margin, cy = y + margin;
  const int ix = static_cast<int>(std::floor(cx)), iy = static_cast<int>(std::floor(cy));
  float wx[4], wy[4];
  BsplineWeights(static_cast<float>(cx - ix), wx);
  BsplineWeights(static_cast<float>(cy - iy), wy);
  float s = 0.0f;
  for (int j = 0; j < 4; ++j) {
    const float* row = c.ptr<float>(std::clamp(iy - 1 + j, 0, c.rows - 1));
    float r = 0.0f;
    for (int i = 0; i < 4; ++i) r += wx[i] * row[std::clamp(ix - 1 + i, 0, c.cols - 1)];
    s += wy[j] * r;
  }
  return s;
}

}  // namespace

SyntheticPair MakeSlantedPlanePair(const SyntheticPlaneSpec& spec) {
  const int w = spec.size.width, h = spec.size.height;
  const double max_d = std::abs(spec.d0) + std::abs(spec.dx) * w + std::abs(spec.dy) * h;
  const int margin = static_cast<int>(std::ceil(max_d / std::max(1e-3, 1.0 - std::abs(spec.dx)))) +
                     static_cast<int>(std::ceil(std::abs(spec.vertical_px))) + 8;
  cv::RNG rng(spec.seed);
  cv::Mat coeff(h + 2 * margin, w + 2 * margin, CV_32F);
  // B-spline smoothing lowers the std of white control values by ~0.5; compensate.
  rng.fill(coeff, cv::RNG::NORMAL, 0.0, spec.contrast / 0.5);
  SyntheticPair pair;
  pair.disparity.create(spec.size, CV_32F);
  cv::Mat lf(spec.size, CV_32F), rf(spec.size, CV_32F);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* l = lf.ptr<float>(y);
      float* r = rf.ptr<float>(y);
      float* d = pair.disparity.ptr<float>(y);
      for (int x = 0; x < w; ++x) {
        d[x] = static_cast<float>(spec.d0 + spec.dx * x + spec.dy * y);
        l[x] = Texture(coeff, margin, x, y);
        // Right pixel (xr, yr) shows the left point x with x - d(x, y) = xr, y = yr - v.
        const double yl = y - spec.vertical_px;
        const double xl = (x + spec.d0 + spec.dy * yl) / (1.0 - spec.dx);
        r[x] = Texture(coeff, margin, xl, yl);
      }
    }
  });
  cv::Mat nl(spec.size, CV_32F), nr(spec.size, CV_32F);
  rng.fill(nl, cv::RNG::NORMAL, 0.0, spec.noise);
  rng.fill(nr, cv::RNG::NORMAL, 0.0, spec.noise);
  cv::Mat(lf + nl + 128.0f).convertTo(pair.left, CV_8U);
  cv::Mat(rf + nr + 128.0f).convertTo(pair.right, CV_8U);
  return pair;
}

}  // namespace fabricqa::stereo
