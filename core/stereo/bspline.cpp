#include "core/stereo/bspline.h"

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/stereo/hot_loop.h"
#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

constexpr double kPole = -0.2679491924311227;  // sqrt(3) - 2

// Samples of the mirror-extended signal needed for the causal initial value: the pole's powers
// fall below 1e-7 after this many terms.
int Horizon(int n) { return std::min(n, static_cast<int>(std::ceil(std::log(1e-7) / std::log(-kPole)))); }

// In-place prefilter of n samples spaced `stride` apart (Unser's recursive algorithm).
void Prefilter1D(float* s, int n, int stride) {
  if (n < 2) return;
  const double z = kPole;
  double sum = 0.0, zk = 1.0;
  for (int k = 0, h = Horizon(n); k < h; ++k) {
    sum += zk * s[k * stride];
    zk *= z;
  }
  std::vector<double> cp(n);
  cp[0] = sum;
  for (int k = 1; k < n; ++k) cp[k] = s[k * stride] + z * cp[k - 1];
  double cm = (z / (z * z - 1.0)) * (cp[n - 1] + z * cp[n - 2]);
  s[(n - 1) * stride] = static_cast<float>(6.0 * cm);
  for (int k = n - 2; k >= 0; --k) {
    cm = z * (cm - cp[k]);
    s[k * stride] = static_cast<float>(6.0 * cm);
  }
}

// The same for four rows of n samples at once, with the same arithmetic per row: one row's
// recursions are chains of dependent multiply-adds (bound by their latency), four independent
// chains overlap. cp: scratch of 4 n doubles.
void Prefilter4Rows(float* const* rows, int n, double* cp) {
  const double z = kPole;
  double sum[4] = {0.0, 0.0, 0.0, 0.0}, zk = 1.0;
  for (int k = 0, h = Horizon(n); k < h; ++k) {
    for (int j = 0; j < 4; ++j) sum[j] += zk * rows[j][k];
    zk *= z;
  }
  for (int j = 0; j < 4; ++j) cp[j] = sum[j];
  for (int k = 1; k < n; ++k) {
    for (int j = 0; j < 4; ++j) cp[4 * k + j] = rows[j][k] + z * cp[4 * (k - 1) + j];
  }
  double cm[4];
  for (int j = 0; j < 4; ++j) {
    cm[j] = (z / (z * z - 1.0)) * (cp[4 * (n - 1) + j] + z * cp[4 * (n - 2) + j]);
    rows[j][n - 1] = static_cast<float>(6.0 * cm[j]);
  }
  for (int k = n - 2; k >= 0; --k) {
    for (int j = 0; j < 4; ++j) {
      cm[j] = z * (cm[j] - cp[4 * k + j]);
      rows[j][k] = static_cast<float>(6.0 * cm[j]);
    }
  }
}

// The same filter applied to whole rows at once (column direction), so the inner loop runs
// along contiguous memory.
void PrefilterColumns(cv::Mat& m, int x0, int x1) {
  const int n = m.rows, w = x1 - x0;
  if (n < 2 || w <= 0) return;
  const double z = kPole;
  std::vector<double> cp(static_cast<size_t>(n) * w);
  std::vector<double> init(w, 0.0);
  double zk = 1.0;
  for (int k = 0, h = Horizon(n); k < h; ++k) {
    const float* r = m.ptr<float>(k) + x0;
    for (int x = 0; x < w; ++x) init[x] += zk * r[x];
    zk *= z;
  }
  for (int x = 0; x < w; ++x) cp[x] = init[x];
  for (int k = 1; k < n; ++k) {
    const float* r = m.ptr<float>(k) + x0;
    double* c = &cp[static_cast<size_t>(k) * w];
    const double* p = c - w;
    for (int x = 0; x < w; ++x) c[x] = r[x] + z * p[x];
  }
  std::vector<double> cm(w);
  {
    const double* a = &cp[static_cast<size_t>(n - 1) * w];
    const double* b = &cp[static_cast<size_t>(n - 2) * w];
    float* r = m.ptr<float>(n - 1) + x0;
    for (int x = 0; x < w; ++x) {
      cm[x] = (z / (z * z - 1.0)) * (a[x] + z * b[x]);
      r[x] = static_cast<float>(6.0 * cm[x]);
    }
  }
  for (int k = n - 2; k >= 0; --k) {
    const double* c = &cp[static_cast<size_t>(k) * w];
    float* r = m.ptr<float>(k) + x0;
    for (int x = 0; x < w; ++x) {
      cm[x] = z * (cm[x] - c[x]);
      r[x] = static_cast<float>(6.0 * cm[x]);
    }
  }
}

