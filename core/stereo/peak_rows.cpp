#include "core/stereo/peak_rows.h"

#include <algorithm>

#include "core/stereo/hot_loop.h"
#include "core/stereo/phase1.h"

namespace fabricqa::stereo {
namespace {

// (& rather than &&, and every output written through a select: no branch in the loops.)
inline void BandFitPixel(int x, float slope, const int* bs, const float* br, const float* rb,
                         const float* ra, const float* sd, const std::uint8_t* lr, const float* du,
                         int w, int band, float sigma_t, float rho_t, std::uint8_t* good,
                         float* init, float* mu, float* ik, float* r0) {
  const int s = bs[x];
  const float xr = static_cast<float>(x) - du[x];
  const bool ok = (lr[x] != 0) & (sd[x] > sigma_t) & (br[x] > rho_t) & (s > -band) & (s < band) &
                  (rb[x] > -2.0f) & (ra[x] > -2.0f) & (xr >= 0.0f) &
                  (xr <= static_cast<float>(w - 1));
  // Shift s of the resampled image is disparity d_up + s (1 - dD/dx): the resampling followed
  // the slope of the estimate.
  const float f = std::clamp(1.0f - slope, 0.5f, 1.5f);
  const PeakFit fit = FitGaussian(rb[x], br[x], ra[x]);
  const float m = du[x] + (static_cast<float>(s) + fit.offset) * f;
  good[x] = ok ? 255 : 0;
  init[x] = ok ? m : du[x];
  mu[x] = ok ? m : 0.0f;
  ik[x] = ok ? std::clamp(fit.inv_k / (f * f), 0.02f, 4.0f) : 1.0f;
  r0[x] = ok ? fit.rho0 : 0.0f;
}

}  // namespace

FQA_HOT_LOOP void BandFitRow(const int* __restrict bs, const float* __restrict br,
                             const float* __restrict rb, const float* __restrict ra,
                             const float* __restrict sd, const std::uint8_t* __restrict lr,
                             const float* __restrict du, int w, int band, float sigma_t,
                             float rho_t, std::uint8_t* __restrict good, float* __restrict init,
                             float* __restrict mu, float* __restrict ik, float* __restrict r0) {
  // The slope's central difference mirrors at the ends (du[-1] = du[1]): 0 there.
  if (w == 1) {
    BandFitPixel(0, 0.0f, bs, br, rb, ra, sd, lr, du, w, band, sigma_t, rho_t, good, init, mu,
                 ik, r0);
    return;
  }
  BandFitPixel(0, 0.0f, bs, br, rb, ra, sd, lr, du, w, band, sigma_t, rho_t, good, init, mu, ik,
               r0);
  for (int x = 1; x + 1 < w; ++x) {
    BandFitPixel(x, 0.5f * (du[x + 1] - du[x - 1]), bs, br, rb, ra, sd, lr, du, w, band, sigma_t,
                 rho_t, good, init, mu, ik, r0);
  }
  BandFitPixel(w - 1, 0.0f, bs, br, rb, ra, sd, lr, du, w, band, sigma_t, rho_t, good, init, mu,
               ik, r0);
}

namespace {

// keep: the pixel keeps the band's model and estimate.
inline void RefitPixel(int x, bool keep, const float* rm, const float* rc, const float* rp,
                       const float* d, const std::uint8_t* g, float step, float rho_t, float* mu,
                       float* ik, float* r0, float* out) {
  const bool weak = (g[x] == 0) | (std::max(rc[x], std::max(rm[x], rp[x])) <= rho_t);
  const PeakFit fit = FitGaussian(rm[x], rc[x], rp[x], 1.0f);
  const bool fitted = !keep & !weak;
  const float m = d[x] + fit.offset * step;
  mu[x] = fitted ? m : mu[x];
  ik[x] = fitted ? std::clamp(fit.inv_k / (step * step), 0.02f, 4.0f) : ik[x];
  r0[x] = fitted ? fit.rho0 : (keep ? r0[x] : 0.0f);
  out[x] = fitted ? m : out[x];
}

}  // namespace

FQA_HOT_LOOP void RefitRow(const float* __restrict rm, const float* __restrict rc,
                           const float* __restrict rp, const float* __restrict d,
                           const std::uint8_t* __restrict g, const int* __restrict only, int w,
                           float step, float rho_t, float* __restrict mu, float* __restrict ik,
                           float* __restrict r0, float* __restrict out) {
  if (only) {
    for (int x = 0; x < w; ++x) RefitPixel(x, only[x] != 0, rm, rc, rp, d, g, step, rho_t, mu, ik, r0, out);
  } else {
    for (int x = 0; x < w; ++x) RefitPixel(x, false, rm, rc, rp, d, g, step, rho_t, mu, ik, r0, out);
  }
}

}  // namespace fabricqa::stereo
