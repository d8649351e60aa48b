#pragma once
// The capture panel's Rig box: which rig Capture & Grade uses (simulated, tethered cameras, folder
// replay), Rescan for the tethered cameras, Folder... for the replay, Swap left/right, and the
// rig's status line. It only shows and asks: the panel switches the session (rig_choice.h does
// the blocking part) and remembers the choice.
#include <QGroupBox>

#include "ui/capture/rig_choice.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace fabricqa::ui {

class RigBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit RigBox(QWidget* parent = nullptr);

  // The active rig: the combo shows it (without emitting kindChosen), Rescan is there for the
  // tethered cameras, Folder... for a replay, and Swap only for a real pair.
  void showActiveRig(RigKind kind, bool simulated);
  // The status line; a problem is highlighted, the simulated rig's description in orange.
  void showStatus(const QString& text, bool problem, bool simulated);

  QComboBox* rigCombo() const { return rig_combo_; }
  QLabel* rigStatus() const { return rig_status_; }
  QPushButton* rescanButton() const { return rescan_button_; }
  QPushButton* folderButton() const { return folder_button_; }
  QPushButton* swapButton() const { return swap_button_; }

 signals:
  // The operator picked `kind` in the combo (also when it is the active one).
  void kindChosen(fabricqa::ui::RigKind kind);
  void rescanRequested();
  void folderRequested();
  void swapRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

  QComboBox* rig_combo_;
  QPushButton* rescan_button_;
  QPushButton* folder_button_;
  QPushButton* swap_button_;
  QLabel* rig_status_;
};

}  // namespace fabricqa::ui
