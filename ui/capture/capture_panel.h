#pragma once
// The operator's Capture & Grade view: the specimen form (defaults remembered between runs, the ID
// field first so a barcode scanner's keystrokes and its Enter start a capture), the SIMULATED
// specimen box while the simulated rig is the device, the live dual preview and one big button.
// A capture only queues jobs; the next specimen can be entered while the last one is graded.
#include <QWidget>

#include <optional>

#include "core/sim/specimen.h"
#include "core/store/records.h"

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
  void setSpecimenCode(const QString& code);

  // What the button does. Returns false (and says why in the panel) when nothing was started.
  bool captureAndGrade();

  static const QStringList& testMethods();

 signals:
  void captureStarted(const QString& code);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void loadDefaults();
  void saveDefaults() const;
  void showStatus(const QString& text, bool error);
  void retranslateUi();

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
  QPushButton* capture_button_;
  QLabel* status_;
  LivePreview* preview_;
};

}  // namespace fabricqa::ui
