#include "core/pilling/yarn_texture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>


namespace fabricqa {
namespace {

// The notch filter's output is the relief times the filter's response to the analysed region,
// which is 1 deep inside and falls towards the edge (about 1/3 of the relief at the edge itself on
// fabricqa-bench-pilling's knit); the fall depends on how far each lattice frequency lies off the
// DFT bins, so no closed-form envelope matches it (dividing by the response to the region's mask
// left +-0.035 mm of a knit's relief in a corner). The gain is measured instead: within
// edge_gain_zone_mm of the edge, the least-squares factor that scales the estimate onto the data,
// sum(z t) / sum(t t) over an edge_gain_window_mm box of samples that are yarn (|z - t| within
// 3 relief RMS: pills and fuzz left out), clamped to [1, edge_gain_max]; full in the outer half
// of the zone, fading to none at its inner end. The gain varies over millimetres, so the sums,
// the box and the distance to the edge are taken on blocks of kBlock x kBlock samples and the
// factor is interpolated bilinearly (full-size buffers cost more in page faults than the work).
void RescaleAtEdge(const cv::Mat& leveled_mm, double spacing_mm, const YarnTextureOptions& options, cv::Mat& relief) {
  if (!(options.edge_gain_window_mm > 0) || !(options.edge_gain_zone_mm > 0)) return;
  constexpr int kBlock = 4;
  const int rows = leveled_mm.rows, cols = leveled_mm.cols;
  double sum2 = 0;
  long long n = 0;
  for (int r = 0; r < rows; r += 3) {
    const float* p = leveled_mm.ptr<float>(r);
    const float* t = relief.ptr<float>(r);
    for (int c = 0; c < cols; c += 3) {
      if (!std::isfinite(p[c])) continue;
      sum2 += static_cast<double>(t[c]) * t[c];
      ++n;
    }
  }
  if (n == 0 || !(sum2 > 0)) return;
  const float yarn_band = static_cast<float>(3.0 * std::sqrt(sum2 / static_cast<double>(n)));
  const int brows = (rows + kBlock - 1) / kBlock, bcols = (cols + kBlock - 1) / kBlock;
  cv::Mat zt(brows, bcols, CV_32F, cv::Scalar(0)), tt(brows, bcols, CV_32F, cv::Scalar(0));
  cv::Mat count(brows, bcols, CV_32S, cv::Scalar(0));
  for (int r = 0; r < rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    const float* t = relief.ptr<float>(r);
    float* a = zt.ptr<float>(r / kBlock);
    float* b = tt.ptr<float>(r / kBlock);
    int* m = count.ptr<int>(r / kBlock);
    for (int c = 0; c < cols; ++c) {
      if (!std::isfinite(p[c])) continue;
      ++m[c / kBlock];
      if (std::abs(p[c] - t[c]) > yarn_band) continue;
      a[c / kBlock] += p[c] * t[c];
      b[c / kBlock] += t[c] * t[c];
    }
  }
  const int k = std::max(3, 2 * static_cast<int>(std::lround(0.5 * options.edge_gain_window_mm / (kBlock * spacing_mm))) + 1);
  cv::boxFilter(zt, zt, -1, {k, k}, {-1, -1}, false, cv::BORDER_CONSTANT);
  cv::boxFilter(tt, tt, -1, {k, k}, {-1, -1}, false, cv::BORDER_CONSTANT);
  // In blocks, to the nearest block outside the region; the image border counts as outside (the
  // DFT's zero pad lies beyond it), hence the one-block frame.
  cv::Mat inside, distance;
  cv::copyMakeBorder(count > 0, inside, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(inside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance = distance(cv::Rect(1, 1, bcols, brows));
  const float zone = static_cast<float>(options.edge_gain_zone_mm / (kBlock * spacing_mm));
  const float max_gain = static_cast<float>(std::max(1.0, options.edge_gain_max));
  cv::Mat factor(brows, bcols, CV_32F, cv::Scalar(1));
  bool any = false;
  for (int r = 0; r < brows; ++r) {
    const float* a = zt.ptr<float>(r);
    const float* b = tt.ptr<float>(r);
    const float* d = distance.ptr<float>(r);
    float* f = factor.ptr<float>(r);
    for (int c = 0; c < bcols; ++c) {
      if (d[c] >= zone || !(b[c] > 0)) continue;
      const float gain = std::clamp(a[c] / b[c], 1.0f, max_gain);
      const float w = d[c] < 0.5f * zone ? 1.f : 2.f * (1.f - d[c] / zone);
      f[c] = 1.f + w * (gain - 1.f);
      any = any || f[c] != 1.f;
    }
  }
  if (!any) return;
  // Bilinear between block centres ((i + 0.5) kBlock - 0.5 in samples), clamped at the border.
  for (int r = 0; r < rows; ++r) {
    const float y = std::clamp((r + 0.5f) / kBlock - 0.5f, 0.f, static_cast<float>(brows - 1));
    const int y0 = std::min(static_cast<int>(y), brows - 2 < 0 ? 0 : brows - 2), y1 = std::min(y0 + 1, brows - 1);
    const float fy = y - y0;
    const float* f0 = factor.ptr<float>(y0);
    const float* f1 = factor.ptr<float>(y1);
    float* t = relief.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      const float x = std::clamp((c + 0.5f) / kBlock - 0.5f, 0.f, static_cast<float>(bcols - 1));
      const int x0 = std::min(static_cast<int>(x), bcols - 2 < 0 ? 0 : bcols - 2), x1 = std::min(x0 + 1, bcols - 1);
      const float a = f0[x0], b = f0[x1], e = f1[x0], g = f1[x1];
      if (a == 1.f && b == 1.f && e == 1.f && g == 1.f) continue;
      const float fx = x - x0;
      t[c] *= (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * e + fx * g);
    }
  }
}

}  // namespace

YarnTexture EstimateYarnTexture(const cv::Mat& leveled_mm, double spacing_mm, const YarnTextureOptions& options) {
  YarnTexture out;
  const int rows = cv::getOptimalDFTSize(leveled_mm.rows), cols = cv::getOptimalDFTSize(leveled_mm.cols);
  cv::Mat filled(rows, cols, CV_32F, cv::Scalar(0));
  for (int r = 0; r < leveled_mm.rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    float* f = filled.ptr<float>(r);
    for (int c = 0; c < leveled_mm.cols; ++c) f[c] = std::isfinite(p[c]) ? p[c] : 0.f;  // leveled: mean ~0
  }
  cv::Mat spectrum;
  cv::dft(filled, spectrum, cv::DFT_COMPLEX_OUTPUT);
  // The input is real, so the spectrum is conjugate-symmetric: peaks are searched in the half
  // c <= cols / 2 and mirrored. Power against the local mean power (a box of 31 x 31 bins) rather
  // than log magnitudes: no transcendental per bin, and one peak raises its own background by
  // only 1/961 of its power.
  const int half_cols = cols / 2 + 1;
  cv::Mat power(rows, half_cols, CV_32F);
  for (int r = 0; r < rows; ++r) {
    const cv::Vec2f* f = spectrum.ptr<cv::Vec2f>(r);
    float* pw = power.ptr<float>(r);
    for (int c = 0; c < half_cols; ++c) pw[c] = f[c][0] * f[c][0] + f[c][1] * f[c][1];
  }
  cv::Mat background;
  cv::blur(power, background, {31, 31}, {-1, -1}, cv::BORDER_REFLECT);
  const float ratio2 = static_cast<float>(options.peak_ratio * options.peak_ratio);
  const double min_freq2 = 1.0 / (options.max_period_mm * options.max_period_mm);  // (cycles / mm)^2

  struct Peak {
    int r, c;
    float excess;
    double freq;
  };
  std::vector<Peak> peaks;
  std::vector<double> fx2(static_cast<std::size_t>(half_cols));
  for (int c = 0; c < half_cols; ++c) {
    const double fx = c / (cols * spacing_mm);
    fx2[static_cast<std::size_t>(c)] = fx * fx;
  }
  for (int r = 0; r < rows; ++r) {
    const double fy = (r <= rows / 2 ? r : r - rows) / (rows * spacing_mm);
    const float* pw = power.ptr<float>(r);
    const float* bg = background.ptr<float>(r);
    for (int c = 0; c < half_cols; ++c) {
      if (pw[c] < ratio2 * bg[c]) continue;
      const double f2 = fx2[static_cast<std::size_t>(c)] + fy * fy;
      if (f2 < min_freq2) continue;
      bool is_max = true;
      for (int dr = -1; dr <= 1 && is_max; ++dr) {
        const float* pp = power.ptr<float>((r + dr + rows) % rows);
        for (int dc = -1; dc <= 1; ++dc) {
          const int cc = c + dc;
          if ((dr || dc) && cc >= 0 && cc < half_cols && pp[cc] > pw[c]) {
            is_max = false;
            break;
          }
        }
      }
      if (is_max) peaks.push_back({r, c, pw[c] / std::max(bg[c], 1e-30f), std::sqrt(f2)});
    }
  }
  if (peaks.empty()) return out;
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.excess > b.excess; });
  if (static_cast<int>(peaks.size()) > options.max_peaks) peaks.resize(static_cast<std::size_t>(options.max_peaks));
  out.peaks = static_cast<int>(peaks.size());
  out.dominant_period_mm = 1.0 / peaks.front().freq;

