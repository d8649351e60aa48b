#include "core/stereo/grey.h"

#include <cmath>

#include <opencv2/core.hpp>
#include <Eigen/Eigenvalues>

namespace fabricqa::stereo {
namespace {

double DepthScale(int depth) {
  switch (depth) {
    case CV_8U: return 1.0;
    case CV_16U: return 255.0 / 65535.0;
    default: return 1.0;  // float input is taken as already on a 0..255 scale
  }
}

// Unit-L1 weights of the first principal component of the colours, sign chosen so the weights
// sum to a positive number (bright stays bright).
cv::Vec3d PrincipalWeights(const cv::Mat& image) {
  cv::Mat f;
  image.convertTo(f, CV_64FC3);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  long long n = 0;
  const int step = std::max(1, static_cast<int>(std::sqrt(image.total() / 250000.0)));
  for (int y = 0; y < f.rows; y += step) {
    const cv::Vec3d* row = f.ptr<cv::Vec3d>(y);
    for (int x = 0; x < f.cols; x += step) {
      Eigen::Vector3d v(row[x][0], row[x][1], row[x][2]);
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

cv::Mat Project(const cv::Mat& image, const cv::Vec3d& weights, double scale) {
  cv::Mat out;
  if (image.channels() == 1) {
    image.convertTo(out, CV_32F, scale);
    return out;
  }
  cv::Matx13f m(static_cast<float>(weights[0] * scale), static_cast<float>(weights[1] * scale),
                static_cast<float>(weights[2] * scale));
  cv::Mat f;
  image.convertTo(f, CV_32FC3);
  cv::transform(f, out, m);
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
  gl -= offset;
  gr -= offset;
  return {gl, gr};
}

}  // namespace fabricqa::stereo
