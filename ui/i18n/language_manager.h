#pragma once
// Switches the interface language at run time. The .qm files are compiled in as Qt resources
// (:/i18n/fabricqa_<code>.qm), so the build tree and an installed copy behave the same.
// Installing a translator makes Qt send QEvent::LanguageChange to every widget, whose
// changeEvent() re-sets its texts: no restart.
#include <QObject>
#include <QString>
#include <QTranslator>

#include <vector>

namespace fabricqa::ui {

struct LanguageChoice {
  QString code;         // "en", "de", "zh_CN"
  QString native_name;  // shown untranslated, so a user lost in a foreign UI finds their own
};

class LanguageManager : public QObject {
  Q_OBJECT

 public:
  explicit LanguageManager(QObject* parent = nullptr);
  ~LanguageManager() override;

  static std::vector<LanguageChoice> available();
  static bool isAvailable(const QString& code);

  // Returns false (and keeps the current language) if `code` is unknown or its catalogue is
  // missing from the resources.
  bool setLanguage(const QString& code);
  QString language() const { return language_; }

 signals:
  void languageChanged(const QString& code);

 private:
  QTranslator translator_;
  bool installed_ = false;
  QString language_ = QStringLiteral("en");
};

}  // namespace fabricqa::ui
