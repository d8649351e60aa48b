#include "core/camera/camera_settings.h"

#include <cstdlib>

#include "core/common/error.h"

namespace fabricqa {

const std::vector<CanonicalSetting>& CanonicalSettings() {
  // Canon EOS first, then Nikon / generic PTP spellings.
  static const std::vector<CanonicalSetting> settings = {
      {"aperture", {"aperture", "f-number"}},
      {"shutter_speed", {"shutterspeed", "shutterspeed2"}},
      {"iso", {"iso", "isospeed"}},
      {"white_balance", {"whitebalance"}},
      {"image_format", {"imageformat", "imagequality", "imageformatsd"}},
      {"capture_target", {"capturetarget"}},
      {"focus_mode", {"focusmode", "focusmode2"}},
  };
  return settings;
}

const CanonicalSetting* FindCanonicalSetting(const std::string& name_or_key) {
  for (const auto& setting : CanonicalSettings()) {
    if (setting.name == name_or_key) return &setting;
    for (const auto& key : setting.driver_keys) {
      if (key == name_or_key) return &setting;
    }
  }
  return nullptr;
}

void CheckSettingValue(const CameraSetting& setting, const std::string& value,
                       const std::string& camera_description) {
  const std::string what = "setting '" + setting.name + "' of " + camera_description;
  if (setting.read_only) ThrowUsage(what + " is read-only on this camera");
  switch (setting.kind) {
    case CameraSetting::Kind::kChoice: {
      if (setting.choices.empty()) return;  // the driver did not list choices: let it decide
      for (const auto& choice : setting.choices) {
        if (choice == value) return;
      }
      std::string list;
      for (const auto& choice : setting.choices) list += (list.empty() ? "" : ", ") + choice;
      ThrowUsage(what + " cannot be '" + value + "'; the camera offers: " + list);
    }
    case CameraSetting::Kind::kRange: {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0' || v < setting.min || v > setting.max) {
        ThrowUsage(what + " must be a number in [" + std::to_string(setting.min) + ", " +
                   std::to_string(setting.max) + "], not '" + value + "'");
      }
      return;
    }
    case CameraSetting::Kind::kToggle:
      if (value != "0" && value != "1") ThrowUsage(what + " must be 0 or 1, not '" + value + "'");
      return;
    case CameraSetting::Kind::kText:
      return;
  }
}

}  // namespace fabricqa
