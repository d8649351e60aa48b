#include "core/stereo/weighted_median.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

// The first value (in ascending order) at which the cumulative weight reaches `half`: a
// quickselect on the values that keeps the weight below the pivot (expected linear time; a full
// sort of each window was 2-3x slower).
float WeightedMedianOf(std::vector<std::pair<float, float>>& votes, float half) {
  auto lo = votes.begin(), hi = votes.end();
  float below = 0.0f;  // weight of the votes left of `lo`
  while (hi - lo > 1) {
    const auto mid = lo + (hi - lo) / 2;
    std::nth_element(lo, mid, hi, [](const auto& a, const auto& b) { return a.first < b.first; });
    float left = 0.0f;
    for (auto it = lo; it != mid; ++it) left += it->second;
    if (below + left >= half) {
      hi = mid;
    } else if (below + left + mid->second >= half) {
      return mid->first;
    } else {
      below += left + mid->second;
      lo = mid + 1;
    }
  }
  return lo->first;
}

}  // namespace

void WeightedMedianFilter(const cv::Mat& guide, const cv::Mat& disparity, const cv::Mat& where,
                          const WeightedMedianParams& params, cv::Mat& out) {
  CV_Assert((guide.type() == CV_32F || guide.type() == CV_32FC3) && disparity.type() == CV_32F &&
            guide.size() == disparity.size());
  const int cn = guide.channels();
  CV_Assert(where.empty() || (where.type() == CV_8U && where.size() == disparity.size()));
  CV_Assert(params.radius_px >= 0 && params.sigma_grey > 0.0f && params.sigma_space_px > 0.0f);
  const int w = disparity.cols, h = disparity.rows, r = params.radius_px;
  // Grey weights by integer difference (the guide is on the 0..255 scale), spatial by offset.
  std::vector<float> grey_w(512);
  for (int i = 0; i < 512; ++i) {
    const float d = static_cast<float>(i);
    grey_w[i] = std::exp(-d * d / (2.0f * params.sigma_grey * params.sigma_grey));
  }
  const int side = 2 * r + 1;
  std::vector<float> space_w(static_cast<size_t>(side) * side);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      space_w[(dy + r) * side + dx + r] = std::exp(-static_cast<float>(dx * dx + dy * dy) /
                                                   (2.0f * params.sigma_space_px * params.sigma_space_px));
    }
  }
  cv::Mat result = disparity.clone();
  ParallelRows(h, [&](int y0, int y1) {
    std::vector<std::pair<float, float>> votes;  // (disparity, weight)
    votes.reserve(space_w.size());
    for (int y = y0; y < y1; ++y) {
      const float* g = guide.ptr<float>(y);  // cn floats a pixel
      const uchar* m = where.empty() ? nullptr : where.ptr<uchar>(y);
      float* o = result.ptr<float>(y);
      for (int x = 0; x < w; ++x) {
        if (m && !m[x]) continue;
        votes.clear();
        float total = 0.0f;
        for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy) {
          const float* gr = guide.ptr<float>(yy);
          const float* dr = disparity.ptr<float>(yy);
          const float* sw = space_w.data() + (yy - y + r) * side + r - x;
          for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx) {
            if (!std::isfinite(dr[xx])) continue;
            // Grey difference, or the mean of the channels' differences.
            float dg = std::abs(gr[cn * xx] - g[cn * x]);
            if (cn == 3) {
              dg = (dg + std::abs(gr[3 * xx + 1] - g[3 * x + 1]) +
                    std::abs(gr[3 * xx + 2] - g[3 * x + 2])) / 3.0f;
            }
            const int diff = std::min(511, static_cast<int>(dg + 0.5f));
            const float wt = grey_w[diff] * sw[xx];
            votes.emplace_back(dr[xx], wt);
            total += wt;
          }
        }
        if (votes.empty()) continue;
        o[x] = WeightedMedianOf(votes, 0.5f * total);
      }
    }
  });
  out = result;
}

}  // namespace fabricqa::stereo
