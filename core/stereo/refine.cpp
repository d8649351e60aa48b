#include "core/stereo/refine.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>

#include "core/jobs/job.h"
#include "core/stereo/hot_loop.h"
#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

// rho substituted for a neighbour outside M (or outside the image) in
// lambda = lambda0 rho (rho_l + rho_r): a pixel whose neighbours are all unmatched gets lambda0.
constexpr float kUnmatchedRho = 0.70710678f;

inline float Neighbour(float v) { return v >= 0.0f ? v : kUnmatchedRho; }

// exp(x) for x <= 0 to ~2e-7 relative: 2^(x log2 e) split into integer and fraction, a degree-6
// polynomial for the fraction. Unlike std::exp the loop around it vectorizes, and the descent
// evaluates it for every pixel of every iteration.
inline float ExpNonPositive(float x) {
  x = x < -80.0f ? -80.0f : x;
  const float t = x * 1.4426950408889634f;
  const float fi = std::floor(t);
  const float f = t - fi;
  const float p =
      1.0f + f * (0.69314718f + f * (0.24022651f + f * (0.05550411f + f * (0.00961813f +
                                                                             f * (0.00133336f + f * 0.00015404f)))));
  const std::int32_t bits = (static_cast<std::int32_t>(fi) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof(scale));
  return p * scale;
}

// Per-pixel terms of one image row: the model's rho (-1 outside M), the data gradient G and
// the spline's derivatives Dx, Dy.
struct RowTerms {
  std::vector<float> rho, g, dx, dy;
  void Resize(int w) {
    rho.assign(w, -1.0f);
    g.assign(w, 0.0f);
    dx.assign(w, 0.0f);
    dy.assign(w, 0.0f);
  }
};

// Image row terms from the three vertex rows a, b, c (each w + 2 long).
// (__restrict: without it the vectorizer gives up on the alias checks of ten arrays and runs the
// second loop one pixel at a time.)
FQA_HOT_LOOP void RowTermsKernel(const float* __restrict a, const float* __restrict b,
                                 const float* __restrict c, const float* __restrict mu,
                                 const float* __restrict ik, const float* __restrict r0, int w,
                                 float* __restrict vs, float* __restrict vd, float* __restrict rho,
                                 float* __restrict g, float* __restrict dx, float* __restrict dy) {
  for (int x = 0; x < w + 2; ++x) {
    vs[x] = (a[x] + 4.0f * b[x] + c[x]) * (1.0f / 6.0f);
    vd[x] = (c[x] - a[x]) * 0.5f;
  }
  for (int x = 0; x < w; ++x) {
    const float d = (vs[x] + 4.0f * vs[x + 1] + vs[x + 2]) * (1.0f / 6.0f);
    dx[x] = (vs[x + 2] - vs[x]) * 0.5f;
    dy[x] = (vd[x] + 4.0f * vd[x + 1] + vd[x + 2]) * (1.0f / 6.0f);
    const float e = d - mu[x];
    const float r = r0[x] * ExpNonPositive(-e * e * ik[x]);
    const bool in_m = r0[x] > 0.0f;
    rho[x] = in_m ? r : -1.0f;
    // G = -(rho0 - rho) drho/dd with drho/dd = -2 e inv_k rho.
    g[x] = in_m ? 2.0f * (r0[x] - r) * e * ik[x] * r : 0.0f;
  }
}

// Lambda-weighted derivatives of one image row (px, py) and its data gradient (g), from its
// terms t and the rho of the rows above and below (rows of -1 outside the image). Edge columns
// take kUnmatchedRho for the missing neighbour; the interior runs branch-free (vectorizes).
inline void WeightPixel(int x, float rl, float rr, const float* rho, const float* up,
                        const float* dn, const float* dx, const float* dy, float lambda0,
                        float* px, float* py) {
  const float r = rho[x];
  const bool in_m = r >= 0.0f;
  const float lx = in_m ? lambda0 * r * (Neighbour(rl) + Neighbour(rr)) : lambda0;
  const float ly = in_m ? lambda0 * r * (Neighbour(up[x]) + Neighbour(dn[x])) : lambda0;
  px[x] = lx * dx[x];
  py[x] = ly * dy[x];
}