inline int MirrorCoarse(int i, int n) {  // mirror without edge repeat
  if (n == 1) return 0;
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}

// cv::BORDER_REFLECT_101 for one sample beyond either end.
inline int Reflect1(int i, int n) {
  if (n == 1) return 0;
  if (i < 0) return 1;
  if (i >= n) return n - 2;
  return i;
}

// Fine control row i (subdivision along the axis) from the coarse rows a, b, c (odd: a, b).
FQA_HOT_LOOP void SubdivideRow(const float* a, const float* b, const float* c, bool even, int n,
                               float* out) {
  if (even) {
    for (int x = 0; x < n; ++x) out[x] = (a[x] + 6.0f * b[x] + c[x]) * 0.125f;
  } else {
    for (int x = 0; x < n; ++x) out[x] = (a[x] + b[x]) * 0.5f;
  }
}

FQA_HOT_LOOP void EvaluateRows(const float* a, const float* b, const float* c, int n, float scale,
                               float* out) {
  const float s = scale * (1.0f / 6.0f);
  for (int x = 0; x < n; ++x) out[x] = (a[x] + 4.0f * b[x] + c[x]) * s;
}

}  // namespace

cv::Mat BsplineUpsample(const cv::Mat& control, cv::Size fine_size, float scale) {
  CV_Assert(control.type() == CV_32F);
  const int cw = control.cols, ch = control.rows, fw = fine_size.width, fh = fine_size.height;
  // Along x: subdivided, then evaluated (each coarse row once).
  cv::Mat wide(ch, fw, CV_32F);
  ParallelRows(ch, [&](int y0, int y1) {
    std::vector<float> f(fw);
    for (int y = y0; y < y1; ++y) {
      const float* c = control.ptr<float>(y);
      for (int x = 0; x < fw; ++x) {
        const int i = x / 2;
        f[x] = x % 2 == 0 ? (c[MirrorCoarse(i - 1, cw)] + 6.0f * c[MirrorCoarse(i, cw)] +
                             c[MirrorCoarse(i + 1, cw)]) * 0.125f
                          : (c[MirrorCoarse(i, cw)] + c[MirrorCoarse(i + 1, cw)]) * 0.5f;
      }
      float* o = wide.ptr<float>(y);
      if (fw == 1) {
        o[0] = f[0];
      } else {
        o[0] = (2.0f * f[1] + 4.0f * f[0]) * (1.0f / 6.0f);
        EvaluateRows(f.data(), f.data() + 1, f.data() + 2, fw - 2, 1.0f, o + 1);
        o[fw - 1] = (2.0f * f[fw - 2] + 4.0f * f[fw - 1]) * (1.0f / 6.0f);
      }
    }
  });
  // Along y: fine rows Y - 1, Y, Y + 1 subdivided from the wide rows, then evaluated.
  cv::Mat fine(fine_size, CV_32F);
  ParallelRows(fh, [&](int y0, int y1) {
    std::vector<float> ring[3];
    int ring_row[3] = {-1, -1, -1};
    for (auto& r : ring) r.resize(fw);
    auto sub = [&](int j) -> const float* {
      const int slot = j % 3;
      if (ring_row[slot] == j) return ring[slot].data();
      const int i = j / 2;
      const bool even = j % 2 == 0;
      const float* a = wide.ptr<float>(MirrorCoarse(even ? i - 1 : i, ch));
      const float* b = wide.ptr<float>(MirrorCoarse(even ? i : i + 1, ch));
      const float* c = wide.ptr<float>(MirrorCoarse(i + 1, ch));
      SubdivideRow(a, b, c, even, fw, ring[slot].data());
      ring_row[slot] = j;
      return ring[slot].data();
    };
    for (int y = y0; y < y1; ++y) {
      const int ya = Reflect1(y - 1, fh), yc = Reflect1(y + 1, fh);
      // Fetch in an order that keeps all three in the 3-slot ring.
      const float* a = sub(ya);
      const float* b = sub(y);
      const float* c = sub(yc);
      EvaluateRows(a, b, c, fw, scale, fine.ptr<float>(y));
    }
  });
  return fine;
}

