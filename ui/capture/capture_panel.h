#pragma once
// The operator's Capture & Grade view: the specimen form (defaults remembered between runs, the ID
// field first so a barcode scanner's keystrokes and its Enter start a capture), the SIMULATED
// specimen box while the simulated rig is the device, the rig choice (simulated, tethered cameras,
// folder replay; remembered as setting capture/device with the CLI's --device names), the live
// dual preview and one big button.
// A capture only queues jobs; the next specimen can be entered while the last one is graded.
#include <QWidget>

#include <optional>

#include "core/sim/specimen.h"
#include "core/store/records.h"
#include "ui/capture/rig_box.h"
#include "ui/capture/rig_choice.h"

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSettings;
class QSpinBox;

namespace fabricqa::ui {

class CaptureSession;
class LivePreview;

class CapturePanel : public QWidget {
  Q_OBJECT

 public:
  // `session` and `settings` must outlive the panel.
  CapturePanel(CaptureSession& session, QSettings& settings, QWidget* parent = nullptr);

  SpecimenRecord specimen() const;
  std::optional<sim::SpecimenSpec> simulatedSpecimen() const;
  LivePreview* livePreview() const { return preview_; }
  QLabel* statusLabel() const { return status_; }
  // The calibration banner: which calibration the next capture uses, its warnings, or why
  // captures are refused. Read again from the calibration store by refreshCalibration() (on
  // show and before every capture, so a calibration just saved by the wizard is picked up).
  QLabel* calibrationBanner() const { return calibration_banner_; }
  void refreshCalibration();
  void setSpecimenCode(const QString& code);

  // The rig: live view stops, the choice is remembered and the session switches off the GUI
  // thread (rigStatus() says "setting up" until the session's rigChanged()). False (and why in
  // the rig status) when the session refuses to switch now.
  bool chooseRig(const RigChoice& choice);
  RigBox* rigBox() const { return rig_box_; }
  QComboBox* rigCombo() const { return rig_box_->rigCombo(); }
  QLabel* rigStatus() const { return rig_box_->rigStatus(); }
  QPushButton* rescanButton() const { return rig_box_->rescanButton(); }
  QPushButton* swapButton() const { return rig_box_->swapButton(); }
  QGroupBox* simulatedSpecimenBox() const { return sim_box_; }

  // What the button does. Returns false (and says why in the panel) when nothing was started.
  bool captureAndGrade();

  // What Capture & Grade captures: one specimen, the next specimen of a triplicate test, or the
  // same specimen N times for a repeatability study.
  enum class Mode { kSingle = 0, kTriplicate = 1, kRepeatability = 2 };
  void setMode(Mode mode);
  Mode mode() const;
  // Triplicate mode: starts test `code` with the form's method; false (and why) when refused.
  bool startTest(const QString& code);
  QString currentTest() const { return test_code_; }
  int testSpecimensQueued() const { return test_specimens_; }
  void setRepetitions(int n);
  QString lastStudy() const { return last_study_; }
  // Re-grades the stored capture of the specimen whose ID was refused as used.
  bool regradeRefusedSpecimen();
  QPushButton* regradeButton() const { return regrade_button_; }

  static const QStringList& testMethods();

 signals:
  void captureStarted(const QString& code);

 protected:
  void changeEvent(QEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void loadDefaults();
  void saveDefaults() const;
  void showStatus(const QString& text, bool error);
  void retranslateUi();
  void updateModeWidgets();
  void onRigChanged();
  void onRigKindChosen(RigKind kind);
  void chooseFolder();
  void showRigStatus(const QString& text, bool problem);

  CaptureSession& session_;
  QSettings& settings_;
  QGroupBox* specimen_box_;
  QLabel* form_labels_[9];
  QLineEdit* id_edit_;
  QLineEdit* lot_edit_;
  QLineEdit* description_edit_;
  QLineEdit* fibre_edit_;
  QLineEdit* construction_edit_;
  QLineEdit* colour_edit_;
  QComboBox* method_combo_;
  QLineEdit* cycles_edit_;
  QLineEdit* operator_edit_;
  QGroupBox* sim_box_ = nullptr;
  QLabel* sim_labels_[4] = {};
  QLabel* sim_note_ = nullptr;
  QComboBox* texture_combo_ = nullptr;
  QDoubleSpinBox* wrinkle_spin_ = nullptr;
  QDoubleSpinBox* pilling_spin_ = nullptr;
  QSpinBox* seed_spin_ = nullptr;
  QGroupBox* mode_box_;
  QLabel* mode_labels_[3];
  QComboBox* mode_combo_;
  QLineEdit* test_edit_;
  QPushButton* test_button_;
  QLabel* test_status_;
  QSpinBox* repetitions_spin_;
  QString test_code_;
  int test_specimens_ = 0;
  QString last_study_;
  QString refused_code_;
  QPushButton* regrade_button_;
  QPushButton* capture_button_;
  QLabel* status_;
  QLabel* calibration_banner_;
  LivePreview* preview_;
  RigBox* rig_box_;
};

}  // namespace fabricqa::ui
