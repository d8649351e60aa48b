#include "ui/capture/capture_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/camera/stereo_rig.h"
#include "ui/capture/capture_session.h"
#include "ui/capture/live_preview.h"
#include "core/pipeline/simulated_rig.h"

namespace fabricqa::ui {
namespace {

const char* const kGroup = "capture/";

QString Key(const char* name) { return QString::fromLatin1(kGroup) + QLatin1String(name); }

}  // namespace

const QStringList& CapturePanel::testMethods() {
  static const QStringList methods{QStringLiteral("AATCC TM124"), QStringLiteral("ASTM D3512"),
                                   QStringLiteral("ASTM D4970"), QStringLiteral("ISO 12945")};
  return methods;
}

CapturePanel::CapturePanel(CaptureSession& session, QSettings& settings, QWidget* parent)
    : QWidget(parent), session_(session), settings_(settings) {
  setObjectName(QStringLiteral("capturePanel"));
  specimen_box_ = new QGroupBox(this);
  auto* form = new QFormLayout(specimen_box_);
  auto add = [&](int index, QWidget* field, const char* object_name) {
    field->setObjectName(QLatin1String(object_name));
    form_labels_[index] = new QLabel(specimen_box_);
    form_labels_[index]->setBuddy(field);
    form->addRow(form_labels_[index], field);
  };
  id_edit_ = new QLineEdit(specimen_box_);
  QFont id_font = id_edit_->font();
  id_font.setPointSizeF(id_font.pointSizeF() * 1.4);
  id_edit_->setFont(id_font);
  add(0, id_edit_, "specimenIdEdit");
  lot_edit_ = new QLineEdit(specimen_box_);
  add(1, lot_edit_, "lotEdit");
  description_edit_ = new QLineEdit(specimen_box_);
  add(2, description_edit_, "descriptionEdit");
  fibre_edit_ = new QLineEdit(specimen_box_);
  add(3, fibre_edit_, "fibreEdit");
  construction_edit_ = new QLineEdit(specimen_box_);
  add(4, construction_edit_, "constructionEdit");
  colour_edit_ = new QLineEdit(specimen_box_);
  add(5, colour_edit_, "colourEdit");
  method_combo_ = new QComboBox(specimen_box_);
  method_combo_->addItems(testMethods());
  add(6, method_combo_, "methodCombo");
  cycles_edit_ = new QLineEdit(specimen_box_);
  add(7, cycles_edit_, "cyclesEdit");
  operator_edit_ = new QLineEdit(specimen_box_);
  add(8, operator_edit_, "operatorEdit");

  {
    // Made whatever the rig, shown while the simulated rig is active.
    sim_box_ = new QGroupBox(this);
    sim_box_->setObjectName(QStringLiteral("simulatedSpecimenBox"));
    sim_box_->setStyleSheet(QStringLiteral("QGroupBox { border: 2px dashed #c77700; margin-top: 1.4em; }"
                                           "QGroupBox::title { color: #c77700; font-weight: bold; "
                                           "subcontrol-origin: margin; left: 8px; }"));
    auto* sim_form = new QFormLayout(sim_box_);
    texture_combo_ = new QComboBox(sim_box_);
    for (const auto& name : sim::TextureNames()) texture_combo_->addItem(QString::fromStdString(name));
    texture_combo_->setObjectName(QStringLiteral("simTextureCombo"));
    wrinkle_spin_ = new QDoubleSpinBox(sim_box_);
    wrinkle_spin_->setRange(0, 1);
    wrinkle_spin_->setSingleStep(0.1);
    wrinkle_spin_->setDecimals(2);
    wrinkle_spin_->setObjectName(QStringLiteral("simWrinkleSpin"));
    pilling_spin_ = new QDoubleSpinBox(sim_box_);
    pilling_spin_->setRange(1, 5);
    pilling_spin_->setSingleStep(0.5);
    pilling_spin_->setDecimals(1);
    pilling_spin_->setObjectName(QStringLiteral("simPillingSpin"));
    seed_spin_ = new QSpinBox(sim_box_);
    seed_spin_->setRange(1, 1000000);
    seed_spin_->setObjectName(QStringLiteral("simSeedSpin"));
    QWidget* fields[] = {texture_combo_, wrinkle_spin_, pilling_spin_, seed_spin_};
    for (int i = 0; i < 4; ++i) {
      sim_labels_[i] = new QLabel(sim_box_);
      sim_form->addRow(sim_labels_[i], fields[i]);
    }
    sim_note_ = new QLabel(sim_box_);
    sim_note_->setWordWrap(true);
    sim_form->addRow(sim_note_);
  }

  mode_box_ = new QGroupBox(this);
  auto* mode_form = new QFormLayout(mode_box_);
  mode_combo_ = new QComboBox(mode_box_);
  mode_combo_->setObjectName(QStringLiteral("captureModeCombo"));
  mode_combo_->addItems({QString(), QString(), QString()});
  auto* test_row = new QHBoxLayout;
  test_edit_ = new QLineEdit(mode_box_);
  test_edit_->setObjectName(QStringLiteral("testIdEdit"));
  test_button_ = new QPushButton(mode_box_);
  test_button_->setObjectName(QStringLiteral("startTestButton"));
  test_row->addWidget(test_edit_, 1);
  test_row->addWidget(test_button_);
  test_status_ = new QLabel(mode_box_);
  test_status_->setObjectName(QStringLiteral("testStatus"));
  test_status_->setWordWrap(true);
  repetitions_spin_ = new QSpinBox(mode_box_);
  repetitions_spin_->setObjectName(QStringLiteral("repetitionsSpin"));
  repetitions_spin_->setRange(2, 30);
  repetitions_spin_->setValue(5);
  for (int i = 0; i < 3; ++i) mode_labels_[i] = new QLabel(mode_box_);
  mode_form->addRow(mode_labels_[0], mode_combo_);
  mode_form->addRow(mode_labels_[1], test_row);
  mode_form->addRow(test_status_);
  mode_form->addRow(mode_labels_[2], repetitions_spin_);

  regrade_button_ = new QPushButton(this);
  regrade_button_->setObjectName(QStringLiteral("regradeUsedButton"));
  regrade_button_->hide();

  capture_button_ = new QPushButton(this);
  capture_button_->setObjectName(QStringLiteral("captureButton"));
  capture_button_->setMinimumHeight(64);
  QFont big = capture_button_->font();
  big.setPointSizeF(big.pointSizeF() * 1.6);
  big.setBold(true);
  capture_button_->setFont(big);
  capture_button_->setDefault(true);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("captureStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  calibration_banner_ = new QLabel(this);
  calibration_banner_->setObjectName(QStringLiteral("calibrationBanner"));
  calibration_banner_->setWordWrap(true);
  calibration_banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  rig_box_ = new RigBox(this);

  auto* left = new QVBoxLayout;
  left->addWidget(rig_box_);
  left->addWidget(calibration_banner_);
  left->addWidget(specimen_box_);
  left->addWidget(mode_box_);
  if (sim_box_) left->addWidget(sim_box_);
  left->addWidget(capture_button_);
  left->addWidget(status_);
  left->addWidget(regrade_button_);
  left->addStretch(1);
  auto* left_widget = new QWidget(this);
  left_widget->setLayout(left);
  left_widget->setMinimumWidth(400);
  left_widget->setMaximumWidth(520);

  preview_ = new LivePreview(session_, this);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(left_widget);
  layout->addWidget(preview_, 1);

  connect(capture_button_, &QPushButton::clicked, this, [this] { captureAndGrade(); });
  // A barcode scanner types the ID and presses Enter.
  connect(id_edit_, &QLineEdit::returnPressed, this, [this] { captureAndGrade(); });
  connect(mode_combo_, &QComboBox::currentIndexChanged, this, [this] { updateModeWidgets(); });
  connect(test_button_, &QPushButton::clicked, this, [this] { startTest(test_edit_->text().trimmed()); });
  connect(test_edit_, &QLineEdit::returnPressed, this, [this] { startTest(test_edit_->text().trimmed()); });
  connect(regrade_button_, &QPushButton::clicked, this, [this] { regradeRefusedSpecimen(); });
  connect(rig_box_, &RigBox::kindChosen, this, &CapturePanel::onRigKindChosen);
  connect(rig_box_, &RigBox::rescanRequested, this, [this] { chooseRig(session_.rigChoice()); });
  connect(rig_box_, &RigBox::folderRequested, this, &CapturePanel::chooseFolder);
  connect(rig_box_, &RigBox::swapRequested, this, [this] {
    const QString refused = session_.swapSides();
    if (!refused.isEmpty()) showRigStatus(refused, true);
  });
  connect(&session_, &CaptureSession::rigChanged, this, &CapturePanel::onRigChanged);
  loadDefaults();
  {
    CalibrationCheckOptions check;
    check.max_calibration_age_days =
        settings_.value(Key("max_calibration_age_days"), check.max_calibration_age_days).toDouble();
    check.refuse_expired_calibration =
        settings_.value(Key("refuse_expired_calibration"), check.refuse_expired_calibration).toBool();
    try {
      session_.setCalibrationCheck(check);
    } catch (const Error& e) {
      FQA_LOG_WARNING << "setting " << kGroup << "max_calibration_age_days ignored: " << e.what();
    }
  }
  retranslateUi();
  updateModeWidgets();
  if (!session_.readOnlyReason().isEmpty()) {
    capture_button_->setEnabled(false);
    test_button_->setEnabled(false);
    showStatus(tr("Captures are disabled: %1").arg(session_.readOnlyReason()), true);
  }
  onRigChanged();
  // The operator's last rig (the tethered cameras by default: the simulated rig is only what
  // stands in while no pair is attached).
  const std::string device =
      settings_.value(Key("device"), QStringLiteral("gphoto2")).toString().toStdString();
  const std::optional<RigChoice> remembered = RigChoice::FromDeviceName(device);
  if (!remembered) FQA_LOG_WARNING << "setting " << kGroup << "device '" << device << "' ignored: not a known rig";
  if (remembered && remembered->kind != RigKind::kSimulated) chooseRig(*remembered);
  id_edit_->setFocus();
}

bool CapturePanel::chooseRig(const RigChoice& choice) {
  // Real cameras are closed for the switch, so their live view ends first; the simulated rig
  // keeps streaming until another rig replaces it (the preview stops it then).
  const bool real_rig = !session_.simulated();
  if (real_rig && session_.rigChangeRefusal().isEmpty()) preview_->stop();
  const QString refused = session_.selectRig(choice);
  if (!refused.isEmpty()) {
    onRigChanged();  // the combo back to what is active
    showRigStatus(refused, true);
    return false;
  }
  settings_.setValue(Key("device"), QString::fromStdString(choice.DeviceName()));
  if (choice.kind == RigKind::kFolder) settings_.setValue(Key("replay_folder"), QString::fromStdString(choice.folder));
  preview_->setEnabled(!real_rig);
  rig_box_->setEnabled(false);
  showRigStatus(choice.kind == RigKind::kTethered ? tr("Looking for the tethered cameras...") : tr("Setting up the rig..."),
                false);
  return true;
}

void CapturePanel::onRigKindChosen(RigKind kind) {
  if (kind == RigKind::kFolder) {
    const QString folder = settings_.value(Key("replay_folder")).toString();
    if (folder.isEmpty()) {
      chooseFolder();
      return;
    }
    chooseRig({kind, folder.toStdString()});
    return;
  }
  chooseRig({kind, {}});
}

void CapturePanel::chooseFolder() {
  const QString folder = QFileDialog::getExistingDirectory(
      this, tr("Folder of image pairs to replay"), settings_.value(Key("replay_folder")).toString());
  if (folder.isEmpty()) {
    onRigChanged();  // cancelled: the combo shows the active rig again
    return;
  }
  chooseRig({RigKind::kFolder, folder.toStdString()});
}

void CapturePanel::onRigChanged() {
  if (session_.rigSwitching()) return;
  StereoRig& rig = session_.rig();
  preview_->setDevices(rig.left_device(), rig.right_device());
  preview_->setEnabled(true);
  rig_box_->setEnabled(true);
  sim_box_->setVisible(session_.simulated());
  rig_box_->showActiveRig(session_.rigChoice().kind, session_.simulated());
  const QString problem = session_.rigProblem();
  showRigStatus(problem.isEmpty() ? session_.rigDescription() : problem + QLatin1Char('\n') + session_.rigDescription(),
                !problem.isEmpty());
  retranslateUi();
  refreshCalibration();
}

void CapturePanel::showRigStatus(const QString& text, bool problem) {
  rig_box_->showStatus(text, problem, session_.simulated());
}

void CapturePanel::setMode(Mode mode) { mode_combo_->setCurrentIndex(static_cast<int>(mode)); }
CapturePanel::Mode CapturePanel::mode() const { return static_cast<Mode>(mode_combo_->currentIndex()); }
void CapturePanel::setRepetitions(int n) { repetitions_spin_->setValue(n); }

void CapturePanel::updateModeWidgets() {
  const Mode m = mode();
  test_edit_->setEnabled(m == Mode::kTriplicate);
  test_button_->setEnabled(m == Mode::kTriplicate && session_.readOnlyReason().isEmpty());
  test_status_->setVisible(m == Mode::kTriplicate);
  repetitions_spin_->setEnabled(m == Mode::kRepeatability);
  if (m != Mode::kTriplicate) return;
  if (test_code_.isEmpty()) {
    test_status_->setText(tr("Start a test (its ID), then capture its %n specimen(s).", nullptr,
                             static_cast<int>(kSpecimensPerTest)));
  } else if (test_specimens_ < static_cast<int>(kSpecimensPerTest)) {
    test_status_->setText(tr("Test %1: specimen %2 of %3 next.")
                              .arg(test_code_)
                              .arg(test_specimens_ + 1)
                              .arg(static_cast<int>(kSpecimensPerTest)));
  } else {
    test_status_->setText(tr("Test %1 has all %2 specimens; start the next test.")
                              .arg(test_code_)
                              .arg(static_cast<int>(kSpecimensPerTest)));
  }
}

bool CapturePanel::startTest(const QString& code) {
  const QString problem = session_.startTest(code.toStdString(), method_combo_->currentText().toStdString());
  if (!problem.isEmpty()) {
    showStatus(problem, true);
    return false;
  }
  test_code_ = code;
  test_specimens_ = 0;
  showStatus(tr("Test %1 started (%2).").arg(code, method_combo_->currentText()), false);
  updateModeWidgets();
  id_edit_->setFocus();
  return true;
}

bool CapturePanel::regradeRefusedSpecimen() {
  const std::string code = refused_code_.toStdString();
  const std::int64_t capture = session_.latestCapture(code);
  if (capture == 0) {
    showStatus(tr("Specimen %1 has no stored capture to re-grade.").arg(refused_code_), true);
    return false;
  }
  try {
    session_.regrade(capture, code);
  } catch (const Error& e) {
    showStatus(QString::fromUtf8(e.what()), true);
    return false;
  }
  regrade_button_->hide();
  showStatus(tr("Specimen %1: re-grading its stored capture with the current model (the old result is kept).")
                 .arg(refused_code_),
             false);
  emit captureStarted(refused_code_);
  id_edit_->clear();
  id_edit_->setFocus();
  return true;
}

SpecimenRecord CapturePanel::specimen() const {
  SpecimenRecord s;
  s.code = id_edit_->text().trimmed().toStdString();
  s.lot = lot_edit_->text().trimmed().toStdString();
  s.description = description_edit_->text().trimmed().toStdString();
  s.fibre_content = fibre_edit_->text().trimmed().toStdString();
  s.construction = construction_edit_->text().trimmed().toStdString();
  s.colour = colour_edit_->text().trimmed().toStdString();
  s.test_method = method_combo_->currentText().toStdString();
  s.cycles = cycles_edit_->text().trimmed().toStdString();
  s.operator_name = operator_edit_->text().trimmed().toStdString();
  return s;
}

void CapturePanel::setSpecimenCode(const QString& code) { id_edit_->setText(code); }

std::optional<sim::SpecimenSpec> CapturePanel::simulatedSpecimen() const {
  if (!session_.simulated()) return std::nullopt;
  sim::SpecimenSpec spec;
  spec.texture = texture_combo_->currentText().toStdString();
  spec.wrinkle_severity = wrinkle_spin_->value();
  spec.pilling_grade = pilling_spin_->value();
  spec.seed = static_cast<uint64_t>(seed_spin_->value());
  return spec;
}

void CapturePanel::refreshCalibration() {
  CaptureCalibration chosen;
  try {
    chosen = session_.captureCalibration();
  } catch (const Error& e) {
    chosen.check.refusal = e.what();  // e.g. an explicit setting that no longer validates
  }
  const CalibrationCheck& check = chosen.check;
  QString text;
  QString style;
  if (check.refused()) {
    text = tr("Captures are refused: %1").arg(QString::fromStdString(check.refusal));
    style = QStringLiteral("background: #fde7e9; color: #b00020; font-weight: bold; padding: 6px;");
  } else {
    const QString id = QString::fromStdString(chosen.calibration.meta.id);
    if (check.source == CalibrationSource::kSimulatedExact) {
      text = tr("Calibration: %1 (%2)").arg(id, QString::fromStdString(check.note));
    } else if (check.age_days >= 0) {
      text = tr("Calibration: %1, %n day(s) old", nullptr, static_cast<int>(check.age_days)).arg(id);
    } else {
      text = tr("Calibration: %1").arg(id);
    }
    for (const std::string& warning : check.warnings) {
      text += QStringLiteral("\n") + tr("Warning: %1").arg(QString::fromStdString(warning));
    }
    style = check.warnings.empty() ? QStringLiteral("color: #444; padding: 2px;")
                                   : QStringLiteral("background: #fff4ce; color: #5c4400; padding: 6px;");
  }
  calibration_banner_->setText(text);
  calibration_banner_->setStyleSheet(style);
  calibration_banner_->setProperty("refused", check.refused());
  calibration_banner_->setProperty("warnings", static_cast<int>(check.warnings.size()));
  calibration_banner_->setProperty("calibrationId", QString::fromStdString(chosen.calibration.meta.id));
}

void CapturePanel::showEvent(QShowEvent* event) {
  refreshCalibration();
  QWidget::showEvent(event);
}

bool CapturePanel::captureAndGrade() {
  const SpecimenRecord s = specimen();
  regrade_button_->hide();
  refreshCalibration();
  const QString problem = session_.checkSpecimenCode(s.code);
  if (!problem.isEmpty()) {
    showStatus(problem, true);
    if (session_.readOnlyReason().isEmpty() && !session_.busy(s.code) && session_.specimenStored(s.code)) {
      refused_code_ = QString::fromStdString(s.code);
      regrade_button_->setText(tr("Re-grade the stored capture of %1").arg(refused_code_));
      regrade_button_->show();
    }
    id_edit_->setFocus();
    id_edit_->selectAll();
    return false;
  }
  const Mode m = mode();
  if (m == Mode::kTriplicate && (test_code_.isEmpty() || test_specimens_ >= static_cast<int>(kSpecimensPerTest))) {
    showStatus(test_code_.isEmpty() ? tr("Start a test first (Triplicate test: enter its ID, then Start test).")
                                    : tr("Test %1 has all its specimens; start the next test.").arg(test_code_),
               true);
    test_edit_->setFocus();
    return false;
  }
  try {
    if (m == Mode::kRepeatability) {
      last_study_ = QString::fromStdString(session_.startRepeatability(s, simulatedSpecimen(), repetitions_spin_->value()));
    } else {
      CaptureTarget target;
      if (m == Mode::kTriplicate) target.test_code = test_code_.toStdString();
      session_.start(s, simulatedSpecimen(), target);
    }
  } catch (const Error& e) {
    showStatus(QString::fromUtf8(e.what()), true);
    return false;
  }
  saveDefaults();
  if (m == Mode::kRepeatability) {
    showStatus(tr("Specimen %1: %2 repetitions queued (study %3); the spread is shown when all are graded.")
                   .arg(QString::fromStdString(s.code))
                   .arg(repetitions_spin_->value())
                   .arg(last_study_),
               false);
  } else if (m == Mode::kTriplicate) {
    ++test_specimens_;
    showStatus(tr("Specimen %1 (%2 of %3 of test %4): capturing, then grading.")
                   .arg(QString::fromStdString(s.code))
                   .arg(test_specimens_)
                   .arg(static_cast<int>(kSpecimensPerTest))
                   .arg(test_code_),
               false);
    updateModeWidgets();
  } else {
    showStatus(tr("Specimen %1: capturing, then grading (see the Jobs dock). You can enter the next specimen now.")
                   .arg(QString::fromStdString(s.code)),
               false);
  }
  emit captureStarted(QString::fromStdString(s.code));
  // Ready for the next scan; a simulated specimen gets a new seed so it is a new piece of fabric.
  id_edit_->clear();
  if (session_.simulated()) seed_spin_->setValue(seed_spin_->value() + 1);
  id_edit_->setFocus();
  return true;
}

void CapturePanel::loadDefaults() {
  lot_edit_->setText(settings_.value(Key("lot")).toString());
  description_edit_->setText(settings_.value(Key("description")).toString());
  fibre_edit_->setText(settings_.value(Key("fibre_content")).toString());
  construction_edit_->setText(settings_.value(Key("construction")).toString());
  colour_edit_->setText(settings_.value(Key("colour")).toString());
  const int method = method_combo_->findText(settings_.value(Key("test_method")).toString());
  method_combo_->setCurrentIndex(method < 0 ? 0 : method);
  cycles_edit_->setText(settings_.value(Key("cycles")).toString());
  operator_edit_->setText(settings_.value(Key("operator")).toString());
  if (sim_box_) {
    const int texture = texture_combo_->findText(settings_.value(Key("sim_texture")).toString());
    texture_combo_->setCurrentIndex(texture < 0 ? 0 : texture);
    wrinkle_spin_->setValue(settings_.value(Key("sim_wrinkle_severity"), 0.5).toDouble());
    pilling_spin_->setValue(settings_.value(Key("sim_pilling_grade"), 3.0).toDouble());
    seed_spin_->setValue(settings_.value(Key("sim_seed"), 1).toInt());
  }
}

void CapturePanel::saveDefaults() const {
  settings_.setValue(Key("lot"), lot_edit_->text());
  settings_.setValue(Key("description"), description_edit_->text());
  settings_.setValue(Key("fibre_content"), fibre_edit_->text());
  settings_.setValue(Key("construction"), construction_edit_->text());
  settings_.setValue(Key("colour"), colour_edit_->text());
  settings_.setValue(Key("test_method"), method_combo_->currentText());
  settings_.setValue(Key("cycles"), cycles_edit_->text());
  settings_.setValue(Key("operator"), operator_edit_->text());
  if (session_.simulated()) {
    settings_.setValue(Key("sim_texture"), texture_combo_->currentText());
    settings_.setValue(Key("sim_wrinkle_severity"), wrinkle_spin_->value());
    settings_.setValue(Key("sim_pilling_grade"), pilling_spin_->value());
    settings_.setValue(Key("sim_seed"), seed_spin_->value() + 1);
  }
}

void CapturePanel::showStatus(const QString& text, bool error) {
  status_->setStyleSheet(error ? QStringLiteral("color: #b00020; font-weight: bold;") : QString());
  status_->setText(text);
}

void CapturePanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    retranslateUi();
    refreshCalibration();
  }
  QWidget::changeEvent(event);
}

