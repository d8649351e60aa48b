#include "core/stereo/vertical.h"

#include <algorithm>
#include <vector>

#include <opencv2/core.hpp>

#include "core/stereo/fast_math.h"
#include "core/stereo/hot_loop.h"
#include "core/stereo/phase1.h"
#include "core/stereo/warp.h"

namespace fabricqa::stereo {
namespace {

// The vertical offset of one pixel's NCC peak in 2-D. On oblique stripes (a twill) a vertical
// shift of the right view looks like a horizontal one, and a fit along the column alone takes the
// horizontal error in as a vertical offset. So: a quadratic in log NCC (a Gaussian peak, as the
// thesis models it) through the centre, its four axis neighbours and the diagonal ones, the
// peak of that, and the pixel's weight rho_centre * det(H) / (h_xx h_yy): the share of its
// vertical curvature left when the horizontal shift is free (1 for isotropic texture, 0 for
// stripes). num = dy * weight, den = weight at good matches whose band winner is the estimate
// itself (left_n / right_n are then its NCC one column either side) and whose centre is the
// peak; 0 elsewhere. Shifts as NccAtShift's: the right window at (x - sx, y + sy).
FQA_HOT_LOOP void VerticalFit2DRow(const float* __restrict up, const float* __restrict down,
                                   const float* __restrict left_n, const float* __restrict right_n,
                                   const float* __restrict pp, const float* __restrict mm,
                                   const float* __restrict centre,
                                   const int* __restrict best_shift, const uchar* __restrict good,
                                   int w, float* __restrict num, float* __restrict den) {
  constexpr float kFloor = 1e-3f;
  // (& rather than &&, selects rather than branches: the loop runs 8 pixels at a time.)
  for (int x = 0; x < w; ++x) {
    const float c = centre[x];
    const bool peak = (good[x] != 0) & (best_shift[x] == 0) & (c >= up[x]) & (c >= down[x]) &
                      (c >= left_n[x]) & (c >= right_n[x]);
    const float l0 = FastLog(std::max(c, kFloor));
    const float lu = FastLog(std::max(up[x], kFloor)), ld = FastLog(std::max(down[x], kFloor));
    const float lm = FastLog(std::max(left_n[x], kFloor)), lp = FastLog(std::max(right_n[x], kFloor));
    const float lpp = FastLog(std::max(pp[x], kFloor)), lmm = FastLog(std::max(mm[x], kFloor));
    const float gx = 0.5f * (lp - lm), gy = 0.5f * (ld - lu);
    const float hxx = lp - 2.0f * l0 + lm, hyy = ld - 2.0f * l0 + lu;
    // L(1, 1) + L(-1, -1) = 2 l0 + hxx + hyy + 2 hxy (both diagonals: the odd terms cancel; one
    // alone made the denim's estimate worse than the 1-D fit).
    const float hxy = 0.5f * (lpp + lmm - 2.0f * l0 - hxx - hyy);
    const float det = hxx * hyy - hxy * hxy;
    const bool ok = peak & (hxx < -1e-6f) & (hyy < -1e-6f) & (det > 1e-12f);
    const float safe_det = ok ? det : 1.0f;
    const float dy = std::clamp((gx * hxy - gy * hxx) / safe_det, -0.5f, 0.5f);
    const float weight = c * safe_det / (ok ? hxx * hyy : 1.0f);
    num[x] = ok ? dy * weight : 0.0f;
    den[x] = ok ? weight : 0.0f;
  }
}

}  // namespace

// Residual vertical disparity (METHOD.md §6) comes from the calibration: one smooth field over
// the image. Each level adds a quadratic in x and y, fitted by weighted least squares to the
// per-pixel 2-D peak offsets of VerticalFit2DRow. (It was a box average, a quarter of the image
// wide, of 1-D fits one row up and down: on the denim at full resolution that put bands of
// +/- 0.05 mm height error into the surface where the true vertical disparity is 0.)
void UpdateVertical(const cv::Mat& left, const WindowStats& ls, const cv::Mat& warped,
                    const WindowStats& ws, const BandPeakSamples& band, double limit, int window_px,
                    cv::Mat& vertical) {
  const int w = left.cols, h = left.rows;
  cv::Mat up, down, pp, mm, product, box;
  NccAtShift(left, ls, warped, ws, 0, -1, window_px, up, product, box);
  NccAtShift(left, ls, warped, ws, 0, 1, window_px, down, product, box);
  NccAtShift(left, ls, warped, ws, 1, 1, window_px, pp, product, box);
  NccAtShift(left, ls, warped, ws, -1, -1, window_px, mm, product, box);
  product.release();
  box.release();
  // Weighted least squares of the quadratic in u = x / cx - 1, t = y / cy - 1 (scaled to [-1, 1]
  // for conditioning): within a row t is constant, so each row needs only the sums of w u^k
  // (k <= 4) and of w dy u^k (k <= 2); the normal equations are built from those afterwards.
  const double cx = 0.5 * w, cy = 0.5 * h;
  std::vector<cv::Vec<double, 8>> row_sums(h);
  ParallelRows(h, [&](int y0, int y1) {
    std::vector<float> num(w), den(w);
    for (int y = y0; y < y1; ++y) {
      VerticalFit2DRow(up.ptr<float>(y), down.ptr<float>(y), band.rho_minus.ptr<float>(y),
                       band.rho_plus.ptr<float>(y), pp.ptr<float>(y), mm.ptr<float>(y),
                       band.rho_centre.ptr<float>(y), band.best_shift.ptr<int>(y),
                       band.good.ptr<uchar>(y), w, num.data(), den.data());
      double w0 = 0, w1 = 0, w2 = 0, w3 = 0, w4 = 0, n0 = 0, n1 = 0, n2 = 0;
      for (int x = 0; x < w; ++x) {
        const double u = x / cx - 1.0, u2 = u * u, e = den[x], n = num[x];
        w0 += e;
        w1 += e * u;
        w2 += e * u2;
        w3 += e * u2 * u;
        w4 += e * u2 * u2;
        n0 += n;
        n1 += n * u;
        n2 += n * u2;
      }
      row_sums[y] = {w0, w1, w2, w3, w4, n0, n1, n2};
    }
  });
  up.release();
  down.release();
  pp.release();
  mm.release();
  // Basis 1, u, t, u^2, u t, t^2 as (power of u, power of t).
  constexpr int kU[6] = {0, 1, 0, 2, 1, 0}, kT[6] = {0, 0, 1, 0, 1, 2};
  cv::Matx<double, 6, 6> ata = cv::Matx<double, 6, 6>::zeros();
  cv::Vec<double, 6> atb = cv::Vec<double, 6>::all(0.0);
  double weight = 0.0;
  for (int y = 0; y < h; ++y) {
    const cv::Vec<double, 8>& m = row_sums[y];
    if (m[0] <= 0.0) continue;
    const double t = y / cy - 1.0, tp[5] = {1.0, t, t * t, t * t * t, t * t * t * t};
    for (int i = 0; i < 6; ++i) {
      atb[i] += tp[kT[i]] * m[5 + kU[i]];
      for (int j = 0; j < 6; ++j) ata(i, j) += tp[kT[i] + kT[j]] * m[kU[i] + kU[j]];
    }
    weight += m[0];
  }
  if (vertical.empty()) vertical = cv::Mat::zeros(left.size(), CV_32F);
  // A few hundred well-conditioned windows are plenty for 6 coefficients; with fewer (a blank or
  // purely striped view) the estimate stays as it is.
  if (weight < 100.0) return;
  cv::Vec<double, 6> p;
  if (!cv::solve(ata, atb, p, cv::DECOMP_CHOLESKY)) return;
  const float lim = static_cast<float>(limit);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* v = vertical.ptr<float>(y);
      const double t = y / cy - 1.0;
      const double a0 = p[0] + p[2] * t + p[5] * t * t, a1 = p[1] + p[4] * t;
      for (int x = 0; x < w; ++x) {
        const double u = x / cx - 1.0;
        v[x] = std::clamp(v[x] + static_cast<float>(a0 + (a1 + p[3] * u) * u), -lim, lim);
      }
    }
  });
}

