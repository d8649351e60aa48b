#pragma once
// Beyond the thesis: the geometric prior of the measurement set-up. The specimen lies on a flat
// table, so its disparity stays within a known relief of one plane d = a x + b y + c. On the
// coarsest pyramid level a low-contrast fabric (a plain weave at 1/16 scale) has little texture,
// and a cluster of false matches there survives the median and every finer level (whose band
// search cannot reach 60 px back): measured on the simulated rig, such clusters made most of the
// height RMS. The plane is fitted robustly to the coarse good matches; the coarse search and
// every finer estimate are then kept within the relief of it.
#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

struct DisparityPlane {
  double a = 0, b = 0, c = 0;  // d(x, y) = a x + b y + c, in the pixels of one level
  float At(int x, int y) const { return static_cast<float>(a * x + b * y + c); }
  // The same plane in the pixels of a level `factor` times finer.
  DisparityPlane Scaled(double factor) const { return {a, b, c * factor}; }
};

// RANSAC (fixed seed) then least squares on the inliers: the plane with the most good matches
// within +/- tolerance_px. Returns false when fewer than min_inlier_share of the good matches (or
// fewer than 30) support any plane: then there is no flat set-up to lean on.
bool FitDisparityPlane(const cv::Mat& disparity, const cv::Mat& good, double tolerance_px,
                       double min_inlier_share, DisparityPlane& plane, double* inlier_share = nullptr);

// rho := -2 (not measured) where disparity `shift` lies farther than half_width_px from the plane.
void MaskOutsidePlaneBand(const DisparityPlane& plane, double half_width_px, int shift, cv::Mat& rho);

// Clamps `disparity` into plane +/- half_width_px; clears `good` (if not empty) where it was outside.
void ClampToPlaneBand(const DisparityPlane& plane, double half_width_px, cv::Mat& disparity, cv::Mat good);

}  // namespace fabricqa::stereo