FQA_HOT_LOOP void WeightKernel(const float* __restrict rho, const float* __restrict up,
                               const float* __restrict dn, const float* __restrict dx,
                               const float* __restrict dy, int w, float lambda0,
                               float* __restrict px, float* __restrict py) {
  if (w == 1) {
    WeightPixel(0, -1.0f, -1.0f, rho, up, dn, dx, dy, lambda0, px, py);
    return;
  }
  WeightPixel(0, -1.0f, rho[1], rho, up, dn, dx, dy, lambda0, px, py);
  for (int x = 1; x + 1 < w; ++x) {
    WeightPixel(x, rho[x - 1], rho[x + 1], rho, up, dn, dx, dy, lambda0, px, py);
  }
  WeightPixel(w - 1, rho[w - 2], -1.0f, rho, up, dn, dx, dy, lambda0, px, py);
}

// The vertical halves of the adjoint stencils over the three weighted rows a, b, c (w + 2
// long each) into gs, xs, yd.
FQA_HOT_LOOP void ColumnTermsKernel(const float* __restrict ga, const float* __restrict gb,
                                    const float* __restrict gc, const float* __restrict xa,
                                    const float* __restrict xb, const float* __restrict xc,
                                    const float* __restrict ya, const float* __restrict yc, int w,
                                    float* __restrict gs, float* __restrict xs,
                                    float* __restrict yd) {
  for (int i = 0; i < w + 2; ++i) {
    gs[i] = (ga[i] + 4.0f * gb[i] + gc[i]) * (1.0f / 6.0f);
    xs[i] = (xa[i] + 4.0f * xb[i] + xc[i]) * (1.0f / 6.0f);
    // Correlation with By = (1/12)[1 4 1; 0 0 0; -1 -4 -1]: row above minus row below.
    yd[i] = (ya[i] - yc[i]) * 0.5f;
  }
}

// New vertex row from the smoothed/differenced neighbour rows gs, xs, yd: w + 4 long, entry
// i + 1 for ringed column i, zeros outside the image.
FQA_HOT_LOOP void VertexUpdateKernel(const float* __restrict gs, const float* __restrict xs,
                                     const float* __restrict yd, const float* __restrict wo,
                                     float* __restrict wn, float* __restrict mo, int w, float beta,
                                     float alpha) {
  for (int u = 0; u < w + 2; ++u) {
    const float grad = (gs[u] + 4.0f * gs[u + 1] + gs[u + 2]) * (1.0f / 6.0f) +
                       (xs[u] - xs[u + 2]) * 0.5f +
                       (yd[u] + 4.0f * yd[u + 1] + yd[u + 2]) * (1.0f / 6.0f);
    const float step = -beta * grad + alpha * mo[u];
    mo[u] = step;
    wn[u] = wo[u] + step;
  }
}

}  // namespace

