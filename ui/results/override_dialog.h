#pragma once
// Asks for an operator's grade override: the new grade, who, and why. The audit log requires a
// reason, so the dialog does not accept without one.
#include <QDialog>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace fabricqa::ui {

class OverrideDialog : public QDialog {
  Q_OBJECT

 public:
  // grade_step: 0.5 for the pilling scales and AATCC TM124's SA grades.
  OverrideDialog(const QString& standard, double current, double min_grade, double max_grade,
                 const QString& who, QWidget* parent = nullptr);

  double grade() const;
  QString who() const;
  QString reason() const;

  void accept() override;

 private:
  QDoubleSpinBox* grade_;
  QLineEdit* who_;
  QPlainTextEdit* reason_;
  QLabel* problem_;
};

}  // namespace fabricqa::ui
