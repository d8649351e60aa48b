#include "ui/capture/rig_box.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace fabricqa::ui {

RigBox::RigBox(QWidget* parent) : QGroupBox(parent) {
  setObjectName(QStringLiteral("rigBox"));
  rig_combo_ = new QComboBox(this);
  rig_combo_->setObjectName(QStringLiteral("rigCombo"));
  rig_combo_->addItems({QString(), QString(), QString()});  // RigKind order, texts in retranslateUi
  rescan_button_ = new QPushButton(this);
  rescan_button_->setObjectName(QStringLiteral("rescanButton"));
  folder_button_ = new QPushButton(this);
  folder_button_->setObjectName(QStringLiteral("rigFolderButton"));
  swap_button_ = new QPushButton(this);
  swap_button_->setObjectName(QStringLiteral("swapSidesButton"));
  rig_status_ = new QLabel(this);
  rig_status_->setObjectName(QStringLiteral("rigStatus"));
  rig_status_->setWordWrap(true);
  rig_status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* row = new QHBoxLayout;
  row->addWidget(rig_combo_, 1);
  row->addWidget(rescan_button_);
  row->addWidget(folder_button_);
  row->addWidget(swap_button_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(rig_status_);

  connect(rig_combo_, &QComboBox::activated, this, [this](int index) { emit kindChosen(static_cast<RigKind>(index)); });
  connect(rescan_button_, &QPushButton::clicked, this, &RigBox::rescanRequested);
  connect(folder_button_, &QPushButton::clicked, this, &RigBox::folderRequested);
  connect(swap_button_, &QPushButton::clicked, this, &RigBox::swapRequested);
  retranslateUi();
}

void RigBox::showActiveRig(RigKind kind, bool simulated) {
  {
    const QSignalBlocker block(rig_combo_);
    rig_combo_->setCurrentIndex(static_cast<int>(kind));
  }
  rescan_button_->setVisible(kind == RigKind::kTethered);
  folder_button_->setVisible(kind == RigKind::kFolder);
  swap_button_->setEnabled(!simulated);
}

void RigBox::showStatus(const QString& text, bool problem, bool simulated) {
  rig_status_->setText(text);
  rig_status_->setProperty("problem", problem);
  rig_status_->setStyleSheet(problem       ? QStringLiteral("background: #fff4ce; color: #5c4400; padding: 6px;")
                             : simulated ? QStringLiteral("color: #c77700; font-weight: bold;")
                                         : QString());
}

void RigBox::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QGroupBox::changeEvent(event);
}

void RigBox::retranslateUi() {
  setTitle(tr("Rig"));
  rig_combo_->setItemText(static_cast<int>(RigKind::kSimulated), tr("Simulated rig"));
  rig_combo_->setItemText(static_cast<int>(RigKind::kTethered), tr("Tethered cameras (libgphoto2)"));
  rig_combo_->setItemText(static_cast<int>(RigKind::kFolder), tr("Folder replay"));
  rig_combo_->setToolTip(tr("The device Capture & Grade uses (setting capture/device; the CLI's --device)"));
  rescan_button_->setText(tr("Rescan"));
  rescan_button_->setToolTip(tr("Detect the tethered cameras again (after plugging one in or freeing it)"));
  folder_button_->setText(tr("Folder..."));
  folder_button_->setToolTip(tr("Choose another folder of image pairs to replay"));
  swap_button_->setText(tr("Swap left/right"));
  swap_button_->setToolTip(tr("Exchanges the two cameras' sides and remembers it for these serials"));
}

}  // namespace fabricqa::ui
