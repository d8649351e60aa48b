#include "ui/capture/live_preview.h"

#include <QComboBox>
#include <QDateTime>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPointer>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <atomic>

#include <opencv2/imgproc.hpp>

#include "core/camera/camera_device.h"
#include "core/camera/settings_copy.h"
#include "core/camera/stereo_rig.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "ui/capture/camera_settings_panel.h"
#include "ui/capture/capture_session.h"
#include "ui/capture/off_gui.h"
#include "ui/capture/preview_canvas.h"

namespace fabricqa::ui {

PreviewFrame MakePreviewFrame(const cv::Mat& bgr, const PreviewOverlayOptions& overlays) {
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
  if (overlays.peaking) {
    f.peaking = FocusPeakingOverlay(grey, overlays.peaking_threshold);
    f.peaking_pixels = CountPeakingPixels(f.peaking);
  }
  if (overlays.loupe) {
    f.loupe_source = LoupeSourceRect(f.image.size(), overlays.loupe_center, overlays.loupe_zoom, overlays.loupe_size_px);
    f.loupe = LoupeCrop(f.image, overlays.loupe_center, overlays.loupe_zoom, overlays.loupe_size_px);
  }
  return f;
}

// Shared by the device thread (which fills it) and the GUI thread (which empties it).
struct CameraPreview::Mailbox {
  std::atomic<bool> busy{false};  // a frame is on its way to the GUI thread
  std::atomic<std::uint64_t> dropped{0};
  PreviewOverlaySettings overlays;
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
  canvas_ = new PreviewCanvas(this);
  connect(canvas_, &PreviewCanvas::loupePointChosen, this, [this](QPointF point) {
    PreviewOverlayOptions o = overlayOptions();
    o.loupe_center = point;
    setOverlayOptions(o);
  });
  const auto tool = [this](const char* name) {
    auto* b = new QToolButton(this);
    b->setObjectName(QLatin1String(name));
    b->setCheckable(true);
    b->setAutoRaise(true);
    return b;
  };
  peaking_button_ = tool("peakingButton");
  loupe_button_ = tool("loupeButton");
  settings_button_ = tool("settingsButton");
  peaking_threshold_ = new QSpinBox(this);
  peaking_threshold_->setObjectName(QStringLiteral("peakingThreshold"));
  // Sobel magnitude of the grey frame: a sharp black-white step is ~1000, fabric texture in
  // focus a few hundred, defocused texture tens.
  peaking_threshold_->setRange(10, 1000);
  peaking_threshold_->setSingleStep(10);
  connect(peaking_threshold_, &QSpinBox::valueChanged, this, [this](int value) {
    PreviewOverlayOptions o = overlayOptions();
    o.peaking_threshold = value;
    setOverlayOptions(o);
  });
  grid_combo_ = new QComboBox(this);
  grid_combo_->setObjectName(QStringLiteral("gridCombo"));
  zoom_combo_ = new QComboBox(this);
  zoom_combo_->setObjectName(QStringLiteral("loupeZoomCombo"));
  zoom_combo_->addItem(QStringLiteral("1:1"), 1);
  zoom_combo_->addItem(QStringLiteral("2:1"), 2);
  connect(peaking_button_, &QToolButton::toggled, this, [this](bool on) {
    PreviewOverlayOptions o = overlayOptions();
    o.peaking = on;
    setOverlayOptions(o);
  });
  connect(loupe_button_, &QToolButton::toggled, this, [this](bool on) {
    PreviewOverlayOptions o = overlayOptions();
    o.loupe = on;
    setOverlayOptions(o);
  });
  connect(grid_combo_, &QComboBox::activated, this, [this](int index) {
    PreviewOverlayOptions o = overlayOptions();
    o.grid = static_cast<PreviewGrid>(index);
    setOverlayOptions(o);
  });
  connect(zoom_combo_, &QComboBox::activated, this, [this](int index) {
    PreviewOverlayOptions o = overlayOptions();
    o.loupe_zoom = zoom_combo_->itemData(index).toInt();
    setOverlayOptions(o);
  });
  settings_panel_ = new CameraSettingsPanel(device_, this);
  settings_panel_->setVisible(false);
  connect(settings_button_, &QToolButton::toggled, this, [this](bool on) {
    settings_panel_->setVisible(on);
    if (on && settings_panel_->settings().empty()) settings_panel_->refresh();
  });
  info_ = new QLabel(this);
  info_->setObjectName(QStringLiteral("previewInfo"));
  histogram_ = new QLabel(this);
  histogram_->setFixedHeight(48);
  warning_ = new QLabel(this);
  warning_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));

  auto* header = new QHBoxLayout;
  header->addWidget(title_, 1);
  header->addWidget(badge_);
  auto* aids = new QHBoxLayout;
  aids->addWidget(peaking_button_);
  aids->addWidget(peaking_threshold_);
  aids->addWidget(grid_combo_);
  aids->addWidget(loupe_button_);
  aids->addWidget(zoom_combo_);
  aids->addStretch(1);
  aids->addWidget(settings_button_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(header);
  layout->addLayout(aids);
  layout->addWidget(canvas_, 1);
  layout->addWidget(info_);
  layout->addWidget(histogram_);
  layout->addWidget(warning_);
  layout->addWidget(settings_panel_);

  // Events come on the device's thread; the pointer is made here and only read on the GUI thread.
  QPointer<CameraPreview> self(this);
  device_->SetEventCallback([self](const CameraEvent& event) {
    const CameraEventKind kind = event.kind;
    const QString message = QString::fromStdString(event.message);
    QMetaObject::invokeMethod(
        QCoreApplication::instance(),
        [self, kind, message] {
          if (self) self->onCameraEvent(kind, message);
        },
        Qt::QueuedConnection);
  });
  // Catches state changes that come without an event (a device closed elsewhere) and retries
  // opening a camera that could not be opened while the operator wants live view.
  state_timer_ = new QTimer(this);
  state_timer_->setInterval(1000);
  connect(state_timer_, &QTimer::timeout, this, [this] {
    updateState();
    if (wanted_ && !open_error_.isEmpty()) retryOpen();
  });
  state_timer_->start();
  retranslateUi();
}

