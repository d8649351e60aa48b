#include "core/stereo/grey.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <Eigen/Eigenvalues>

#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

double DepthScale(int depth) {
  switch (depth) {
    case CV_8U: return 1.0;
    case CV_16U: return 255.0 / 65535.0;
    default: return 1.0;  // float input is taken as already on a 0..255 scale
  }
}

// The colour of a pixel as doubles (what convertTo(CV_64FC3) gives), straight from the source.
template <typename T>
Eigen::Vector3d ColourAt(const cv::Mat& image, int y, int x) {
  const T* p = image.ptr<T>(y) + 3 * static_cast<size_t>(x);
  return Eigen::Vector3d(static_cast<double>(p[0]), static_cast<double>(p[1]),
                         static_cast<double>(p[2]));
}

// Unit-L1 weights of the first principal component of the colours, sign chosen so the weights
// sum to a positive number (bright stays bright). Reads the sampled pixels where they are (a
// double copy of a whole 10 Mpx colour image was 240 MB of fresh memory for 1/36 of it).
cv::Vec3d PrincipalWeights(const cv::Mat& image) {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  long long n = 0;
  const int step = std::max(1, static_cast<int>(std::sqrt(image.total() / 250000.0)));
  for (int y = 0; y < image.rows; y += step) {
    for (int x = 0; x < image.cols; x += step) {
      Eigen::Vector3d v;
      switch (image.depth()) {
        case CV_8U: v = ColourAt<uchar>(image, y, x); break;
        case CV_16U: v = ColourAt<ushort>(image, y, x); break;
        default: v = ColourAt<float>(image, y, x); break;
      }
      mean += v;
      cov += v * v.transpose();
      ++n;
    }
  }
  if (n == 0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  mean /= static_cast<double>(n);
  cov = cov / static_cast<double>(n) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d e = eig.eigenvectors().col(2);
  if (eig.eigenvalues()(2) <= 1e-9) return {1.0 / 3, 1.0 / 3, 1.0 / 3};  // flat colour
  if (e.sum() < 0) e = -e;
  e /= e.cwiseAbs().sum();
  return {e(0), e(1), e(2)};
}

// In blocks of rows on all threads: the colour case converts each block to float in a small
// scratch (a whole-image CV_32FC3 copy was 120 MB of fresh memory per view) before projecting.
cv::Mat Project(const cv::Mat& image, const cv::Vec3d& weights, double scale) {
  cv::Mat out(image.size(), CV_32F);
  const cv::Matx13f m(static_cast<float>(weights[0] * scale), static_cast<float>(weights[1] * scale),
                      static_cast<float>(weights[2] * scale));
  constexpr int kBlockRows = 16;
  ParallelRows(image.rows, [&](int y0, int y1) {
    cv::Mat f;
    for (int b = y0; b < y1; b += kBlockRows) {
      const int e = std::min(y1, b + kBlockRows);
      cv::Mat dst = out.rowRange(b, e);
      if (image.channels() == 1) {
        image.rowRange(b, e).convertTo(dst, CV_32F, scale);
      } else {
        image.rowRange(b, e).convertTo(f, CV_32FC3);
        cv::transform(f, dst, m);
      }
    }
  });
  return out;
}

}  // namespace

std::pair<cv::Mat, cv::Mat> MatchingGrey(const cv::Mat& left, const cv::Mat& right) {
  CV_Assert(left.type() == right.type());
  cv::Mat l = left, r = right;
  if (left.channels() == 4) {
    std::vector<cv::Mat> lc, rc;
    cv::split(left, lc);
    cv::split(right, rc);
    lc.pop_back();
    rc.pop_back();
    cv::merge(lc, l);
    cv::merge(rc, r);
  }
  const cv::Vec3d w = l.channels() == 3 ? PrincipalWeights(l) : cv::Vec3d(1, 0, 0);
  const double scale = DepthScale(l.depth());
  cv::Mat gl = Project(l, w, scale), gr = Project(r, w, scale);
  const float offset = static_cast<float>(cv::mean(gl)[0]);
  ParallelRows(gl.rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* a = gl.ptr<float>(y);
      float* b = gr.ptr<float>(y);
      for (int x = 0; x < gl.cols; ++x) {
        a[x] -= offset;
        b[x] -= offset;
      }
    }
  });
  return {gl, gr};
}

}  // namespace fabricqa::stereo
