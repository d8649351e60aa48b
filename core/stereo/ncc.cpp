#include "core/stereo/ncc.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace fabricqa::stereo {

void ParallelRows(int rows, const std::function<void(int, int)>& fn) {
  if (rows <= 0) return;
  const int stripes = std::max(1, std::min(rows / 16, 4 * std::max(1, cv::getNumThreads())));
  cv::parallel_for_(cv::Range(0, stripes), [&](const cv::Range& r) {
    for (int s = r.start; s < r.end; ++s) {
      const int y0 = static_cast<int>(static_cast<long long>(rows) * s / stripes);
      const int y1 = static_cast<int>(static_cast<long long>(rows) * (s + 1) / stripes);
      if (y1 > y0) fn(y0, y1);
    }
  });
}

void BoxMean(const cv::Mat& src, cv::Mat& dst, int window_px) {
  CV_Assert(src.type() == CV_32F && dst.type() == CV_32F && dst.size() == src.size());
  CV_Assert(src.data != dst.data);
  // A row range of a Mat is a ROI: OpenCV's filters read the real rows above and below it, so
  // the stripes join without seams.
  ParallelRows(src.rows, [&](int y0, int y1) {
    cv::Mat d = dst.rowRange(y0, y1);
    cv::boxFilter(src.rowRange(y0, y1), d, CV_32F, cv::Size(window_px, window_px),
                  cv::Point(-1, -1), true, cv::BORDER_REFLECT_101);
  });
}

WindowStats ComputeWindowStats(const cv::Mat& image, int window_px, double min_std) {
  WindowStats s;
  s.mean.create(image.size(), CV_32F);
  s.std.create(image.size(), CV_32F);
  s.inv_std.create(image.size(), CV_32F);
  cv::Mat sq(image.size(), CV_32F);
  ParallelRows(image.rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* p = image.ptr<float>(y);
      float* q = sq.ptr<float>(y);
      for (int x = 0; x < image.cols; ++x) q[x] = p[x] * p[x];
    }
  });
  BoxMean(image, s.mean, window_px);
  BoxMean(sq, s.std, window_px);  // E[I^2] for now
  const float min_std_f = static_cast<float>(min_std);
  ParallelRows(image.rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* m = s.mean.ptr<float>(y);
      float* sd = s.std.ptr<float>(y);
      float* is = s.inv_std.ptr<float>(y);
      for (int x = 0; x < image.cols; ++x) {
        const float var = std::max(sd[x] - m[x] * m[x], 0.0f);
        const float v = std::sqrt(var);
        sd[x] = v;
        is[x] = v > min_std_f ? 1.0f / v : 0.0f;
      }
    }
  });
  return s;
}

void NccAtShift(const cv::Mat& left, const WindowStats& ls, const cv::Mat& right,
                const WindowStats& rs, int shift_x, int shift_y, int window_px, cv::Mat& rho,
                cv::Mat& product, cv::Mat& box) {
  const int w = left.cols, h = left.rows;
  rho.create(left.size(), CV_32F);
  product.create(left.size(), CV_32F);
  box.create(left.size(), CV_32F);
  // Column range of left pixels whose shifted partner x - shift_x lies inside the right image.
  const int x0 = std::clamp(shift_x, 0, w), x1 = std::clamp(w + shift_x, 0, w);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int yr = std::clamp(y + shift_y, 0, h - 1);
      const float* l = left.ptr<float>(y);
      const float* r = right.ptr<float>(yr) - shift_x;
      float* p = product.ptr<float>(y);
      // Outside the overlap the product is continued with the nearest valid column so the box
      // filter near the overlap edge stays sane; those pixels get rho = 0 below anyway.
      for (int x = 0; x < x0; ++x) p[x] = 0.0f;
      for (int x = x0; x < x1; ++x) p[x] = l[x] * r[x];
      for (int x = std::max(x1, 0); x < w; ++x) p[x] = 0.0f;
    }
  });
  BoxMean(product, box, window_px);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int yr = std::clamp(y + shift_y, 0, h - 1);
      const float* c = box.ptr<float>(y);
      const float* ml = ls.mean.ptr<float>(y);
      const float* il = ls.inv_std.ptr<float>(y);
      const float* mr = rs.mean.ptr<float>(yr) - shift_x;
      const float* ir = rs.inv_std.ptr<float>(yr) - shift_x;
      float* out = rho.ptr<float>(y);
      for (int x = 0; x < x0; ++x) out[x] = 0.0f;
      for (int x = x0; x < x1; ++x) {
        const float v = (c[x] - ml[x] * mr[x]) * il[x] * ir[x];
        out[x] = std::clamp(v, -1.0f, 1.0f);
      }
      for (int x = std::max(x1, 0); x < w; ++x) out[x] = 0.0f;
    }
  });
}

void ShiftTracker::Reset(cv::Size size) {
  best_shift.create(size, CV_32S);
  best_shift.setTo(0);
  best_rho.create(size, CV_32F);
  best_rho.setTo(-2.0f);
  rho_before.create(size, CV_32F);
  rho_before.setTo(-2.0f);
  rho_after.create(size, CV_32F);
  rho_after.setTo(-2.0f);
  last_rho.create(size, CV_32F);
  last_rho.setTo(-2.0f);
}

void ShiftTracker::Add(int shift, const cv::Mat& rho) {
  ParallelRows(rho.rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* r = rho.ptr<float>(y);
      int* bs = best_shift.ptr<int>(y);
      float* br = best_rho.ptr<float>(y);
      float* rb = rho_before.ptr<float>(y);
      float* ra = rho_after.ptr<float>(y);
      float* lr = last_rho.ptr<float>(y);
      for (int x = 0; x < rho.cols; ++x) {
        const float v = r[x];
        if (bs[x] == shift - 1 && br[x] > -2.0f) ra[x] = v;
        if (v > br[x]) {
          br[x] = v;
          bs[x] = shift;
          rb[x] = lr[x];
          ra[x] = -2.0f;
        }
        lr[x] = v;
      }
    }
  });
}

}  // namespace fabricqa::stereo
