#include "ui/capture/live_preview.h"

#include <QDateTime>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPointer>
#include <QPushButton>
#include <QVBoxLayout>

#include <atomic>

#include <opencv2/imgproc.hpp>

#include "core/camera/camera_device.h"
#include "core/camera/stereo_rig.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "ui/capture/capture_session.h"

namespace fabricqa::ui {

PreviewFrame MakePreviewFrame(const cv::Mat& bgr) {
  PreviewFrame f;
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  f.image = QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  std::size_t dark = 0, bright = 0;
  for (int y = 0; y < grey.rows; ++y) {
    const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
    for (int x = 0; x < grey.cols; ++x) {
      ++f.histogram[row[x] >> 2];
      dark += row[x] <= 2;
      bright += row[x] >= 253;
    }
  }
  const double n = std::max<double>(1.0, static_cast<double>(grey.total()));
  f.clipped_dark = static_cast<double>(dark) / n;
  f.clipped_bright = static_cast<double>(bright) / n;
  cv::Mat laplacian;
  cv::Laplacian(grey, laplacian, CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(laplacian, mean, stddev);
  f.sharpness = stddev[0] * stddev[0];
  return f;
}

// Shared by the device thread (which fills it) and the GUI thread (which empties it).
struct CameraPreview::Mailbox {
  std::atomic<bool> busy{false};  // a frame is on its way to the GUI thread
  std::atomic<std::uint64_t> dropped{0};
};

namespace {

QImage HistogramImage(const PreviewFrame& f, QSize size) {
  QImage image(size, QImage::Format_RGB32);
  image.fill(QColor(30, 30, 30));
  QPainter p(&image);
  const int peak = std::max(1, *std::max_element(f.histogram.begin(), f.histogram.end()));
  const double bin_w = static_cast<double>(size.width()) / static_cast<double>(f.histogram.size());
  for (std::size_t i = 0; i < f.histogram.size(); ++i) {
    const double h = static_cast<double>(f.histogram[i]) / peak * (size.height() - 2);
    const bool clip = i == 0 || i + 1 == f.histogram.size();
    p.fillRect(QRectF(i * bin_w, size.height() - h, std::max(1.0, bin_w - 1), h),
               clip ? QColor(230, 60, 40) : QColor(200, 200, 200));
  }
  return image;
}

}  // namespace

CameraPreview::CameraPreview(std::shared_ptr<CameraDevice> device, QString side, QWidget* parent)
    : QWidget(parent), device_(std::move(device)), side_(std::move(side)), mailbox_(std::make_shared<Mailbox>()) {
  title_ = new QLabel(this);
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  badge_ = new QLabel(this);
  badge_->setObjectName(QStringLiteral("simulatedBadge"));
  badge_->setStyleSheet(QStringLiteral("background: #c77700; color: white; font-weight: bold; padding: 1px 6px;"));
  badge_->setVisible(device_->Identity().is_simulated);
  picture_ = new QLabel(this);
  picture_->setMinimumSize(320, 214);
  picture_->setAlignment(Qt::AlignCenter);
  picture_->setStyleSheet(QStringLiteral("background: #202020; color: #bbbbbb;"));
  picture_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
  info_ = new QLabel(this);
  info_->setObjectName(QStringLiteral("previewInfo"));
  histogram_ = new QLabel(this);
  histogram_->setFixedHeight(48);
  warning_ = new QLabel(this);
  warning_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));

