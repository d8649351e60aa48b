#pragma once
// Segment-based plane fitting, for the cost-filter option (MatchOptions::cost_filter_segment_
// min_area_px, off by default). "A region of homogeneous colour lies on one plane" (Tao et al.
// 2001; Bleyer & Gelautz 2005; Klaus et al., ICPR 2006): the left colour image is cut into
// regions (Felzenszwalb & Huttenlocher's graph segmentation, IJCV 2004, with their sigma 0.8 and
// k 300; OpenCV's cv::ximgproc::segmentation), each region gets a plane fitted robustly (RANSAC,
// then least squares on the inliers) to its reliable estimates (those that passed the left-right
// check), and neighbouring regions whose estimates lie on a region's plane are grouped with it
// into one layer (Klaus et al.'s grouping; the plane refitted to the whole layer), so that a
// small region, or one with few reliable estimates, takes the plane of the larger surface.
// Then every reliable estimate within inlier_px of its layer's plane takes the plane's value, and
// a region takes a neighbouring region's plane where the per-pixel matching cost says it fits
// better (Klaus et al.'s plane assignment, without their iterations).
// Why: in areas of little texture the filtered cost is flat and each pixel's sub-pixel estimate
// is noise of a few tenths of a pixel; a plane through many such estimates is not. Estimates off
// the plane (another object inside the colour region, an occlusion) and the left-right failures
// are left alone. No rounding, no ground truth: the planes come from the matcher's estimates.
#include <cstdint>

#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

struct PixelCostView;

struct SegmentPlaneParams {
  int min_area_px = 0;            // regions merged below this area (px); 0 = off
  double colour_k = 300.0;        // Felzenszwalb & Huttenlocher's k (larger: larger regions)
  float inlier_px = 0.5f;         // an estimate this close to a plane supports it
  double min_support = 0.5;       // inliers / pixels of a region for its own plane to be trusted
  int min_inliers = 20;           // ... and at least this many
  double layer_fraction = 0.9;    // a neighbour joins a layer when this share of its reliable
  int layer_min_points = 5;       // estimates (at least this many) lie on the layer's plane
  int ransac_iterations = 200;
  std::uint64_t seed = 0x5e6d;    // RANSAC's samples (per region: seed + label)

  void Check() const;
};

// The colour regions of `guide` (CV_32FC3 on a 0..255 scale, or CV_32F grey): CV_32S labels
// 0..n-1.
cv::Mat SegmentLabels(const cv::Mat& guide, const SegmentPlaneParams& params);

// disparity: CV_32F, NaN = unreliable (not used, not changed); the reliable estimates on their
// layer's plane take its value, clamped to [min_d, max_d]. With the two views' per-pixel cost
// (core/stereo/pixel_cost.h), then each region's reliable estimates take a neighbouring region's
// plane where the summed similarity is higher there (Klaus et al.'s plane assignment). Returns
// the number of layers.
int FitPlanesToSegments(const cv::Mat& labels, cv::Mat& disparity, float min_d, float max_d,
                        const SegmentPlaneParams& params, const PixelCostView* left = nullptr,
                        const PixelCostView* right = nullptr);

// SegmentLabels then FitPlanesToSegments; nothing when params.min_area_px is 0.
int FitSegmentPlanes(const cv::Mat& guide, cv::Mat& disparity, float min_d, float max_d,
                     const SegmentPlaneParams& params, const PixelCostView* left = nullptr,
                     const PixelCostView* right = nullptr);

}  // namespace fabricqa::stereo