CameraPreview::~CameraPreview() {
  device_->SetEventCallback(nullptr);
  stop();
}

PreviewOverlayOptions CameraPreview::overlayOptions() const { return mailbox_->overlays.get(); }

void CameraPreview::setOverlayOptions(const PreviewOverlayOptions& options) {
  mailbox_->overlays.set(options);
  canvas_->setGrid(options.grid);
  canvas_->setLoupeEnabled(options.loupe);
  syncOverlayControls();
}

void CameraPreview::syncOverlayControls() {
  const PreviewOverlayOptions o = overlayOptions();
  const QSignalBlocker b1(peaking_button_), b2(loupe_button_), b3(grid_combo_), b4(zoom_combo_),
      b5(peaking_threshold_);
  peaking_button_->setChecked(o.peaking);
  peaking_threshold_->setValue(o.peaking_threshold);
  peaking_threshold_->setEnabled(o.peaking);
  loupe_button_->setChecked(o.loupe);
  grid_combo_->setCurrentIndex(static_cast<int>(o.grid));
  zoom_combo_->setCurrentIndex(zoom_combo_->findData(o.loupe_zoom));
  zoom_combo_->setEnabled(o.loupe);
}

void CameraPreview::onCameraEvent(CameraEventKind kind, const QString& message) {
  switch (kind) {
    case CameraEventKind::kDisconnected:
      disconnect_reason_ = message;
      break;
    case CameraEventKind::kReconnected:
      disconnect_reason_.clear();
      live_view_problem_.clear();
      settings_panel_->refresh();  // another body may have been plugged in with other settings
      if (wanted_ && !running()) start();
      break;
    case CameraEventKind::kBusy:
      warning_->setText(tr("Camera busy: %1").arg(message));
      break;
    case CameraEventKind::kLiveViewStopped:
      live_view_problem_ = message;
      break;
  }
  updateState();
}

void CameraPreview::retryOpen() {
  if (reopening_) return;
  reopening_ = true;
  std::shared_ptr<CameraDevice> device = device_;
  RunOffGui(
      this,
      [device] {
        if (device->State() != ConnectionState::kConnected) device->Open();
        return true;
      },
      [this](std::optional<bool> opened, const QString& error) {
        reopening_ = false;
        if (!opened) {
          open_error_ = error;
          updateState();
          return;
        }
        open_error_.clear();
        if (wanted_) start();
      });
}

