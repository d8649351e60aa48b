#include "core/stereo/narrow_fit.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>

#include "core/stereo/hot_loop.h"
#include "core/stereo/phase1.h"
#include "core/stereo/warp.h"

namespace fabricqa::stereo {
namespace {

// Row sums the NCC at shifts -1, 0, +1 needs: the left image L, L^2, the resampled right image
// W, W^2, and L times W one column right, in place and one column left.
enum Channel { kL, kL2, kW, kW2, kProdMinus, kProdCentre, kProdPlus, kChannels };

}  // namespace
FQA_HOT_LOOP void RowBoxSum(const float* raw, int w, int r, float* pad, float* out) {
  if (w > 2 * r) {
    for (int i = 0; i < r; ++i) {
      pad[i] = raw[Reflect101(i - r, w)];
      pad[w + r + i] = raw[Reflect101(w + i, w)];
    }
    std::memcpy(pad + r, raw, static_cast<size_t>(w) * sizeof(float));
  } else {
    for (int i = -r; i < w + r; ++i) pad[i + r] = raw[Reflect101(i, w)];
  }
  if (r == 2) {
    // The default 5 x 5 window in one pass (one store per value instead of five), adding in
    // the same order as the loop below.
    for (int x = 0; x < w; ++x) out[x] = (((pad[x] + pad[x + 1]) + pad[x + 2]) + pad[x + 3]) + pad[x + 4];
    return;
  }
  for (int x = 0; x < w; ++x) out[x] = pad[x];
  for (int t = 1; t <= 2 * r; ++t) {
    const float* p = pad + t;
    for (int x = 0; x < w; ++x) out[x] += p[x];
  }
}

FQA_HOT_LOOP void SumRows(const float* const* rows, int k, size_t offset, int w, float* out) {
  if (k == 5) {  // as RowBoxSum: one pass, the same order of additions
    const float* __restrict a = rows[0] + offset;
    const float* __restrict b = rows[1] + offset;
    const float* __restrict c = rows[2] + offset;
    const float* __restrict d = rows[3] + offset;
    const float* __restrict e = rows[4] + offset;
    for (int x = 0; x < w; ++x) out[x] = (((a[x] + b[x]) + c[x]) + d[x]) + e[x];
    return;
  }
  const float* first = rows[0] + offset;
  for (int x = 0; x < w; ++x) out[x] = first[x];
  for (int t = 1; t < k; ++t) {
    const float* src = rows[t] + offset;
    for (int x = 0; x < w; ++x) out[x] += src[x];
  }
}

namespace {

// The narrow fit's per-row passes as kernels of their own: inside the lambda they ran one pixel
// at a time (no AVX2 clone, and seven pointers into one buffer the vectorizer could not tell
// apart).
FQA_HOT_LOOP void NarrowChannels(const float* __restrict l, const float* __restrict q, int w,
                                 float* __restrict c_l, float* __restrict c_l2,
                                 float* __restrict c_w, float* __restrict c_w2,
                                 float* __restrict c_c, float* __restrict c_m,
                                 float* __restrict c_p) {
  for (int x = 0; x < w; ++x) {
    c_l[x] = l[x];
    c_l2[x] = l[x] * l[x];
    c_w[x] = q[x];
    c_w2[x] = q[x] * q[x];
    c_c[x] = l[x] * q[x];
  }
  // Outside the overlap the product is 0, as in NccAtShift.
  for (int x = 0; x + 1 < w; ++x) c_m[x] = l[x] * q[x + 1];
  c_m[w - 1] = 0.0f;
  c_p[0] = 0.0f;
  for (int x = 1; x < w; ++x) c_p[x] = l[x] * q[x - 1];
}

// Mean and inverse std of the windows of one image (sums s, s2 of a row) and the std itself.
FQA_HOT_LOOP void WindowMoments(const float* __restrict s, const float* __restrict s2, int w,
                                float norm, float min_std, float* __restrict mean,
                                float* __restrict inv_std, float* __restrict std_out) {
  for (int x = 0; x < w; ++x) {
    const float m = s[x] * norm;
    const float dev = std::sqrt(std::max(s2[x] * norm - m * m, 0.0f));
    mean[x] = m;
    inv_std[x] = dev > min_std ? 1.0f / dev : 0.0f;
    if (std_out) std_out[x] = dev;
  }
}

// NCC at shifts -1, 0, +1 (shift -1 pairs x with resampled column x + 1, +1 with x - 1:
// NccAtShift's rule; 0 where the partner leaves the image).
FQA_HOT_LOOP void NccTriple(const float* __restrict s_m, const float* __restrict s_c,
                            const float* __restrict s_p, const float* __restrict ml,
                            const float* __restrict il, const float* __restrict mw,
                            const float* __restrict iw, int w, float norm,
                            float* __restrict rm, float* __restrict rc, float* __restrict rp) {
  auto ncc = [&](float box, int x, int partner) {
    return std::clamp((box * norm - ml[x] * mw[partner]) * il[x] * iw[partner], -1.0f, 1.0f);
  };
  for (int x = 0; x < w; ++x) rc[x] = ncc(s_c[x], x, x);
  for (int x = 0; x + 1 < w; ++x) rm[x] = ncc(s_m[x], x, x + 1);
  rm[w - 1] = 0.0f;
  rp[0] = 0.0f;
  for (int x = 1; x < w; ++x) rp[x] = ncc(s_p[x], x, x - 1);
}

// The peak fit of one row: where the centre is a good peak, the Gaussian's centre becomes the
// disparity; elsewhere the upsampled estimate stays. A kernel of its own with selects only, so
// the fit (log / exp included) runs 8 pixels at a time.
inline void FitPixel(int x, float slope, float rm, float rc, float rp, const uchar* lr,
                     const float* sd, const float* du, int w, float sigma_t, float rho_t,
                     float verify_rho_t, float* d, uchar* good, float* ik, float* r0,
                     uchar* weak) {
  // (& rather than &&: no branches in the loop.)
  const float xr = static_cast<float>(x) - du[x];
  const bool ok = (lr[x] != 0) & (sd[x] > sigma_t) & (rc > rho_t) & (rc >= rm) & (rc >= rp) &
                  (xr >= 0.0f) & (xr <= static_cast<float>(w - 1));
  // Shift k of the resampled image is disparity d_up + k (1 - dD/dx): the resampling followed
  // the estimate's slope.
  const float f = std::clamp(1.0f - slope, 0.5f, 1.5f);
  const PeakFit fit = FitGaussian(rm, rc, rp);
  good[x] = ok ? 255 : 0;
  d[x] = ok ? du[x] + fit.offset * f : du[x];
  ik[x] = ok ? std::clamp(fit.inv_k / (f * f), 0.02f, 4.0f) : 1.0f;
  r0[x] = ok ? fit.rho0 : 0.0f;
  weak[x] = (sd[x] > sigma_t) & (rc < verify_rho_t) ? 255 : 0;
}

FQA_HOT_LOOP void FitRow(const float* __restrict rm, const float* __restrict rc,
                         const float* __restrict rp, const uchar* __restrict lr,
                         const float* __restrict sd, const float* __restrict du, int w,
                         float sigma_t, float rho_t, float verify_rho_t, float* __restrict d,
                         uchar* __restrict good, float* __restrict ik, float* __restrict r0,
                         uchar* __restrict weak) {
  if (w == 1) {
    FitPixel(0, 0.0f, rm[0], rc[0], rp[0], lr, sd, du, w, sigma_t, rho_t, verify_rho_t, d, good,
             ik, r0, weak);
    return;
  }
  FitPixel(0, 0.5f * (du[1] - du[0]), rm[0], rc[0], rp[0], lr, sd, du, w, sigma_t, rho_t,
           verify_rho_t, d, good, ik, r0, weak);
  for (int x = 1; x + 1 < w; ++x) {
    FitPixel(x, 0.5f * (du[x + 1] - du[x - 1]), rm[x], rc[x], rp[x], lr, sd, du, w, sigma_t,
             rho_t, verify_rho_t, d, good, ik, r0, weak);
  }
  FitPixel(w - 1, 0.5f * (du[w - 1] - du[w - 2]), rm[w - 1], rc[w - 1], rp[w - 1], lr, sd, du, w,
           sigma_t, rho_t, verify_rho_t, d, good, ik, r0, weak);
}

// Folds the second pair's fit of one row into the first's: where both found the peak, the
// blend; where only the second did, its estimate, model and good flag. (weak stays the first
// pair's: the verification's test is on the plain views.)
FQA_HOT_LOOP void MergeRow(const float* __restrict d2, const uchar* __restrict good2,
                           const float* __restrict ik2, const float* __restrict r02, int w,
                           const float* __restrict weight, float* __restrict d,
                           uchar* __restrict good, float* __restrict ik, float* __restrict r0) {
  for (int x = 0; x < w; ++x) {
    const bool second = good2[x] != 0, both = second & (good[x] != 0);
    d[x] = both ? d[x] + weight[x] * (d2[x] - d[x]) : (second ? d2[x] : d[x]);
    ik[x] = second & !both ? ik2[x] : ik[x];
    r0[x] = second & !both ? r02[x] : r0[x];
    good[x] = second ? 255 : good[x];
  }
}

// The merge weight of one row from the window sums of the left's energy e and e^2 (see
// NarrowFitPair::left_energy).
FQA_HOT_LOOP void ConcentrationWeights(const float* __restrict s_e, const float* __restrict s_e2,
                                       int w, float pixels, float weight, float full_share,
                                       float* __restrict out) {
  const float slope = weight / (1.0f - full_share);
  for (int x = 0; x < w; ++x) {
    const float share = s_e2[x] > 1e-12f ? s_e[x] * s_e[x] / (pixels * s_e2[x]) : 1.0f;
    out[x] = std::clamp(slope * (1.0f - share), 0.0f, weight);
  }
}

}  // namespace

NarrowFitResult NarrowFit(const cv::Mat& left, const cv::Mat& right,
                          const cv::Mat& d_up, const cv::Mat& vertical, const cv::Mat& lr_ok,
                          const MatchOptions& opt, bool keep_maps, const NarrowFitPair* second) {
  const int w = left.cols, h = left.rows;
  const int r = opt.window_px / 2, k = 2 * r + 1;
  const float norm = 1.0f / static_cast<float>(k * k);
  constexpr float kMinStd = 1e-3f;  // ComputeWindowStats' default: flatter windows give NCC 0
  NarrowFitResult out;
  if (keep_maps) {
    out.rho_centre.create(left.size(), CV_32F);
    out.left_std.create(left.size(), CV_32F);
  }
  out.disparity.create(left.size(), CV_32F);
  out.weak.create(left.size(), CV_8U);
  out.good.create(left.size(), CV_8U);
  out.model.mu = out.disparity;  // the model's centre is the estimate itself
  out.model.inv_k.create(left.size(), CV_32F);
  out.model.rho0.create(left.size(), CV_32F);
  const float sigma_t = static_cast<float>(opt.sigma_t), rho_t = static_cast<float>(opt.rho_t);
  const float verify_rho_t = static_cast<float>(opt.verify_rho_t);
  // One streaming pass per stripe: each source row is resampled once, its window sums along the
  // row go to a ring of k + 1 rows, and each output row sums k of them. Nothing image-sized is
  // held besides the outputs (the whole-image version made ten 40 MB temporaries at 10 Mpx,
  // and first-touching fresh memory is a large part of the cost on this VM).
  if (second) {
    CV_Assert(second->left.size() == left.size() && second->right.size() == right.size() &&
              second->left.type() == CV_32F && second->right.type() == CV_32F);
  }
  const int pairs = second ? 2 : 1;
  const bool by_energy = second && !second->left_energy.empty();
  if (by_energy) {
    CV_Assert(second->left_energy.size() == left.size() && second->left_energy.type() == CV_32F &&
              second->full_share >= 0.0f && second->full_share < 1.0f);
  }
  // The second pair's merge weight per pixel needs the window sums of e and e^2: two more channels.
  const size_t row_channels = (static_cast<size_t>(kChannels) * pairs + (by_energy ? 2 : 0)) * w;
  ParallelRows(h, [&](int y0, int y1) {
    const int slots = k + 1;
    std::vector<float> ring(static_cast<size_t>(slots) * row_channels);
    std::vector<int> ring_row(slots, -1);
    std::vector<float> warped(w), raw(static_cast<size_t>(kChannels) * w), pad(w + 2 * r);
    std::vector<float> sums(row_channels), mw(w), iw(w), ml(w), il(w);
    std::vector<float> rm_row(w), rp_row(w), rc_row(w), sd_row(w);
    // The second pair's fit of the current row, merged into the first's.
    std::vector<float> d2, ik2, r02, sd2, rc2, merge_weight;
    std::vector<uchar> good2, weak2;
    if (second) {
      d2.resize(w), ik2.resize(w), r02.resize(w), sd2.resize(w), rc2.resize(w);
      good2.resize(w), weak2.resize(w);
      merge_weight.assign(w, second->weight);
    }
    std::vector<const float*> rows(k);
    // The window row sums of pair p's channels for source row j (dst: kChannels rows of w).
    auto channel_sums = [&](const cv::Mat& l_image, const cv::Mat& r_image, int j, float* dst) {
      WarpRightRow(r_image, d_up.ptr<float>(j), vertical, j, warped.data());
      const float* l = l_image.ptr<float>(j);
      const float* q = warped.data();
      float* c_l = raw.data() + static_cast<size_t>(kL) * w;
      float* c_l2 = raw.data() + static_cast<size_t>(kL2) * w;
      float* c_w = raw.data() + static_cast<size_t>(kW) * w;
      float* c_w2 = raw.data() + static_cast<size_t>(kW2) * w;
      float* c_m = raw.data() + static_cast<size_t>(kProdMinus) * w;
      float* c_c = raw.data() + static_cast<size_t>(kProdCentre) * w;
      float* c_p = raw.data() + static_cast<size_t>(kProdPlus) * w;
      NarrowChannels(l, q, w, c_l, c_l2, c_w, c_w2, c_c, c_m, c_p);
      for (int c = 0; c < kChannels; ++c) {
        RowBoxSum(raw.data() + static_cast<size_t>(c) * w, w, r, pad.data(),
                  dst + static_cast<size_t>(c) * w);
      }
    };
    auto row_sums = [&](int j) -> const float* {
      const int slot = j % slots;
      float* dst = ring.data() + static_cast<size_t>(slot) * row_channels;
      if (ring_row[slot] == j) return dst;
      channel_sums(left, right, j, dst);
      if (second) channel_sums(second->left, second->right, j, dst + static_cast<size_t>(kChannels) * w);
      if (by_energy) {
        const float* e = second->left_energy.ptr<float>(j);
        float* c_e = raw.data();
        float* c_e2 = raw.data() + w;
        for (int x = 0; x < w; ++x) {
          c_e[x] = e[x];
          c_e2[x] = e[x] * e[x];
        }
        float* e_dst = dst + static_cast<size_t>(2 * kChannels) * w;
        RowBoxSum(c_e, w, r, pad.data(), e_dst);
        RowBoxSum(c_e2, w, r, pad.data(), e_dst + w);
      }
      ring_row[slot] = j;
      return dst;
    };
    // NCC at -1, 0, +1 and the peak fit of one pair's sums (channel block at `s`).
    auto fit_row = [&](const float* s, int y, float* sd, float* rho_c, float* d, uchar* good,
                       float* ik, float* r0, uchar* weak) {
      const float* s_l = s + static_cast<size_t>(kL) * w;
      const float* s_l2 = s + static_cast<size_t>(kL2) * w;
      const float* s_w = s + static_cast<size_t>(kW) * w;
      const float* s_w2 = s + static_cast<size_t>(kW2) * w;
      const float* s_m = s + static_cast<size_t>(kProdMinus) * w;
      const float* s_c = s + static_cast<size_t>(kProdCentre) * w;
      const float* s_p = s + static_cast<size_t>(kProdPlus) * w;
      WindowMoments(s_w, s_w2, w, norm, kMinStd, mw.data(), iw.data(), nullptr);
      WindowMoments(s_l, s_l2, w, norm, kMinStd, ml.data(), il.data(), sd);
      NccTriple(s_m, s_c, s_p, ml.data(), il.data(), mw.data(), iw.data(), w, norm, rm_row.data(),
                rho_c, rp_row.data());
      FitRow(rm_row.data(), rho_c, rp_row.data(), lr_ok.ptr<uchar>(y), sd, d_up.ptr<float>(y), w,
             sigma_t, rho_t, verify_rho_t, d, good, ik, r0, weak);
    };
    for (int y = y0; y < y1; ++y) {
      for (int t = 0; t < k; ++t) rows[t] = row_sums(Reflect101(y - r + t, h));
      // The channels of a ring row are contiguous: one sum over all of them.
      SumRows(rows.data(), k, 0, static_cast<int>(row_channels), sums.data());
      float* sd = keep_maps ? out.left_std.ptr<float>(y) : sd_row.data();
      float* rho_c = keep_maps ? out.rho_centre.ptr<float>(y) : rc_row.data();
      float* d = out.disparity.ptr<float>(y);
      uchar* good = out.good.ptr<uchar>(y);
      float* ik = out.model.inv_k.ptr<float>(y);
      float* r0 = out.model.rho0.ptr<float>(y);
      fit_row(sums.data(), y, sd, rho_c, d, good, ik, r0, out.weak.ptr<uchar>(y));
      if (second) {
        fit_row(sums.data() + static_cast<size_t>(kChannels) * w, y, sd2.data(), rc2.data(),
                d2.data(), good2.data(), ik2.data(), r02.data(), weak2.data());
        if (by_energy) {
          const float* s_e = sums.data() + static_cast<size_t>(2 * kChannels) * w;
          ConcentrationWeights(s_e, s_e + w, w, static_cast<float>(k * k), second->weight,
                               second->full_share, merge_weight.data());
        }
        MergeRow(d2.data(), good2.data(), ik2.data(), r02.data(), w, merge_weight.data(), d, good,
                 ik, r0);
      }
    }
  });
  return out;
}

}  // namespace fabricqa::stereo

