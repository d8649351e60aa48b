#pragma once
// A tethered camera driven through libgphoto2 (behind GphotoApi). One worker thread per camera
// owns its session (Camera* + GPContext*); every call is marshalled to it, live view is a loop on
// it, and captures and settings changes run between two preview frames.
//
// Failures, by libgphoto2 code:
//   -53 claimed by another process -> Error(kDevice) telling how to free it from gvfs;
//   -110 busy -> retried with exponential backoff, a kBusy event per retry, then a clear error;
//   -52 / -7 (and -34/-35) gone -> kDisconnected event, session closed, the camera is re-detected
//   every reconnect_interval_ms and reopened by serial number (on whatever port it now has),
//   kReconnected event, live view resumes if it was on.
//
// Captured files: gp_camera_capture + gp_camera_file_get. When the camera's capture target is
// its internal RAM the file is deleted from the camera after download (RAM captures otherwise
// fill the camera's buffer and block further shots); on a memory card it is kept there as the
// lab's backup copy.
#include <atomic>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "core/camera/camera_device.h"
#include "core/camera/camera_worker.h"
#include "core/camera/gphoto_api.h"

namespace fabricqa {

class OptionSet;

struct GphotoCameraOptions {
  int busy_max_tries = 5;            // attempts of one call while the camera answers busy
  int busy_initial_backoff_ms = 100;  // doubled after each busy answer
  int reconnect_interval_ms = 1000;   // re-detection period while disconnected
  int live_view_max_bad_frames = 10;  // consecutive undecodable frames before live view stops

  void Check() const;
  void Describe(OptionSet& set);
};

// Ports held by this program's open cameras, so that a camera looking for itself after an unplug
// never opens (and disturbs) a sibling that another worker owns.
class GphotoPortClaims {
 public:
  bool TryClaim(const std::string& port, const void* owner);
  void Release(const std::string& port, const void* owner);

 private:
  std::mutex mutex_;
  std::vector<std::pair<std::string, const void*>> claims_;
};

class GphotoCamera : public CameraDevice {
 public:
  // `where` as found by Autodetect. `expected_serial`, if given, makes Open refuse a different
  // camera at that port. Cameras of one backend share `claims`.
  GphotoCamera(std::shared_ptr<GphotoApi> api, GphotoDetectedCamera where,
               GphotoCameraOptions options = {},
               std::shared_ptr<GphotoPortClaims> claims = nullptr,
               std::string expected_serial = {});
  ~GphotoCamera() override;

  CameraIdentity Identity() const override;
  ConnectionState State() const override { return state_.load(); }
  void Open() override;
  void Close() override;
  // Known once open (the driver's abilities); false before.
  bool SupportsLiveView() const override { return can_preview_.load(); }
  LiveFrame CaptureLiveFrame() override;
  void StartLiveView(LiveFrameCallback on_frame) override;
  void StopLiveView() override;
  bool LiveViewRunning() const override { return live_view_on_.load(); }
  CapturedImage Capture(TriggerGateParty* trigger = nullptr) override;
  std::vector<CameraSetting> ListSettings() override;
  void SetSetting(const std::string& name, const std::string& value) override;
  void SetEventCallback(CameraEventCallback callback) override;

 private:
  // Everything below runs on the worker only.
  std::optional<std::chrono::milliseconds> IdleStep();
  void OpenOnWorker();
  void CloseOnWorker();
  void LiveViewStep(std::optional<std::chrono::milliseconds>* next);
  CapturedImage CaptureOnWorker(TriggerGateParty* trigger);
  void RequireConnected(const std::string& action);
  template <typename Call>
  int WithBusyRetry(const std::string& action, Call call);
  void Check(int result, const std::string& action);
  void HandleGone(const std::string& action);
  bool TryReconnect();
  std::string ReadSerial(GphotoSession& session);
  void AdoptSession(std::unique_ptr<GphotoSession> session, const std::string& port);
  void Emit(CameraEventKind kind, const std::string& message);
  std::string Describe() const { return Identity().Describe(); }

  const std::shared_ptr<GphotoApi> api_;
  const GphotoCameraOptions options_;
  const std::shared_ptr<GphotoPortClaims> claims_;
  const std::string expected_serial_;

  mutable std::mutex identity_mutex_;
  CameraIdentity identity_;
  std::mutex event_mutex_;
  CameraEventCallback on_event_;

  std::atomic<ConnectionState> state_{ConnectionState::kClosed};
  std::atomic<bool> can_preview_{false};
  std::atomic<bool> live_view_on_{false};

  // Worker-only state.
  std::unique_ptr<GphotoSession> session_;
  std::string claimed_port_;
  bool want_open_ = false;
  bool can_capture_ = false;
  std::string capture_target_;
  LiveFrameCallback on_frame_;
  std::uint64_t frame_sequence_ = 0;
  int bad_frames_ = 0;

  CameraWorker worker_;  // last: stopped before the state it uses is destroyed
};

}  // namespace fabricqa
