#pragma once
// "Same settings on both": the rig's two cameras must expose alike or the stereo matcher sees two
// different fabrics. Copies every canonical setting from one camera to the other that both have
// and that the target accepts with that value, and says for each one it could not copy why.
#include <string>
#include <vector>

#include "core/camera/camera_device.h"

namespace fabricqa {

struct SettingCopyOutcome {
  std::string name;   // canonical name
  std::string value;  // the source's value
  bool copied = false;
  std::string reason;  // why not copied (empty when copied or already equal)
};

struct SettingsCopyReport {
  std::vector<SettingCopyOutcome> settings;
  int copied() const;
  int not_copied() const;
  // One line per setting that was not copied, for the operator.
  std::string Summary() const;
};

// Runs the devices' own setting calls (each on its camera's thread); may take seconds with real
// cameras, so never call it on a GUI thread. Never throws for one setting: a refusal is reported.
SettingsCopyReport CopyCommonSettings(CameraDevice& from, CameraDevice& to);

}  // namespace fabricqa
