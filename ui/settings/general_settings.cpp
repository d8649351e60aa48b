#include "ui/settings/general_settings.h"

#include <QLocale>
#include <QSettings>

#include <algorithm>

#include "core/common/paths.h"
#include "ui/i18n/language_manager.h"

namespace fabricqa::ui {

QString GeneralSettings::DefaultLanguage() {
  const QString name = QLocale::system().name();  // e.g. "de_DE", "zh_CN"
  for (const auto& choice : LanguageManager::available()) {
    if (choice.code == name || choice.code == name.section(QLatin1Char('_'), 0, 0)) return choice.code;
  }
  return QStringLiteral("en");
}

QString GeneralSettings::DefaultDataFolder() { return QString::fromStdString(UserDataDir()); }

GeneralSettings GeneralSettings::Load(const QSettings& settings) {
  GeneralSettings g;
  g.language = settings.value(QStringLiteral("general/language"), DefaultLanguage()).toString();
  if (!LanguageManager::isAvailable(g.language)) g.language = QStringLiteral("en");
  g.lab_name = settings.value(QStringLiteral("general/lab_name")).toString();
  g.data_folder = settings.value(QStringLiteral("general/data_folder")).toString();
  if (g.data_folder.isEmpty()) g.data_folder = DefaultDataFolder();
  const int level = settings.value(QStringLiteral("general/log_level"), 1).toInt();
  g.log_level = static_cast<LogLevel>(std::clamp(level, 0, 3));
  return g;
}

void GeneralSettings::Save(QSettings& settings) const {
  settings.setValue(QStringLiteral("general/language"), language);
  settings.setValue(QStringLiteral("general/lab_name"), lab_name);
  settings.setValue(QStringLiteral("general/data_folder"), data_folder);
  settings.setValue(QStringLiteral("general/log_level"), static_cast<int>(log_level));
}

}  // namespace fabricqa::ui
