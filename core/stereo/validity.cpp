#include "core/stereo/validity.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>

#include "core/stereo/fast_math.h"
#include "core/stereo/hot_loop.h"
#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// counts[x] += sign * (good[x] != 0).
FQA_HOT_LOOP void AddRow(const std::uint8_t* __restrict good, int w, std::int16_t sign,
                         std::int16_t* __restrict counts) {
  for (int x = 0; x < w; ++x) counts[x] = static_cast<std::int16_t>(counts[x] + (good[x] != 0 ? sign : 0));
}

// out[x] = sum of padded[x .. x + k - 1] (padded: w + k - 1 column counts, zeros outside).
FQA_HOT_LOOP void WindowCounts(const std::int16_t* __restrict padded, int w, int k,
                               std::int16_t* __restrict out) {
  for (int x = 0; x < w; ++x) out[x] = padded[x];
  for (int t = 1; t < k; ++t) {
    const std::int16_t* p = padded + t;
    for (int x = 0; x < w; ++x) out[x] = static_cast<std::int16_t>(out[x] + p[x]);
  }
}

// The rule of one row; returns its valid count. The support share is cv::boxFilter's
// (normalized, BORDER_CONSTANT) value: the count in double times 1 / area, rounded to float.
FQA_HOT_LOOP int ValidityRow(float* __restrict d, float* __restrict c,
                             const std::uint8_t* __restrict g, const std::int16_t* __restrict count,
                             const float* __restrict mu, const float* __restrict ik,
                             const float* __restrict r0, const std::uint8_t* __restrict refuted,
                             int w, double inv_area, float range_lo, float range_hi) {
  int valid_count = 0;
  const float x_max = static_cast<float>(w - 1);
  for (int x = 0; x < w; ++x) {
    const float dv = d[x];
    const float xr = static_cast<float>(x) - dv;
    // Outside the searched range (give or take the sub-pixel margin) the estimate is an
    // extrapolation of the smoothing, not a measurement.
    const bool valid = (std::abs(dv) <= FLT_MAX) & (count[x] > 0) & (xr >= 0.0f) & (xr <= x_max) &
                       (dv >= range_lo) & (dv <= range_hi) & (refuted[x] == 0);
    const float e = dv - mu[x];
    const float at_match = std::clamp(r0[x] * FastExp(-e * e * ik[x]), 0.0f, 1.0f);
    // Interpolated or smoothed: as trustworthy as the share of good matches around it.
    const float share = static_cast<float>(static_cast<double>(count[x]) * inv_area);
    const float smoothed = std::clamp(0.5f * share, 0.0f, 0.5f);
    const float conf = g[x] != 0 ? at_match : smoothed;
    c[x] = valid ? conf : 0.0f;
    d[x] = valid ? dv : kInf;
    valid_count += valid;
  }
  return valid_count;
}

// Range of the finite values of a validated row (+inf marks the invalid), in 8 lanes so it
// vectorizes without reassociating a float reduction.
void RowRange(const float* d, int w, float& lo, float& hi) {
  float mn[8], mx[8];
  for (int j = 0; j < 8; ++j) {
    mn[j] = kInf;
    mx[j] = -kInf;
  }
  int x = 0;
  for (; x + 8 <= w; x += 8) {
    for (int j = 0; j < 8; ++j) {
      const float v = d[x + j];
      mn[j] = v < mn[j] ? v : mn[j];
      mx[j] = (v != kInf && v > mx[j]) ? v : mx[j];
    }
  }
  for (; x < w; ++x) {
    const float v = d[x];
    mn[0] = v < mn[0] ? v : mn[0];
    mx[0] = (v != kInf && v > mx[0]) ? v : mx[0];
  }
  for (int j = 0; j < 8; ++j) {
    lo = std::min(lo, mn[j]);
    hi = std::max(hi, mx[j]);
  }
}

}  // namespace

ValiditySummary ValidateDisparity(cv::Mat& disparity, const cv::Mat& good, const PeakModel& model,
                                  const cv::Mat& refuted, int support_radius_px, float range_lo,
                                  float range_hi, cv::Mat& confidence) {
  CV_Assert(disparity.type() == CV_32F && good.type() == CV_8U && good.size() == disparity.size());
  const int w = disparity.cols, h = disparity.rows, r = support_radius_px, k = 2 * r + 1;
  CV_Assert(r >= 0 && k * k <= std::numeric_limits<std::int16_t>::max());
  const double inv_area = 1.0 / (static_cast<double>(k) * k);
  confidence.create(disparity.size(), CV_32F);
  std::vector<long long> row_valid(h, 0);
  std::vector<float> row_min(h, kInf), row_max(h, -kInf);
  ParallelRows(h, [&](int y0, int y1) {
    // Column counts of the good matches in rows y - r .. y + r, and the window counts.
    std::vector<std::int16_t> padded(static_cast<size_t>(w) + k - 1, 0), count(w);
    std::int16_t* column = padded.data() + r;
    for (int j = std::max(0, y0 - r); j <= std::min(h - 1, y0 + r); ++j) {
      AddRow(good.ptr<uchar>(j), w, 1, column);
    }
    const std::vector<std::uint8_t> none(refuted.empty() ? w : 0, 0);
    for (int y = y0; y < y1; ++y) {
      if (y > y0) {
        if (y + r < h) AddRow(good.ptr<uchar>(y + r), w, 1, column);
        if (y - r - 1 >= 0) AddRow(good.ptr<uchar>(y - r - 1), w, -1, column);
      }
      WindowCounts(padded.data(), w, k, count.data());
      float* d = disparity.ptr<float>(y);
      row_valid[y] = ValidityRow(d, confidence.ptr<float>(y), good.ptr<uchar>(y), count.data(),
                                 model.mu.ptr<float>(y), model.inv_k.ptr<float>(y),
                                 model.rho0.ptr<float>(y),
                                 refuted.empty() ? none.data() : refuted.ptr<uchar>(y), w,
                                 inv_area, range_lo, range_hi);
      RowRange(d, w, row_min[y], row_max[y]);
    }
  });
  ValiditySummary out;
  float lo = kInf, hi = -kInf;
  for (int y = 0; y < h; ++y) {
    out.valid += row_valid[y];
    lo = std::min(lo, row_min[y]);
    hi = std::max(hi, row_max[y]);
  }
  out.min = out.valid ? lo : 0.0f;
  out.max = out.valid ? hi : 0.0f;
  return out;
}

}  // namespace fabricqa::stereo
