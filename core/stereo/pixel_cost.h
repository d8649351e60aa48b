#pragma once
// The per-pixel matching cost of Hosni et al.'s cost-volume filtering (TPAMI 2013), for the
// cost-filter option (MatchOptions::cost_filter_cost = "ad_gradient"): the colour absolute
// difference truncated at 7 grey levels and the difference of the horizontal grey gradients
// truncated at 2, weighted 0.11 / 0.89. A 5 x 5 NCC already aggregates over a window that does
// not know the edges: on a thin object of little texture (Tsukuba's lamp arm, 5 px wide in front
// of the poster) the background's texture dominates every window and wins. A per-pixel cost
// leaves all the support to the edge-aware filter.
#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

// One view prepared for the cost: its colour as CV_32FC3 on a 0..255 scale (empty for a grey
// input: the grey image stands in) and the horizontal gradient of its grey image.
struct PixelCostView {
  cv::Mat colour;   // CV_32FC3 or empty
  cv::Mat grey;     // CV_32F, the matcher's grey image
  cv::Mat grad_x;   // CV_32F, central difference / 2
};

// input: the image as the caller gave it (CV_8U / CV_16U / CV_32F, 1 or 3 channels; float is
// taken as 0..255); grey: the matcher's grey image of it.
PixelCostView PreparePixelCostView(const cv::Mat& input, const cv::Mat& grey);

// 1 - C / C_max (1 = identical) of the left pixel (x, y) with the right pixel (x - d, y), for
// every left pixel; the right column is clamped to the image.
void PixelSimilarityAtShift(const PixelCostView& left, const PixelCostView& right, int d,
                            cv::Mat& similarity);

// The same similarity of the left pixel (x, y) at a fractional disparity d: the right view
// linearly interpolated at x - d; 0 (the worst) where x - d is outside the right image.
float PixelSimilarityAt(const PixelCostView& left, const PixelCostView& right, int x, int y,
                        float d);

}  // namespace fabricqa::stereo
