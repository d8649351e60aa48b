#pragma once
// Which rig the capture session uses (the operator's choice, remembered in the settings as the
// CLI's --device name) and the blocking part of switching to it: detecting the tethered cameras
// through the camera layer, pairing two of them by the persisted serials, or opening a folder
// replay. Plain C++ without Qt, so the session runs it off the GUI thread and tests drive it with
// the scripted gphoto API. What went wrong is returned, not thrown: the session falls back to the
// simulated rig and says why.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/gphoto_api.h"
#include "core/camera/gphoto_backend.h"
#include "core/camera/stereo_rig.h"

namespace fabricqa::ui {

enum class RigKind { kSimulated, kTethered, kFolder };

struct RigChoice {
  RigKind kind = RigKind::kTethered;
  std::string folder;  // kFolder only

  // The CLI's --device name: "simulated", "gphoto2", "folder:PATH".
  std::string DeviceName() const;
  // nullopt for a name the GUI does not know (or "folder:" without a path).
  static std::optional<RigChoice> FromDeviceName(const std::string& name);
  bool operator==(const RigChoice& other) const { return kind == other.kind && folder == other.folder; }
};

struct RigOpening {
  enum class Outcome {
    kOpened,          // `rig` is set
    kNoCamera,        // detection found nothing
    kOneCamera,       // one usable camera; the stereo rig needs two
    kCameraUnusable,  // fewer than two usable cameras and one could not be opened (-53 gvfs claim, ...)
    kFailed,          // detection, opening or the folder failed: `error`
  };
  Outcome outcome = Outcome::kFailed;
  std::shared_ptr<StereoRig> rig;
  std::vector<ProbedCamera> cameras;  // what tethered detection found (the usable and the others)
  std::string error;                  // kCameraUnusable: that camera's reason; kFailed: what failed
};

// Opens the tethered pair (kTethered) or the folder replay (kFolder); not for kSimulated.
// `gphoto` null means the real libgphoto2. The rig's sides come from `assignment_path` (empty:
// DefaultRigAssignmentPath(), the file `fabricqa-cli capture` uses too). Blocks while cameras are
// probed and opened.
RigOpening OpenChosenRig(const RigChoice& choice, const std::shared_ptr<GphotoApi>& gphoto,
                         const std::string& assignment_path);

}  // namespace fabricqa::ui
