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

// Joins chains end to end where two ends lie within `max_gap_px` of each other and the chains
// continue each other: each end's outward direction (over `direction_px` pixels) within
// `max_angle_deg` of the other's reversed, the gap ahead of both ends and at most 3/4
// of `max_gap_px` to their side. Chains that meet at a
// junction (a shared node pixel) are joined the same way, the straightest pairs first, so that a
// wrinkle crossing another one stays one chain. A bridged gap is filled by a straight pixel line.
std::vector<std::vector<cv::Point>> LinkChains(std::vector<std::vector<cv::Point>> chains, double max_gap_px,
                                               double max_angle_deg, int direction_px = 6);

// Moving average (window 2 * half + 1, shrinking at the ends) of a chain.
std::vector<cv::Point2d> SmoothChain(const std::vector<cv::Point>& chain, int half = 2);
double ChainLength(const std::vector<cv::Point2d>& points);

}  // namespace fabricqa
