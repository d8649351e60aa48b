#pragma once
// Both cameras of the rig side by side while live view runs: the picture, fps, resolution,
// connection state, a SIMULATED badge for simulated devices, the exposure histogram with a
// clipping warning and a sharpness number (variance of the Laplacian) as a focus aid; per view
// the focus peaking, grid and loupe toggles (preview_overlays.h) and the camera's settings
// (camera_settings_panel.h); "same settings on both" for the pair. A camera that is unplugged or
// cannot be opened shows why over its picture and how to fix it, and comes back by itself.
//
// Frames arrive on each device's own thread; the image, its histogram, its sharpness, the
// peaking overlay and the loupe crop are computed there, and the finished, immutable frame is
// handed to the GUI thread by a queued call. While the GUI has not shown the previous frame of a camera, newer frames of it are
// dropped, so a busy GUI costs frames, never responsiveness.
#include <QImage>
#include <QWidget>

#include <array>
#include <memory>
#include <vector>

#include "core/camera/camera_device.h"
#include "ui/capture/preview_overlays.h"

namespace cv {
class Mat;
}
class QComboBox;
class QHBoxLayout;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;
class QToolButton;

namespace fabricqa::ui {

class CameraSettingsPanel;
class CaptureSession;
class PreviewCanvas;

// One live frame ready to paint (made on the device thread, read-only afterwards).
struct PreviewFrame {
  QImage image;
  std::array<int, 64> histogram{};  // luminance, 4 levels per bin
  double clipped_dark = 0, clipped_bright = 0;  // fractions of pixels at <= 2 / >= 253
  double sharpness = 0;                         // variance of the Laplacian of the grey image
  std::uint64_t sequence = 0;
  QImage peaking;      // null unless peaking was on for this frame
  int peaking_pixels = 0;
  QImage loupe;        // null unless the loupe was on for this frame
  QRect loupe_source;  // the frame pixels the loupe shows
};
PreviewFrame MakePreviewFrame(const cv::Mat& bgr, const PreviewOverlayOptions& overlays = {});  // CV_8UC3

class CameraPreview : public QWidget {
  Q_OBJECT

 public:
  CameraPreview(std::shared_ptr<CameraDevice> device, QString side, QWidget* parent = nullptr);
  ~CameraPreview() override;

  void start();
  void stop();
  bool running() const;
  std::uint64_t framesShown() const { return shown_; }
  std::uint64_t framesDropped() const;
  double fps() const { return fps_; }
  const QImage& lastImage() const { return last_.image; }
  const PreviewFrame& lastFrame() const { return last_; }

  // Overlays apply from the next frame on (they are computed with it on the camera's thread).
  PreviewOverlayOptions overlayOptions() const;
  void setOverlayOptions(const PreviewOverlayOptions& options);

  ConnectionState connectionState() const { return device_->State(); }
  // The banner over the picture: why the camera is unusable and what to do; empty when fine.
  QString stateMessage() const;
  PreviewCanvas* canvas() const { return canvas_; }
  CameraSettingsPanel* settingsPanel() const { return settings_panel_; }
  std::shared_ptr<CameraDevice> device() const { return device_; }

 signals:
  void frameShown();
  // The connection state or the banner changed.
  void stateChanged();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Mailbox;
  void show(const std::shared_ptr<const PreviewFrame>& frame);
  void onCameraEvent(CameraEventKind kind, const QString& message);
  void retryOpen();
  void syncOverlayControls();
  void updateState();
  void retranslateUi();

  std::shared_ptr<CameraDevice> device_;
  QString side_;
  std::shared_ptr<Mailbox> mailbox_;
  PreviewFrame last_;
  bool accepting_ = false;  // false after stop(): a frame already on its way is not shown
  std::uint64_t shown_ = 0;
  double fps_ = 0;
  qint64 fps_window_start_ms_ = 0;
  int fps_window_frames_ = 0;
  bool wanted_ = false;          // the operator wants live view (kept across failures)
  bool reopening_ = false;       // a retry of Open() is running off the GUI thread
  QString open_error_;           // why the last Open() failed
  QString disconnect_reason_;    // the device's message when it went away
  QString live_view_problem_;    // why live view stopped by itself
  ConnectionState shown_state_ = ConnectionState::kClosed;

  QLabel* title_;
  QLabel* badge_;
  PreviewCanvas* canvas_;
  QToolButton* peaking_button_;
  QSpinBox* peaking_threshold_;
  QComboBox* grid_combo_;
  QToolButton* loupe_button_;
  QComboBox* zoom_combo_;
  QToolButton* settings_button_;
  CameraSettingsPanel* settings_panel_;
  QTimer* state_timer_;
  QLabel* info_;
  QLabel* histogram_;
  QLabel* warning_;
};

class LivePreview : public QWidget {
  Q_OBJECT

 public:
  explicit LivePreview(CaptureSession& session, QWidget* parent = nullptr);
  // Any two devices (tests, a rig other than the session's).
  LivePreview(std::shared_ptr<CameraDevice> left, std::shared_ptr<CameraDevice> right, QWidget* parent = nullptr);
  ~LivePreview() override;

  void start();
  void stop();
  bool running() const;
  CameraPreview* camera(int index) const { return cameras_[index]; }
  // Shows another rig's devices (the session switched rigs or swapped sides): live view is
  // stopped first and the views (their overlays, settings panel, banners) are made anew for the
  // new devices. Nothing happens when both are the devices already shown.
  void setDevices(std::shared_ptr<CameraDevice> left, std::shared_ptr<CameraDevice> right);

  // Copies the left camera's settings to the right one (what both offer), off the GUI thread;
  // copyFinished() tells when, copyReport() what could not be copied.
  void copySettingsLeftToRight();
  QString copyReport() const;

 signals:
  void copyFinished();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

  CameraPreview* cameras_[2];
  QHBoxLayout* row_;
  QPushButton* toggle_;
  QPushButton* same_settings_;
  QLabel* copy_report_;
};

}  // namespace fabricqa::ui
