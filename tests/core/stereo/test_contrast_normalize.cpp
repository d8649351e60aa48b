// The contrast-normalized second peak fit (MatchOptions::normalized_fit_weight): the
// normalization itself, the merge of the two fits, and the case it is for, a scene whose albedo
// follows its relief.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/stereo/contrast_normalize.h"
#include "core/stereo/evaluate.h"
#include "core/stereo/matcher.h"
#include "core/stereo/narrow_fit.h"
#include "core/stereo/synthetic_pair.h"

namespace fabricqa::stereo {
namespace {

cv::Mat RandomTexture(cv::Size size, std::uint64_t seed) {
  cv::Mat g(size, CV_32F);
  cv::RNG rng(seed);
  rng.fill(g, cv::RNG::UNIFORM, 0.0, 255.0);
  cv::GaussianBlur(g, g, cv::Size(), 1.2);
  return g;
}

// The same formula from whole-image OpenCV box filters (their default border, reflect-101).
cv::Mat ReferenceNormalization(const cv::Mat& g, int window_px, double floor_grey) {
  cv::Mat mean, energy, out;
  cv::boxFilter(g, mean, CV_32F, cv::Size(window_px, window_px));
  const cv::Mat detail = g - mean;
  cv::boxFilter(detail.mul(detail), energy, CV_32F, cv::Size(window_px, window_px));
  cv::sqrt(energy + floor_grey * floor_grey, energy);
  cv::divide(detail, energy, out, 20.0);
  return out;
}

TEST(ContrastNormalize, MatchesWholeImageBoxFiltersUpToTheBorders) {
  const cv::Mat g = RandomTexture(cv::Size(131, 77), 3);
  for (int window : {3, 5, 7}) {
    cv::Mat energy;
    const cv::Mat ours = NormalizeLocalContrast(g, window, 2.0, &energy);
    const cv::Mat reference = ReferenceNormalization(g, window, 2.0);
    EXPECT_LT(cv::norm(ours, reference, cv::NORM_INF), 1e-3) << "window " << window;
    cv::Mat mean, reference_energy;
    cv::boxFilter(g, mean, CV_32F, cv::Size(window, window));
    const cv::Mat detail = g - mean;
    cv::boxFilter(detail.mul(detail), reference_energy, CV_32F, cv::Size(window, window));
    EXPECT_LT(cv::norm(energy, reference_energy, cv::NORM_INF), 1e-3 * cv::norm(reference_energy, cv::NORM_INF));
  }
  // A single row and a single column (the reflection's degenerate cases) do not crash and stay finite.
  for (const cv::Mat& thin : {g.row(5).clone(), g.col(7).clone()}) {
    const cv::Mat n = NormalizeLocalContrast(thin, 3, 2.0);
    EXPECT_TRUE(cv::checkRange(n));
  }
}

TEST(ContrastNormalize, EqualizesContrastButNotNoiseOnFlatAreas) {
  // Left half: texture at 1/8 of the right half's contrast; a flat strip with noise of 0.3 grey
  // levels at the bottom.
  // (x 4: the dim half's local contrast, ~10 grey levels, stands well above the floor.)
  cv::Mat g = (RandomTexture(cv::Size(200, 120), 5) - 127.5) * 4.0;
  g.colRange(0, 100) *= 0.125;
  cv::Mat noise(40, 200, CV_32F);
  cv::RNG(9).fill(noise, cv::RNG::NORMAL, 0.0, 0.3);
  noise.copyTo(g.rowRange(80, 120));
  const cv::Mat n = NormalizeLocalContrast(g, 3, 2.0);
  cv::Scalar mean, dim, bright, flat;
  cv::meanStdDev(n(cv::Rect(10, 10, 80, 60)), mean, dim);
  cv::meanStdDev(n(cv::Rect(110, 10, 80, 60)), mean, bright);
  cv::meanStdDev(n(cv::Rect(10, 90, 180, 25)), mean, flat);
  cv::Scalar before_dim, before_bright;
  cv::meanStdDev(g(cv::Rect(10, 10, 80, 60)), mean, before_dim);
  cv::meanStdDev(g(cv::Rect(110, 10, 80, 60)), mean, before_bright);
  EXPECT_NEAR(before_bright[0] / before_dim[0], 8.0, 0.5);
  EXPECT_LT(bright[0] / dim[0], 1.5);  // 8 : 1 before
  EXPECT_GT(bright[0] / dim[0], 0.95);
  EXPECT_LT(flat[0], 0.25 * bright[0]);  // the floor keeps the flat strip's noise small
}

TEST(NarrowFit, MergesTheSecondPairsFit) {
  SyntheticPlaneSpec spec;
  spec.size = cv::Size(240, 160);
  spec.d0 = 12.3;
  const SyntheticPair p = MakeSlantedPlanePair(spec);
  cv::Mat left, right;
  p.left.convertTo(left, CV_32F);
  p.right.convertTo(right, CV_32F);
  cv::Mat d_up = p.disparity + 0.3;
  cv::Mat lr_ok(left.size(), CV_8U, cv::Scalar(255));
  const MatchOptions opt;
  NarrowFitPair second;
  second.left = NormalizeLocalContrast(left, 3, 2.0);
  second.right = NormalizeLocalContrast(right, 3, 2.0);
  const NarrowFitResult a = NarrowFit(left, right, d_up, cv::Mat(), lr_ok, opt);
  const NarrowFitResult b = NarrowFit(second.left, second.right, d_up, cv::Mat(), lr_ok, opt);
  for (float weight : {0.0f, 0.7f, 1.0f}) {
    second.weight = weight;
    const NarrowFitResult m = NarrowFit(left, right, d_up, cv::Mat(), lr_ok, opt, false, &second);
    EXPECT_EQ(cv::countNonZero(m.weak != a.weak), 0);
    int both = 0, only_second = 0, wrong = 0;
    for (int y = 0; y < left.rows; ++y) {
      for (int x = 0; x < left.cols; ++x) {
        const bool ga = a.good.at<uchar>(y, x) != 0, gb = b.good.at<uchar>(y, x) != 0;
        const float da = a.disparity.at<float>(y, x), db = b.disparity.at<float>(y, x);
        float expect = da;
        if (ga && gb) {
          expect = da + weight * (db - da);
          ++both;
        } else if (gb) {
          expect = db;
          ++only_second;
        }
        if (std::abs(m.disparity.at<float>(y, x) - expect) > 1e-5f) ++wrong;
        if ((m.good.at<uchar>(y, x) != 0) != (ga || gb)) ++wrong;
      }
    }
    EXPECT_EQ(wrong, 0) << "weight " << weight;
    EXPECT_GT(both, static_cast<int>(left.total() / 2));
  }
  // Per pixel, from the left's energy: the weight where the 5 x 5 window's contrast sits on half
  // of its pixels' worth or fewer ((sum e)^2 / (25 sum e^2) <= 0.5), 0 where it is even.
  second.weight = 0.8f;
  second.full_share = 0.5f;
  cv::Mat energy;
  NormalizeLocalContrast(left, 3, 2.0, &energy);
  // Half of the image with its contrast on a few pixels (a sparse set of bright dots), a
  // quarter with it even, the rest as the texture has it.
  energy.colRange(0, energy.cols / 2).setTo(0.5f);
  energy.colRange(energy.cols / 2, 3 * energy.cols / 4).setTo(50.0f);
  for (int y = 0; y < energy.rows; y += 3) {
    for (int x = 0; x < energy.cols / 2; x += 3) energy.at<float>(y, x) = 400.0f;
  }
  second.left_energy = energy;
  const NarrowFitResult m = NarrowFit(left, right, d_up, cv::Mat(), lr_ok, opt, false, &second);
  cv::Mat s1, s2;
  cv::boxFilter(energy, s1, CV_32F, cv::Size(5, 5), cv::Point(-1, -1), false);
  cv::boxFilter(energy.mul(energy), s2, CV_32F, cv::Size(5, 5), cv::Point(-1, -1), false);
  int wrong = 0, full = 0, none = 0;
  for (int y = 0; y < left.rows; ++y) {
    for (int x = 0; x < left.cols; ++x) {
      if (!a.good.at<uchar>(y, x) || !b.good.at<uchar>(y, x)) continue;
      const float share = s1.at<float>(y, x) * s1.at<float>(y, x) / (25.0f * s2.at<float>(y, x));
      const float weight = std::clamp(0.8f * (1.0f - share) / 0.5f, 0.0f, 0.8f);
      full += weight == 0.8f;
      none += weight < 0.05f;
      const float da = a.disparity.at<float>(y, x), db = b.disparity.at<float>(y, x);
      if (std::abs(m.disparity.at<float>(y, x) - (da + weight * (db - da))) > 1e-4f) ++wrong;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(full, static_cast<int>(left.total() / 5));
  EXPECT_GT(none, static_cast<int>(left.total() / 10));
}

// A ridged surface whose albedo follows the ridges, as denim's: bright stripes (the weft) on the
// lower flanks, dark (the warp floats) over the crests, faint fine texture everywhere.
struct RidgedScene {
  static constexpr double kPeriodPx = 14.0, kAmplitudePx = 0.4, kBaseDisparityPx = 15.0;
  std::vector<cv::Vec4d> waves;  // kx, ky, phase, amplitude of the fine texture
  explicit RidgedScene(std::uint64_t seed) {
    cv::RNG rng(seed);
    for (int i = 0; i < 40; ++i) {
      const double wavelength = rng.uniform(2.2, 6.0), angle = rng.uniform(0.0, CV_PI);
      const double k = 2 * CV_PI / wavelength;
      waves.emplace_back(k * std::cos(angle), k * std::sin(angle), rng.uniform(0.0, 2 * CV_PI), 1.0 / 40);
    }
  }
  double Phase(double x, double y) const { return 2 * CV_PI * (x + 0.5 * y) / kPeriodPx; }
  double Disparity(double x, double y) const { return kBaseDisparityPx + kAmplitudePx * std::sin(Phase(x, y)); }
  double Albedo(double x, double y) const {
    const double m = 0.5 + 0.5 * std::sin(Phase(x, y));
    const double t = std::clamp(m / 0.5, 0.0, 1.0), dark = t * t * (3 - 2 * t);
    double fine = 0;
    for (const cv::Vec4d& w : waves) fine += w[3] * std::cos(w[0] * x + w[1] * y + w[2]);
    const double base = 200.0 + (40.0 - 200.0) * dark;
    return base * (1.0 + 1.2 * fine);
  }
};

TEST(Match, ContrastNormalizedFitRecoversReliefWhereTheAlbedoFollowsIt) {
  const RidgedScene scene(17);
  const cv::Size size(320, 240);
  cv::Mat left(size, CV_32F), right(size, CV_32F), truth(size, CV_32F);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      left.at<float>(y, x) = static_cast<float>(scene.Albedo(x, y));
      truth.at<float>(y, x) = static_cast<float>(scene.Disparity(x, y));
      // The right view's pixel x shows the left view's point x_l = x + d(x_l).
      double xl = x + RidgedScene::kBaseDisparityPx;
      for (int i = 0; i < 8; ++i) xl = x + scene.Disparity(xl, y);
      right.at<float>(y, x) = static_cast<float>(scene.Albedo(xl, y));
    }
  }
  cv::Mat noise(size, CV_32F);
  cv::RNG rng(23);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.5);
  left += noise;
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.5);
  right += noise;
  cv::Mat mask(size, CV_8U, cv::Scalar(0));
  mask(cv::Rect(30, 10, size.width - 40, size.height - 20)).setTo(255);
  auto errors = [&](double weight, double& mean_error) {
    MatchOptions o;
    o.phase2_max_pixels = 2e4;  // level 0 takes the narrow fit, as a full-resolution pair does
    o.min_coarse_px = 40;
    o.normalized_fit_weight = weight;
    // The views have no vertical disparity: the narrow fit alone (on these oblique ridges the
    // vertical fit's offsets are rejected or not depending on the weight, which would blur what
    // this test measures).
    o.vertical_search_px = 0.0;
    const MatchResult r = Match(left, right, 8, 24, o);
    cv::Mat e = r.disparity - truth;
    mean_error = cv::mean(e, mask)[0];
    return EvaluateDisparity(r.disparity, truth, mask, {0.5});
  };
  double mean_plain = 0, mean_normalized = 0;
  const DisparityErrors plain = errors(0.0, mean_plain);
  const DisparityErrors normalized = errors(0.7, mean_normalized);
  RecordProperty("rms_plain", std::to_string(plain.rms));
  RecordProperty("rms_normalized", std::to_string(normalized.rms));
  std::printf("ridged scene: RMS %.4f -> %.4f px, mean error %.4f -> %.4f px\n", plain.rms,
              normalized.rms, mean_plain, mean_normalized);
  // Measured: RMS 0.286 -> 0.202 px, mean -0.136 -> -0.101 px. (Before the vertical field was
  // checked, the vertical search found an offset on these ridges that is not there, and it
  // happened to pull both means towards the truth: -0.062 -> -0.022 px, RMS 0.279 -> 0.204.)
  EXPECT_LT(normalized.rms, 0.8 * plain.rms);
  EXPECT_LT(std::abs(mean_normalized), 0.85 * std::abs(mean_plain));
}

}  // namespace
}  // namespace fabricqa::stereo
