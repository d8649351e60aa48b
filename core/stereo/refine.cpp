#include "core/stereo/refine.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "core/jobs/job.h"
#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

// rho substituted for a neighbour outside M (or outside the image) in
// lambda = lambda0 rho (rho_l + rho_r): a pixel whose neighbours are all unmatched gets lambda0.
constexpr float kUnmatchedRho = 0.70710678f;

inline float Neighbour(float v) { return v >= 0.0f ? v : kUnmatchedRho; }

}  // namespace

// The descent runs on control vertices with a one-vertex ring around the image (every vertex
// that influences an image pixel is a free variable), and the energy sums over image pixels only.
// The gradient is then the exact adjoint of D = W conv B; with mirrored borders instead it is
// not, and the descent can diverge along the image edges.
void RefineControlVertices(cv::Mat& control, const PeakModel& model, const RefineParams& p,
                           const CancellationToken* cancel) {
  CV_Assert(control.type() == CV_32F);
  if (p.iterations <= 0) return;
  const int w = control.cols, h = control.rows;
  cv::Mat wp;  // (h + 2) x (w + 2), vertex (y, x) of the image grid at (y + 1, x + 1)
  cv::copyMakeBorder(control, wp, 1, 1, 1, 1, cv::BORDER_REFLECT_101);
  cv::Mat momentum = cv::Mat::zeros(wp.size(), CV_32F);
  cv::Mat rho(control.size(), CV_32F);
  // Per-pixel terms with a two-pixel ring of zeros (image pixel (y, x) at (y + 2, x + 2)), so the
  // correlations for the ring vertices read zeros outside the image.
  cv::Mat g = cv::Mat::zeros(h + 4, w + 4, CV_32F);
  cv::Mat px = cv::Mat::zeros(h + 4, w + 4, CV_32F);
  cv::Mat py = cv::Mat::zeros(h + 4, w + 4, CV_32F);
  const float lambda0 = static_cast<float>(p.lambda0);
  const float beta = static_cast<float>(p.beta), alpha = static_cast<float>(p.alpha);

  for (int it = 0; it < p.iterations; ++it) {
    if (cancel && cancel->cancelled()) throw JobCancelled();
    // Pass 1: D, Dx, Dy at the image pixels; the model's rho at D and the data gradient G.
    ParallelRows(h, [&](int y0, int y1) {
      std::vector<float> vs(w + 2), vd(w + 2);
      for (int y = y0; y < y1; ++y) {
        const float* a = wp.ptr<float>(y);
        const float* b = wp.ptr<float>(y + 1);
        const float* c = wp.ptr<float>(y + 2);
        for (int x = 0; x < w + 2; ++x) {
          vs[x] = (a[x] + 4.0f * b[x] + c[x]) * (1.0f / 6.0f);
          vd[x] = (c[x] - a[x]) * 0.5f;
        }
        const float* mu = model.mu.ptr<float>(y);
        const float* ik = model.inv_k.ptr<float>(y);
        const float* r0 = model.rho0.ptr<float>(y);
        float* ro = rho.ptr<float>(y);
        float* go = g.ptr<float>(y + 2) + 2;
        float* dxo = px.ptr<float>(y + 2) + 2;
        float* dyo = py.ptr<float>(y + 2) + 2;
        for (int x = 0; x < w; ++x) {
          const float d = (vs[x] + 4.0f * vs[x + 1] + vs[x + 2]) * (1.0f / 6.0f);
          dxo[x] = (vs[x + 2] - vs[x]) * 0.5f;
          dyo[x] = (vd[x] + 4.0f * vd[x + 1] + vd[x + 2]) * (1.0f / 6.0f);
          if (r0[x] > 0.0f) {
            const float e = d - mu[x];
            const float r = r0[x] * std::exp(-e * e * ik[x]);
            const float drho = -2.0f * e * ik[x] * r;
            ro[x] = r;
            go[x] = -(r0[x] - r) * drho;
          } else {
            ro[x] = -1.0f;  // outside M
            go[x] = 0.0f;
          }
        }
      }
    });
    // Pass 2: local-coherence weights times the derivatives (in place over Dx, Dy).
    ParallelRows(h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        const float* r = rho.ptr<float>(y);
        const float* ru = y > 0 ? rho.ptr<float>(y - 1) : nullptr;
        const float* rd = y + 1 < h ? rho.ptr<float>(y + 1) : nullptr;
        float* dx = px.ptr<float>(y + 2) + 2;
        float* dy = py.ptr<float>(y + 2) + 2;
        for (int x = 0; x < w; ++x) {
          float lx = lambda0, ly = lambda0;
          if (r[x] >= 0.0f) {
            const float rl = x > 0 ? Neighbour(r[x - 1]) : kUnmatchedRho;
            const float rr = x + 1 < w ? Neighbour(r[x + 1]) : kUnmatchedRho;
            const float rup = ru ? Neighbour(ru[x]) : kUnmatchedRho;
            const float rdn = rd ? Neighbour(rd[x]) : kUnmatchedRho;
            lx = lambda0 * r[x] * (rl + rr);
            ly = lambda0 * r[x] * (rup + rdn);
          }
          dx[x] *= lx;
          dy[x] *= ly;
        }
      }
    });
    // Pass 3, for every vertex including the ring: dE/dW = G corr B + Px corr Bx + Py corr By,
    // then the momentum step.
    ParallelRows(h + 2, [&](int v0, int v1) {
      std::vector<float> gs(w + 4), xs(w + 4), yd(w + 4);
      for (int v = v0; v < v1; ++v) {
        // Vertex row v (padded) is image row v - 1; its pixel neighbours are image rows
        // v - 2 .. v, i.e. rows v .. v + 2 of the zero-ringed arrays.
        const float* ga = g.ptr<float>(v);
        const float* gb = g.ptr<float>(v + 1);
        const float* gc = g.ptr<float>(v + 2);
        const float* xa = px.ptr<float>(v);
        const float* xb = px.ptr<float>(v + 1);
        const float* xc = px.ptr<float>(v + 2);
        const float* ya = py.ptr<float>(v);
        const float* yc = py.ptr<float>(v + 2);
        for (int x = 0; x < w + 4; ++x) {
          gs[x] = (ga[x] + 4.0f * gb[x] + gc[x]) * (1.0f / 6.0f);
          xs[x] = (xa[x] + 4.0f * xb[x] + xc[x]) * (1.0f / 6.0f);
          // Correlation with By = (1/12)[1 4 1; 0 0 0; -1 -4 -1]: row above minus row below.
          yd[x] = (ya[x] - yc[x]) * 0.5f;
        }
        float* wr = wp.ptr<float>(v);
        float* mo = momentum.ptr<float>(v);
        for (int u = 0; u < w + 2; ++u) {
          // Vertex column u (padded): neighbours at columns u .. u + 2 of the ringed arrays.
          const float grad = (gs[u] + 4.0f * gs[u + 1] + gs[u + 2]) * (1.0f / 6.0f) +
                             (xs[u] - xs[u + 2]) * 0.5f +
                             (yd[u] + 4.0f * yd[u + 1] + yd[u + 2]) * (1.0f / 6.0f);
          const float step = -beta * grad + alpha * mo[u];
          mo[u] = step;
          wr[u] += step;
        }
      }
    });
  }
  wp(cv::Rect(1, 1, w, h)).copyTo(control);
}

}  // namespace fabricqa::stereo
