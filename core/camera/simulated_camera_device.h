#pragma once
// A camera whose pictures come from a function: the simulated rig (core/sim renders a specimen as
// seen by two calibrated virtual cameras) plugs in here, one device per virtual camera, and the
// rest of the program -- StereoRig, the live preview -- cannot tell it from a tethered camera
// except by identity().is_simulated, which the UI shows.
//
// The frame source is called on the device's own thread (live view) or on the capturing thread
// (Capture), never on both at once for one device.
#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "core/camera/camera_device.h"
#include "core/camera/camera_worker.h"

namespace fabricqa {

struct SimulatedFrameRequest {
  bool full_resolution = false;    // Capture: true; live view: false
  int preview_max_width_px = 1000;  // for live view: the source may render at this width or less
  std::uint64_t sequence = 0;       // frames (live and captured) requested so far, from 1
  std::map<std::string, std::string> settings;  // current values by canonical name
};

// Returns a BGR (CV_8UC3) or grey (CV_8UC1) image, or CV_16U for 16-bit captures. Throwing
// Error makes the request fail with that message.
using SimulatedFrameSource = std::function<cv::Mat(const SimulatedFrameRequest&)>;

struct SimulatedCameraOptions {
  std::string model = "FabricQA simulated camera";
  std::string serial = "sim-0";       // distinct per device: the rig assigns sides by it
  std::vector<CameraSetting> settings;  // offered to the UI; values are passed to the source
  double live_fps = 15.0;
  int preview_max_width_px = 1000;
  std::string capture_extension = ".png";  // lossless: the simulated truth stays exact
  std::vector<int> capture_encode_params;  // cv::imwrite flags for capture_extension
};

class SimulatedCameraDevice : public CameraDevice {
 public:
  SimulatedCameraDevice(SimulatedFrameSource source, SimulatedCameraOptions options = {});
  ~SimulatedCameraDevice() override;

  CameraIdentity Identity() const override { return identity_; }
  ConnectionState State() const override { return state_.load(); }
  void Open() override { state_.store(ConnectionState::kConnected); }
  void Close() override;
  bool SupportsLiveView() const override { return true; }
  LiveFrame CaptureLiveFrame() override;
  void StartLiveView(LiveFrameCallback on_frame) override;
  void StopLiveView() override;
  bool LiveViewRunning() const override { return live_view_on_.load(); }
  CapturedImage Capture(TriggerGateParty* trigger = nullptr) override;
  std::vector<CameraSetting> ListSettings() override;
  void SetSetting(const std::string& name, const std::string& value) override;
  void SetEventCallback(CameraEventCallback) override {}

 private:
  SimulatedFrameRequest MakeRequest(bool full_resolution);
  void RequireOpen(const std::string& action) const;
  std::optional<std::chrono::milliseconds> IdleStep();

  const SimulatedFrameSource source_;
  const SimulatedCameraOptions options_;
  CameraIdentity identity_;
  std::atomic<ConnectionState> state_{ConnectionState::kClosed};
  std::atomic<bool> live_view_on_{false};

  mutable std::mutex mutex_;  // settings, sequence, and one source call at a time
  std::vector<CameraSetting> settings_;
  std::uint64_t sequence_ = 0;
  std::mutex source_mutex_;
  LiveFrameCallback on_frame_;  // worker only

  CameraWorker worker_;
};

}  // namespace fabricqa
