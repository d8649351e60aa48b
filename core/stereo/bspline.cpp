#include "core/stereo/bspline.h"

#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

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

}  // namespace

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
    for (int y = y0; y < y1; ++y) Prefilter1D(values.ptr<float>(y), values.cols, 1);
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
