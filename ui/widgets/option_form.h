#pragma once
// A form built from an OptionSet: a spin box per number (with the option's range), a check box
// per flag, a combo box per string with choices and a line edit per free string; the option's
// help text (translated through the "Options" context when the
// catalogue has it) is the label, its --flag name and default the tooltip. Engine modules describe their
// options once (Describe(OptionSet&)); this turns that list into a settings page, and
// option_settings.h into QSettings keys.
#include <QWidget>

#include <string>
#include <vector>

#include "core/common/option_set.h"

class QLabel;
class QSettings;

namespace fabricqa::ui {

class OptionForm : public QWidget {
  Q_OBJECT

 public:
  // `options` must outlive the form; the widgets start at the options' current values.
  explicit OptionForm(OptionSet& options, QWidget* parent = nullptr);

  // Options -> widgets.
  void refresh();
  // Widgets -> options, validated by OptionSet::Set (throws Error(kUsage) naming the option).
  void apply();
  void resetToDefaults();
  // QSettings -> options -> widgets; widgets -> options -> QSettings.
  void load(const QSettings& settings);
  void save(QSettings& settings);

  QWidget* editor(const std::string& name) const;
  OptionSet& options() const { return options_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();
  QWidget* createEditor(const OptionInfo& option);
  std::string editorText(std::size_t i) const;
  void setEditorText(std::size_t i, const std::string& text);

  OptionSet& options_;
  std::vector<QWidget*> editors_;  // parallel to options_.options()
  std::vector<QLabel*> labels_;    // parallel too; nullptr for check boxes (their own text)
};

}  // namespace fabricqa::ui
