#pragma once
// Wizard page 1: the target type and its dimensions, and "Print target" (a PDF at exact scale
// with a ruler, from core/calib/target_pdf).
#include <QWizardPage>

#include "core/calib/targets.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace fabricqa::ui {

class CalibWizard;

class CalibTargetPage : public QWizardPage {
  Q_OBJECT

 public:
  explicit CalibTargetPage(CalibWizard& wizard);
  void showTarget(const TargetSpec& spec);  // fills the fields (no signal loop)
  bool validatePage() override;             // the fields make a valid target
  QLabel* status() const { return status_; }

 private:
  TargetSpec fromFields() const;
  void onTypeChanged();
  void updateFieldVisibility(TargetType type);
  void print();

  CalibWizard& wizard_;
  bool filling_ = false;
  QComboBox* type_;
  QSpinBox* cols_;
  QSpinBox* rows_;
  QDoubleSpinBox* spacing_;
  QDoubleSpinBox* diameter_;
  QDoubleSpinBox* fold_offset_;
  QDoubleSpinBox* marker_;
  QLineEdit* dictionary_;
  QComboBox* paper_;
  QPushButton* print_;
  QLabel* summary_;
  QLabel* status_;
  QLabel* labels_[7];
};

}  // namespace fabricqa::ui
