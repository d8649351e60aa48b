#include "ui/capture/capture_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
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

  if (session_.simulated()) {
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

  auto* left = new QVBoxLayout;
  left->addWidget(specimen_box_);
  if (sim_box_) left->addWidget(sim_box_);
  left->addWidget(capture_button_);
  left->addWidget(status_);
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
  loadDefaults();
  retranslateUi();
  id_edit_->setFocus();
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
  if (!sim_box_) return std::nullopt;
  sim::SpecimenSpec spec;
  spec.texture = texture_combo_->currentText().toStdString();
  spec.wrinkle_severity = wrinkle_spin_->value();
  spec.pilling_grade = pilling_spin_->value();
  spec.seed = static_cast<uint64_t>(seed_spin_->value());
  return spec;
}

bool CapturePanel::captureAndGrade() {
  const SpecimenRecord s = specimen();
  const QString problem = session_.checkSpecimenCode(s.code);
  if (!problem.isEmpty()) {
    showStatus(problem, true);
    id_edit_->setFocus();
    id_edit_->selectAll();
    return false;
  }
  try {
    session_.start(s, simulatedSpecimen());
  } catch (const Error& e) {
    showStatus(QString::fromUtf8(e.what()), true);
    return false;
  }
  saveDefaults();
  showStatus(tr("Specimen %1: capturing, then grading (see the Jobs dock). You can enter the next specimen now.")
                 .arg(QString::fromStdString(s.code)),
             false);
  emit captureStarted(QString::fromStdString(s.code));
  // Ready for the next scan; a simulated specimen gets a new seed so it is a new piece of fabric.
  id_edit_->clear();
  if (seed_spin_) seed_spin_->setValue(seed_spin_->value() + 1);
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
  if (sim_box_) {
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
  if (event->type() == QEvent::LanguageChange) retranslateUi();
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
    const auto& rig = session_.simulatedRig()->options().rig;
    sim_note_->setText(tr("Captures at %1 x %2 (scale %3; setting capture/simulated_scale).")
                           .arg(qRound(sim::kSensorWidthPx * rig.scale))
                           .arg(qRound(sim::kSensorHeightPx * rig.scale))
                           .arg(rig.scale));
  }
  capture_button_->setText(tr("Capture && Grade"));
}

}  // namespace fabricqa::ui
