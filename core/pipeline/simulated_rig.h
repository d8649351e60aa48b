#pragma once
// The simulated rig as two camera devices: the default device when no camera is attached. The
// specimen on the virtual table is set with Place(); each camera renders what it sees of it
// through the simulator. A static scene is rendered once per camera and resolution (radiance),
// and every frame only applies the sensor (noise, gamma), which is what lets live view stream
// at preview rate while a full-resolution capture stays exact.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/stereo_calibration.h"
#include "core/calib/targets.h"
#include "core/camera/simulated_camera_device.h"
#include "core/sim/renderer.h"
#include "core/sim/specimen.h"
#include "core/sim/target_scene.h"
#include "core/sim/virtual_rig.h"

namespace fabricqa {

struct SimulatedRigOptions {
  sim::RigSpec rig;                 // the capture resolution is rig.scale
  sim::RenderOptions render;
  double preview_scale = 0.25;      // live view renders at this scale of the full sensor
  double live_fps = 15;             // live view frame rate of each camera
  double height_grid_mm = 0.05;     // the specimen's height field sampling for rendering
  // Captures as PNG (half the disk: ~15 MB a full-resolution image) instead of uncompressed TIFF
  // (~30 MB). Both are lossless; PNG costs ~0.3 s CPU to encode and ~0.2 s to decode per image,
  // work a real camera does not ask of us (it hands over its file) but the grade's read does.
  bool png_captures = false;

  void Check() const;
};

// The simulator's description of a calibration target. Throws Error(kUsage) for a target the
// simulator cannot draw (ChArUco).
sim::SimTargetSpec ToSimTarget(const TargetSpec& spec);

class SimulatedRig {
 public:
  explicit SimulatedRig(SimulatedRigOptions options = {});

  // Puts a new specimen on the table (the next frames and captures show it).
  void Place(const sim::SpecimenSpec& specimen);
  sim::SpecimenSpec placed() const;

  // Calibration: instead of the specimen, a target held at the first of a scripted sequence of
  // poses (the hand of the operator); NextTargetPose() moves it to the next one, wrapping around.
  // The frames are rendered images of the target: detection and calibration run on them as on
  // real views. Place() puts the specimen back. Throws Error(kUsage) for an empty sequence.
  void PlaceTarget(const sim::SimTargetSpec& target, std::vector<sim::TargetPose> poses);
  // A sequence of `views` poses that keeps the whole target inside both images (seeded).
  std::vector<sim::TargetPose> TargetPoseSequence(const sim::SimTargetSpec& target, int views,
                                                  std::uint64_t seed) const;
  int NextTargetPose();            // returns the new pose's index; -1 when no target is placed
  bool targetPlaced() const;
  int targetPoseIndex() const;     // -1 when no target is placed
  // The rig's exact calibration at the capture resolution.
  StereoCalibration Calibration() const;
  const SimulatedRigOptions& options() const { return options_; }

  // The two devices (serials "sim-left" and "sim-right"); they share this rig.
  std::shared_ptr<CameraDevice> left_device() { return Device(0); }
  std::shared_ptr<CameraDevice> right_device() { return Device(1); }

  // What the devices call: camera 0 (left) or 1 (right).
  cv::Mat Frame(int camera, const SimulatedFrameRequest& request);

 private:
  struct Cache {
    std::shared_ptr<const sim::Scene> scene;
    std::optional<cv::Mat> radiance[2];
  };
  std::shared_ptr<CameraDevice> Device(int camera);
  cv::Mat Radiance(int camera, const sim::Renderer& renderer, Cache& cache);

  SimulatedRigOptions options_;
  sim::VirtualRig capture_rig_, preview_rig_;
  sim::Renderer capture_renderer_, preview_renderer_;
  mutable std::mutex mutex_;
  sim::SpecimenSpec spec_;
  std::optional<sim::SimTargetSpec> target_;  // set: the target is shown instead of the specimen
  std::vector<sim::TargetPose> target_poses_;
  int target_pose_ = -1;
  std::uint64_t generation_ = 0;
  Cache capture_cache_, preview_cache_;
  std::mutex render_mutex_[2];  // one render per camera at a time
  std::shared_ptr<CameraDevice> devices_[2];
};

}  // namespace fabricqa
