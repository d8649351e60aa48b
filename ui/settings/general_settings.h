#pragma once
// The settings every user sees on the General page, stored under "general/" in QSettings.
#include <QString>

#include "core/common/log.h"

class QSettings;

namespace fabricqa::ui {

struct GeneralSettings {
  QString language;     // "en", "de" or "zh_CN"
  QString lab_name;     // shown in the title bar
  QString data_folder;  // sessions and results; defaults to the XDG data folder
  LogLevel log_level = LogLevel::kInfo;  // stderr and the Log dock's filter

  static GeneralSettings Load(const QSettings& settings);
  void Save(QSettings& settings) const;
  // The language of the user's locale when FabricQA has it, else English.
  static QString DefaultLanguage();
  static QString DefaultDataFolder();
};

}  // namespace fabricqa::ui
