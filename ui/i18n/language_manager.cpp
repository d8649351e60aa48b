#include "ui/i18n/language_manager.h"

#include <QCoreApplication>
#include <QLocale>

#include "core/common/log.h"

namespace fabricqa::ui {

LanguageManager::LanguageManager(QObject* parent) : QObject(parent) {}

LanguageManager::~LanguageManager() {
  if (installed_) QCoreApplication::removeTranslator(&translator_);
}

std::vector<LanguageChoice> LanguageManager::available() {
  return {{QStringLiteral("en"), QStringLiteral("English")},
          {QStringLiteral("de"), QStringLiteral("Deutsch")},
          {QStringLiteral("zh_CN"), QString::fromUtf8("中文")}};
}

bool LanguageManager::isAvailable(const QString& code) {
  for (const auto& choice : available()) {
    if (choice.code == code) return true;
  }
  return false;
}

bool LanguageManager::setLanguage(const QString& code) {
  if (!isAvailable(code)) {
    FQA_LOG_WARNING << "unknown interface language '" << code.toStdString() << "'; keeping "
                    << language_.toStdString();
    return false;
  }
  if (code == language_ && (installed_ || code == QLatin1String("en"))) return true;
  if (installed_) {
    // Removing a translator sends LanguageChange too, which is what brings English back.
    QCoreApplication::removeTranslator(&translator_);
    installed_ = false;
  }
  if (code != QLatin1String("en")) {
    const QString catalogue = QStringLiteral(":/i18n/fabricqa_%1.qm").arg(code);
    if (!translator_.load(catalogue)) {
      FQA_LOG_ERROR << "translation " << catalogue.toStdString()
                    << " is missing from this build; showing English";
      language_ = QStringLiteral("en");
      emit languageChanged(language_);
      return false;
    }
    QCoreApplication::installTranslator(&translator_);
    installed_ = true;
  }
  language_ = code;
  QLocale::setDefault(QLocale(code == QLatin1String("en") ? QStringLiteral("en_US") : code));
  FQA_LOG_INFO << "interface language: " << code.toStdString();
  emit languageChanged(language_);
  return true;
}

}  // namespace fabricqa::ui