void BsplineEvaluate(const cv::Mat& control, cv::Mat& disparity) {
  CV_Assert(control.type() == CV_32F);
  const float k[3] = {1.0f / 6.0f, 4.0f / 6.0f, 1.0f / 6.0f};
  cv::Mat kernel(1, 3, CV_32F, const_cast<float*>(k));
  cv::sepFilter2D(control, disparity, CV_32F, kernel, kernel, cv::Point(-1, -1), 0.0,
                  cv::BORDER_REFLECT_101);
}

void BsplinePrefilter(cv::Mat& values) {
  CV_Assert(values.type() == CV_32F);
  ParallelRows(values.rows, [&](int y0, int y1) {
    const int n = values.cols;
    int y = y0;
    if (n >= 2) {
      std::vector<double> cp(4 * static_cast<size_t>(n));
      for (; y + 4 <= y1; y += 4) {
        float* rows[4] = {values.ptr<float>(y), values.ptr<float>(y + 1), values.ptr<float>(y + 2),
                          values.ptr<float>(y + 3)};
        Prefilter4Rows(rows, n, cp.data());
      }
    }
    for (; y < y1; ++y) Prefilter1D(values.ptr<float>(y), n, 1);
  });
  // Columns: split into vertical bands processed in parallel.
  const int bands = std::max(1, std::min(values.cols / 64, 8));
  cv::parallel_for_(cv::Range(0, bands), [&](const cv::Range& r) {
    for (int b = r.start; b < r.end; ++b) {
      PrefilterColumns(values, values.cols * b / bands, values.cols * (b + 1) / bands);
    }
  });
}

cv::Mat BsplineSubdivide(const cv::Mat& control, cv::Size fine_size) {
  CV_Assert(control.type() == CV_32F);
  auto at = [](int i, int n) {  // mirror without edge repeat
    if (n == 1) return 0;
    if (i < 0) return -i;
    if (i >= n) return 2 * n - 2 - i;
    return i;
  };
  const int cw = control.cols, ch = control.rows;
  // Along x.
  cv::Mat wide(ch, fine_size.width, CV_32F);
  ParallelRows(ch, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* c = control.ptr<float>(y);
      float* o = wide.ptr<float>(y);
      for (int x = 0; x < fine_size.width; ++x) {
        const int i = x / 2;
        if (x % 2 == 0) {
          o[x] = (c[at(i - 1, cw)] + 6.0f * c[at(i, cw)] + c[at(i + 1, cw)]) * 0.125f;
        } else {
          o[x] = (c[at(i, cw)] + c[at(i + 1, cw)]) * 0.5f;
        }
      }
    }
  });
  // Along y.
  cv::Mat fine(fine_size, CV_32F);
  ParallelRows(fine_size.height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int i = y / 2;
      float* o = fine.ptr<float>(y);
      if (y % 2 == 0) {
        const float* a = wide.ptr<float>(at(i - 1, ch));
        const float* b = wide.ptr<float>(at(i, ch));
        const float* c = wide.ptr<float>(at(i + 1, ch));
        for (int x = 0; x < fine_size.width; ++x) o[x] = (a[x] + 6.0f * b[x] + c[x]) * 0.125f;
      } else {
        const float* a = wide.ptr<float>(at(i, ch));
        const float* b = wide.ptr<float>(at(i + 1, ch));
        for (int x = 0; x < fine_size.width; ++x) o[x] = (a[x] + b[x]) * 0.5f;
      }
    }
  });
  return fine;
}

}  // namespace fabricqa::stereo
