#pragma once
// Disparity error statistics as the Middlebury v2 evaluation computes them: bad-pixel
// percentages |d_est - d_gt| > t over the white pixels of a mask, and the RMS error.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

struct DisparityErrors {
  long long pixels = 0;             // pixels evaluated (mask == 255 and ground truth known)
  std::vector<double> thresholds;   // px
  std::vector<double> bad_percent;  // one per threshold
  double rms = 0.0;                 // px
  double mean_abs = 0.0;            // px
  double BadPercent(double threshold) const;  // throws if the threshold was not evaluated
};

// Ground-truth PNG (8-bit, disparity = value / scale, `invalid_value` = unknown) to CV_32F with
// NaN where unknown.
cv::Mat DecodeGroundTruth(const cv::Mat& encoded, double scale, int invalid_value = 0);

// estimate: CV_32F; non-finite estimates count as bad and are left out of the RMS (evaluate a
// dense map for Middlebury numbers). mask: CV_8U, only 255 counts; empty = all pixels with
// known ground truth.
DisparityErrors EvaluateDisparity(const cv::Mat& estimate, const cv::Mat& ground_truth,
                                  const cv::Mat& mask, const std::vector<double>& thresholds);

// Middlebury scores dense maps: fills each invalid pixel with the smaller of the
// nearest valid disparities to its left and right on the same row (occlusions belong to the
// background).
cv::Mat DensifyForEvaluation(const cv::Mat& disparity);

// A Middlebury pair as stored under ../shared/data/stereo/<name>/ (see its README.md).
struct MiddleburyPair {
  std::string name;
  cv::Mat left, right;  // as stored (colour)
  cv::Mat ground_truth; // CV_32F, NaN unknown
  std::vector<std::pair<std::string, cv::Mat>> masks;  // nonocc / all / disc, or "validGT"
  int num_disparities = 0;
  double gt_scale = 1.0;
};
// dir: the pair's folder; reads datasets.json one level up for scale and range.
MiddleburyPair LoadMiddleburyPair(const std::string& dir);

}  // namespace fabricqa::stereo
