#pragma once
// Two cameras as one instrument: sides by serial number (persisted, swappable) and synchronized
// pair capture into a session folder.
//
// A capture releases both shutters together: each camera's own thread arrives at a TriggerGate
// right before its shutter call, and the steady-clock times at release give the measured trigger
// skew (software release skew; exposure latency inside the camera is not observable). Both
// full-resolution files are written to the session folder atomically (temporary name, then
// rename), then a JSON sidecar, before anything is computed from them:
//   <pair>_left.<ext>, <pair>_right.<ext>, <pair>.json
// If one camera fails, the other's image is kept and the sidecar says the pair is incomplete and
// which camera failed and why. If the folder cannot be written (read-only, disk full), the
// capture fails with a clear message and no file of the pair is left behind.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "core/camera/camera_device.h"
#include "core/camera/rig_assignment.h"

namespace fabricqa {

struct PairCaptureRequest {
  std::string session_dir;
  std::string pair_name;       // empty: the next free "pair_0001", "pair_0002", ...
  std::string calibration_id;  // recorded in the sidecar; may be empty
};

struct SideCapture {
  std::string side;  // "left" / "right"
  CameraIdentity camera;
  bool saved = false;
  std::string path;           // the written file, when saved
  std::string original_name;  // the camera's file name
  std::string exif_time;
  std::string trigger_time;        // ISO 8601 UTC
  double trigger_offset_ms = 0.0;  // after the earlier of the two triggers
  std::size_t bytes = 0;
  std::map<std::string, std::string> settings;  // canonical name -> value at capture
  std::string error;                             // why this side failed
};

struct PairCaptureResult {
  std::string pair_name;
  std::string sidecar_path;
  bool complete = false;
  double skew_ms = 0.0;  // |left trigger - right trigger|; only meaningful when complete
  SideCapture left, right;
  std::string message;  // for the operator: what was saved, or which camera failed and why
};

class StereoRig {
 public:
  using FileWriter = std::function<void(const std::string& path, std::string_view bytes)>;

  // Opens closed devices (their serials are needed), then assigns sides from the assignment file
  // (`assignment_path`, empty = DefaultRigAssignmentPath()) and stores the result. Throws
  // Error(kDevice) if both report the same serial.
  StereoRig(std::shared_ptr<CameraDevice> a, std::shared_ptr<CameraDevice> b,
            std::string assignment_path = {});

  CameraDevice& left() const { return *left_; }
  CameraDevice& right() const { return *right_; }
  std::shared_ptr<CameraDevice> left_device() const { return left_; }
  std::shared_ptr<CameraDevice> right_device() const { return right_; }
  const std::string& assignment_path() const { return assignment_path_; }

  // Exchanges the sides and stores them.
  void Swap();

  // Throws Error(kBadInput) if the session folder cannot be created or written (nothing is
  // captured then), or if writing a file fails (nothing of the pair is kept); Error(kDevice) if
  // both cameras fail; Error(kUsage) if the pair name is taken.
  PairCaptureResult CapturePair(const PairCaptureRequest& request);

  // Where files go; WriteFileAtomically unless replaced (tests inject a full disk). The two
  // images of a pair are written at the same time, from two threads.
  void SetFileWriter(FileWriter writer) { writer_ = std::move(writer); }

 private:
  void Store() const;

  std::shared_ptr<CameraDevice> left_, right_;
  std::string assignment_path_;
  FileWriter writer_;
};

// The next free "pair_NNNN" in a session folder.
std::string NextPairName(const std::string& session_dir);

}  // namespace fabricqa
