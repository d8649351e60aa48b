#pragma once
// Both cameras of the rig side by side while live view runs: the picture, fps, resolution,
// connection state, a SIMULATED badge for simulated devices, the exposure histogram with a
// clipping warning and a sharpness number (variance of the Laplacian) as a focus aid.
//
// Frames arrive on each device's own thread; the image, its histogram and its sharpness are
// computed there, and the finished, immutable frame is handed to the GUI thread by a queued
// call. While the GUI has not shown the previous frame of a camera, newer frames of it are
// dropped, so a busy GUI costs frames, never responsiveness.
#include <QImage>
#include <QWidget>

#include <array>
#include <memory>
#include <vector>

namespace cv {
class Mat;
}
namespace fabricqa {
class CameraDevice;
}

class QLabel;
class QPushButton;

namespace fabricqa::ui {

class CaptureSession;

// One live frame ready to paint (made on the device thread, read-only afterwards).
struct PreviewFrame {
  QImage image;
  std::array<int, 64> histogram{};  // luminance, 4 levels per bin
  double clipped_dark = 0, clipped_bright = 0;  // fractions of pixels at <= 2 / >= 253
  double sharpness = 0;                         // variance of the Laplacian of the grey image
  std::uint64_t sequence = 0;
};
PreviewFrame MakePreviewFrame(const cv::Mat& bgr);  // CV_8UC3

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

 signals:
  void frameShown();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  struct Mailbox;
  void show(const std::shared_ptr<const PreviewFrame>& frame);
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

  QLabel* title_;
  QLabel* badge_;
  QLabel* picture_;
  QLabel* info_;
  QLabel* histogram_;
  QLabel* warning_;
};

class LivePreview : public QWidget {
  Q_OBJECT

 public:
  explicit LivePreview(CaptureSession& session, QWidget* parent = nullptr);
  ~LivePreview() override;

  void start();
  void stop();
  bool running() const;
  CameraPreview* camera(int index) const { return cameras_[index]; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslateUi();

  CameraPreview* cameras_[2];
  QPushButton* toggle_;
};

}  // namespace fabricqa::ui
