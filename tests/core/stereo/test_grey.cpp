// The matching grey conversion against the whole-image OpenCV calls it is made of (a double copy
// of the colours for the principal component, a float copy and cv::transform for the
// projection), for every input type, and its contract: zero-mean left view, texture kept.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <Eigen/Eigenvalues>

#include "core/stereo/grey.h"

namespace fabricqa::stereo {
namespace {

// The conversion as it was written with whole-image copies.
std::pair<cv::Mat, cv::Mat> Reference(const cv::Mat& left, const cv::Mat& right) {
  const double scale = left.depth() == CV_16U ? 255.0 / 65535.0 : 1.0;
  cv::Vec3d w(1, 0, 0);
  if (left.channels() == 3) {
    cv::Mat f;
    left.convertTo(f, CV_64FC3);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    long long n = 0;
    const int step = std::max(1, static_cast<int>(std::sqrt(left.total() / 250000.0)));
    for (int y = 0; y < f.rows; y += step) {
      for (int x = 0; x < f.cols; x += step) {
        const cv::Vec3d p = f.at<cv::Vec3d>(y, x);
        Eigen::Vector3d v(p[0], p[1], p[2]);
        mean += v;
        cov += v * v.transpose();
        ++n;
      }
    }
    mean /= static_cast<double>(n);
    cov = cov / static_cast<double>(n) - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d e = eig.eigenvectors().col(2);
    if (e.sum() < 0) e = -e;
    e /= e.cwiseAbs().sum();
    w = cv::Vec3d(e(0), e(1), e(2));
  }
  auto project = [&](const cv::Mat& image) {
    cv::Mat out;
    if (image.channels() == 1) {
      image.convertTo(out, CV_32F, scale);
      return out;
    }
    const cv::Matx13f m(static_cast<float>(w[0] * scale), static_cast<float>(w[1] * scale),
                        static_cast<float>(w[2] * scale));
    cv::Mat f;
    image.convertTo(f, CV_32FC3);
    cv::transform(f, out, m);
    return out;
  };
  cv::Mat gl = project(left), gr = project(right);
  const float offset = static_cast<float>(cv::mean(gl)[0]);
  gl -= offset;
  gr -= offset;
  return {gl, gr};
}

TEST(MatchingGrey, MatchesTheWholeImageConversionForEveryType) {
  cv::RNG rng(29);
  for (const int type : {CV_8UC1, CV_8UC3, CV_16UC1, CV_16UC3, CV_32FC1, CV_32FC3}) {
    // 203 columns: row blocks whose rows end in a SIMD tail; 250 rows: several blocks a stripe.
    cv::Mat left(250, 203, type), right(250, 203, type);
    const double hi = CV_MAT_DEPTH(type) == CV_16U ? 65535.0 : 255.0;
    rng.fill(left, cv::RNG::UNIFORM, 0.0, hi);
    rng.fill(right, cv::RNG::UNIFORM, 0.0, hi);
    if (CV_MAT_CN(type) == 3) {
      // Correlated channels, as a print: the principal component is not a plain average.
      std::vector<cv::Mat> c;
      cv::split(left, c);
      c[1] = 0.5 * c[0] + 0.2 * c[1];
      cv::merge(c, left);
    }
    const auto [gl, gr] = MatchingGrey(left, right);
    const auto [rl, rr] = Reference(left, right);
    ASSERT_EQ(gl.type(), CV_32F);
    EXPECT_LT(cv::norm(gl, rl, cv::NORM_INF), 1e-3) << "type " << type;
    EXPECT_LT(cv::norm(gr, rr, cv::NORM_INF), 1e-3) << "type " << type;
    EXPECT_NEAR(cv::mean(gl)[0], 0.0, 1e-3);
    cv::Scalar mean, sd;
    cv::meanStdDev(gl, mean, sd);
    EXPECT_GT(sd[0], 10.0) << "type " << type;  // the texture is kept
  }
}

}  // namespace
}  // namespace fabricqa::stereo
