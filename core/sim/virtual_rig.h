#pragma once
// The reference stereo rig of METHOD.md §1 as two exact virtual cameras: Canon-like sensors
// (3888 x 2592, 5.7 um pixels, 28 mm lens), 130 mm baseline, 13 deg total toe-in, 350 mm working
// distance, looking down at the table. Its calibration is exact by construction, so anything
// calibrated or reconstructed from its images can be compared with the truth.
//
// World frame (right-handed, mm): x right and y down as seen from above, w = into the table
// (w = -h, heights point up). Camera frames are OpenCV's (x right, y down, z forward); a camera
// looking straight down has the identity rotation. Pose convention: X_cam = R X_world + t.
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "core/calib/stereo_calibration.h"
#include "core/common/option_set.h"

namespace fabricqa::sim {

struct RigSpec {
  double scale = 1;                 // 1 = 3888 x 2592; any 1/N with N dividing both (0.5, 0.25, 1/3 ...)
  double baseline_mm = 130;
  double toe_in_deg = 13;           // total convergence of the two optical axes
  double working_distance_mm = 350; // camera centre to table along each optical axis
  double focal_mm = 28;
  double pixel_um = 5.7;
  bool distortion = true;           // small radial distortion (k1, k2), different per camera
  bool misalignment = true;         // seeded small rotations (< 0.3 deg) and principal point offsets
  double gain_difference = 0.06;    // right camera exposure / left - 1
  double white_balance_difference = 0.04;  // right camera red gain up, blue gain down by this
  double vignetting = 0.25;         // fraction of light lost in the image corners
  double noise_sigma = 1.0;         // Gaussian sensor noise, 8-bit grey levels
  double gamma = 2.2;               // output encoding (1 = linear)
  double exposure = 1.0;            // linear scale: white (albedo 1) under the flash at the centre -> 1
  uint64_t seed = 1;                // not in Describe (64 bits); callers bind it

  void Check() const;  // throws Error(kUsage)
  void Describe(OptionSet& set);
  int downscale() const;  // N of scale = 1/N
};

// The full-resolution sensor.
inline constexpr int kSensorWidthPx = 3888;
inline constexpr int kSensorHeightPx = 2592;

struct VirtualCamera {
  std::string name;                 // "left" / "right"
  cv::Size image_size;
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Matx<double, 1, 5> D = cv::Matx<double, 1, 5>::zeros();  // k1 k2 p1 p2 k3
  cv::Matx33d R = cv::Matx33d::eye();  // world -> camera
  cv::Vec3d t;                         // world -> camera, mm
  cv::Vec3d gain_rgb{1, 1, 1};         // per channel sensor gain (R, G, B)

  cv::Vec3d center_world() const { return -(R.t() * t); }
  cv::Vec3d ToCamera(const cv::Vec3d& world) const { return R * world + t; }
  // Distorted pixel of a world point (OpenCV model, pixel centres at integer coordinates).
  cv::Point2d Project(const cv::Vec3d& world) const;
  // Normalized undistorted coordinates (x/z, y/z) from normalized distorted ones, by Newton
  // iteration to 1e-12 (exact for our purposes).
  cv::Point2d Undistort(cv::Point2d distorted_normalized) const;
  // Unit ray direction (world frame) of pixel (u, v).
  cv::Vec3d PixelRayWorld(double u, double v) const;
};

class VirtualRig {
 public:
  explicit VirtualRig(const RigSpec& spec);  // throws Error(kUsage) for a bad spec

  const RigSpec& spec() const { return spec_; }
  cv::Size image_size() const { return left_.image_size; }
  const VirtualCamera& left() const { return left_; }
  const VirtualCamera& right() const { return right_; }
  const VirtualCamera& camera(int index) const { return index == 0 ? left_ : right_; }

  // The exact calibration (CONTRACTS.md convention X_r = R X_l + T, mm) at image_size().
  StereoCalibration Calibration() const;
  // World -> left camera (X_left = R (x, y, -h) + t): the plane_to_left pose of truth height maps.
  const cv::Matx33d& world_to_left_R() const { return left_.R; }
  const cv::Vec3d& world_to_left_t() const { return left_.t; }
  // The flash, above the rig between the cameras (world frame).
  cv::Vec3d flash_world() const { return flash_world_; }
  // Size of one pixel on the table at the image centre (mm).
  double pixel_footprint_mm() const;

 private:
  RigSpec spec_;
  VirtualCamera left_, right_;
  cv::Vec3d flash_world_;
};

}  // namespace fabricqa::sim
