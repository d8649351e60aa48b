#pragma once
// Wrinkle map components -> one-pixel skeleton -> polylines (pixel chains) between end points
// and junctions; closed loops become closed chains.
#include <vector>

#include <opencv2/core.hpp>

namespace fabricqa {

// `mask`: CV_8UC1, non-zero = wrinkle pixel. Returns 8-connected pixel chains of the skeleton,
// each ordered along the wrinkle; spurs shorter than `min_spur_px` hanging off a junction are
// dropped (thinning artefacts).
std::vector<std::vector<cv::Point>> TraceWrinkleChains(const cv::Mat& mask, int min_spur_px = 3);

// Moving average (window 2 * half + 1, shrinking at the ends) of a chain.
std::vector<cv::Point2d> SmoothChain(const std::vector<cv::Point>& chain, int half = 2);
double ChainLength(const std::vector<cv::Point2d>& points);

}  // namespace fabricqa
