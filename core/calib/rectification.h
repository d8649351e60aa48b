#pragma once
// Rectification of a calibrated pair to the parallel-axis geometry (cv::stereoRectify), the remap
// tables, and the way back from rectified-left pixels to the original left image — the grid every
// output (xyz_left.pfm, pill positions) is reported on.
#include <memory>
#include <mutex>

#include <opencv2/core.hpp>

#include "core/calib/stereo_calibration.h"

namespace fabricqa {

// Disparity d = x_left - x_right on the rectified images (Middlebury). No CALIB_ZERO_DISPARITY: for
// the converged reference rig (13 deg toe-in) equal principal points put the specimen ~0.19 f to
// the side in each rectified view, and with alpha = 0 OpenCV 4.6 then zooms in ~1.5x and keeps
// about a quarter of the specimen (measured on the simulated rig: 22 % of the rectified view
// matched, 80 % without the flag). With the flag off the rectified principal points differ, so
// d = f*b/Z - (P2(0,2) - P1(0,2)) can be small or negative; Q includes the offset
// (Q(3,3) = (cx1 - cx2)/Tx), so reproject with Q and choose matcher ranges with
// DisparityOffsetPx().
struct Rectification {
  cv::Size image_size;      // of the original images
  cv::Size rectified_size;  // of the rectified views (larger than image_size when covering)
  double alpha = 0;
  bool cover = false;       // RectifyCovering's framing instead of stereoRectify's alpha
  cv::Matx33d R1, R2;
  cv::Matx34d P1, P2;
  cv::Matx44d Q;          // disparity-to-depth, mm
  cv::Rect roi1, roi2;    // valid pixels of each rectified image
  // cv::initUndistortRectifyMap tables, fixed point (CV_16SC2 + CV_16UC1): rectified <- original.
  cv::Mat left_map1, left_map2, right_map1, right_map2;
  // CV_8U, 255 where the rectified pixel shows its original image (all of it but the corners at
  // alpha 0; covering views also have areas outside, which RectifyPair fills by replicating the
  // border, so results there must be dropped).
  cv::Mat left_inside, right_inside;
  // Rectified-left coordinates of every ORIGINAL left pixel (CV_32FC2), for cv::remap of
  // rectified-grid results onto the original grid. Computed on first use (OriginalToRectifiedGridMap)
  // and shared by every copy, so per calibration and size (ComputeRectification caches).
  const cv::Mat& OriginalLeftToRectifiedMap() const;

  double focal_px() const { return P1(0, 0); }
  double baseline_mm() const { return -P2(0, 3) / P2(0, 0); }
  // Raw disparity of a point at depth Z: f*b/Z - DisparityOffsetPx().
  double DisparityOffsetPx() const { return P2(0, 2) - P1(0, 2); }

  // Rectifies both images (any type cv::remap accepts). Throws Error(kBadInput) if a size differs.
  // Outside the original image: black, or the replicated border for covering views.
  void RectifyPair(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_rectified, cv::Mat& right_rectified,
                   int interpolation = 1 /* cv::INTER_LINEAR */) const;
  // Rectified-left pixel -> original (distorted) left pixel, exact (no iteration).
  cv::Point2d RectifiedLeftToOriginal(const cv::Point2d& p) const;
  // Original left pixel -> rectified-left pixel (cv::undistortPoints with R1, P1).
  cv::Point2d OriginalLeftToRectified(const cv::Point2d& p) const;

  // Internal: the calibration the maps were made from.
  cv::Matx33d K1, K2;
  cv::Matx<double, 1, 5> D1, D2;

 private:
  struct LazyMap {
    std::once_flag once;
    cv::Mat map;
  };
  std::shared_ptr<LazyMap> original_to_rectified_ = std::make_shared<LazyMap>();  // shared by copies
};

// For every pixel of an original (distorted) image of `size`, its rectified position under
// camera K, D, rectifying rotation R and projection P (CV_32FC2): cv::undistortPoints exactly on a
// grid_step_px grid, bilinear in between: the mapping is smooth (reference rig at 1/4 scale:
// 0.0023 px off with an 8 px grid, under 1e-3 px with 4 px), and a 4 px grid undistorts 1/16 of
// the pixels.
cv::Mat OriginalToRectifiedGridMap(const cv::Matx33d& K, const cv::Mat& D, const cv::Matx33d& R, const cv::Matx34d& P,
                                   cv::Size size, int grid_step_px = 4);

// Maps for `image_size` (the calibration is scaled for exact integer down-scales). alpha as for
// cv::stereoRectify: 0 = only valid pixels, 1 = all source pixels. When the calibration carries
// stored rectification for the same size and alpha, that is used as is. cover: RectifyCovering's
// framing instead (alpha and the stored matrices are not used). Results are cached per
// (calibration id and contents, size, alpha, cover); copies share the maps.
Rectification ComputeRectification(const StereoCalibration& calibration, cv::Size image_size, double alpha,
                                   bool cover = false);

// stereoRectify's rotations with a framing of our own, so that no pixel either camera sees is lost:
// on the converged reference rig stereoRectify's alpha = 0 at the image size crops a strip of each
// view (the right view's at the specimen's left edge, the left view's at its right edge: ~6 % of
// the specimen both cameras see, simulated knit at 1/4 scale valid 0.940 -> 0.997 with this), and
// alpha = 1 keeps everything only by shrinking the focal length 7 %. Here both views keep the
// cameras' native focal length (mean of fx, fy of both; alpha 0 magnified 4 % on that rig) and get
// their own principal point x (the offset enters Q as with alpha), a common principal point y, and
// an output size that holds the whole footprint of both images plus 1 px (reference rig: 9 % more
// pixels than the images, 1993 x 1382 for 1944 x 1296). Side-by-side rigs only (throws
// Error(kBadInput) otherwise); the size is capped at 1.5x the images' by lowering the focal length.
// *rectified_size receives the output size.
StoredRectification RectifyCovering(const StereoCalibration& calibration, cv::Size* rectified_size);

// Just stereoRectify's matrices for the calibration's own size (no maps), to store in calib.yaml.
StoredRectification RectifyMatrices(const StereoCalibration& calibration, double alpha);

}  // namespace fabricqa
