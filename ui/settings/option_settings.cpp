#include "ui/settings/option_settings.h"

#include <QSettings>

#include "core/common/error.h"
#include "core/common/log.h"

namespace fabricqa::ui {

QString OptionSettingsKey(const OptionSet& set, const OptionInfo& option) {
  const QString group = set.group().empty() ? QStringLiteral("options")
                                            : QString::fromStdString(set.group());
  return group + QLatin1Char('/') + QString::fromStdString(option.name);
}

int LoadOptionSet(const QSettings& settings, OptionSet& set) {
  int applied = 0;
  for (const auto& option : set.options()) {
    const QString key = OptionSettingsKey(set, option);
    if (!settings.contains(key)) continue;
    const std::string text = settings.value(key).toString().toStdString();
    try {
      set.Set(option.name, text);
      ++applied;
    } catch (const Error& e) {
      FQA_LOG_WARNING << "ignoring setting " << key.toStdString() << " = '" << text << "' in "
                      << settings.fileName().toStdString() << ": " << e.what();
    }
  }
  return applied;
}

void SaveOptionSet(QSettings& settings, const OptionSet& set) {
  for (const auto& option : set.options()) {
    settings.setValue(OptionSettingsKey(set, option), QString::fromStdString(OptionValueText(option)));
  }
}

}  // namespace fabricqa::ui
