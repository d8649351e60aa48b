#include "ui/results/override_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QStringList>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace fabricqa::ui {

bool IsGradeOf(const std::vector<double>& grades, double value) {
  return std::any_of(grades.begin(), grades.end(), [&](double g) { return std::abs(g - value) < 1e-6; });
}

QString GradeList(const std::vector<double>& grades) {
  QStringList texts;
  for (double g : grades) texts << QString::number(g);
  return texts.join(QStringLiteral(", "));
}

OverrideDialog::OverrideDialog(const QString& standard, double current, std::vector<double> grades,
                               const QString& who, QWidget* parent)
    : QDialog(parent), standard_(standard), grades_(std::move(grades)) {
  std::sort(grades_.begin(), grades_.end());
  const bool halves = std::any_of(grades_.begin(), grades_.end(), [](double g) { return g != std::floor(g); });
  setObjectName(QStringLiteral("overrideDialog"));
  setWindowTitle(tr("Override the %1 grade").arg(standard));
  grade_ = new QDoubleSpinBox(this);
  grade_->setObjectName(QStringLiteral("overrideGradeSpin"));
  if (!grades_.empty()) grade_->setRange(grades_.front(), grades_.back());
  grade_->setSingleStep(halves ? 0.5 : 1.0);
  grade_->setDecimals(halves ? 1 : 0);
  grade_->setValue(current);
  who_ = new QLineEdit(who, this);
  who_->setObjectName(QStringLiteral("overrideWhoEdit"));
  reason_ = new QPlainTextEdit(this);
  reason_->setObjectName(QStringLiteral("overrideReasonEdit"));
  reason_->setPlaceholderText(tr("Why the measured grade is wrong (kept in the audit log and shown in reports)"));
  problem_ = new QLabel(this);
  problem_->setObjectName(QStringLiteral("overrideProblem"));
  problem_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
  auto* form = new QFormLayout;
  form->addRow(tr("Measured grade:"), new QLabel(QString::number(current, 'f', 1), this));
  form->addRow(tr("New grade:"), grade_);
  form->addRow(tr("Who:"), who_);
  form->addRow(tr("Reason (required):"), reason_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &OverrideDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &OverrideDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(problem_);
  layout->addWidget(buttons);
}

double OverrideDialog::grade() const { return grade_->value(); }
QString OverrideDialog::who() const { return who_->text().trimmed(); }
QString OverrideDialog::reason() const { return reason_->toPlainText().trimmed(); }

void OverrideDialog::accept() {
  if (reason().isEmpty()) {
    problem_->setText(tr("An override needs a reason."));
    reason_->setFocus();
    return;
  }
  if (who().isEmpty()) {
    problem_->setText(tr("An override needs the name of who makes it."));
    who_->setFocus();
    return;
  }
  if (!IsGradeOf(grades_, grade())) {
    problem_->setText(tr("%1 is no grade of %2 (%3).").arg(grade()).arg(standard_, GradeList(grades_)));
    grade_->setFocus();
    return;
  }
  QDialog::accept();
}

}  // namespace fabricqa::ui
