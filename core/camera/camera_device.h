#pragma once
// What every camera looks like to the rest of the program, whatever drives it: a tethered DSLR
// through libgphoto2, an archive folder replayed as a rig, or the simulated rig. StereoRig and
// the live preview only ever talk to this interface, so a new kind of device plugs in without
// touching them.
//
// Threading: every method may be called from any thread; implementations serialise access to
// their hardware themselves. Callbacks (live frames, events) run on the device's own thread and
// must not block for long; the GUI marshals them onto its own thread.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/common/json.h"

namespace fabricqa {

struct CameraIdentity {
  std::string backend;  // "gphoto2", "folder", "simulated"
  std::string model;    // "Canon EOS 550D"
  std::string serial;   // the key left/right are assigned by; empty if the camera reports none
  std::string port;     // "usb:001,004", "disk:/path", "folder:/path#left", ...
  bool is_simulated = false;

  // The camera in one phrase for messages: model, serial and port.
  std::string Describe() const;
  // Serial if known, else backend + port (a camera without a serial is only known by its port).
  std::string Key() const;
};

// {"backend", "model", "serial", "port", "simulated"}: the camera as detection lists, capture
// sidecars and pair results all name it, so the three read alike.
Json CameraIdentityJson(const CameraIdentity& identity);

// One decoded live-view (preview) frame.
struct LiveFrame {
  cv::Mat image_bgr;  // CV_8UC3
  std::chrono::steady_clock::time_point timestamp;
  std::uint64_t sequence = 0;  // counts frames since the device was opened
};

// One full-resolution capture, exactly as the camera produced it.
struct CapturedImage {
  std::string bytes;              // the file (JPEG, CR2, NEF, PNG, ...) byte for byte
  std::string original_name;      // the camera's file name, e.g. "IMG_0042.JPG"
  std::string exif_time;          // EXIF DateTimeOriginal as ISO 8601 local time; empty if absent
  std::chrono::system_clock::time_point wall_time;        // when the trigger was released
  std::chrono::steady_clock::time_point trigger_time;     // same instant, for skew measurement
};

// One camera setting with the choices the camera itself offers.
struct CameraSetting {
  enum class Kind { kChoice, kText, kRange, kToggle };
  std::string name;    // canonical name ("aperture") or, for others, the driver's key
  std::string key;     // the driver's key ("f-number" on a Nikon)
  std::string label;   // the driver's human label
  Kind kind = Kind::kChoice;
  std::string value;
  std::vector<std::string> choices;  // kChoice: every value the camera accepts now
  double min = 0, max = 0, step = 0;  // kRange
  bool read_only = false;
};

enum class CameraEventKind {
  kDisconnected,     // the camera went away; the device keeps trying to reopen it
  kReconnected,      // reopened by serial (possibly on another port); live view resumes
  kBusy,             // the camera answered "busy"; the device is retrying
  kLiveViewStopped,  // live view ended by an error (the message says which)
};
const char* CameraEventKindName(CameraEventKind kind);

struct CameraEvent {
  CameraEventKind kind;
  CameraIdentity camera;
  std::string message;
};

using CameraEventCallback = std::function<void(const CameraEvent&)>;
using LiveFrameCallback = std::function<void(const LiveFrame&)>;

enum class ConnectionState { kClosed, kConnected, kDisconnected };
const char* ConnectionStateName(ConnectionState state);

class TriggerGateParty;

class CameraDevice {
 public:
  virtual ~CameraDevice() = default;

  virtual CameraIdentity Identity() const = 0;
  virtual ConnectionState State() const = 0;

  // Open may throw Error(kDevice) with what to do (free the camera from gvfs, plug it in, ...).
  virtual void Open() = 0;
  // Idempotent; after Close returns no callback runs any more.
  virtual void Close() = 0;

  virtual bool SupportsLiveView() const = 0;
  // Grabs one live-view frame now. Throws Error(kDevice) if the device has no live view.
  virtual LiveFrame CaptureLiveFrame() = 0;
  // Streams frames to `on_frame` on the device's thread until StopLiveView; captures and settings
  // changes are interleaved between frames. After StopLiveView returns, on_frame is not called.
  virtual void StartLiveView(LiveFrameCallback on_frame) = 0;
  virtual void StopLiveView() = 0;
  virtual bool LiveViewRunning() const = 0;

  // Full-resolution capture. If `trigger` is given the device arrives at it immediately before
  // releasing the shutter, from the thread that talks to the hardware, so that two devices
  // sharing one TriggerGate fire together (see trigger_gate.h). Throws Error(kDevice) naming the
  // camera.
  virtual CapturedImage Capture(TriggerGateParty* trigger = nullptr) = 0;

  // The canonical settings (aperture, shutter_speed, iso, white_balance, image_format,
  // capture_target, focus_mode) the camera has, with its current value and choices.
  virtual std::vector<CameraSetting> ListSettings() = 0;
  // `name` is a canonical name or the driver's own key. Throws Error(kUsage) listing the choices
  // when the value is not one of them, Error(kDevice) when the camera refuses.
  virtual void SetSetting(const std::string& name, const std::string& value) = 0;

  // Replaces the event callback (nullptr to remove). Events run on the device's thread.
  virtual void SetEventCallback(CameraEventCallback callback) = 0;
};

// A device as found by enumeration, before it is opened.
struct DetectedDevice {
  CameraIdentity identity;  // serial may be empty until the device is opened
};

class CameraBackend {
 public:
  virtual ~CameraBackend() = default;
  virtual std::string Name() const = 0;
  virtual std::vector<DetectedDevice> Enumerate() = 0;
  // Creates (does not open) a device for something Enumerate returned.
  virtual std::shared_ptr<CameraDevice> Create(const DetectedDevice& device) = 0;
};

}  // namespace fabricqa
