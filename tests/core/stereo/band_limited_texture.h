#pragma once
// The seeded random texture the cost-filter and segment-plane scenes paint their surfaces with.
#include <cstdint>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace fabricqa::stereo::test {

// Band-limited random texture: Gaussian noise blurred by sigma 1 px, scaled to `mean_grey` with
// standard deviation `contrast` (grey levels), CV_32F.
inline cv::Mat BandLimitedTexture(cv::Size size, std::uint64_t seed, double mean_grey, double contrast) {
  cv::RNG rng(seed);
  cv::Mat t(size, CV_32F);
  rng.fill(t, cv::RNG::NORMAL, 0.0, 1.0);
  cv::GaussianBlur(t, t, cv::Size(0, 0), 1.0);
  cv::Scalar mean, std;
  cv::meanStdDev(t, mean, std);
  return (t - mean[0]) * (contrast / std[0]) + mean_grey;
}

}  // namespace fabricqa::stereo::test
