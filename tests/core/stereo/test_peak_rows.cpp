// The peak fits' row kernels against the per-pixel code with branches they replaced (the
// matcher's band fit, fractional re-fit and vertical term), on random rows that take every
// matcher's band fit and fractional re-fit), on random rows that take every
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/stereo/peak_rows.h"
#include "core/stereo/phase1.h"

namespace fabricqa::stereo {
namespace {

constexpr int kW = 61;  // 7 x 8 + a tail of 5

std::vector<float> Uniform(cv::RNG& rng, float lo, float hi) {
  std::vector<float> v(kW);
  for (float& x : v) x = rng.uniform(lo, hi);
  return v;
}

std::vector<std::uint8_t> Flags(cv::RNG& rng, double share) {
  std::vector<std::uint8_t> v(kW);
  for (auto& x : v) x = rng.uniform(0.0, 1.0) < share ? 255 : 0;
  return v;
}

void ExpectNear(const std::vector<float>& a, const std::vector<float>& b, const char* what) {
  for (int x = 0; x < kW; ++x) {
    EXPECT_NEAR(a[x], b[x], 1e-5 * std::max(1.0f, std::abs(b[x]))) << what << " at " << x;
  }
}

TEST(PeakRows, BandFitMatchesThePerPixelFit) {
  cv::RNG rng(3);
  const int band = 4;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<int> bs(kW);
    for (int& s : bs) s = rng.uniform(-band, band + 1);  // the ends are not good matches
    const auto br = Uniform(rng, 0.3f, 1.0f), sd = Uniform(rng, 0.0f, 3.0f);
    auto rb = Uniform(rng, -0.5f, 0.95f), ra = Uniform(rng, -0.5f, 0.95f);
    for (int x = 0; x < kW; x += 9) rb[x] = -2.0f;  // not measured
    for (int x = 4; x < kW; x += 11) ra[x] = -2.0f;
    std::vector<float> du(kW);
    for (int x = 0; x < kW; ++x) du[x] = 3.0f + 0.3f * x + rng.uniform(-0.5f, 0.5f);
    du[2] = 10.0f;    // partner left of the image
    du[kW - 3] = -6;  // ... and right of it
    const auto lr = Flags(rng, 0.8);
    std::vector<std::uint8_t> good(kW);
    std::vector<float> init(kW), mu(kW), ik(kW), r0(kW);
    BandFitRow(bs.data(), br.data(), rb.data(), ra.data(), sd.data(), lr.data(), du.data(), kW,
               band, 1.0f, 0.6f, good.data(), init.data(), mu.data(), ik.data(), r0.data());
    std::vector<std::uint8_t> good_ref(kW);
    std::vector<float> init_ref(kW), mu_ref(kW), ik_ref(kW), r0_ref(kW);
    int fitted = 0;
    for (int x = 0; x < kW; ++x) {
      const int s = bs[x];
      const bool ok = lr[x] && sd[x] > 1.0f && br[x] > 0.6f && s > -band && s < band &&
                      rb[x] > -2.0f && ra[x] > -2.0f && x - du[x] >= 0.0f && x - du[x] <= kW - 1;
      good_ref[x] = ok ? 255 : 0;
      if (!ok) {
        init_ref[x] = du[x];
        mu_ref[x] = 0.0f;
        ik_ref[x] = 1.0f;
        r0_ref[x] = 0.0f;
        continue;
      }
      ++fitted;
      const int xm = x == 0 ? 1 : x - 1, xp = x == kW - 1 ? kW - 2 : x + 1;  // mirrored
      const float slope = 0.5f * (du[xp] - du[xm]);
      const float f = std::clamp(1.0f - slope, 0.5f, 1.5f);
      const PeakFit fit = FitGaussian(rb[x], br[x], ra[x]);
      mu_ref[x] = du[x] + (static_cast<float>(s) + fit.offset) * f;
      ik_ref[x] = std::clamp(fit.inv_k / (f * f), 0.02f, 4.0f);
      r0_ref[x] = fit.rho0;
      init_ref[x] = mu_ref[x];
    }
    EXPECT_GT(fitted, 5);
    EXPECT_EQ(good, good_ref);
    ExpectNear(init, init_ref, "init");
    ExpectNear(mu, mu_ref, "mu");
    ExpectNear(ik, ik_ref, "inv_k");
    ExpectNear(r0, r0_ref, "rho0");
  }
}

TEST(PeakRows, RefitMatchesThePerPixelFit) {
  cv::RNG rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const auto rm = Uniform(rng, 0.2f, 1.0f), rc = Uniform(rng, 0.2f, 1.0f);
    const auto rp = Uniform(rng, 0.2f, 1.0f), d = Uniform(rng, 10.0f, 20.0f);
    const auto g = Flags(rng, 0.8);
    std::vector<int> only(kW);
    for (int& o : only) o = rng.uniform(0, 3) == 0 ? 1 : 0;
    const bool with_only = trial % 2 == 1;
    // Outputs start from a previous model, which the kept pixels must keep.
    const auto mu0 = Uniform(rng, 10.0f, 20.0f), ik0 = Uniform(rng, 0.1f, 2.0f);
    const auto r00 = Uniform(rng, 0.5f, 1.0f), init0 = Uniform(rng, 10.0f, 20.0f);
    auto mu = mu0, ik = ik0, r0 = r00, init = init0;
    auto mu_ref = mu0, ik_ref = ik0, r0_ref = r00, init_ref = init0;
    const float step = 0.25f, rho_t = 0.6f;
    RefitRow(rm.data(), rc.data(), rp.data(), d.data(), g.data(), with_only ? only.data() : nullptr,
             kW, step, rho_t, mu.data(), ik.data(), r0.data(), init.data());
    int fitted = 0, weak = 0;
    for (int x = 0; x < kW; ++x) {
      if (with_only && only[x] != 0) continue;
      if (!g[x] || std::max(rc[x], std::max(rm[x], rp[x])) <= rho_t) {
        r0_ref[x] = 0.0f;
        ++weak;
        continue;
      }
      ++fitted;
      const PeakFit fit = FitGaussian(rm[x], rc[x], rp[x], 1.0f);
      mu_ref[x] = d[x] + fit.offset * step;
      ik_ref[x] = std::clamp(fit.inv_k / (step * step), 0.02f, 4.0f);
      r0_ref[x] = fit.rho0;
      init_ref[x] = mu_ref[x];
    }
    EXPECT_GT(fitted, 5);
    EXPECT_GT(weak, 0);
    ExpectNear(mu, mu_ref, "mu");
    ExpectNear(ik, ik_ref, "inv_k");
    ExpectNear(r0, r0_ref, "rho0");
    ExpectNear(init, init_ref, "init");
  }
}

}  // namespace
}  // namespace fabricqa::stereo
