#pragma once
// The joint weighted median of a disparity map (Ma et al., "Constant time weighted median
// filtering for stereo matching and beyond", ICCV 2013; the post-processing of Hosni et al.'s
// cost-volume filtering): each pixel takes the value that splits the weights of its window's
// disparities in half, a neighbour weighing exp(-dI^2 / 2 sigma_grey^2) exp(-r^2 / 2
// sigma_space^2) by its grey-level difference dI and distance r. It removes isolated false
// winners and follows the guide's edges. Written here rather than taken from
// cv::ximgproc::weightedMedianFilter, which quantizes a float input to 256 levels over its
// range (Aloe's 0..223: ~0.9 px steps, bad>0.5 43.6 -> 46.6 %).
#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

struct WeightedMedianParams {
  int radius_px = 9;
  float sigma_grey = 25.5f;  // grey levels (0..255 scale)
  float sigma_space_px = 9.0f;
};

// guide: CV_32F grey or CV_32FC3 colour (dI = the mean of the channels' differences), 0..255
// scale; disparity: CV_32F, non-finite = no vote; only pixels where `where` is
// non-zero change (empty = all; a non-finite pixel there takes its window's median). A pixel
// with no finite vote in its window keeps its value. out may be disparity.
void WeightedMedianFilter(const cv::Mat& guide, const cv::Mat& disparity, const cv::Mat& where,
                          const WeightedMedianParams& params, cv::Mat& out);

}  // namespace fabricqa::stereo
