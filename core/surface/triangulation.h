#pragma once
// From a disparity map in the rectified left view to metric 3D points in the ORIGINAL left
// camera frame (mm), on the rectified grid and on the original left image's pixel grid.
#include <opencv2/core.hpp>

namespace fabricqa {

// What triangulation needs from the calibration and its rectification.
struct RectifiedGeometry {
  cv::Size original_size;   // left image size the calibration applies to
  cv::Size rectified_size;
  cv::Matx33d K1;           // original left camera
  cv::Mat D1;               // its distortion (1x5)
  cv::Matx33d R1;           // original left frame -> rectified left frame
  cv::Matx34d P1;           // rectified left projection
  cv::Matx44d Q;            // disparity-to-depth (stereoRectify)
};

// CV_32FC3 points (rectified left pixel grid) in the original left camera frame, NaN where the
// disparity is invalid (non-finite or not positive after the Q mapping).
cv::Mat TriangulateRectified(const cv::Mat& disparity, const RectifiedGeometry& geometry);

// For every pixel of the original left image, its position in the rectified left image
// (CV_32FC2): core/calib's OriginalToRectifiedGridMap. The reconstruction uses the cached
// Rectification::OriginalLeftToRectifiedMap (the same map, computed once per calibration).
cv::Mat OriginalToRectifiedMap(const RectifiedGeometry& geometry, int grid_step_px = 8);

// xyz_left.pfm content: for each original left pixel, the surface point it sees (left camera
// frame, mm; NaN unknown), sampling the disparity bilinearly at the pixel's rectified position.
cv::Mat XyzAtOriginalLeftGrid(const cv::Mat& disparity, const RectifiedGeometry& geometry,
                              const cv::Mat& original_to_rectified);

}  // namespace fabricqa
