#include "core/surface/triangulation.h"

#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/rectification.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Q maps (x, y, d, 1) to homogeneous rectified-frame coordinates; R1^T brings them back to the
// original left camera frame.
inline cv::Vec3f PointFromDisparity(double x, double y, double d, const cv::Matx44d& Q,
                                    const cv::Matx33d& R1t) {
  const cv::Vec4d h = Q * cv::Vec4d(x, y, d, 1.0);
  if (!(std::abs(h[3]) > 1e-12)) return {kNaN, kNaN, kNaN};
  const cv::Vec3d rect(h[0] / h[3], h[1] / h[3], h[2] / h[3]);
  if (!(rect[2] > 0)) return {kNaN, kNaN, kNaN};
  const cv::Vec3d left = R1t * rect;
  return {static_cast<float>(left[0]), static_cast<float>(left[1]), static_cast<float>(left[2])};
}

}  // namespace

cv::Mat TriangulateRectified(const cv::Mat& disparity, const RectifiedGeometry& g) {
  if (disparity.type() != CV_32FC1) ThrowBadInput("triangulation needs a float32 disparity map");
  cv::Mat xyz(disparity.size(), CV_32FC3);
  const cv::Matx33d R1t = g.R1.t();
  cv::parallel_for_(cv::Range(0, disparity.rows), [&](const cv::Range& rows) {
    for (int r = rows.start; r < rows.end; ++r) {
      const float* d = disparity.ptr<float>(r);
      cv::Vec3f* out = xyz.ptr<cv::Vec3f>(r);
      for (int c = 0; c < disparity.cols; ++c) {
        out[c] = std::isfinite(d[c]) ? PointFromDisparity(c, r, d[c], g.Q, R1t) : cv::Vec3f(kNaN, kNaN, kNaN);
      }
    }
  });
  return xyz;
}

cv::Mat OriginalToRectifiedMap(const RectifiedGeometry& g, int step) {
  return OriginalToRectifiedGridMap(g.K1, g.D1, g.R1, g.P1, g.original_size, step);
}

cv::Mat XyzAtOriginalLeftGrid(const cv::Mat& disparity, const RectifiedGeometry& g,
                              const cv::Mat& original_to_rectified) {
  if (original_to_rectified.size() != g.original_size || original_to_rectified.type() != CV_32FC2) {
    ThrowBadInput("original-to-rectified map does not match the left image size");
  }
  cv::Mat xyz(g.original_size, CV_32FC3);
  const cv::Matx33d R1t = g.R1.t();
  const int dw = disparity.cols, dh = disparity.rows;
  cv::parallel_for_(cv::Range(0, g.original_size.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const cv::Vec2f* m = original_to_rectified.ptr<cv::Vec2f>(y);
      cv::Vec3f* out = xyz.ptr<cv::Vec3f>(y);
      for (int x = 0; x < g.original_size.width; ++x) {
        const float rx = m[x][0], ry = m[x][1];
        out[x] = cv::Vec3f(kNaN, kNaN, kNaN);
        if (!(rx >= 0 && ry >= 0 && rx <= dw - 1 && ry <= dh - 1)) continue;
        const int x0 = std::min(static_cast<int>(rx), dw - 2), y0 = std::min(static_cast<int>(ry), dh - 2);
        const float fx = rx - x0, fy = ry - y0;
        const float* r0 = disparity.ptr<float>(y0);
        const float* r1 = disparity.ptr<float>(y0 + 1);
        const float a = r0[x0], b = r0[x0 + 1], c = r1[x0], d = r1[x0 + 1];
        // All four neighbours must be known: interpolating across an invalid pixel would invent
        // surface at a hole's edge.
        if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c) || !std::isfinite(d)) continue;
        const double disp = (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d);
        out[x] = PointFromDisparity(rx, ry, disp, g.Q, R1t);
      }
    }
  });
  return xyz;
}

}  // namespace fabricqa
