#include "core/pilling/yarn_texture.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/pilling/surface_statistics.h"

namespace fabricqa {

YarnTexture EstimateYarnTexture(const cv::Mat& leveled_mm, double spacing_mm, const YarnTextureOptions& options) {
  YarnTexture out;
  const HeightPercentiles pct = ComputeHeightPercentiles(leveled_mm, 50.0);
  const int rows = cv::getOptimalDFTSize(leveled_mm.rows), cols = cv::getOptimalDFTSize(leveled_mm.cols);
  cv::Mat filled(rows, cols, CV_32F, cv::Scalar(0));
  for (int r = 0; r < leveled_mm.rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    float* f = filled.ptr<float>(r);
    for (int c = 0; c < leveled_mm.cols; ++c) f[c] = std::isfinite(p[c]) ? p[c] - static_cast<float>(pct.median_mm) : 0.f;
  }
  cv::Mat spectrum;
  cv::dft(filled, spectrum, cv::DFT_COMPLEX_OUTPUT);
  cv::Mat planes[2];
  cv::split(spectrum, planes);
  cv::Mat log_mag;
  cv::magnitude(planes[0], planes[1], log_mag);
  log_mag += 1e-12f;
  cv::log(log_mag, log_mag);
  // Local background of the log spectrum: peaks are a few bins wide, the background varies slowly.
  cv::Mat background;
  cv::blur(log_mag, background, {31, 31}, {-1, -1}, cv::BORDER_REFLECT);
  const float threshold = static_cast<float>(std::log(options.peak_ratio));
  const double min_freq = 1.0 / options.max_period_mm;  // cycles per mm

  struct Peak {
    int r, c;
    float excess;
    double freq;
  };
  std::vector<Peak> peaks;
  for (int r = 0; r < rows; ++r) {
    const double fy = (r <= rows / 2 ? r : r - rows) / (rows * spacing_mm);
    const float* m = log_mag.ptr<float>(r);
    const float* b = background.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      const double fx = (c <= cols / 2 ? c : c - cols) / (cols * spacing_mm);
      const double f = std::sqrt(fx * fx + fy * fy);
      if (f < min_freq) continue;
      const float excess = m[c] - b[c];
      if (excess < threshold) continue;
      bool is_max = true;
      for (int dr = -1; dr <= 1 && is_max; ++dr) {
        const float* mm = log_mag.ptr<float>((r + dr + rows) % rows);
        for (int dc = -1; dc <= 1; ++dc) {
          if ((dr || dc) && mm[(c + dc + cols) % cols] > m[c]) {
            is_max = false;
            break;
          }
        }
      }
      if (is_max) peaks.push_back({r, c, excess, f});
    }
  }
  if (peaks.empty()) return out;
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.excess > b.excess; });
  if (static_cast<int>(peaks.size()) > options.max_peaks) peaks.resize(static_cast<std::size_t>(options.max_peaks));
  out.peaks = static_cast<int>(peaks.size());
  out.dominant_period_mm = 1.0 / peaks.front().freq;

  cv::Mat mask(rows, cols, CV_8U, cv::Scalar(0));
  const int rad = options.notch_radius_bins;
  for (const Peak& p : peaks) {
    for (int dr = -rad; dr <= rad; ++dr) {
      for (int dc = -rad; dc <= rad; ++dc) {
        if (dr * dr + dc * dc > rad * rad) continue;
        mask.at<uchar>((p.r + dr + rows) % rows, (p.c + dc + cols) % cols) = 1;
      }
    }
  }
  cv::Mat kept(spectrum.size(), spectrum.type(), cv::Scalar::all(0));
  spectrum.copyTo(kept, mask);
  cv::Mat relief;
  cv::idft(kept, relief, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
  out.relief_mm = relief(cv::Rect(0, 0, leveled_mm.cols, leveled_mm.rows)).clone();
  double sum2 = 0;
  long long n = 0;
  for (int r = 0; r < leveled_mm.rows; ++r) {
    const float* p = leveled_mm.ptr<float>(r);
    float* t = out.relief_mm.ptr<float>(r);
    for (int c = 0; c < leveled_mm.cols; ++c) {
      if (!std::isfinite(p[c])) {
        t[c] = std::numeric_limits<float>::quiet_NaN();
      } else {
        sum2 += static_cast<double>(t[c]) * t[c];
        ++n;
      }
    }
  }
  out.rms_mm = n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : 0.0;
  out.upper_extent_mm = -ComputeHeightPercentiles(-out.relief_mm, 0.5).low_tail_mm;
  return out;
}

}  // namespace fabricqa