  // Keep the peaks' neighbourhoods (and their conjugate bins) and zero the rest of the spectrum
  // in place: the bins are saved, the spectrum cleared and the bins written back, which needs no
  // second full-size spectrum or mask (each fresh 2000 x 1400 buffer costs page faults).
  std::vector<std::pair<int, cv::Vec2f>> kept_bins;
  const int rad = options.notch_radius_bins;
  kept_bins.reserve(peaks.size() * static_cast<std::size_t>((2 * rad + 1) * (2 * rad + 1)) * 2);
  for (const Peak& p : peaks) {
    for (int dr = -rad; dr <= rad; ++dr) {
      for (int dc = -rad; dc <= rad; ++dc) {
        if (dr * dr + dc * dc > rad * rad) continue;
        const int r = (p.r + dr + rows) % rows, c = (p.c + dc + cols) % cols;
        const int rc = (rows - r) % rows, cc = (cols - c) % cols;  // the conjugate bin
        kept_bins.emplace_back(r * cols + c, spectrum.at<cv::Vec2f>(r, c));
        kept_bins.emplace_back(rc * cols + cc, spectrum.at<cv::Vec2f>(rc, cc));
      }
    }
  }
  spectrum.setTo(cv::Scalar::all(0));
  for (const auto& [index, value] : kept_bins) spectrum.at<cv::Vec2f>(index / cols, index % cols) = value;
  cv::Mat relief;
  cv::idft(spectrum, relief, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  RescaleAtEdge(leveled_mm, spacing_mm, options, relief);
  // A view, not a copy: callers read it row by row.
  out.relief_mm = relief(cv::Rect(0, 0, leveled_mm.cols, leveled_mm.rows));
  // NaN outside the analysed region; RMS and crest height (crest_percentile) from an even
  // subsample, which is plenty for a periodic signal.
  double sum2 = 0;
  long long n = 0;
  std::vector<float> sample;
  const std::size_t stride = std::max<std::size_t>(1, leveled_mm.total() / 200000);
  std::size_t index = 0;
  for (int r = 0; r < leveled_mm.rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    float* t = out.relief_mm.ptr<float>(r);
    for (int c = 0; c < leveled_mm.cols; ++c, ++index) {
      if (!std::isfinite(p[c])) {
        t[c] = std::numeric_limits<float>::quiet_NaN();
      } else {
        sum2 += static_cast<double>(t[c]) * t[c];
        ++n;
        if (index % stride == 0) sample.push_back(t[c]);
      }
    }
  }
  out.rms_mm = n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : 0.0;
  if (!sample.empty()) {
    const double q = 0.01 * options.crest_percentile;
    const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(sample.size() - 1));
    std::nth_element(sample.begin(), sample.begin() + k, sample.end());
    out.upper_extent_mm = sample[static_cast<std::size_t>(k)];
  }
  return out;
}

}  // namespace fabricqa
