#pragma once
// One camera's settings as the camera itself offers them: aperture, shutter speed, ISO, white
// balance, image format, capture target and focus mode, each with the list of choices read from
// the device (a combo box), or shown as "not offered" when the device has no such setting (the
// simulated rig renders one fixed exposure, so it offers none). Reading and changing settings
// runs off the GUI thread (the device runs it on its own thread); the panel is disabled while a
// request is in flight and says what the camera answered.
#include <QWidget>

#include <memory>
#include <vector>

#include "core/camera/camera_device.h"

class QFormLayout;
class QLabel;
class QPushButton;

namespace fabricqa::ui {

class CameraSettingsPanel : public QWidget {
  Q_OBJECT

 public:
  CameraSettingsPanel(std::shared_ptr<CameraDevice> device, QWidget* parent = nullptr);

  // Reads the settings again (after a reconnection, or after "same settings on both").
  void refresh();
  // Asks the camera to take `value` for `name` (a canonical name).
  void apply(const QString& name, const QString& value);

  bool busy() const { return busy_; }
  const std::vector<CameraSetting>& settings() const { return settings_; }
  QString status() const;
  // The editor of a canonical setting, or nullptr when the camera does not offer it.
  QWidget* editor(const QString& name) const;

 signals:
  // A refresh or a change finished (successfully or not).
  void settled();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void rebuild();
  void setBusy(bool busy);
  void retranslateUi();
  QString labelFor(const std::string& canonical) const;

  std::shared_ptr<CameraDevice> device_;
  std::vector<CameraSetting> settings_;
  bool busy_ = false;
  bool loaded_ = false;
  bool rebuilding_ = false;
  QString error_;

  QPushButton* refresh_;
  QWidget* form_host_;
  QFormLayout* form_;
  QLabel* status_;
};

}  // namespace fabricqa::ui