namespace fabricqa::stereo {

namespace {

// NccAlongDisparity's per-row passes as kernels (in its row lambdas they ran on SSE2, one
// function call per pass). Multiply-adds are not contracted into FMAs: the values stay those of
// the plain loops they replaced, bit for bit.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define FQA_EXACT_HOT_LOOP FQA_HOT_LOOP __attribute__((optimize("-ffp-contract=off")))
#else
#define FQA_EXACT_HOT_LOOP FQA_HOT_LOOP
#endif

FQA_EXACT_HOT_LOOP void LeftChannels(const float* __restrict l, int w, float* __restrict c_l,
                                     float* __restrict c_l2) {
  for (int x = 0; x < w; ++x) {
    c_l[x] = l[x];
    c_l2[x] = l[x] * l[x];
  }
}

FQA_EXACT_HOT_LOOP void Offset(const float* __restrict d, int w, float offset,
                               float* __restrict out) {
  for (int x = 0; x < w; ++x) out[x] = d[x] + offset;
}

FQA_EXACT_HOT_LOOP void ResampledChannels(const float* __restrict l, const float* __restrict q,
                                          int w, float* __restrict c_w, float* __restrict c_w2,
                                          float* __restrict c_p) {
  for (int x = 0; x < w; ++x) {
    c_w[x] = q[x];
    c_w2[x] = q[x] * q[x];
    c_p[x] = l[x] * q[x];
  }
}

// Mean and inverse std of the left windows from their sums.
FQA_EXACT_HOT_LOOP void LeftMoments(const float* __restrict s, const float* __restrict s2, int w,
                                    float norm, float min_std, float* __restrict ml,
                                    float* __restrict il) {
  for (int x = 0; x < w; ++x) {
    const float m = s[x] * norm;
    const float sd = std::sqrt(std::max(s2[x] * norm - m * m, 0.0f));
    ml[x] = m;
    il[x] = sd > min_std ? 1.0f / sd : 0.0f;
  }
}

FQA_EXACT_HOT_LOOP void AlongNcc(const float* __restrict s_w, const float* __restrict s_w2,
                                 const float* __restrict s_p, const float* __restrict ml,
                                 const float* __restrict il, int w, float norm, float min_std,
                                 float* __restrict out) {
  for (int x = 0; x < w; ++x) {
    const float m = s_w[x] * norm;
    const float sd = std::sqrt(std::max(s_w2[x] * norm - m * m, 0.0f));
    const float iw = sd > min_std ? 1.0f / sd : 0.0f;
    out[x] = std::clamp((s_p[x] * norm - ml[x] * m) * il[x] * iw, -1.0f, 1.0f);
  }
}

}  // namespace

void NccAlongDisparity(const cv::Mat& left, const cv::Mat& right, const cv::Mat& disparity,
                       const cv::Mat& vertical, const std::vector<float>& offsets, int window_px,
                       std::vector<cv::Mat>& rho) {
  const int w = left.cols, h = left.rows, n = static_cast<int>(offsets.size());
  const int r = window_px / 2, k = 2 * r + 1;
  const float norm = 1.0f / static_cast<float>(k * k);
  constexpr float kMinStd = 1e-3f;
  const int channels = 2 + 3 * n;  // L, L^2, then W, W^2, L W per offset
  rho.resize(n);
  for (auto& m : rho) m.create(left.size(), CV_32F);
  ParallelRows(h, [&](int y0, int y1) {
    const int slots = k + 1;
    const size_t plane = static_cast<size_t>(w);
    std::vector<float> ring(static_cast<size_t>(slots) * channels * plane);
    std::vector<int> ring_row(slots, -1);
    std::vector<float> raw(channels * plane), pad(w + 2 * r), sums(channels * plane);
    std::vector<float> shifted(w), warped(w), ml(w), il(w);
    std::vector<const float*> rows(k);
    auto row_sums = [&](int j) -> const float* {
      const int slot = j % slots;
      float* dst = ring.data() + static_cast<size_t>(slot) * channels * plane;
      if (ring_row[slot] == j) return dst;
      const float* l = left.ptr<float>(j);
      const float* d = disparity.ptr<float>(j);
      LeftChannels(l, w, raw.data(), raw.data() + plane);
      for (int o = 0; o < n; ++o) {
        Offset(d, w, offsets[o], shifted.data());
        WarpRightRow(right, shifted.data(), vertical, j, warped.data());
        float* c_w = raw.data() + (2 + 3 * o) * plane;
        ResampledChannels(l, warped.data(), w, c_w, c_w + plane, c_w + 2 * plane);
      }
      for (int c = 0; c < channels; ++c) RowBoxSum(raw.data() + c * plane, w, r, pad.data(), dst + c * plane);
      ring_row[slot] = j;
      return dst;
    };
    for (int y = y0; y < y1; ++y) {
      for (int t = 0; t < k; ++t) rows[t] = row_sums(Reflect101(y - r + t, h));
      SumRows(rows.data(), k, 0, static_cast<int>(channels * plane), sums.data());
      LeftMoments(sums.data(), sums.data() + plane, w, norm, kMinStd, ml.data(), il.data());
      for (int o = 0; o < n; ++o) {
        const float* s_w = sums.data() + (2 + 3 * o) * plane;
        AlongNcc(s_w, s_w + plane, s_w + 2 * plane, ml.data(), il.data(), w, norm, kMinStd,
                 rho[o].ptr<float>(y));
      }
    }
  });
}

}  // namespace fabricqa::stereo

