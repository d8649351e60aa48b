#include "core/stereo/phase1.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace fabricqa::stereo {

float SubpixelOffset(SubpixelMethod method, float rm, float r0, float rp) {
  switch (method) {
    case SubpixelMethod::kInteger: return 0.0f;
    case SubpixelMethod::kParabola: {
      const float cm = (1 - rm) * (1 - rm), c0 = (1 - r0) * (1 - r0), cp = (1 - rp) * (1 - rp);
      const float den = cm - 2.0f * c0 + cp;
      if (!(den > 1e-9f)) return 0.0f;
      return std::clamp(0.5f * (cm - cp) / den, -0.5f, 0.5f);
    }
    case SubpixelMethod::kGaussian:
    case SubpixelMethod::kProposed: return FitGaussian(rm, r0, rp).offset;
  }
  return 0.0f;
}

Phase1Result MatchFullRange(const cv::Mat& left, const WindowStats& ls, const cv::Mat& right,
                            int d_lo, int d_hi, const MatchOptions& opt, SubpixelMethod method,
                            const DisparityPlane* prior, double prior_half_width) {
  const int w = left.cols, h = left.rows;
  const WindowStats rs = ComputeWindowStats(right, opt.window_px);
  ShiftTracker track;
  track.Reset(left.size());
  // Right-view winner for the left-right check: for each right pixel the disparity whose left
  // partner correlates best.
  cv::Mat right_best(left.size(), CV_32F, cv::Scalar(-2.0f));
  cv::Mat right_d(left.size(), CV_32S, cv::Scalar(d_lo));
  cv::Mat rho, product, box;
  for (int d = d_lo; d <= d_hi; ++d) {
    NccAtShift(left, ls, right, rs, d, 0, opt.window_px, rho, product, box);
    if (prior) MaskOutsidePlaneBand(*prior, prior_half_width, d, rho);
    track.Add(d, rho);
    const int x0 = std::clamp(d, 0, w), x1 = std::clamp(w + d, 0, w);
    ParallelRows(h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        const float* r = rho.ptr<float>(y);
        float* rb = right_best.ptr<float>(y);
        int* rd = right_d.ptr<int>(y);
        for (int x = x0; x < x1; ++x) {
          if (r[x] > rb[x - d]) {
            rb[x - d] = r[x];
            rd[x - d] = d;
          }
        }
      }
    });
  }
  rho.release();
  product.release();
  box.release();

  Phase1Result out;
  out.disparity.create(left.size(), CV_32F);
  out.good.create(left.size(), CV_8U);
  out.lr_ok.create(left.size(), CV_8U);
  out.model.mu.create(left.size(), CV_32F);
  out.model.inv_k.create(left.size(), CV_32F);
  out.model.rho0.create(left.size(), CV_32F);
  out.best_rho = track.best_rho;
  const float sigma_t = static_cast<float>(opt.sigma_t), rho_t = static_cast<float>(opt.rho_t);
  const float lr_tol = static_cast<float>(opt.lr_tolerance_px);
  std::vector<long long> row_good(h, 0);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int* bs = track.best_shift.ptr<int>(y);
      const float* br = track.best_rho.ptr<float>(y);
      const float* rb = track.rho_before.ptr<float>(y);
      const float* ra = track.rho_after.ptr<float>(y);
      const float* sd = ls.std.ptr<float>(y);
      const int* rd = right_d.ptr<int>(y);
      float* disp = out.disparity.ptr<float>(y);
      uchar* good = out.good.ptr<uchar>(y);
      uchar* lr = out.lr_ok.ptr<uchar>(y);
      float* mu = out.model.mu.ptr<float>(y);
      float* ik = out.model.inv_k.ptr<float>(y);
      float* r0 = out.model.rho0.ptr<float>(y);
      for (int x = 0; x < w; ++x) {
        const int d = bs[x];
        const int xr = x - d;
        const bool lr_pass = xr >= 0 && xr < w && std::abs(rd[xr] - d) <= lr_tol;
        lr[x] = lr_pass ? 255 : 0;
        const bool ok = lr_pass && sd[x] > sigma_t && br[x] > rho_t && d > d_lo && d < d_hi &&
                        rb[x] > -2.0f && ra[x] > -2.0f;
        good[x] = ok ? 255 : 0;
        if (ok) {
          const PeakFit fit = FitGaussian(rb[x], br[x], ra[x]);
          disp[x] = static_cast<float>(d) + SubpixelOffset(method, rb[x], br[x], ra[x]);
          mu[x] = static_cast<float>(d) + fit.offset;
          ik[x] = std::clamp(fit.inv_k, 0.02f, 4.0f);
          r0[x] = fit.rho0;
          ++row_good[y];
        } else {
          disp[x] = static_cast<float>(d);
          mu[x] = 0.0f;
          ik[x] = 1.0f;
          r0[x] = 0.0f;
        }
      }
    }
  });
  long long total = 0;
  for (long long g : row_good) total += g;
  out.good_fraction = static_cast<double>(total) / (static_cast<double>(w) * h);
  return out;
}

bool FillScanlines(cv::Mat& disparity, const cv::Mat& good) {
  const int w = disparity.cols, h = disparity.rows;
  std::vector<char> row_has(h, 0);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* d = disparity.ptr<float>(y);
      const uchar* g = good.ptr<uchar>(y);
      int prev = -1;
      for (int x = 0; x < w; ++x) {
        if (!g[x]) continue;
        if (prev < 0) {
          for (int i = 0; i < x; ++i) d[i] = d[x];
        } else if (x - prev > 1) {
          const float a = d[prev], b = d[x];
          const float inv = 1.0f / static_cast<float>(x - prev);
          for (int i = prev + 1; i < x; ++i) d[i] = a + (b - a) * static_cast<float>(i - prev) * inv;
        }
        prev = x;
      }
      if (prev >= 0) {
        for (int i = prev + 1; i < w; ++i) d[i] = d[prev];
        row_has[y] = 1;
      }
    }
  });
  int nearest = -1;
  for (int y = 0; y < h; ++y) {
    if (row_has[y]) {
      nearest = y;
      break;
    }
  }
  if (nearest < 0) return false;
  // Rows without a good match copy the nearest row that has one (above wins ties).
  std::vector<int> source(h, -1);
  int last = -1;
  for (int y = 0; y < h; ++y) {
    if (row_has[y]) last = y;
    source[y] = last;
  }
  int next = -1;
  for (int y = h - 1; y >= 0; --y) {
    if (row_has[y]) {
      next = y;
      continue;
    }
    const int up = source[y];
    int pick = up;
    if (up < 0 || (next >= 0 && next - y < y - up)) pick = next;
    disparity.row(pick).copyTo(disparity.row(y));
  }
  return true;
}

void MedianFilterFloat(cv::Mat& disparity, int size) {
  if (size <= 1) return;
  double lo = 0, hi = 0;
  cv::minMaxLoc(disparity, &lo, &hi);
  if (hi - lo < 1e-9) return;
  // medianBlur supports windows above 5 x 5 for 8-bit data only: code the map's range in 255
  // steps (at the coarsest level a step is a few hundredths of a pixel, and the refinement that
  // follows works in float anyway).
  const double scale = 255.0 / (hi - lo);
  cv::Mat q;
  disparity.convertTo(q, CV_8U, scale, -lo * scale);
  cv::Mat m;
  cv::medianBlur(q, m, size);
  m.convertTo(disparity, CV_32F, 1.0 / scale, lo);
}

}  // namespace fabricqa::stereo