double VerticalFieldGain(const cv::Mat& left, const cv::Mat& right, const cv::Mat& disparity,
                         const cv::Mat& vertical, const cv::Mat& good, int window_px) {
  CV_Assert(!vertical.empty() && vertical.size() == left.size() && good.size() == left.size());
  const int h = left.rows, w = left.cols;
  constexpr int kStrips = 4;
  const int strip_h = std::min(h, std::max(16, h / 40)), margin = window_px / 2 + 2;
  double sum_with = 0.0, sum_without = 0.0;
  long count = 0;
  cv::Mat warped, rho[3], product, box;
  for (int k = 0; k < kStrips; ++k) {
    const int y0 = std::clamp(static_cast<int>((k + 0.5) * h / kStrips) - strip_h / 2, 0, h - strip_h);
    const cv::Rect strip(0, y0, w, strip_h);
    const cv::Mat l = left(strip), d = disparity(strip), g = good(strip);
    const WindowStats ls = ComputeWindowStats(l, window_px);
    for (const bool shifted : {true, false}) {
      // The right view's strip at the same rows: a vertical shift of a pixel or two reads rows
      // beyond it only within `margin` of its ends, which are not counted.
      WarpRight(right(strip), d, shifted ? vertical(strip) : cv::Mat(), warped);
      const WindowStats ws = ComputeWindowStats(warped, window_px);
      for (int s = -1; s <= 1; ++s) NccAtShift(l, ls, warped, ws, s, 0, window_px, rho[s + 1], product, box);
      double& sum = shifted ? sum_with : sum_without;
      for (int y = margin; y < strip_h - margin; ++y) {
        const uchar* gy = g.ptr<uchar>(y);
        const float *a = rho[0].ptr<float>(y), *b = rho[1].ptr<float>(y), *c = rho[2].ptr<float>(y);
        for (int x = 0; x < w; ++x) {
          if (!gy[x]) continue;
          // The horizontal peak (the disparity free to follow the vertical shift), capped at 1:
          // the Gaussian's height extrapolates above it on sharp peaks.
          const float peak = b[x] >= a[x] && b[x] >= c[x] ? FitGaussian(a[x], b[x], c[x]).rho0
                                                          : std::max(a[x], c[x]);
          sum += std::min(peak, 1.0f);
          if (shifted) ++count;
        }
      }
    }
  }
  return count > 0 ? (sum_with - sum_without) / static_cast<double>(count) : 0.0;
}

}  // namespace fabricqa::stereo