QString CameraPreview::stateMessage() const { return canvas_->stateBanner(); }

void CameraPreview::start() {
  wanted_ = true;
  if (device_->LiveViewRunning()) return;
  std::shared_ptr<Mailbox> mailbox = mailbox_;
  QPointer<CameraPreview> self(this);
  accepting_ = true;
  live_view_problem_.clear();
  try {
    if (device_->State() == ConnectionState::kClosed) device_->Open();
    device_->StartLiveView([mailbox, self](const LiveFrame& frame) {
      // Device thread. Drop the frame while the GUI still has one to paint.
      if (mailbox->busy.exchange(true)) {
        mailbox->dropped.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      auto prepared = std::make_shared<PreviewFrame>(MakePreviewFrame(frame.image_bgr, mailbox->overlays.get()));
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
    open_error_.clear();
  } catch (const Error& e) {
    FQA_LOG_WARNING << side_.toStdString() << " camera: live view cannot start: " << e.what();
    if (device_->State() == ConnectionState::kConnected) {
      live_view_problem_ = QString::fromUtf8(e.what());  // e.g. a camera without live view
    } else if (device_->State() != ConnectionState::kDisconnected) {
      open_error_ = QString::fromUtf8(e.what());
    }
  }
  fps_window_start_ms_ = QDateTime::currentMSecsSinceEpoch();
  fps_window_frames_ = 0;
  updateState();
}

void CameraPreview::stop() {
  wanted_ = false;
  open_error_.clear();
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
  canvas_->setFrame(last_.image, last_.peaking, last_.loupe, last_.loupe_source);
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
  if (!last_.peaking.isNull() && !last_.image.isNull()) {
    text += tr(" | in focus %1 %").arg(100.0 * last_.peaking_pixels / std::max(1LL, static_cast<long long>(last_.image.width()) * last_.image.height()), 0, 'f', 1);
  }
  if (!running()) text += tr(" | live view off");
  info_->setText(text);
  canvas_->setPlaceholder(!running() && shown_ == 0 ? tr("Live view is off") : QString());

  // The banner: what makes the camera unusable now, and what the operator can do.
  QString banner;
  if (state == ConnectionState::kDisconnected) {
    banner = tr("Camera disconnected") + QLatin1Char('\n') +
             (disconnect_reason_.isEmpty() ? tr("The camera stopped answering.") : disconnect_reason_) +
             QLatin1Char('\n') +
             tr("Check the USB cable and that the camera is switched on and awake; it is reopened "
                "automatically, live view resumes by itself.");
  } else if (!open_error_.isEmpty()) {
    banner = tr("The camera cannot be opened") + QLatin1Char('\n') + open_error_ + QLatin1Char('\n') +
             tr("Opening is retried every second while live view is on.");
  } else if (!live_view_problem_.isEmpty() && state == ConnectionState::kConnected && !running()) {
    banner = tr("Live view stopped") + QLatin1Char('\n') + live_view_problem_;
  }
  if (state == ConnectionState::kConnected && state != shown_state_) disconnect_reason_.clear();
  const bool changed = banner != canvas_->stateBanner() || state != shown_state_;
  shown_state_ = state;
  canvas_->setStateBanner(banner);
  if (changed) emit stateChanged();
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
  peaking_button_->setText(tr("Peaking"));
  peaking_button_->setToolTip(tr("Focus peaking: tints the edges that are in focus"));
  peaking_threshold_->setToolTip(tr("Peaking threshold: edges stronger than this are tinted (lower shows more)"));
  loupe_button_->setText(tr("Loupe"));
  loupe_button_->setToolTip(tr("Shows live-view pixels at 1:1 or 2:1; click or hover the point to inspect"));
  settings_button_->setText(tr("Settings"));
  settings_button_->setToolTip(tr("The camera's own settings"));
  const int grid = grid_combo_->currentIndex();
  grid_combo_->clear();
  grid_combo_->addItems({tr("No grid"), tr("Thirds"), tr("Fine grid")});
  grid_combo_->setCurrentIndex(std::max(0, grid));
  grid_combo_->setToolTip(tr("Framing grid"));
  zoom_combo_->setToolTip(tr("Loupe magnification"));
  syncOverlayControls();
  updateState();
}

LivePreview::LivePreview(CaptureSession& session, QWidget* parent)
    : LivePreview(session.rig().left_device(), session.rig().right_device(), parent) {}

LivePreview::LivePreview(std::shared_ptr<CameraDevice> left, std::shared_ptr<CameraDevice> right, QWidget* parent)
    : QWidget(parent) {
  setObjectName(QStringLiteral("livePreview"));
  cameras_[0] = new CameraPreview(std::move(left), QStringLiteral("left"), this);
  cameras_[1] = new CameraPreview(std::move(right), QStringLiteral("right"), this);
  toggle_ = new QPushButton(this);
  toggle_->setObjectName(QStringLiteral("liveViewButton"));
  toggle_->setCheckable(true);
  connect(toggle_, &QPushButton::toggled, this, [this](bool on) {
    if (on) start();
    else stop();
  });
  same_settings_ = new QPushButton(this);
  same_settings_->setObjectName(QStringLiteral("sameSettingsButton"));
  connect(same_settings_, &QPushButton::clicked, this, &LivePreview::copySettingsLeftToRight);
  copy_report_ = new QLabel(this);
  copy_report_->setObjectName(QStringLiteral("copySettingsReport"));
  copy_report_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(toggle_);
  buttons->addWidget(same_settings_);
  buttons->addWidget(copy_report_, 1);
  row_ = new QHBoxLayout;
  row_->addWidget(cameras_[0], 1);
  row_->addWidget(cameras_[1], 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addLayout(row_, 1);
  retranslateUi();
}

void LivePreview::setDevices(std::shared_ptr<CameraDevice> left, std::shared_ptr<CameraDevice> right) {
  if (cameras_[0]->device() == left && cameras_[1]->device() == right) return;
  stop();
  std::shared_ptr<CameraDevice> devices[2] = {std::move(left), std::move(right)};
  for (int i = 0; i < 2; ++i) {
    auto* replacement = new CameraPreview(std::move(devices[i]), i == 0 ? QStringLiteral("left") : QStringLiteral("right"), this);
    row_->replaceWidget(cameras_[i], replacement);
    // Deleted now: its destructor detaches the device's callbacks, so none reaches a dead view.
    delete cameras_[i];
    cameras_[i] = replacement;
  }
  copy_report_->clear();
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

QString LivePreview::copyReport() const { return copy_report_->text(); }

void LivePreview::copySettingsLeftToRight() {
  same_settings_->setEnabled(false);
  copy_report_->setText(tr("Copying the left camera's settings to the right camera..."));
  std::shared_ptr<CameraDevice> from = cameras_[0]->device(), to = cameras_[1]->device();
  RunOffGui(
      this, [from, to] { return CopyCommonSettings(*from, *to); },
      [this](std::optional<SettingsCopyReport> report, const QString& error) {
        same_settings_->setEnabled(true);
        if (!report) {
          copy_report_->setText(tr("The settings were not copied: %1").arg(error));
        } else if (report->settings.empty()) {
          copy_report_->setText(tr("Neither camera offers settings that can be copied."));
        } else {
          QString text = tr("%n setting(s) copied to the right camera", nullptr, report->copied());
          if (report->not_copied() > 0) {
            text += tr("; not copied:") + QLatin1Char('\n') + QString::fromStdString(report->Summary());
          } else {
            text += tr("; both cameras now have the same settings.");
          }
          copy_report_->setText(text);
        }
        for (auto* c : cameras_) {
          if (c->settingsPanel()->isVisible() || !c->settingsPanel()->settings().empty()) c->settingsPanel()->refresh();
        }
        emit copyFinished();
      });
}

void LivePreview::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslateUi();
  QWidget::changeEvent(event);
}

void LivePreview::retranslateUi() {
  toggle_->setText(toggle_->isChecked() ? tr("Stop live view") : tr("Start live view"));
  same_settings_->setText(tr("Same settings on both"));
  same_settings_->setToolTip(tr("Copies the left camera's settings to the right camera where both offer them"));
}

}  // namespace fabricqa::ui