namespace fabricqa::stereo {

namespace {

// NCC of one row at column shift s from its window sums (0 where x - s leaves the image).
FQA_HOT_LOOP void ShiftNcc(const float* __restrict sums, const float* __restrict ml,
                           const float* __restrict il, const float* __restrict mr,
                           const float* __restrict ir, int s, int x0, int x1, int w, float norm,
                           float* __restrict out) {
  for (int x = 0; x < x0; ++x) out[x] = 0.0f;
  for (int x = x0; x < x1; ++x) {
    out[x] = std::clamp((sums[x] * norm - ml[x] * mr[x - s]) * il[x] * ir[x - s], -1.0f, 1.0f);
  }
  for (int x = x1; x < w; ++x) out[x] = 0.0f;
}

// ShiftTracker::Add for one row, written as selects so it vectorizes.
FQA_HOT_LOOP void TrackShift(const float* __restrict v, int s, int w, int* __restrict bs,
                             float* __restrict br, float* __restrict rb, float* __restrict ra,
                             float* __restrict lr) {
  for (int x = 0; x < w; ++x) {
    const float value = v[x], best = br[x], last = lr[x];
    const int shift = bs[x];
    const float after = shift == s - 1 && best > -2.0f ? value : ra[x];
    const bool better = value > best;
    br[x] = better ? value : best;
    bs[x] = better ? s : shift;
    rb[x] = better ? last : rb[x];
    ra[x] = better ? -2.0f : after;
    lr[x] = value;
  }
}

}  // namespace

void SearchBandRows(const cv::Mat& left, const WindowStats& ls, const cv::Mat& warped,
                    const WindowStats& ws, int band, int window_px,
                    const std::function<void(const BandRow&)>& row_done) {
  const int w = left.cols, h = left.rows, n = 2 * band + 1;
  const int r = window_px / 2, k = 2 * r + 1;
  const float norm = 1.0f / static_cast<float>(k * k);
  ParallelRows(h, [&](int y0, int y1) {
    const int slots = k + 1;
    const size_t plane = static_cast<size_t>(w);
    std::vector<float> ring(static_cast<size_t>(slots) * n * plane);
    std::vector<int> ring_row(slots, -1);
    std::vector<float> raw(plane), pad(w + 2 * r), sums(plane), vals(plane);
    // The tracker of one row (ShiftTracker::Reset's start values each row).
    std::vector<int> bs(plane);
    std::vector<float> br(plane), rb(plane), ra(plane), lr(plane), rc(plane);
    std::vector<const float*> rows(k);
    auto row_sums = [&](int j) -> const float* {
      const int slot = j % slots;
      float* dst = ring.data() + static_cast<size_t>(slot) * n * plane;
      if (ring_row[slot] == j) return dst;
      const float* l = left.ptr<float>(j);
      const float* q = warped.ptr<float>(j);
      for (int i = 0; i < n; ++i) {
        const int s = i - band;
        // NccAtShift's rule: the product is 0 where x - s leaves the image.
        const int x0 = std::clamp(s, 0, w), x1 = std::clamp(w + s, 0, w);
        for (int x = 0; x < x0; ++x) raw[x] = 0.0f;
        for (int x = x0; x < x1; ++x) raw[x] = l[x] * q[x - s];
        for (int x = x1; x < w; ++x) raw[x] = 0.0f;
        RowBoxSum(raw.data(), w, r, pad.data(), dst + i * plane);
      }
      ring_row[slot] = j;
      return dst;
    };
    for (int y = y0; y < y1; ++y) {
      for (int t = 0; t < k; ++t) rows[t] = row_sums(Reflect101(y - r + t, h));
      const float* ml = ls.mean.ptr<float>(y);
      const float* il = ls.inv_std.ptr<float>(y);
      const float* mr = ws.mean.ptr<float>(y);
      const float* ir = ws.inv_std.ptr<float>(y);
      std::fill(bs.begin(), bs.end(), 0);
      std::fill(br.begin(), br.end(), -2.0f);
      std::fill(rb.begin(), rb.end(), -2.0f);
      std::fill(ra.begin(), ra.end(), -2.0f);
      std::fill(lr.begin(), lr.end(), -2.0f);
      for (int i = 0; i < n; ++i) {
        const int s = i - band;
        const size_t off = i * plane;
        SumRows(rows.data(), k, off, w, sums.data());
        const int x0 = std::clamp(s, 0, w), x1 = std::clamp(w + s, 0, w);
        ShiftNcc(sums.data(), ml, il, mr, ir, s, x0, x1, w, norm, vals.data());
        TrackShift(vals.data(), s, w, bs.data(), br.data(), rb.data(), ra.data(), lr.data());
        if (s == 0) std::copy(vals.begin(), vals.end(), rc.begin());
      }
      row_done(BandRow{y, bs.data(), br.data(), rb.data(), ra.data(), rc.data()});
    }
  });
}

void SearchBand(const cv::Mat& left, const WindowStats& ls, const cv::Mat& warped,
                const WindowStats& ws, int band, int window_px, ShiftTracker& track,
                cv::Mat& rho_centre) {
  const int w = left.cols;
  track.Reset(left.size());
  rho_centre.create(left.size(), CV_32F);
  SearchBandRows(left, ls, warped, ws, band, window_px, [&](const BandRow& row) {
    const int y = row.y;
    std::copy(row.best_shift, row.best_shift + w, track.best_shift.ptr<int>(y));
    std::copy(row.best_rho, row.best_rho + w, track.best_rho.ptr<float>(y));
    std::copy(row.rho_before, row.rho_before + w, track.rho_before.ptr<float>(y));
    std::copy(row.rho_after, row.rho_after + w, track.rho_after.ptr<float>(y));
    std::copy(row.rho_centre, row.rho_centre + w, rho_centre.ptr<float>(y));
  });
}

}  // namespace fabricqa::stereo
