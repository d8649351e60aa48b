#include "core/pipeline/simulated_rig.h"

#include "core/common/error.h"
#include "core/common/log.h"

namespace fabricqa {
namespace {

sim::RigSpec PreviewSpec(sim::RigSpec spec, double scale) {
  spec.scale = scale;
  return spec;
}

}  // namespace

void SimulatedRigOptions::Check() const {
  rig.Check();
  render.Check();
  CheckOption(preview_scale > 0 && preview_scale <= 1, "preview_scale", "in (0, 1]");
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
  ++generation_;
  capture_cache_ = {};
  preview_cache_ = {};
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
    devices_[camera] = std::make_shared<SimulatedCameraDevice>(
        [this, camera](const SimulatedFrameRequest& r) { return Frame(camera, r); }, o);
  }
  return devices_[camera];
}

cv::Mat SimulatedRig::Radiance(int camera, const sim::Renderer& renderer, Cache& cache) {
  std::shared_ptr<const sim::SpecimenScene> scene;
  std::uint64_t generation = 0;
  {
    std::lock_guard lock(mutex_);
    if (cache.radiance[camera]) return *cache.radiance[camera];
    if (!cache.scene) {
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