void CapturePanel::retranslateUi() {
  specimen_box_->setTitle(tr("Specimen"));
  const QString labels[] = {tr("Specimen &ID:"), tr("&Lot:"),    tr("&Fabric:"),
                            tr("Fi&bre content:"), tr("C&onstruction:"), tr("Colo&ur:"),
                            tr("Test &method:"),  tr("&Cycles (wash / abrasion):"), tr("O&perator:")};
  for (int i = 0; i < 9; ++i) form_labels_[i]->setText(labels[i]);
  id_edit_->setPlaceholderText(tr("scan or type, Enter starts"));
  if (sim_box_) {
    sim_box_->setTitle(tr("SIMULATED specimen (no camera attached)"));
    sim_box_->setToolTip(tr("The simulated rig renders this specimen; it is not a real measurement."));
    const QString sim_labels[] = {tr("Texture:"), tr("Wrinkle severity (0-1):"), tr("Pilling grade (5-1):"),
                                  tr("Seed:")};
    for (int i = 0; i < 4; ++i) sim_labels_[i]->setText(sim_labels[i]);
    if (const auto simulated = session_.simulatedRig()) {
      const auto& rig = simulated->options().rig;
      sim_note_->setText(tr("Captures at %1 x %2 (scale %3; setting capture/simulated_scale).")
                             .arg(qRound(sim::kSensorWidthPx * rig.scale))
                             .arg(qRound(sim::kSensorHeightPx * rig.scale))
                             .arg(rig.scale));
    }
  }
  capture_button_->setText(tr("Capture && Grade"));
  mode_box_->setTitle(tr("Mode"));
  mode_labels_[0]->setText(tr("Capture:"));
  mode_labels_[1]->setText(tr("&Test ID:"));
  mode_labels_[1]->setBuddy(test_edit_);
  mode_labels_[2]->setText(tr("&Repetitions:"));
  mode_labels_[2]->setBuddy(repetitions_spin_);
  mode_combo_->setItemText(0, tr("Single specimen"));
  mode_combo_->setItemText(1, tr("Triplicate test (3 specimens)"));
  mode_combo_->setItemText(2, tr("Repeatability study (same specimen N times)"));
  test_button_->setText(tr("Start test"));
  test_edit_->setPlaceholderText(tr("e.g. T-2026-001"));
  repetitions_spin_->setToolTip(tr("The specimen is placed on the table again before every repetition."));
  updateModeWidgets();
}

}  // namespace fabricqa::ui
