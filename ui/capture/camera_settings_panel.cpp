#include "ui/capture/camera_settings_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

#include "core/camera/camera_settings.h"
#include "ui/capture/off_gui.h"

namespace fabricqa::ui {

CameraSettingsPanel::CameraSettingsPanel(std::shared_ptr<CameraDevice> device, QWidget* parent)
    : QWidget(parent), device_(std::move(device)) {
  setObjectName(QStringLiteral("cameraSettingsPanel"));
  refresh_ = new QPushButton(this);
  refresh_->setObjectName(QStringLiteral("refreshSettings"));
  connect(refresh_, &QPushButton::clicked, this, &CameraSettingsPanel::refresh);
  form_host_ = new QWidget(this);
  form_ = new QFormLayout(form_host_);
  form_->setContentsMargins(0, 0, 0, 0);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("settingsStatus"));
  status_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(form_host_);
  layout->addWidget(status_);
  layout->addWidget(refresh_, 0, Qt::AlignLeft);
  retranslateUi();
}

QString CameraSettingsPanel::status() const { return status_->text(); }

QWidget* CameraSettingsPanel::editor(const QString& name) const {
  return form_host_->findChild<QWidget*>(QStringLiteral("setting_") + name);
}

void CameraSettingsPanel::setBusy(bool busy) {
  busy_ = busy;
  form_host_->setEnabled(!busy);
  refresh_->setEnabled(!busy);
}

void CameraSettingsPanel::refresh() {
  if (busy_) return;
  setBusy(true);
  status_->setText(tr("Reading the camera's settings..."));
  std::shared_ptr<CameraDevice> device = device_;
  RunOffGui(
      this, [device] { return device->ListSettings(); },
      [this](std::optional<std::vector<CameraSetting>> settings, const QString& error) {
        setBusy(false);
        loaded_ = true;
        error_ = error;
        settings_ = settings ? std::move(*settings) : std::vector<CameraSetting>{};
        rebuild();
        status_->setText(error.isEmpty() ? QString() : tr("The settings cannot be read: %1").arg(error));
        emit settled();
      });
}

void CameraSettingsPanel::apply(const QString& name, const QString& value) {
  // Editors emit editingFinished when rebuild() deletes them: that is not the operator's choice.
  if (busy_ || rebuilding_) return;
  const auto same = std::find_if(settings_.begin(), settings_.end(), [&](const CameraSetting& s) {
    return s.name == name.toStdString() && s.value == value.toStdString();
  });
  if (same != settings_.end()) return;
  setBusy(true);
  status_->setText(tr("Setting %1 to %2...").arg(labelFor(name.toStdString()), value));
  std::shared_ptr<CameraDevice> device = device_;
  const std::string n = name.toStdString(), v = value.toStdString();
  RunOffGui(
      this,
      [device, n, v] {
        device->SetSetting(n, v);
        return device->ListSettings();
      },
      [this, name, value](std::optional<std::vector<CameraSetting>> settings, const QString& error) {
        setBusy(false);
        if (settings) settings_ = std::move(*settings);
        rebuild();
        status_->setText(error.isEmpty() ? tr("%1 is now %2.").arg(labelFor(name.toStdString()), value)
                                         : tr("The camera did not take %1 = %2: %3")
                                               .arg(labelFor(name.toStdString()), value, error));
        emit settled();
      });
}

QString CameraSettingsPanel::labelFor(const std::string& canonical) const {
  if (canonical == "aperture") return tr("Aperture");
  if (canonical == "shutter_speed") return tr("Shutter speed");
  if (canonical == "iso") return tr("ISO");
  if (canonical == "white_balance") return tr("White balance");
  if (canonical == "image_format") return tr("Image format");
  if (canonical == "capture_target") return tr("Capture target");
  if (canonical == "focus_mode") return tr("Focus mode");
  return QString::fromStdString(canonical);
}

void CameraSettingsPanel::rebuild() {
  rebuilding_ = true;
  while (form_->rowCount() > 0) form_->removeRow(0);
  rebuilding_ = false;
  if (!loaded_) return;
  const bool simulated = device_->Identity().is_simulated;
  for (const auto& canonical : CanonicalSettings()) {
    const QString name = QString::fromStdString(canonical.name);
    const auto it = std::find_if(settings_.begin(), settings_.end(),
                                 [&](const CameraSetting& s) { return s.name == canonical.name; });
    if (it == settings_.end()) {
      auto* none = new QLabel(!error_.isEmpty() ? tr("unknown (not readable)")
                              : simulated       ? tr("not offered (the simulated rig renders one fixed exposure)")
                                                : tr("not offered by this camera"),
                              form_host_);
      none->setObjectName(QStringLiteral("unavailable_") + name);
      none->setEnabled(false);
      form_->addRow(labelFor(canonical.name), none);
      continue;
    }
    const CameraSetting& s = *it;
    const QString current = QString::fromStdString(s.value);
    QWidget* editor = nullptr;
    switch (s.kind) {
      case CameraSetting::Kind::kChoice: {
        auto* combo = new QComboBox(form_host_);
        for (const auto& c : s.choices) combo->addItem(QString::fromStdString(c));
        if (combo->findText(current) < 0) combo->addItem(current);
        combo->setCurrentText(current);
        connect(combo, &QComboBox::activated, this, [this, name, combo](int) {
          apply(name, combo->currentText());
        });
        editor = combo;
        break;
      }
      case CameraSetting::Kind::kRange: {
        auto* spin = new QDoubleSpinBox(form_host_);
        spin->setRange(s.min, s.max);
        if (s.step > 0) spin->setSingleStep(s.step);
        spin->setValue(current.toDouble());
        connect(spin, &QDoubleSpinBox::editingFinished, this, [this, name, spin] {
          apply(name, QString::number(spin->value()));
        });
        editor = spin;
        break;
      }
      case CameraSetting::Kind::kToggle: {
        auto* check = new QCheckBox(form_host_);
        check->setChecked(current == QLatin1String("1"));
        connect(check, &QCheckBox::toggled, this,
                [this, name](bool on) { apply(name, on ? QStringLiteral("1") : QStringLiteral("0")); });
        editor = check;
        break;
      }
      case CameraSetting::Kind::kText: {
        auto* line = new QLineEdit(current, form_host_);
        connect(line, &QLineEdit::editingFinished, this, [this, name, line] {
          apply(name, line->text());
        });
        editor = line;
        break;
      }
    }
    editor->setObjectName(QStringLiteral("setting_") + name);
    editor->setEnabled(!s.read_only);
    if (s.read_only) editor->setToolTip(tr("Read-only on this camera"));
    form_->addRow(labelFor(canonical.name), editor);
  }
}

void CameraSettingsPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void CameraSettingsPanel::retranslateUi() {
  refresh_->setText(tr("Read settings from the camera"));
  rebuild();
}

}  // namespace fabricqa::ui
