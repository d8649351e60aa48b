#include "core/stereo/warp.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

inline void CubicWeights(float t, float* w) {
  const float t2 = t * t, t3 = t2 * t;
  w[0] = 0.5f * (-t3 + 2.0f * t2 - t);
  w[1] = 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f);
  w[2] = 0.5f * (-3.0f * t3 + 4.0f * t2 + t);
  w[3] = 0.5f * (t3 - t2);
}

inline float Row4(const float* row, int w, int i0, const float* wx) {
  if (i0 >= 1 && i0 + 2 < w) {
    return wx[0] * row[i0 - 1] + wx[1] * row[i0] + wx[2] * row[i0 + 1] + wx[3] * row[i0 + 2];
  }
  float s = 0.0f;
  for (int k = 0; k < 4; ++k) s += wx[k] * row[std::clamp(i0 - 1 + k, 0, w - 1)];
  return s;
}

}  // namespace

void WarpRightRow(const cv::Mat& right, const float* d, const cv::Mat& vertical, int y, float* o) {
  const int w = right.cols, h = right.rows;
  const bool has_v = !vertical.empty();
  const float* v = has_v ? vertical.ptr<float>(y) : nullptr;
  const float* row = right.ptr<float>(y);
  for (int x = 0; x < w; ++x) {
    const float xs = std::clamp(static_cast<float>(x) - d[x], -2.0f, static_cast<float>(w + 1));
    const float fx = std::floor(xs);
    float wx[4];
    CubicWeights(xs - fx, wx);
    const int i0 = static_cast<int>(fx);
    if (!has_v || v[x] == 0.0f) {
      o[x] = Row4(row, w, i0, wx);
      continue;
    }
    const float ys = std::clamp(static_cast<float>(y) + v[x], 0.0f, static_cast<float>(h - 1));
    const float fy = std::floor(ys);
    float wy[4];
    CubicWeights(ys - fy, wy);
    const int j0 = static_cast<int>(fy);
    float s = 0.0f;
    for (int k = 0; k < 4; ++k) {
      s += wy[k] * Row4(right.ptr<float>(std::clamp(j0 - 1 + k, 0, h - 1)), w, i0, wx);
    }
    o[x] = s;
  }
}

void WarpRight(const cv::Mat& right, const cv::Mat& disparity, const cv::Mat& vertical,
               cv::Mat& out) {
  CV_Assert(right.type() == CV_32F && disparity.type() == CV_32F &&
            disparity.size() == right.size());
  out.create(right.size(), CV_32F);
  ParallelRows(right.rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) WarpRightRow(right, disparity.ptr<float>(y), vertical, y, out.ptr<float>(y));
  });
}

}  // namespace fabricqa::stereo
