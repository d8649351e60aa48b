#include "core/camera/settings_copy.h"

#include <algorithm>

#include "core/camera/camera_settings.h"

namespace fabricqa {
namespace {

const CameraSetting* Find(const std::vector<CameraSetting>& settings, const std::string& name) {
  const auto it = std::find_if(settings.begin(), settings.end(), [&](const CameraSetting& s) { return s.name == name; });
  return it == settings.end() ? nullptr : &*it;
}

}  // namespace

int SettingsCopyReport::copied() const {
  return static_cast<int>(std::count_if(settings.begin(), settings.end(), [](const auto& s) { return s.copied; }));
}

int SettingsCopyReport::not_copied() const {
  return static_cast<int>(
      std::count_if(settings.begin(), settings.end(), [](const auto& s) { return !s.copied && !s.reason.empty(); }));
}

std::string SettingsCopyReport::Summary() const {
  std::string out;
  for (const auto& s : settings) {
    if (s.copied || s.reason.empty()) continue;
    out += (out.empty() ? "" : "\n") + s.name + ": " + s.reason;
  }
  return out;
}

SettingsCopyReport CopyCommonSettings(CameraDevice& from, CameraDevice& to) {
  SettingsCopyReport report;
  const std::string from_name = from.Identity().Describe();
  const std::string to_name = to.Identity().Describe();
  std::vector<CameraSetting> source, target;
  // Reading a list can fail as a whole (camera gone): then nothing is copied, and each canonical
  // setting says so, so the report is never silently empty.
  std::string source_error, target_error;
  try {
    source = from.ListSettings();
  } catch (const std::exception& e) {
    source_error = e.what();
  }
  try {
    target = to.ListSettings();
  } catch (const std::exception& e) {
    target_error = e.what();
  }
  for (const auto& canonical : CanonicalSettings()) {
    SettingCopyOutcome outcome;
    outcome.name = canonical.name;
    const CameraSetting* s = Find(source, canonical.name);
    const CameraSetting* t = Find(target, canonical.name);
    if (!source_error.empty()) {
      outcome.reason = "cannot read the settings of " + from_name + ": " + source_error;
    } else if (!target_error.empty()) {
      outcome.reason = "cannot read the settings of " + to_name + ": " + target_error;
    } else if (!s && !t) {
      continue;  // neither camera has it: nothing to say
    } else if (!s) {
      outcome.reason = "not offered by " + from_name;
    } else if (!t) {
      outcome.value = s->value;
      outcome.reason = "not offered by " + to_name;
    } else {
      outcome.value = s->value;
      if (t->value == s->value) {
        report.settings.push_back(outcome);  // already equal: neither copied nor a problem
        continue;
      }
      try {
        CheckSettingValue(*t, s->value, to_name);
        to.SetSetting(canonical.name, s->value);
        outcome.copied = true;
      } catch (const std::exception& e) {
        outcome.reason = e.what();
      }
    }
    report.settings.push_back(outcome);
  }
  return report;
}

}  // namespace fabricqa
