#pragma once
// Shared between the target detectors (targets.cpp, circle_targets.cpp, charuco_target.cpp).
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/targets.h"

namespace fabricqa::calib_internal {

// Fraction of pixels >= level inside the convex hull of `outline` grown by `grow` about its
// centroid (whole image when outline is empty).
double SaturatedFraction(const cv::Mat& grey, const std::vector<cv::Point2f>& outline, double grow, int level);
// Fraction of pixels >= level inside the dark circles of a circle-target detection (their inner
// 80 %, sized from the nearest neighbour's distance and the circle diameter in mm).
double SaturatedCircleFraction(const cv::Mat& grey, const TargetDetection& d, double diameter_mm, int level);
// Reverses a grid's point order if needed so the first point is leftmost (or topmost).
void CanonicalGridOrder(std::vector<cv::Point2f>& points);
// Fills quality.usable / reason from edge width and over-exposure.
void JudgeQuality(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options, TargetDetection& d);

TargetDetection DetectCircleGrid(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options);
TargetDetection DetectTwoPlane(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options);
TargetDetection DetectCharuco(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options);

}  // namespace fabricqa::calib_internal

#include <opencv2/aruco/charuco.hpp>

namespace fabricqa {
// The OpenCV board for a charuco spec (throws Error(kUsage) for a dictionary too small for it).
cv::Ptr<cv::aruco::CharucoBoard> MakeCharucoBoard(const TargetSpec& spec);
}  // namespace fabricqa

namespace fabricqa::calib_internal {
// cv::Mat(Matx) copies, so `m.copyTo(cv::Mat(matx))` silently writes into a temporary; this
// converts explicitly (any depth, any shape with R*C elements).
template <int R, int C>
cv::Matx<double, R, C> ToMatx(const cv::Mat& m) {
  cv::Mat d;
  m.convertTo(d, CV_64F);
  d = d.reshape(1, 1).clone();
  CV_Assert(int(d.total()) >= R * C);
  return cv::Matx<double, R, C>(d.ptr<double>());
}
}  // namespace fabricqa::calib_internal
