#include "ui/calib/calib_target_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/common/error.h"
#include "core/pipeline/simulated_rig.h"
#include "ui/calib/calib_wizard.h"

namespace fabricqa::ui {
namespace {

QDoubleSpinBox* MmBox(double lo, double hi) {
  auto* b = new QDoubleSpinBox;
  b->setRange(lo, hi);
  b->setDecimals(2);
  b->setSuffix(QStringLiteral(" mm"));
  return b;
}

}  // namespace

CalibTargetPage::CalibTargetPage(CalibWizard& wizard) : wizard_(wizard) {
  setObjectName(QStringLiteral("calibTargetPage"));
  setTitle(tr("Calibration target"));
  setSubTitle(tr("Choose the target you will hold in front of both cameras and enter its dimensions. "
                 "Print it at 100 % and check the printed ruler before use."));
  type_ = new QComboBox;
  type_->setObjectName(QStringLiteral("targetType"));
  type_->addItem(tr("Chessboard"), static_cast<int>(TargetType::kChessboard));
  type_->addItem(tr("Symmetric circle grid"), static_cast<int>(TargetType::kCircles));
  type_->addItem(tr("Asymmetric circle grid"), static_cast<int>(TargetType::kAsymmetricCircles));
  type_->addItem(tr("Two-plane circle target (reference)"), static_cast<int>(TargetType::kTwoPlaneCircles));
  type_->addItem(tr("ChArUco board"), static_cast<int>(TargetType::kCharuco));
  cols_ = new QSpinBox;
  cols_->setRange(2, 60);
  rows_ = new QSpinBox;
  rows_->setRange(2, 60);
  spacing_ = MmBox(1, 500);
  diameter_ = MmBox(0.5, 200);
  fold_offset_ = MmBox(0, 100);
  marker_ = MmBox(0, 400);
  marker_->setSpecialValueText(tr("0.7 x square"));
  dictionary_ = new QLineEdit;
  auto* form = new QFormLayout;
  const QString label_text[7] = {tr("Columns:"),   tr("Rows:"),           tr("Spacing:"),  tr("Circle diameter:"),
                                 tr("Fold offset:"), tr("Marker side:"), tr("Dictionary:")};
  QWidget* fields[7] = {cols_, rows_, spacing_, diameter_, fold_offset_, marker_, dictionary_};
  form->addRow(tr("Target:"), type_);
  for (int i = 0; i < 7; ++i) {
    labels_[i] = new QLabel(label_text[i]);
    form->addRow(labels_[i], fields[i]);
  }
  summary_ = new QLabel;
  summary_->setObjectName(QStringLiteral("targetSummary"));
  summary_->setWordWrap(true);
  paper_ = new QComboBox;
  paper_->addItem(tr("A4"), QStringLiteral("a4"));
  paper_->addItem(tr("Letter"), QStringLiteral("letter"));
  print_ = new QPushButton(tr("Print target..."));
  print_->setObjectName(QStringLiteral("printTarget"));
  status_ = new QLabel;
  status_->setObjectName(QStringLiteral("targetStatus"));
  status_->setWordWrap(true);
  auto* print_row = new QHBoxLayout;
  print_row->addWidget(new QLabel(tr("Paper:")));
  print_row->addWidget(paper_);
  print_row->addWidget(print_);
  print_row->addStretch();
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(summary_);
  layout->addLayout(print_row);
  layout->addWidget(status_);
  layout->addStretch();

  connect(type_, &QComboBox::currentIndexChanged, this, &CalibTargetPage::onTypeChanged);
  for (QSpinBox* b : {cols_, rows_})
    connect(b, &QSpinBox::valueChanged, this, [this] {
      if (!filling_) validatePage();
    });
  for (QDoubleSpinBox* b : {spacing_, diameter_, fold_offset_, marker_})
    connect(b, &QDoubleSpinBox::valueChanged, this, [this] {
      if (!filling_) validatePage();
    });
  connect(print_, &QPushButton::clicked, this, &CalibTargetPage::print);
  showTarget(wizard_.target());
}

void CalibTargetPage::showTarget(const TargetSpec& spec) {
  filling_ = true;
  type_->setCurrentIndex(type_->findData(static_cast<int>(spec.type)));
  cols_->setValue(spec.cols);
  rows_->setValue(spec.rows);
  spacing_->setValue(spec.spacing);
  diameter_->setValue(spec.diameter);
  fold_offset_->setValue(spec.fold_offset);
  marker_->setValue(spec.marker);
  dictionary_->setText(QString::fromStdString(spec.dictionary));
  updateFieldVisibility(spec.type);
  summary_->setText(QString::fromStdString(spec.Text()));
  filling_ = false;
}

void CalibTargetPage::updateFieldVisibility(TargetType type) {
  const bool circles = type == TargetType::kCircles || type == TargetType::kAsymmetricCircles ||
                       type == TargetType::kTwoPlaneCircles;
  const bool visible[7] = {true, true, true, circles, type == TargetType::kTwoPlaneCircles,
                           type == TargetType::kCharuco, type == TargetType::kCharuco};
  QWidget* fields[7] = {cols_, rows_, spacing_, diameter_, fold_offset_, marker_, dictionary_};
  for (int i = 0; i < 7; ++i) labels_[i]->setVisible(visible[i]), fields[i]->setVisible(visible[i]);
}

void CalibTargetPage::onTypeChanged() {
  if (filling_) return;
  const auto type = static_cast<TargetType>(type_->currentData().toInt());
  TargetSpec spec = TargetSpec::DefaultFor(type);
  // Sizes that fit the reference rig's field of view, as the simulator's defaults.
  if (type != TargetType::kCharuco) {
    try {
      const sim::SimTargetSpec s = sim::SimTargetSpec::DefaultFor(TargetTypeName(type));
      spec.cols = s.cols, spec.rows = s.rows, spec.spacing = s.spacing, spec.diameter = s.diameter;
      spec.fold_offset = s.fold_offset;
    } catch (const Error&) {
    }
  }
  wizard_.setTarget(spec);
  validatePage();
}

TargetSpec CalibTargetPage::fromFields() const {
  TargetSpec spec;
  spec.type = static_cast<TargetType>(type_->currentData().toInt());
  spec.cols = cols_->value();
  spec.rows = rows_->value();
  spec.spacing = spacing_->value();
  spec.diameter = diameter_->value();
  spec.fold_offset = fold_offset_->value();
  spec.marker = marker_->value();
  spec.dictionary = dictionary_->text().trimmed().toStdString();
  return spec;
}

bool CalibTargetPage::validatePage() {
  try {
    const TargetSpec spec = fromFields();
    wizard_.setTarget(spec);
    status_->clear();
    return true;
  } catch (const std::exception& e) {
    status_->setText(tr("This target cannot be used: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

void CalibTargetPage::print() {
  if (!validatePage()) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Print target"), QStringLiteral("target.pdf"),
                                                    tr("PDF files (*.pdf)"));
  if (path.isEmpty()) return;
  const QString error = wizard_.printTarget(path, paper_->currentData().toString());
  status_->setText(error.isEmpty() ? tr("Written %1. Print it at 100 % (no fit to page) and check the ruler.").arg(path)
                                   : tr("The target could not be written: %1").arg(error));
}

}  // namespace fabricqa::ui
