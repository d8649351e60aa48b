#include "core/pilling/surface_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fabricqa {

ArealStatistics ComputeArealStatistics(const cv::Mat& leveled_mm) {
  ArealStatistics s;
  double sum = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  long long n = 0;
  for (int r = 0; r < leveled_mm.rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    for (int c = 0; c < leveled_mm.cols; ++c) {
      if (!std::isfinite(p[c])) continue;
      sum += p[c];
      lo = std::min(lo, static_cast<double>(p[c]));
      hi = std::max(hi, static_cast<double>(p[c]));
      ++n;
    }
  }
  if (n == 0) return s;
  s.valid_samples = n;
  s.mean_mm = sum / static_cast<double>(n);
  // Second pass about the mean: central moments without the cancellation of raw sums.
  double m2 = 0, m3 = 0, m4 = 0;
  for (int r = 0; r < leveled_mm.rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    for (int c = 0; c < leveled_mm.cols; ++c) {
      if (!std::isfinite(p[c])) continue;
      const double d = p[c] - s.mean_mm, d2 = d * d;
      m2 += d2;
      m3 += d2 * d;
      m4 += d2 * d2;
    }
  }
  m2 /= static_cast<double>(n);
  m3 /= static_cast<double>(n);
  m4 /= static_cast<double>(n);
  s.Sq_mm = std::sqrt(m2);
  s.Ssk = m2 > 0 ? m3 / (m2 * s.Sq_mm) : 0.0;
  s.Sku = m2 > 0 ? m4 / (m2 * m2) : 0.0;
  s.Sp_mm = hi - s.mean_mm;
  s.Sv_mm = s.mean_mm - lo;
  s.Sz_mm = s.Sp_mm + s.Sv_mm;
  return s;
}

double MaterialRatio(const cv::Mat& leveled_mm, double mean_mm, double c_mm) {
  const double level = mean_mm + c_mm;
  long long above = 0, n = 0;
  for (int r = 0; r < leveled_mm.rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    for (int c = 0; c < leveled_mm.cols; ++c) {
      if (!std::isfinite(p[c])) continue;
      ++n;
      above += p[c] > level ? 1 : 0;
    }
  }
  return n > 0 ? static_cast<double>(above) / static_cast<double>(n) : 0.0;
}

HeightPercentiles ComputeHeightPercentiles(const cv::Mat& leveled_mm, double low_percent,
                                           int max_samples) {
  const std::size_t total = leveled_mm.total();
  const std::size_t stride = std::max<std::size_t>(1, total / static_cast<std::size_t>(std::max(max_samples, 1)));
  std::vector<float> values;
  values.reserve(total / stride + 1);
  std::size_t index = 0;
  for (int r = 0; r < leveled_mm.rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    for (int c = 0; c < leveled_mm.cols; ++c, ++index) {
      if (index % stride == 0 && std::isfinite(p[c])) values.push_back(p[c]);
    }
  }
  HeightPercentiles out;
  if (values.empty()) return out;
  auto at = [&](double percent) {
    const auto k = static_cast<std::ptrdiff_t>(
        std::clamp(percent / 100.0, 0.0, 1.0) * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return static_cast<double>(values[static_cast<std::size_t>(k)]);
  };
  out.median_mm = at(50.0);
  out.low_tail_mm = at(low_percent);
  return out;
}

}  // namespace fabricqa
