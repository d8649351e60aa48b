#pragma once
// One camera's calibration from target views: Zhang's method through cv::calibrateCameraExtended
// (closed-form start, then maximum likelihood), with the distortion model chosen by the user,
// parameter standard deviations, per-view RMS and automatic rejection of outlier views.
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/targets.h"
#include "core/common/option_set.h"

namespace fabricqa {

// "full5": k1 k2 p1 p2 k3 free. "k1_fx=fy": the thesis' reduced model (k1 only, square pixels,
// no tangential distortion).
inline constexpr const char* kModelFull5 = "full5";
inline constexpr const char* kModelReducedK1 = "k1_fx=fy";

struct MonoCalibrationOptions {
  std::string model = kModelFull5;
  bool reject_outliers = true;
  // A view is an outlier when its RMS exceeds max(outlier_factor x median view RMS,
  // outlier_min_rms_px): the floor keeps a uniformly good set from losing its best views.
  double outlier_factor = 3;
  double outlier_min_rms_px = 0.5;
  int min_views = 3;                 // planar targets; the two-plane target needs only 1
  // Circle targets: the centre of a circle's image (an ellipse) is not the image of its centre.
  // Once a first calibration gives the poses, the offset is computed exactly (projected conic)
  // and removed, and the camera recalibrated.
  bool correct_circle_bias = true;
  int max_iterations = 200;

  void Check() const;
  void Describe(OptionSet& set);
  int CalibrateFlags() const;
};

struct CalibrationView {
  std::string name;            // file name (or index) for messages
  bool used = false;
  double rms_px = -1;          // per-view reprojection RMS (final calibration, or the round it was dropped)
  std::string rejected_reason; // empty when used
};

struct MonoCalibration {
  std::string camera;          // "left" / "right", for messages
  cv::Size image_size;
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Matx<double, 1, 5> D = cv::Matx<double, 1, 5>::zeros();
  double rms_px = -1;
  std::vector<std::pair<std::string, double>> std_dev;  // fx fy cx cy k1 k2 p1 p2 k3 (1 sigma)
  std::vector<CalibrationView> views;                   // every input view, in input order
  // Per input view (empty when not used): its pose and the image points the calibration used
  // (after circle-bias correction), for the stereo step.
  std::vector<cv::Vec3d> rvecs, tvecs;
  std::vector<std::vector<cv::Point2f>> image_points;
  int rounds = 0;              // calibrations run (outlier rejection and bias correction)
};

// detections[i] belongs to names[i]. Throws Error(kMeasurement) when fewer than min_views views
// are usable, listing each unusable view and why.
MonoCalibration CalibrateCamera(const std::vector<TargetDetection>& detections, const std::vector<std::string>& names,
                                const TargetSpec& spec, const MonoCalibrationOptions& options,
                                const std::string& camera);

// Initial camera matrix (principal point at the image centre, square pixels) from the planar
// homographies of the views; for the two-plane target each plane is one homography, so a single
// view suffices.
cv::Matx33d InitialCameraMatrix(const std::vector<std::vector<cv::Point3f>>& object_points,
                                const std::vector<std::vector<cv::Point2f>>& image_points,
                                const std::vector<std::vector<int>>& ids, const TargetSpec& spec, cv::Size image_size);

// Centre of a circle's image (an ellipse) minus the image of the circle's centre (px): subtract
// it from measured ellipse centres. centre, normal in the target frame; pose target -> camera.
cv::Point2d CircleCentreBias(const cv::Matx33d& K, const cv::Matx<double, 1, 5>& D, const cv::Vec3d& rvec,
                             const cv::Vec3d& tvec, const cv::Point3d& centre, const cv::Vec3d& normal, double radius);

}  // namespace fabricqa
