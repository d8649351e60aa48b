// The joint weighted median of the cost-filter option (core/stereo/weighted_median.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

#include "core/stereo/weighted_median.h"

namespace fabricqa::stereo {
namespace {

// Two regions split at column `edge`: grey 60 / 180 (+ seeded texture of +/- 8 grey levels),
// disparity `left_d` / `right_d`.
void TwoRegions(cv::Size size, int edge, float left_d, float right_d, cv::Mat& guide,
                cv::Mat& disparity) {
  cv::RNG rng(11);
  guide.create(size, CV_32F);
  rng.fill(guide, cv::RNG::UNIFORM, -8.0, 8.0);
  disparity.create(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      guide.at<float>(y, x) += x < edge ? 60.0f : 180.0f;
      disparity.at<float>(y, x) = x < edge ? left_d : right_d;
    }
  }
}

TEST(WeightedMedian, RemovesIsolatedFalseWinnersAndKeepsTheEdge) {
  const cv::Size size(120, 80);
  const int edge = 57;
  const float d_left = 10.25f, d_right = 30.75f;
  cv::Mat guide, truth;
  TwoRegions(size, edge, d_left, d_right, guide, truth);
  // 5 % false winners anywhere in the range, 2 % failed checks (NaN).
  cv::Mat noisy = truth.clone();
  cv::RNG rng(12);
  int outliers = 0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double u = rng.uniform(0.0, 1.0);
      if (u < 0.05) {
        noisy.at<float>(y, x) = static_cast<float>(rng.uniform(0.0, 64.0));
        ++outliers;
      } else if (u < 0.07) {
        noisy.at<float>(y, x) = std::numeric_limits<float>::quiet_NaN();
      }
    }
  }
  ASSERT_GT(outliers, 300);
  const cv::Mat votes = noisy == noisy;  // the checked pixels change, the others stay NaN
  cv::Mat out;
  WeightedMedianFilter(guide, noisy, votes, WeightedMedianParams{}, out);
  int wrong = 0, still_nan = 0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const float o = out.at<float>(y, x);
      if (!votes.at<uchar>(y, x)) {
        still_nan += std::isnan(o);
        continue;
      }
      // The exact region value, up to the column next to the edge: the grey weights keep the
      // other region's votes (120 grey levels away) out.
      if (o != truth.at<float>(y, x)) ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(still_nan, cv::countNonZero(votes == 0));
}

TEST(WeightedMedian, KeepsSubPixelValuesOverAWideRange) {
  // A plane over Aloe's range (0..223) seen under a uniform guide: the weights are symmetric,
  // so the median of each window is its centre. A filter that quantizes a float input to 256
  // levels over its range (cv::ximgproc::weightedMedianFilter: 0.445 px here) fails this.
  const cv::Size size(100, 60);
  const cv::Mat guide(size, CV_32F, cv::Scalar(100.0f));
  cv::Mat plane(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) plane.at<float>(y, x) = 0.0371f * x + 3.65f * y;
  }
  cv::Mat out;
  WeightedMedianFilter(guide, plane, cv::Mat(), WeightedMedianParams{}, out);
  const cv::Rect inner(10, 10, 80, 40);
  double max_error = 0.0;
  cv::minMaxLoc(cv::abs(out(inner) - plane(inner)), nullptr, &max_error);
  EXPECT_LT(max_error, 1e-3);
}

TEST(WeightedMedian, RejectsMismatchedInput) {
  cv::Mat guide(10, 10, CV_32F, cv::Scalar(1.0f)), d(10, 12, CV_32F, cv::Scalar(0.0f)), out;
  EXPECT_ANY_THROW(WeightedMedianFilter(guide, d, cv::Mat(), WeightedMedianParams{}, out));
}

}  // namespace
}  // namespace fabricqa::stereo
