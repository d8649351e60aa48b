#include "core/camera/simulated_camera_device.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/camera/camera_settings.h"
#include "core/camera/trigger_gate.h"
#include "core/common/error.h"
#include "core/common/log.h"

namespace fabricqa {

SimulatedCameraDevice::SimulatedCameraDevice(SimulatedFrameSource source,
                                             SimulatedCameraOptions options)
    : source_(std::move(source)), options_(std::move(options)),
      settings_(options_.settings), worker_("simulated camera " + options_.serial) {
  if (!source_) throw Error(ErrorKind::kInternal, "a simulated camera needs a frame source");
  CheckOption(options_.live_fps > 0 && options_.live_fps <= 240, "live_fps", "in (0, 240]");
  CheckOption(options_.preview_max_width_px >= 16, "preview_max_width_px", "at least 16");
  CheckOption(!options_.serial.empty(), "serial", "non-empty (the rig assigns sides by it)");
  identity_.backend = "simulated";
  identity_.model = options_.model;
  identity_.serial = options_.serial;
  identity_.port = "simulated:" + options_.serial;
  identity_.is_simulated = true;
  worker_.Start([this] { return IdleStep(); });
}

SimulatedCameraDevice::~SimulatedCameraDevice() {
  Close();
  worker_.Stop();
}

void SimulatedCameraDevice::Close() {
  StopLiveView();
  state_.store(ConnectionState::kClosed);
}

void SimulatedCameraDevice::RequireOpen(const std::string& action) const {
  if (state_.load() != ConnectionState::kConnected) {
    ThrowDevice("cannot " + action + " with " + identity_.Describe() + ": it is not open");
  }
}

SimulatedFrameRequest SimulatedCameraDevice::MakeRequest(bool full_resolution) {
  std::lock_guard<std::mutex> lock(mutex_);
  SimulatedFrameRequest request;
  request.full_resolution = full_resolution;
  request.preview_max_width_px = options_.preview_max_width_px;
  request.sequence = ++sequence_;
  for (const auto& s : settings_) request.settings[s.name] = s.value;
  return request;
}

LiveFrame SimulatedCameraDevice::CaptureLiveFrame() {
  RequireOpen("grab a live-view frame");
  const SimulatedFrameRequest request = MakeRequest(false);
  cv::Mat image;
  {
    std::lock_guard<std::mutex> lock(source_mutex_);
    image = source_(request);
  }
  if (image.empty()) ThrowDevice(identity_.Describe() + ": the simulator returned no image");
  if (image.channels() == 1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
  return LiveFrame{image, std::chrono::steady_clock::now(), request.sequence};
}

std::optional<std::chrono::milliseconds> SimulatedCameraDevice::IdleStep() {
  if (!live_view_on_.load() || !on_frame_) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  try {
    on_frame_(CaptureLiveFrame());
  } catch (const std::exception& e) {
    FQA_LOG_ERROR << identity_.Describe() << ": live view stopped: " << e.what();
    live_view_on_.store(false);
    on_frame_ = nullptr;
    return std::nullopt;
  }
  // Paces the stream at live_fps, counting the render time.
  const auto period = std::chrono::duration<double, std::milli>(1000.0 / options_.live_fps);
  const auto spent = std::chrono::steady_clock::now() - start;
  const auto rest = std::chrono::duration_cast<std::chrono::milliseconds>(period - spent);
  return std::max(rest, std::chrono::milliseconds(0));
}

void SimulatedCameraDevice::StartLiveView(LiveFrameCallback on_frame) {
  RequireOpen("start live view");
  worker_.Run([&] {
    on_frame_ = std::move(on_frame);
    live_view_on_.store(true);
  });
}

void SimulatedCameraDevice::StopLiveView() {
  if (worker_.stopping()) return;
  worker_.Run([this] {
    live_view_on_.store(false);
    on_frame_ = nullptr;
  });
}

CapturedImage SimulatedCameraDevice::Capture(TriggerGateParty* trigger) {
  RequireOpen("capture");
  if (trigger) trigger->ArriveAndWait();
  CapturedImage image;
  image.trigger_time = std::chrono::steady_clock::now();
  image.wall_time = std::chrono::system_clock::now();
  const SimulatedFrameRequest request = MakeRequest(true);
  cv::Mat frame;
  {
    std::lock_guard<std::mutex> lock(source_mutex_);
    frame = source_(request);
  }
  if (frame.empty()) ThrowDevice(identity_.Describe() + ": the simulator returned no image");
  std::vector<uchar> bytes;
  if (!cv::imencode(options_.capture_extension, frame, bytes, options_.capture_encode_params)) {
    ThrowDevice(identity_.Describe() + ": cannot encode the rendered image as " + options_.capture_extension);
  }
  image.bytes.assign(bytes.begin(), bytes.end());
  char name[64];
  std::snprintf(name, sizeof(name), "SIM_%06llu", static_cast<unsigned long long>(request.sequence));
  image.original_name = name + options_.capture_extension;
  return image;
}

std::vector<CameraSetting> SimulatedCameraDevice::ListSettings() {
  std::lock_guard<std::mutex> lock(mutex_);
  return settings_;
}

void SimulatedCameraDevice::SetSetting(const std::string& name, const std::string& value) {
  std::lock_guard<std::mutex> lock(mutex_);
  const CanonicalSetting* canonical = FindCanonicalSetting(name);
  for (auto& s : settings_) {
    if (s.name == name || s.key == name || (canonical && s.name == canonical->name)) {
      CheckSettingValue(s, value, identity_.Describe());
      s.value = value;
      return;
    }
  }
  ThrowUsage(identity_.Describe() + " has no setting '" + name + "'");
}

}  // namespace fabricqa