  auto* header = new QHBoxLayout;
  header->addWidget(title_, 1);
  header->addWidget(badge_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(header);
  layout->addWidget(picture_, 1);
  layout->addWidget(info_);
  layout->addWidget(histogram_);
  layout->addWidget(warning_);
  retranslateUi();
}

CameraPreview::~CameraPreview() { stop(); }

void CameraPreview::start() {
  if (device_->LiveViewRunning()) return;
  std::shared_ptr<Mailbox> mailbox = mailbox_;
  QPointer<CameraPreview> self(this);
  accepting_ = true;
  try {
    if (device_->State() != ConnectionState::kConnected) device_->Open();
    device_->StartLiveView([mailbox, self](const LiveFrame& frame) {
      // Device thread. Drop the frame while the GUI still has one to paint.
      if (mailbox->busy.exchange(true)) {
        mailbox->dropped.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      auto prepared = std::make_shared<PreviewFrame>(MakePreviewFrame(frame.image_bgr));
      prepared->sequence = frame.sequence;
      std::shared_ptr<const PreviewFrame> done = std::move(prepared);
      // The preview's destructor stops live view first, so `self` is alive while this runs; the
      // queued call is discarded if the preview is gone by the time the GUI gets to it.
      QMetaObject::invokeMethod(
          self.data(),
          [mailbox, self, done] {
            mailbox->busy.store(false);
            if (self && self->accepting_) self->show(done);
          },
          Qt::QueuedConnection);
    });
  } catch (const Error& e) {
    FQA_LOG_WARNING << side_.toStdString() << " camera: live view cannot start: " << e.what();
    warning_->setText(QString::fromUtf8(e.what()));
  }
  fps_window_start_ms_ = QDateTime::currentMSecsSinceEpoch();
  fps_window_frames_ = 0;
  updateState();
}

void CameraPreview::stop() {
  accepting_ = false;
  device_->StopLiveView();
  mailbox_->busy.store(false);
  fps_ = 0;
  updateState();
}

bool CameraPreview::running() const { return device_->LiveViewRunning(); }
std::uint64_t CameraPreview::framesDropped() const { return mailbox_->dropped.load(); }

void CameraPreview::show(const std::shared_ptr<const PreviewFrame>& frame) {
  last_ = *frame;
  ++shown_;
  ++fps_window_frames_;
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  if (now - fps_window_start_ms_ >= 1000) {
    fps_ = 1000.0 * fps_window_frames_ / static_cast<double>(now - fps_window_start_ms_);
    fps_window_start_ms_ = now;
    fps_window_frames_ = 0;
  }
  picture_->setPixmap(QPixmap::fromImage(
      last_.image.scaled(picture_->size(), Qt::KeepAspectRatio, Qt::FastTransformation)));
  histogram_->setPixmap(QPixmap::fromImage(HistogramImage(last_, QSize(std::max(64, histogram_->width()), 48))));
  if (last_.clipped_bright > 0.01 || last_.clipped_dark > 0.01) {
    warning_->setText(tr("Clipping: %1 % white, %2 % black - adjust the exposure")
                          .arg(100 * last_.clipped_bright, 0, 'f', 1)
                          .arg(100 * last_.clipped_dark, 0, 'f', 1));
  } else {
    warning_->clear();
  }
  updateState();
  emit frameShown();
}

void CameraPreview::updateState() {
  const ConnectionState state = device_->State();
  QString connection = state == ConnectionState::kConnected      ? tr("connected")
                       : state == ConnectionState::kDisconnected ? tr("DISCONNECTED")
                                                                 : tr("closed");
  QString text = tr("%1 | %2 x %3 | %4 fps | sharpness %5")
                     .arg(connection)
                     .arg(last_.image.width())
                     .arg(last_.image.height())
                     .arg(fps_, 0, 'f', 1)
                     .arg(last_.sharpness, 0, 'f', 1);
  if (!running()) text += tr(" | live view off");
  info_->setText(text);
  if (!running() && shown_ == 0) picture_->setText(tr("Live view is off"));
}

void CameraPreview::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void CameraPreview::retranslateUi() {
  const CameraIdentity id = device_->Identity();
  title_->setText(tr("%1 camera: %2 (%3)")
                      .arg(side_ == QLatin1String("left") ? tr("Left") : tr("Right"),
                           QString::fromStdString(id.model), QString::fromStdString(id.serial)));
  badge_->setText(tr("SIMULATED"));
  updateState();
}

LivePreview::LivePreview(CaptureSession& session, QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("livePreview"));
  cameras_[0] = new CameraPreview(session.rig().left_device(), QStringLiteral("left"), this);
  cameras_[1] = new CameraPreview(session.rig().right_device(), QStringLiteral("right"), this);
  toggle_ = new QPushButton(this);
  toggle_->setObjectName(QStringLiteral("liveViewButton"));
  toggle_->setCheckable(true);
  connect(toggle_, &QPushButton::toggled, this, [this](bool on) {
    if (on) start();
    else stop();
  });
  auto* row = new QHBoxLayout;
  row->addWidget(cameras_[0], 1);
  row->addWidget(cameras_[1], 1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(toggle_, 0, Qt::AlignLeft);
  layout->addLayout(row, 1);
  retranslateUi();
}

LivePreview::~LivePreview() { stop(); }

void LivePreview::start() {
  for (auto* c : cameras_) c->start();
  const QSignalBlocker block(toggle_);
  toggle_->setChecked(true);
  retranslateUi();
}

void LivePreview::stop() {
  for (auto* c : cameras_) c->stop();
  const QSignalBlocker block(toggle_);
  toggle_->setChecked(false);
  retranslateUi();
}

bool LivePreview::running() const { return cameras_[0]->running() || cameras_[1]->running(); }

void LivePreview::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void LivePreview::retranslateUi() {
  toggle_->setText(toggle_->isChecked() ? tr("Stop live view") : tr("Start live view"));
}

}  // namespace fabricqa::ui
