#include "core/pipeline/simulated_rig.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/common/log.h"

namespace fabricqa {
namespace {

sim::RigSpec PreviewSpec(sim::RigSpec spec, double scale) {
  spec.scale = scale;
  return spec;
}

}  // namespace

sim::SimTargetSpec ToSimTarget(const TargetSpec& spec) {
  const std::string name = TargetTypeName(spec.type);
  const auto& names = sim::SimTargetNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    ThrowUsage("the simulated rig cannot show a " + name + " target; choose chessboard, circles, acircles or "
               "twoplane-circles");
  }
  sim::SimTargetSpec out = sim::SimTargetSpec::DefaultFor(name);
  out.cols = spec.cols, out.rows = spec.rows, out.spacing = spec.spacing, out.diameter = spec.diameter;
  out.fold_offset = spec.fold_offset;
  out.Check();
  return out;
}

void SimulatedRigOptions::Check() const {
  rig.Check();
  render.Check();
  CheckOption(preview_scale > 0 && preview_scale <= 1, "preview_scale", "in (0, 1]");
  CheckOption(live_fps > 0 && live_fps <= 60, "live_fps", "in (0, 60]");
  CheckOption(height_grid_mm >= 0.01 && height_grid_mm <= 1, "height_grid_mm", "in [0.01, 1]");
}

SimulatedRig::SimulatedRig(SimulatedRigOptions options)
    : options_((options.Check(), options)),
      capture_rig_(options_.rig),
      preview_rig_(PreviewSpec(options_.rig, options_.preview_scale)),
      capture_renderer_(capture_rig_, options_.render),
      preview_renderer_(preview_rig_, options_.render) {
  spec_.wrinkle_severity = 0.4;
  spec_.pilling_grade = 4;
}

void SimulatedRig::Place(const sim::SpecimenSpec& specimen) {
  specimen.Check();
  std::lock_guard lock(mutex_);
  spec_ = specimen;
  target_.reset();
  target_poses_.clear();
  target_pose_ = -1;
  ++generation_;
  capture_cache_ = {};
  preview_cache_ = {};
}

void SimulatedRig::PlaceTarget(const sim::SimTargetSpec& target, std::vector<sim::TargetPose> poses) {
  target.Check();
  if (poses.empty()) ThrowUsage("the simulated rig needs at least one pose to hold the calibration target at");
  std::lock_guard lock(mutex_);
  target_ = target;
  target_poses_ = std::move(poses);
  target_pose_ = 0;
  ++generation_;
  capture_cache_ = {};
  preview_cache_ = {};
}

std::vector<sim::TargetPose> SimulatedRig::TargetPoseSequence(const sim::SimTargetSpec& target, int views,
                                                              std::uint64_t seed) const {
  // Poses are chosen on the capture rig; the preview rig is the same geometry at another scale.
  return sim::RandomTargetPoses(capture_rig_, target, views, seed);
}

int SimulatedRig::NextTargetPose() {
  std::lock_guard lock(mutex_);
  if (!target_) return -1;
  target_pose_ = (target_pose_ + 1) % static_cast<int>(target_poses_.size());
  ++generation_;
  capture_cache_ = {};
  preview_cache_ = {};
  return target_pose_;
}

bool SimulatedRig::targetPlaced() const {
  std::lock_guard lock(mutex_);
  return target_.has_value();
}

int SimulatedRig::targetPoseIndex() const {
  std::lock_guard lock(mutex_);
  return target_pose_;
}

sim::SpecimenSpec SimulatedRig::placed() const {
  std::lock_guard lock(mutex_);
  return spec_;
}

StereoCalibration SimulatedRig::Calibration() const {
  StereoCalibration c = capture_rig_.Calibration();
  c.meta.left_serial = "sim-left";
  c.meta.right_serial = "sim-right";
  return c;
}

std::shared_ptr<CameraDevice> SimulatedRig::Device(int camera) {
  std::lock_guard lock(mutex_);
  if (!devices_[camera]) {
    const std::string side = camera == 0 ? "left" : "right";
    SimulatedCameraOptions o;
    o.model = "FabricQA simulated rig (" + side + ")";
    o.serial = "sim-" + side;
    o.live_fps = options_.live_fps;
    if (!options_.png_captures) {
      o.capture_extension = ".tiff";
      o.capture_encode_params = {cv::IMWRITE_TIFF_COMPRESSION, 1};  // 1 = none
    }
    devices_[camera] = std::make_shared<SimulatedCameraDevice>(
        [this, camera](const SimulatedFrameRequest& r) { return Frame(camera, r); }, o);
  }
  return devices_[camera];
}

cv::Mat SimulatedRig::Radiance(int camera, const sim::Renderer& renderer, Cache& cache) {
  std::shared_ptr<const sim::Scene> scene;
  std::uint64_t generation = 0;
  {
    std::lock_guard lock(mutex_);
    if (cache.radiance[camera]) return *cache.radiance[camera];
    if (!cache.scene && target_) {
      cache.scene = std::make_shared<const sim::TargetScene>(*target_, target_poses_[target_pose_], options_.rig.seed);
    } else if (!cache.scene) {
      auto specimen = std::make_shared<const sim::Specimen>(sim::GenerateSpecimen(spec_));
      cache.scene = std::make_shared<const sim::SpecimenScene>(specimen, options_.height_grid_mm);
    }
    scene = cache.scene;
    generation = generation_;
  }
  // Rendering takes seconds at full resolution: outside the rig's lock, one per camera.
  std::lock_guard render_lock(render_mutex_[camera]);
  const cv::Mat radiance = renderer.RenderRadiance(*scene, camera);
  std::lock_guard lock(mutex_);
  if (generation == generation_) cache.radiance[camera] = radiance;
  return radiance;
}

cv::Mat SimulatedRig::Frame(int camera, const SimulatedFrameRequest& request) {
  const bool full = request.full_resolution;
  const sim::Renderer& renderer = full ? capture_renderer_ : preview_renderer_;
  const cv::Mat radiance = Radiance(camera, renderer, full ? capture_cache_ : preview_cache_);
  // A new noise draw per frame, distinct per camera: like a real sensor.
  return renderer.ApplySensor(radiance, camera, request.sequence * 2 + static_cast<std::uint64_t>(camera) + 1);
}

}  // namespace fabricqa
