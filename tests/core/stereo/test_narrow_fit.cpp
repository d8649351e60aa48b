// The level without phase 2: the streaming narrow fit against the whole-image NCC it replaces,
// and the matcher's accuracy when its finest level takes that path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "core/stereo/evaluate.h"
#include "core/stereo/matcher.h"
#include "core/stereo/narrow_fit.h"
#include "core/stereo/ncc.h"
#include "core/stereo/synthetic_pair.h"
#include "core/stereo/warp.h"

namespace fabricqa::stereo {
namespace {

SyntheticPair Plane(std::uint64_t seed, double vertical_px = 0.0) {
  SyntheticPlaneSpec spec;
  spec.size = cv::Size(320, 240);
  spec.d0 = 12.3;
  spec.dx = 0.01;
  spec.dy = 0.005;
  spec.vertical_px = vertical_px;
  spec.seed = seed;
  return MakeSlantedPlanePair(spec);
}

// Catmull-Rom resampling written out per pixel, edges replicated: the reference for the
// vectorized rows (8 pixels at a time with gathers, a scalar tail).
float CatmullRomAt(const cv::Mat& img, float xs, float ys) {
  auto weights = [](float t, float* w) {
    const float t2 = t * t, t3 = t2 * t;
    w[0] = 0.5f * (-t3 + 2.0f * t2 - t);
    w[1] = 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f);
    w[2] = 0.5f * (-3.0f * t3 + 4.0f * t2 + t);
    w[3] = 0.5f * (t3 - t2);
  };
  const float fx = std::floor(xs), fy = std::floor(ys);
  float wx[4], wy[4];
  weights(xs - fx, wx);
  weights(ys - fy, wy);
  double s = 0.0;
  for (int k = 0; k < 4; ++k) {
    const int yy = std::clamp(static_cast<int>(fy) - 1 + k, 0, img.rows - 1);
    for (int m = 0; m < 4; ++m) {
      const int xx = std::clamp(static_cast<int>(fx) - 1 + m, 0, img.cols - 1);
      s += wy[k] * wx[m] * img.at<float>(yy, xx);
    }
  }
  return static_cast<float>(s);
}

// WarpRight's largest difference from Catmull-Rom at the same positions (vertical: empty = none),
// the clamping at the image edges as WarpRight does.
double WorstWarpError(const cv::Mat& right, const cv::Mat& d, const cv::Mat& vertical) {
  cv::Mat out;
  WarpRight(right, d, vertical, out);
  double worst = 0.0;
  for (int y = 0; y < right.rows; ++y) {
    for (int x = 0; x < right.cols; ++x) {
      const float xs = std::clamp(x - d.at<float>(y, x), -2.0f, right.cols + 1.0f);
      const float ys = vertical.empty() ? static_cast<float>(y)
                                        : std::clamp(y + vertical.at<float>(y, x), 0.0f, right.rows - 1.0f);
      worst = std::max(worst, double(std::abs(out.at<float>(y, x) - CatmullRomAt(right, xs, ys))));
    }
  }
  return worst;
}

TEST(Warp, MatchesCatmullRomAtFractionalPositionsAndEdges) {
  cv::Mat right(37, 53, CV_32F);  // 53 = 6 x 8 + a tail of 5
  cv::RNG rng(11);
  rng.fill(right, cv::RNG::UNIFORM, 0.0, 255.0);
  cv::Mat d(right.size(), CV_32F), v(right.size(), CV_32F);
  rng.fill(d, cv::RNG::UNIFORM, -4.0, 9.0);   // partners beyond both image edges
  rng.fill(v, cv::RNG::UNIFORM, -1.6, 1.6);
  v.row(3).setTo(0.0f);
  for (const bool with_vertical : {false, true}) {
    EXPECT_LT(WorstWarpError(right, d, with_vertical ? v : cv::Mat()), 1e-3) << "vertical " << with_vertical;
  }
}

// Smooth estimates, as the matcher resamples along: groups of 8 pixels that read consecutive
// columns (slope 0), columns up to 16 apart (compressed, slope 0.6) or repeated ones (stretched,
// slope -0.5) take loads and permutes instead of gathers; vertical offsets that cross a row
// inside a group, and the image ends, take the gathers.
TEST(Warp, SmoothEstimatesMatchCatmullRom) {
  cv::Mat right(29, 203, CV_32F);
  cv::RNG rng(13);
  rng.fill(right, cv::RNG::UNIFORM, 0.0, 255.0);
  for (const float slope : {0.0f, 0.6f, -0.5f, 0.01f}) {
    cv::Mat d(right.size(), CV_32F), v(right.size(), CV_32F);
    for (int y = 0; y < d.rows; ++y) {
      for (int x = 0; x < d.cols; ++x) {
        d.at<float>(y, x) = 7.3f + slope * x + 0.02f * y;
        v.at<float>(y, x) = 0.3f + 0.004f * x - 0.05f * y;
      }
    }
    for (const bool with_vertical : {false, true}) {
      const double worst = WorstWarpError(right, d, with_vertical ? v : cv::Mat());
      EXPECT_LT(worst, 1e-3) << "slope " << slope << ", vertical " << with_vertical;
    }
  }
}

TEST(NarrowFit, SamplesTheSameNccAsTheWholeImagePasses) {
  const SyntheticPair p = Plane(21, 0.3);
  cv::Mat left, right;
  p.left.convertTo(left, CV_32F);
  p.right.convertTo(right, CV_32F);
  // An estimate 0.3 px off the truth with a wave in it, a vertical offset, and a few rows
  // without vertical offset: every branch of the resampling.
  cv::Mat d_up = p.disparity.clone(), vertical(left.size(), CV_32F);
  for (int y = 0; y < d_up.rows; ++y) {
    for (int x = 0; x < d_up.cols; ++x) {
      d_up.at<float>(y, x) += 0.3f * std::sin(0.05f * x);
      vertical.at<float>(y, x) = y < 10 ? 0.0f : 0.3f;
    }
  }
  MatchOptions opt;
  const WindowStats ls = ComputeWindowStats(left, opt.window_px);
  cv::Mat lr_ok(left.size(), CV_8U, cv::Scalar(255));
  const NarrowFitResult fit = NarrowFit(left, right, d_up, vertical, lr_ok, opt, true);

  cv::Mat warped, rho[3], product, box;
  WarpRight(right, d_up, vertical, warped);
  const WindowStats ws = ComputeWindowStats(warped, opt.window_px);
  for (int k = 0; k < 3; ++k) {
    NccAtShift(left, ls, warped, ws, k - 1, 0, opt.window_px, rho[k], product, box);
  }
  EXPECT_LT(cv::norm(fit.rho_centre, rho[1], cv::NORM_INF), 1e-3);
  EXPECT_LT(cv::norm(fit.left_std, ls.std, cv::NORM_INF), 1e-3);
  {
    // The verification's mask (textured, NCC at the estimate below verify_rho_t), with a
    // threshold that splits this plane's windows; without the maps the rest is the same.
    MatchOptions v = opt;
    std::vector<float> values(rho[1].begin<float>(), rho[1].end<float>());
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    v.verify_rho_t = values[values.size() / 2];
    const NarrowFitResult lean = NarrowFit(left, right, d_up, vertical, lr_ok, v);
    EXPECT_TRUE(lean.rho_centre.empty());
    EXPECT_TRUE(lean.left_std.empty());
    EXPECT_EQ(cv::norm(lean.disparity, fit.disparity, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::countNonZero(lean.good != fit.good), 0);
    int weak = 0, wrong = 0;
    for (int y = 0; y < left.rows; ++y) {
      for (int x = 0; x < left.cols; ++x) {
        const float c = rho[1].at<float>(y, x), sd = ls.std.at<float>(y, x);
        if (std::abs(c - static_cast<float>(v.verify_rho_t)) < 1e-3f || std::abs(sd - 1.0f) < 1e-3f) continue;
        const bool expect = sd > v.sigma_t && c < v.verify_rho_t;
        weak += expect;
        if (expect != (lean.weak.at<uchar>(y, x) != 0)) ++wrong;
      }
    }
    EXPECT_GT(weak, static_cast<int>(left.total() / 4));
    EXPECT_EQ(wrong, 0);
  }
  // The peak test uses all three shifts: where the whole-image NCC has a clear peak at the
  // centre the streaming pass must call the pixel good, and the reverse.
  int disagree = 0, clear = 0;
  for (int y = 0; y < left.rows; ++y) {
    for (int x = 1; x + 1 < left.cols; ++x) {
      const float c = rho[1].at<float>(y, x);
      const float margin = c - std::max(rho[0].at<float>(y, x), rho[2].at<float>(y, x));
      if (std::abs(margin) < 1e-3f || std::abs(c - static_cast<float>(opt.rho_t)) < 1e-3f) continue;
      const bool expect_good = margin > 0 && c > opt.rho_t && ls.std.at<float>(y, x) > opt.sigma_t &&
                               x - d_up.at<float>(y, x) >= 0.0f;
      ++clear;
      if (expect_good != (fit.good.at<uchar>(y, x) != 0)) ++disagree;
    }
  }
  EXPECT_GT(clear, left.total() / 2);
  EXPECT_EQ(disagree, 0);
  EXPECT_GT(cv::countNonZero(fit.good), static_cast<int>(left.total() / 2));
}

TEST(NarrowFit, NccAlongDisparityMatchesResamplingThenNcc) {
  const SyntheticPair p = Plane(23, 0.4);
  cv::Mat left, right;
  p.left.convertTo(left, CV_32F);
  p.right.convertTo(right, CV_32F);
  cv::Mat d = p.disparity + 0.2, vertical(left.size(), CV_32F, cv::Scalar(0.4));
  const std::vector<float> offsets = {-0.25f, 0.0f, 0.5f};
  std::vector<cv::Mat> rho;
  NccAlongDisparity(left, right, d, vertical, offsets, 5, rho);
  ASSERT_EQ(rho.size(), offsets.size());
  const WindowStats ls = ComputeWindowStats(left, 5);
  for (size_t i = 0; i < offsets.size(); ++i) {
    cv::Mat warped, expected, product, box;
    WarpRight(right, d + offsets[i], vertical, warped);
    NccAtShift(left, ls, warped, ComputeWindowStats(warped, 5), 0, 0, 5, expected, product, box);
    EXPECT_LT(cv::norm(rho[i], expected, cv::NORM_INF), 1e-3) << "offset " << offsets[i];
  }
  // The true disparity (offset -0.2) correlates better than 0.7 px off it.
  EXPECT_GT(cv::mean(rho[0])[0], cv::mean(rho[2])[0] + 0.05);
}

TEST(NarrowFit, SearchBandMatchesShiftByShiftTracking) {
  const SyntheticPair p = Plane(24);
  cv::Mat left, right;
  p.left.convertTo(left, CV_32F);
  p.right.convertTo(right, CV_32F);
  // An estimate 1.6 px off: the winners lie at shift 2 mostly, a few at 1.
  cv::Mat warped, d = p.disparity - 1.6;
  WarpRight(right, d, cv::Mat(), warped);
  const WindowStats ls = ComputeWindowStats(left, 5), ws = ComputeWindowStats(warped, 5);
  ShiftTracker streamed, expected;
  cv::Mat centre;
  SearchBand(left, ls, warped, ws, 4, 5, streamed, centre);
  expected.Reset(left.size());
  cv::Mat rho, product, box, expected_centre;
  for (int s = -4; s <= 4; ++s) {
    NccAtShift(left, ls, warped, ws, s, 0, 5, rho, product, box);
    expected.Add(s, rho);
    if (s == 0) expected_centre = rho.clone();
  }
  EXPECT_LT(cv::norm(centre, expected_centre, cv::NORM_INF), 1e-3);
  EXPECT_LT(cv::norm(streamed.best_rho, expected.best_rho, cv::NORM_INF), 1e-3);
  // Ties within float noise may pick the other shift (and so other neighbours); there must be
  // next to none, and the neighbours agree wherever the winner does.
  cv::Mat differ = streamed.best_shift != expected.best_shift;
  EXPECT_LT(cv::countNonZero(differ), static_cast<int>(left.total() / 1000));
  const cv::Mat same = streamed.best_shift == expected.best_shift;
  EXPECT_LT(cv::norm(streamed.rho_before, expected.rho_before, cv::NORM_INF, same), 1e-3);
  EXPECT_LT(cv::norm(streamed.rho_after, expected.rho_after, cv::NORM_INF, same), 1e-3);
  cv::Mat at_two = streamed.best_shift == 2;
  EXPECT_GT(cv::countNonZero(at_two), static_cast<int>(left.total() / 2));
}

TEST(NarrowFit, FinestLevelWithoutPhase2StaysSubPixel) {
  const SyntheticPair p = Plane(22);
  MatchOptions o;
  o.phase2_max_pixels = 2e4;  // level 0 (77 kpx) takes the narrow fit, the coarser ones phase 2
  o.min_coarse_px = 40;
  MatchResult r = Match(p.left, p.right, 6, 24, o);
  cv::Mat mask(p.left.size(), CV_8U, cv::Scalar(255));
  mask.colRange(0, 30).setTo(0);
  const DisparityErrors e = EvaluateDisparity(r.disparity, p.disparity, mask, {0.5});
  EXPECT_GT(r.valid_fraction, 0.9);
  EXPECT_LT(e.rms, 0.15);
  EXPECT_LT(e.bad_percent[0], 1.0);
}

}  // namespace
}  // namespace fabricqa::stereo
