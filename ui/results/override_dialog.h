#pragma once
// Asks for an operator's grade override: the new grade, who, and why. The audit log requires a
// reason, so the dialog does not accept without one.
#include <QDialog>

#include <vector>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace fabricqa::ui {

// Whether `value` is one of `grades`; "1, 2, 3, 3.5, 4, 5" for messages.
bool IsGradeOf(const std::vector<double>& grades, double value);
QString GradeList(const std::vector<double>& grades);

class OverrideDialog : public QDialog {
  Q_OBJECT

 public:
  // grades: every grade of the standard (GradesOfStandard); only those are accepted.
  OverrideDialog(const QString& standard, double current, std::vector<double> grades, const QString& who,
                 QWidget* parent = nullptr);

  double grade() const;
  QString who() const;
  QString reason() const;

  void accept() override;

 private:
  QDoubleSpinBox* grade_;
  QLineEdit* who_;
  QPlainTextEdit* reason_;
  QLabel* problem_;
  QString standard_;
  std::vector<double> grades_;
};

}  // namespace fabricqa::ui
