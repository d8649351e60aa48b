// The matcher's validity and confidence pass against the image-wide code it replaced (a box
// filter of the good-match mask, then a loop per pixel), on random maps that take every rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/stereo/validity.h"

namespace fabricqa::stereo {
namespace {

TEST(Validity, MatchesTheBoxFilterAndPerPixelRule) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const cv::Size size(83, 67);  // stripes of unequal height, a row tail after 8-wide groups
  cv::RNG rng(17);
  for (const int radius : {0, 2, 8}) {
    cv::Mat disparity(size, CV_32F), good(size, CV_8U), refuted(size, CV_8U);
    PeakModel model;
    model.mu.create(size, CV_32F);
    model.inv_k.create(size, CV_32F);
    model.rho0.create(size, CV_32F);
    rng.fill(disparity, cv::RNG::UNIFORM, 5.0, 30.0);   // partners left of the image too
    rng.fill(model.mu, cv::RNG::UNIFORM, 5.0, 30.0);
    rng.fill(model.inv_k, cv::RNG::UNIFORM, 0.02, 4.0);
    rng.fill(model.rho0, cv::RNG::UNIFORM, 0.0, 1.2);
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        // Sparse good matches with an empty band (pixels without support) in the middle.
        const bool empty = y > 25 && y < 45;
        good.at<uchar>(y, x) = !empty && rng.uniform(0, 10) == 0 ? 255 : 0;
        refuted.at<uchar>(y, x) = rng.uniform(0, 20) == 0 ? 255 : 0;
        const float d = disparity.at<float>(y, x);
        if (rng.uniform(0, 30) == 0) disparity.at<float>(y, x) = kInf;
        if (rng.uniform(0, 30) == 0) disparity.at<float>(y, x) = std::nanf("");
        if (rng.uniform(0, 10) == 0) model.mu.at<float>(y, x) = d;  // the narrow fit's e = 0
      }
    }
    const float lo = 8.0f, hi = 27.0f;
    for (const bool with_refuted : {false, true}) {
      const cv::Mat no = with_refuted ? refuted : cv::Mat();
      cv::Mat d = disparity.clone(), confidence;
      const ValiditySummary summary = ValidateDisparity(d, good, model, no, radius, lo, hi, confidence);

      cv::Mat ref = disparity.clone(), ref_conf(size, CV_32F), g, support;
      good.convertTo(g, CV_32F, 1.0 / 255.0);
      const int k = 2 * radius + 1;
      cv::boxFilter(g, support, CV_32F, cv::Size(k, k), cv::Point(-1, -1), true,
                    cv::BORDER_CONSTANT);
      long long valid = 0;
      float ref_lo = kInf, ref_hi = -kInf;
      for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < size.width; ++x) {
          float& dv = ref.at<float>(y, x);
          const float s = support.at<float>(y, x), xr = x - dv;
          const bool ok = std::isfinite(dv) && s > 0.0f && xr >= 0.0f && xr <= size.width - 1 &&
                          dv >= lo && dv <= hi && !(with_refuted && refuted.at<uchar>(y, x));
          float& c = ref_conf.at<float>(y, x);
          if (!ok) {
            dv = kInf;
            c = 0.0f;
            continue;
          }
          if (good.at<uchar>(y, x)) {
            const float e = dv - model.mu.at<float>(y, x);
            c = std::clamp(model.rho0.at<float>(y, x) * std::exp(-e * e * model.inv_k.at<float>(y, x)),
                           0.0f, 1.0f);
          } else {
            c = std::clamp(0.5f * s, 0.0f, 0.5f);
          }
          ++valid;
          ref_lo = std::min(ref_lo, dv);
          ref_hi = std::max(ref_hi, dv);
        }
      }
      ASSERT_GT(valid, 100);
      ASSERT_LT(valid, size.area() * 3 / 4);
      EXPECT_EQ(summary.valid, valid) << "radius " << radius;
      EXPECT_EQ(summary.min, ref_lo);
      EXPECT_EQ(summary.max, ref_hi);
      int differ = 0;
      double worst = 0.0;
      for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < size.width; ++x) {
          const float a = d.at<float>(y, x), b = ref.at<float>(y, x);
          if (!(a == b)) ++differ;
          worst = std::max(worst, double(std::abs(confidence.at<float>(y, x) - ref_conf.at<float>(y, x))));
        }
      }
      EXPECT_EQ(differ, 0) << "radius " << radius << ", refuted " << with_refuted;
      // The Gaussian's exp is a polynomial (core/stereo/fast_math.h); the support share is exact.
      EXPECT_LT(worst, 1e-6);
    }
  }
}

}  // namespace
}  // namespace fabricqa::stereo
