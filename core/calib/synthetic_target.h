#pragma once
// Anti-aliased images of calibration targets seen by a known camera: each dark shape is
// rasterised 8x finer (pixel-centre sampling) and averaged down (cv::resize INTER_AREA) tile by tile, so
// a 3888 x 2592 view needs no 8x-sized buffer. Used by the tests and the calibration benchmark
// to measure detection and calibration against exact truth.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/stereo_calibration.h"
#include "core/calib/targets.h"

namespace fabricqa {

struct SyntheticCamera {
  cv::Size image_size{3888, 2592};
  cv::Matx33d K = cv::Matx33d::eye();
  cv::Matx<double, 1, 5> D = cv::Matx<double, 1, 5>::zeros();
};

struct SyntheticImageOptions {
  int supersample = 8;
  double paper_grey = 215, ink_grey = 35;
  double blur_sigma_px = 0;   // optical blur after sampling
  double noise_sigma = 0;     // grey levels, Gaussian
  std::uint64_t seed = 1;
};

// Pose: target frame -> camera frame, X_cam = R(rvec) X_target + tvec (mm).
cv::Mat RenderTargetImage(const TargetSpec& spec, const SyntheticCamera& camera, const cv::Vec3d& rvec,
                          const cv::Vec3d& tvec, const SyntheticImageOptions& options = {});

// The dark shapes of a target as planar polygons in the target frame (mm), for renderers and
// for the printable PDF.
std::vector<std::vector<cv::Point3d>> TargetDarkPolygons(const TargetSpec& spec, int circle_vertices = 256);

// Rotation vector that turns the camera's optical axis towards `look_at` from `eye` (both in the
// same frame) — handy to pose synthetic views.
void LookAt(const cv::Vec3d& eye, const cv::Vec3d& look_at, const cv::Vec3d& up, cv::Matx33d& R_world_to_camera,
            cv::Vec3d& t_world_to_camera);

}  // namespace fabricqa

namespace fabricqa {

// A stereo rig with exact truth at the reference geometry of METHOD.md §1 (3888 x 2592, fx ~4900
// px, ~130 mm baseline, toed in on a point 350 mm away), scaled by `scale` (image size and focal
// lengths). Left camera frame = rig frame for the truth (R, T as calib.yaml).
struct SyntheticRig {
  SyntheticCamera left, right;
  cv::Matx33d R_world_to_left, R_world_to_right;
  cv::Vec3d t_world_to_left, t_world_to_right;
  StereoCalibration Truth() const;
};
SyntheticRig ReferenceRig(double scale = 1.0, bool distortion = true);

struct SyntheticView {
  cv::Mat left, right;
  cv::Vec3d rvec_world, tvec_world;  // target -> world
};
// `count` target poses spread over the common field of view and tilted in turn about both axes
// (seeded, deterministic); each is checked to keep the whole target inside both images.
std::vector<SyntheticView> RenderCalibrationViews(const SyntheticRig& rig, const TargetSpec& spec, int count,
                                                  const SyntheticImageOptions& options = {}, std::uint64_t seed = 7);

}  // namespace fabricqa

namespace fabricqa {
// Vertical error an `estimated` calibration leaves after rectification on EXACT projections of
// the views' target points (no detection noise): RMS and max of y_left - y_right, px.
void TrueRectifiedVerticalError(const StereoCalibration& estimated, const SyntheticRig& rig, const TargetSpec& spec,
                                const std::vector<SyntheticView>& views, double& rms_px, double& max_px);
}  // namespace fabricqa
