#pragma once
// Canonical setting names and the driver keys that mean the same thing on different cameras
// (libgphoto2 exposes Canon and Nikon bodies with different widget names).
#include <string>
#include <vector>

#include "core/camera/camera_device.h"

namespace fabricqa {

struct CanonicalSetting {
  std::string name;                    // "aperture"
  std::vector<std::string> driver_keys;  // in order of preference: {"aperture", "f-number"}
};

// aperture, shutter_speed, iso, white_balance, image_format, capture_target, focus_mode.
const std::vector<CanonicalSetting>& CanonicalSettings();
// The canonical entry for a canonical name or any of its driver keys; nullptr if none.
const CanonicalSetting* FindCanonicalSetting(const std::string& name_or_key);

// Throws Error(kUsage) naming the setting, the camera and the accepted choices when `value` is
// not acceptable for `setting` (read-only, not a choice, out of range).
void CheckSettingValue(const CameraSetting& setting, const std::string& value,
                       const std::string& camera_description);

}  // namespace fabricqa
