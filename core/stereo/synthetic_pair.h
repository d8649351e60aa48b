#pragma once
// Rectified pairs with exactly known disparity, for tests and benchmarks: the scene texture is a
// cubic B-spline over random control values, so both views are sampled from one continuous
// function at exact positions (no interpolation error in the ground truth).
#include <cstdint>

#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

struct SyntheticPlaneSpec {
  cv::Size size{640, 480};
  // Left-view disparity d(x, y) = d0 + dx * x + dy * y (px), x_right = x_left - d.
  double d0 = 20.0, dx = 0.01, dy = 0.005;
  double vertical_px = 0.0;   // y_right = y_left + vertical_px
  double contrast = 40.0;     // std of the texture (grey levels)
  double noise = 1.0;         // std of additive noise per view (grey levels)
  std::uint64_t seed = 1;
};

struct SyntheticPair {
  cv::Mat left, right;  // CV_8U
  cv::Mat disparity;    // CV_32F, exact left-view disparity
};

SyntheticPair MakeSlantedPlanePair(const SyntheticPlaneSpec& spec);

}  // namespace fabricqa::stereo
