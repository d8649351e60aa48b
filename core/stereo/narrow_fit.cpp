#include "core/stereo/narrow_fit.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "core/stereo/phase1.h"

namespace fabricqa::stereo {

NarrowFitResult NarrowFit(const cv::Mat& left, const WindowStats& ls, const cv::Mat& warped,
                          const cv::Mat& d_up, const cv::Mat& lr_ok, const MatchOptions& opt) {
  const int w = left.cols, h = left.rows;
  const WindowStats ws = ComputeWindowStats(warped, opt.window_px);
  cv::Mat rho[3], product, box;
  for (int k = 0; k < 3; ++k) NccAtShift(left, ls, warped, ws, k - 1, 0, opt.window_px, rho[k], product, box);
  product.release();
  box.release();
  NarrowFitResult out;
  out.rho_centre = rho[1];
  out.disparity.create(left.size(), CV_32F);
  out.good.create(left.size(), CV_8U);
  out.model.mu = out.disparity;  // the model's centre is the estimate itself
  out.model.inv_k.create(left.size(), CV_32F);
  out.model.rho0.create(left.size(), CV_32F);
  const float sigma_t = static_cast<float>(opt.sigma_t), rho_t = static_cast<float>(opt.rho_t);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* rm = rho[0].ptr<float>(y);
      const float* rc = rho[1].ptr<float>(y);
      const float* rp = rho[2].ptr<float>(y);
      const float* sd = ls.std.ptr<float>(y);
      const uchar* lr = lr_ok.ptr<uchar>(y);
      const float* du = d_up.ptr<float>(y);
      float* d = out.disparity.ptr<float>(y);
      uchar* good = out.good.ptr<uchar>(y);
      float* ik = out.model.inv_k.ptr<float>(y);
      float* r0 = out.model.rho0.ptr<float>(y);
      for (int x = 0; x < w; ++x) {
        // Shift k of the resampled image is disparity d_up + k (1 - dD/dx): the resampling
        // followed the estimate's slope.
        const bool ok = lr[x] && sd[x] > sigma_t && rc[x] > rho_t && rc[x] >= rm[x] && rc[x] >= rp[x] &&
                        x - du[x] >= 0.0f && x - du[x] <= static_cast<float>(w - 1);
        good[x] = ok ? 255 : 0;
        if (!ok) {
          d[x] = du[x];
          ik[x] = 1.0f;
          r0[x] = 0.0f;
          continue;
        }
        const float slope = 0.5f * (du[std::min(x + 1, w - 1)] - du[std::max(x - 1, 0)]);
        const float f = std::clamp(1.0f - slope, 0.5f, 1.5f);
        const PeakFit fit = FitGaussian(rm[x], rc[x], rp[x]);
        d[x] = du[x] + fit.offset * f;
        ik[x] = std::clamp(fit.inv_k / (f * f), 0.02f, 4.0f);
        r0[x] = fit.rho0;
      }
    }
  });
  return out;
}

}  // namespace fabricqa::stereo
