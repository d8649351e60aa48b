#pragma once
// Beyond the thesis: a grey image with its local contrast equalized, for the second peak fit of a
// narrow-fit level (MatchOptions::normalized_fit_weight).
//
// Why: NCC's shift estimate over a window is the disparity averaged with weights that grow with
// the square of the local grey gradient. Where the albedo follows the relief (denim: the white
// weft shows between the indigo warp floats, so the stripes' edges lie on the lower flanks of the
// twill ridges), the high-contrast edges dominate every window and the estimate reads the
// disparity there: on the simulated denim the heights came out 0.019 mm low on average and three
// quarters of the twill's relief was missing. A window normalized by its own contrast weighs the
// faint fibre texture on the indigo as much as the edges.
#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

// (g - box mean) / sqrt(box variance of that + floor_grey^2), times a fixed gain so textured
// windows keep a grey-level std of about 20 (sigma_t keeps its meaning); window_px: the box (odd);
// floor_grey: contrast below this (grey levels) is not amplified, so noise on flat areas stays
// small. CV_32F in, CV_32F out.
// energy (optional): the local energy itself, the box mean of (g - box mean)^2 (grey levels^2),
// which NarrowFitPair::left_energy takes.
cv::Mat NormalizeLocalContrast(const cv::Mat& grey, int window_px, double floor_grey,
                               cv::Mat* energy = nullptr);

}  // namespace fabricqa::stereo