// The descent runs on control vertices with a one-vertex ring around the image (every vertex
// that influences an image pixel is a free variable), and the energy sums over image pixels only,
// so the gradient is the exact adjoint of D = W conv B (mirrored borders are not, and make the
// descent diverge along the image edges).
//
// One fused pass per iteration: each stripe walks its rows with small ring buffers of per-row
// terms, reading the old vertices and writing new ones (double-buffered), so an iteration costs
// about seven full-image memory passes instead of twenty.
void RefineControlVertices(cv::Mat& control, const PeakModel& model, const RefineParams& p,
                           const CancellationToken* cancel) {
  CV_Assert(control.type() == CV_32F);
  if (p.iterations <= 0) return;
  const int w = control.cols, h = control.rows;
  cv::Mat w_old, w_new;  // (h + 2) x (w + 2): image vertex (y, x) at (y + 1, x + 1)
  cv::copyMakeBorder(control, w_old, 1, 1, 1, 1, cv::BORDER_REFLECT_101);
  w_new.create(w_old.size(), CV_32F);
  cv::Mat momentum = cv::Mat::zeros(w_old.size(), CV_32F);
  const float lambda0 = static_cast<float>(p.lambda0);
  const float beta = static_cast<float>(p.beta), alpha = static_cast<float>(p.alpha);

  for (int it = 0; it < p.iterations; ++it) {
    if (cancel && cancel->cancelled()) throw JobCancelled();
    ParallelRows(h + 2, [&](int v0, int v1) {
      RowTerms ring[5];
      for (auto& r : ring) r.Resize(w);
      int ring_row[5] = {-100, -100, -100, -100, -100};
      std::vector<float> vs(w + 2), vd(w + 2);
      const std::vector<float> outside(w, -1.0f);  // rho of a row beyond the image
      // Image row y's terms (y in [0, h)), computed once per stripe and kept in the ring.
      auto terms = [&](int y) -> const RowTerms* {
        if (y < 0 || y >= h) return nullptr;
        RowTerms& t = ring[y % 5];
        if (ring_row[y % 5] == y) return &t;
        ring_row[y % 5] = y;
        RowTermsKernel(w_old.ptr<float>(y), w_old.ptr<float>(y + 1), w_old.ptr<float>(y + 2),
                       model.mu.ptr<float>(y), model.inv_k.ptr<float>(y), model.rho0.ptr<float>(y),
                       w, vs.data(), vd.data(), t.rho.data(), t.g.data(), t.dx.data(),
                       t.dy.data());
        return &t;
      };
      // Lambda-weighted derivatives of image row y, zero outside the image.
      std::vector<float> pxr[3], pyr[3], gr[3];
      int p_row[3] = {-100, -100, -100};
      for (int k = 0; k < 3; ++k) {
        pxr[k].assign(w + 2, 0.0f);
        pyr[k].assign(w + 2, 0.0f);
        gr[k].assign(w + 2, 0.0f);
      }
      auto weighted = [&](int y) -> int {  // returns the ring slot
        const int slot = ((y % 3) + 3) % 3;
        if (p_row[slot] == y) return slot;
        p_row[slot] = y;
        float* px = pxr[slot].data() + 1;
        float* py = pyr[slot].data() + 1;
        float* g = gr[slot].data() + 1;
        const RowTerms* t = terms(y);
        if (!t) {
          std::fill(pxr[slot].begin(), pxr[slot].end(), 0.0f);
          std::fill(pyr[slot].begin(), pyr[slot].end(), 0.0f);
          std::fill(gr[slot].begin(), gr[slot].end(), 0.0f);
          return slot;
        }
        const RowTerms* up = terms(y - 1);
        const RowTerms* dn = terms(y + 1);
        WeightKernel(t->rho.data(), up ? up->rho.data() : outside.data(),
                     dn ? dn->rho.data() : outside.data(), t->dx.data(), t->dy.data(), w, lambda0,
                     px, py);
        std::copy(t->g.begin(), t->g.end(), g);
        return slot;
      };
      std::vector<float> gs(w + 4, 0.0f), xs(w + 4, 0.0f), yd(w + 4, 0.0f);
      for (int v = v0; v < v1; ++v) {
        // Vertex row v is image row v - 1; its pixel neighbours are image rows v - 2 .. v.
        // (Compute the lower rows first so the 5-row ring still holds what they need.)
        const int sa = weighted(v - 2), sb = weighted(v - 1), sc = weighted(v);
        const float* ga = gr[sa].data();
        const float* gb = gr[sb].data();
        const float* gc = gr[sc].data();
        const float* xa = pxr[sa].data();
        const float* xb = pxr[sb].data();
        const float* xc = pxr[sc].data();
        const float* ya = pyr[sa].data();
        const float* yc = pyr[sc].data();
        // Columns of the ringed rows: index i is image column i - 1 (zeros at 0 and w + 1).
        ColumnTermsKernel(ga, gb, gc, xa, xb, xc, ya, yc, w, gs.data() + 1, xs.data() + 1,
                          yd.data() + 1);
        const float* wo = w_old.ptr<float>(v);
        float* wn = w_new.ptr<float>(v);
        float* mo = momentum.ptr<float>(v);
        // Vertex column u is image column u - 1; its neighbours are image columns u - 2 .. u,
        // ringed indices u - 1 .. u + 1.
        VertexUpdateKernel(gs.data(), xs.data(), yd.data(), wo, wn, mo, w, beta, alpha);
      }
    });
    std::swap(w_old, w_new);
  }
  w_old(cv::Rect(1, 1, w, h)).copyTo(control);
}

}  // namespace fabricqa::stereo
