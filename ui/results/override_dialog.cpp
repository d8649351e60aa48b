#include "ui/results/override_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QVBoxLayout>

namespace fabricqa::ui {

OverrideDialog::OverrideDialog(const QString& standard, double current, double min_grade, double max_grade,
                               const QString& who, QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("overrideDialog"));
  setWindowTitle(tr("Override the %1 grade").arg(standard));
  grade_ = new QDoubleSpinBox(this);
  grade_->setObjectName(QStringLiteral("overrideGradeSpin"));
  grade_->setRange(min_grade, max_grade);
  grade_->setSingleStep(0.5);
  grade_->setDecimals(1);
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
  QDialog::accept();
}

}  // namespace fabricqa::ui
