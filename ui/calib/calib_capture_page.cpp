#include "ui/calib/calib_capture_page.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>

#include <opencv2/imgproc.hpp>

#include "core/camera/camera_device.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/pipeline/simulated_rig.h"
#include "ui/calib/calib_wizard.h"

namespace fabricqa::ui {

// ---------------------------------------------------------------------------------------------
CalibPreviewView::CalibPreviewView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(240, 160);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CalibPreviewView::setFrame(const QImage& frame) {
  frame_ = frame;
  update();
}

void CalibPreviewView::setDetection(const std::vector<cv::Point2f>& points, bool found, QSize frame_size) {
  points_.clear();
  for (const cv::Point2f& p : points) points_.emplace_back(p.x, p.y);
  points_frame_size_ = frame_size;
  found_ = found;
  update();
}

void CalibPreviewView::setCoverage(const CoverageGrid& coverage) {
  coverage_ = coverage;
  update();
}

void CalibPreviewView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(25, 25, 25));
  if (frame_.isNull()) {
    p.setPen(Qt::lightGray);
    p.drawText(rect(), Qt::AlignCenter, tr("waiting for the camera..."));
    return;
  }
  const QSize fitted = frame_.size().scaled(size(), Qt::KeepAspectRatio);
  const QRect target((width() - fitted.width()) / 2, (height() - fitted.height()) / 2, fitted.width(), fitted.height());
  p.drawImage(target, frame_);
  p.setRenderHint(QPainter::Antialiasing);
  // Covered cells: green wash, stronger with more points.
  if (coverage_.image_size.area() > 0) {
    const double cw = double(target.width()) / coverage_.cols, ch = double(target.height()) / coverage_.rows;
    for (int i = 0; i < static_cast<int>(coverage_.counts.size()); ++i) {
      if (coverage_.counts[i] == 0) continue;
      const int alpha = std::min(110, 40 + 4 * coverage_.counts[i]);
      p.fillRect(QRectF(target.left() + (i % coverage_.cols) * cw, target.top() + (i / coverage_.cols) * ch, cw, ch),
                 QColor(0, 200, 0, alpha));
    }
  }
  if (!points_.empty() && points_frame_size_.width() > 0) {
    const double s = double(target.width()) / points_frame_size_.width();
    p.setPen(QPen(found_ ? QColor(0, 255, 255) : QColor(255, 80, 80), 1.5));
    for (const QPointF& q : points_) {
      p.drawEllipse(QPointF(target.left() + (q.x() + 0.5) * s, target.top() + (q.y() + 0.5) * s), 3.0, 3.0);
    }
    // The first point marks the target's origin, so a flipped reading is visible.
    p.setBrush(QColor(255, 200, 0));
    const QPointF& o = points_.front();
    p.drawEllipse(QPointF(target.left() + (o.x() + 0.5) * s, target.top() + (o.y() + 0.5) * s), 4.0, 4.0);
  }
}

// ---------------------------------------------------------------------------------------------
// Lives as long as anyone uses it: the device callbacks and the detection thread hold it.
struct CalibCapturePage::Worker {
  TargetSpec spec;
  int max_width_px = 800;
  std::chrono::milliseconds interval{100};
  std::mutex mutex;
  std::condition_variable wake;
  bool stopping = false;
  cv::Mat latest[2];
  bool fresh[2] = {false, false};
  CalibCapturePage* page = nullptr;  // guarded by mutex; null once stopped
  std::atomic<bool> in_flight{false};
  std::thread thread;

  void Offer(int camera, const cv::Mat& frame) {
    std::lock_guard lock(mutex);
    latest[camera] = frame.clone();  // the device may reuse its buffer
    fresh[camera] = true;
    wake.notify_one();
  }

  void Run() {
    for (;;) {
      cv::Mat frames[2];
      {
        std::unique_lock lock(mutex);
        wake.wait(lock, [&] { return stopping || (fresh[0] && fresh[1] && !in_flight.load()); });
        if (stopping) return;
        frames[0] = latest[0], frames[1] = latest[1];
        fresh[0] = fresh[1] = false;
      }
      auto result = std::make_shared<LiveResult>();
      try {
        cv::parallel_for_(cv::Range(0, 2), [&](const cv::Range& r) {
          for (int c = r.start; c < r.end; ++c) {
            result->detections[c] = DetectOnPreview(frames[c], spec, max_width_px);
            cv::Mat rgb;
            cv::cvtColor(frames[c], rgb, frames[c].channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
            result->frames[c] = QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
          }
        });
      } catch (const std::exception& e) {
        FQA_LOG_WARNING << "calibration preview: detection failed: " << e.what();
        continue;
      }
      std::unique_lock lock(mutex);
      if (!page) return;
      in_flight = true;
      QMetaObject::invokeMethod(page, [p = page, result] { p->onLiveResult(result); }, Qt::QueuedConnection);
      if (wake.wait_for(lock, interval, [&] { return stopping; })) return;
    }
  }
};

QString GuidanceHintText(GuidanceHint hint) {
  switch (hint) {
    case GuidanceHint::kShowTarget: return CalibCapturePage::tr("Show the whole target to both cameras.");
    case GuidanceHint::kHoldStill: return CalibCapturePage::tr("Hold the target still.");
    case GuidanceHint::kTiltMore: return CalibCapturePage::tr("Tilt the target more (up to about 40 degrees).");
    case GuidanceHint::kMoveCloser: return CalibCapturePage::tr("Bring the target closer so that it fills more of the image.");
    case GuidanceHint::kMoveFarther: return CalibCapturePage::tr("Move the target farther away.");
    case GuidanceHint::kMoveLeft: return CalibCapturePage::tr("Move the target to the uncovered area on the left.");
    case GuidanceHint::kMoveRight: return CalibCapturePage::tr("Move the target to the uncovered area on the right.");
    case GuidanceHint::kMoveUp: return CalibCapturePage::tr("Move the target to the uncovered area at the top.");
    case GuidanceHint::kMoveDown: return CalibCapturePage::tr("Move the target to the uncovered area at the bottom.");
    case GuidanceHint::kEnoughViews: return CalibCapturePage::tr("Enough views: continue to compute the calibration.");
  }
  return {};
}

CalibCapturePage::CalibCapturePage(CalibWizard& wizard) : wizard_(wizard), gate_(wizard.options().guidance) {
  setObjectName(QStringLiteral("calibCapturePage"));
  setTitle(tr("Capture views"));
  setSubTitle(tr("Move the target through the field of view, tilting it. A view is taken when the target is "
                 "still and the view adds something; the green cells show where target points fell so far."));
  auto* previews = new QHBoxLayout;
  for (int c = 0; c < 2; ++c) {
    views_[c] = new CalibPreviewView;
    views_[c]->setObjectName(c == 0 ? QStringLiteral("calibPreviewLeft") : QStringLiteral("calibPreviewRight"));
    previews->addWidget(views_[c], 1);
  }
  auto* bars = new QGridLayout;
  const QString names[4] = {tr("X"), tr("Y"), tr("Size"), tr("Skew")};
  for (int i = 0; i < 4; ++i) {
    bars_[i] = new QProgressBar;
    bars_[i]->setRange(0, 100);
    bars_[i]->setValue(0);
    bars->addWidget(new QLabel(names[i]), i, 0);
    bars->addWidget(bars_[i], i, 1);
  }
  hint_ = new QLabel;
  hint_->setObjectName(QStringLiteral("calibHint"));
  hint_->setWordWrap(true);
  QFont bold = hint_->font();
  bold.setBold(true);
  hint_->setFont(bold);
  count_ = new QLabel;
  auto_capture_ = new QCheckBox(tr("Capture automatically when the target is still and the view is new"));
  auto_capture_->setChecked(true);
  scripted_ = new QCheckBox(tr("Simulated rig: move the target to its next scripted pose after each capture"));
  scripted_->setChecked(true);
  capture_ = new QPushButton(tr("Capture view"));
  capture_->setObjectName(QStringLiteral("captureView"));
  next_pose_ = new QPushButton(tr("Next simulated pose"));
  clear_ = new QPushButton(tr("Discard all views"));
  list_ = new QListWidget;
  list_->setObjectName(QStringLiteral("calibViewList"));
  list_->setMaximumHeight(120);

  auto* side = new QVBoxLayout;
  side->addLayout(bars);
  side->addWidget(hint_);
  side->addWidget(count_);
  side->addStretch();
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(capture_);
  buttons->addWidget(next_pose_);
  buttons->addWidget(clear_);
  buttons->addStretch();
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(list_, 2);
  bottom->addLayout(side, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(previews, 1);
  layout->addWidget(auto_capture_);
  layout->addWidget(scripted_);
  layout->addLayout(buttons);
  layout->addLayout(bottom);

  connect(capture_, &QPushButton::clicked, this, [this] { wizard_.captureView(); });
  connect(next_pose_, &QPushButton::clicked, this, [this] { nextSimulatedPose(); });
  connect(clear_, &QPushButton::clicked, this, [this] { wizard_.clearViews(); });
  connect(&wizard_, &CalibWizard::viewsChanged, this, &CalibCapturePage::onViewsChanged);
  connect(&wizard_, &CalibWizard::viewCaptured, this, &CalibCapturePage::onViewCaptured);
  connect(&wizard_, &CalibWizard::captureFailed, this, [this](const QString& message) {
    last_problem_ = tr("The capture failed: %1").arg(message);
    updateGuidance();
    emit completeChanged();
  });
}

CalibCapturePage::~CalibCapturePage() { stopLive(); }

void CalibCapturePage::initializePage() {
  const TargetSpec spec = wizard_.target();
  const bool sim = wizard_.simulatedRig() != nullptr;
  scripted_->setVisible(sim);
  next_pose_->setVisible(sim);
  last_problem_.clear();
  if (sim) {
    try {
      const sim::SimTargetSpec target = ToSimTarget(spec);
      SimulatedRig& rig = *wizard_.simulatedRig();
      rig.PlaceTarget(target, rig.TargetPoseSequence(target, wizard_.options().simulated_poses,
                                                     wizard_.options().simulated_seed));
    } catch (const std::exception& e) {
      last_problem_ = tr("The simulated rig cannot hold this target: %1").arg(QString::fromUtf8(e.what()));
    }
  }
  gate_ = AutoCaptureGate(wizard_.options().guidance);
  onViewsChanged();
  startLive();
}

void CalibCapturePage::startLive() {
  stopLive();
  auto worker = std::make_shared<Worker>();
  worker->spec = wizard_.target();
  worker->max_width_px = wizard_.options().preview_detection_width_px;
  worker->interval = std::chrono::milliseconds(std::max(0, wizard_.options().preview_detection_interval_ms));
  worker->page = this;
  worker->thread = std::thread([w = worker.get()] { w->Run(); });
  worker_ = worker;
  try {
    for (int c = 0; c < 2; ++c) {
      std::weak_ptr<Worker> weak = worker;
      wizard_.device(c)->StartLiveView([weak, c](const LiveFrame& frame) {
        if (auto w = weak.lock()) w->Offer(c, frame.image_bgr);
      });
    }
    live_ = true;
  } catch (const std::exception& e) {
    last_problem_ = tr("Live view cannot start: %1").arg(QString::fromUtf8(e.what()));
    stopLive();
  }
  updateGuidance();
}

void CalibCapturePage::stopLive() {
  // Also called from the destructor, after the wizard's own members are gone: nothing to do then.
  if (!live_ && !worker_) return;
  for (int c = 0; c < 2; ++c) {
    try {
      if (wizard_.device(c) && wizard_.device(c)->LiveViewRunning()) wizard_.device(c)->StopLiveView();
    } catch (const std::exception& e) {
      FQA_LOG_WARNING << "calibration preview: stopping live view: " << e.what();
    }
  }
  if (worker_) {
    {
      std::lock_guard lock(worker_->mutex);
      worker_->stopping = true;
      worker_->page = nullptr;
      worker_->wake.notify_all();
    }
    if (worker_->thread.joinable()) worker_->thread.join();
    worker_.reset();
  }
  live_ = false;
}

void CalibCapturePage::onLiveResult(const std::shared_ptr<LiveResult>& result) {
  if (worker_) {
    std::lock_guard lock(worker_->mutex);
    worker_->in_flight = false;
    worker_->wake.notify_one();
  }
  ++detections_done_;
  for (int c = 0; c < 2; ++c) {
    const TargetDetection& d = result->detections[c];
    found_[c] = d.quality.usable;
    views_[c]->setFrame(result->frames[c]);
    views_[c]->setDetection(d.image_points, d.quality.usable, result->frames[c].size());
    if (preview_size_[c] != result->frames[c].size()) {
      preview_size_[c] = result->frames[c].size();
      onViewsChanged();  // coverage onto the preview's grid
    }
  }
  live_problem_.clear();
  if (!found_[0] || !found_[1]) {
    const TargetDetection& bad = found_[0] ? result->detections[1] : result->detections[0];
    live_problem_ = (found_[0] ? tr("Right camera: %1") : tr("Left camera: %1")).arg(QString::fromStdString(bad.quality.reason));
  }
  const bool take = gate_.Update(result->detections[0], result->detections[1], captured_params_, coverage_[0], coverage_[1]);
  if (take && auto_capture_->isChecked() && !wizard_.capturing()) {
    gate_.Captured();
    wizard_.captureView();
  }
  updateGuidance();
  emit detected();
}

void CalibCapturePage::onViewsChanged() {
  captured_params_.clear();
  for (int c = 0; c < 2; ++c) {
    const QSize size = preview_size_[c];
    coverage_[c] = CoverageGrid(wizard_.options().calibration.coverage_cols, wizard_.options().calibration.coverage_rows,
                                cv::Size(size.width(), size.height()));
  }
  list_->clear();
  for (const CalibView& v : wizard_.views()) {
    const TargetDetection* d[2] = {&v.left_detection, &v.right_detection};
    QString text = QString::fromStdString(v.name);
    for (int c = 0; c < 2; ++c) {
      text += c == 0 ? tr(" - left: ") : tr(", right: ");
      text += d[c]->quality.usable ? tr("%n point(s)", nullptr, d[c]->quality.points_found)
                                   : QString::fromStdString(d[c]->quality.reason);
    }
    if (v.dropped) text += tr(" (dropped)");
    list_->addItem(text);
    if (v.dropped || !v.left_detection.quality.usable || !v.right_detection.quality.usable) continue;
    captured_params_.push_back(ComputeViewParams(v.left_detection));
    for (int c = 0; c < 2; ++c) {
      if (coverage_[c].image_size.area() <= 0) continue;
      // Full-resolution points onto the preview's pixel grid.
      const double f = double(coverage_[c].image_size.width) / d[c]->image_size.width;
      std::vector<cv::Point2f> scaled;
      for (const cv::Point2f& p : d[c]->image_points) scaled.emplace_back(float((p.x + 0.5) * f - 0.5), float((p.y + 0.5) * f - 0.5));
      coverage_[c].Add(scaled);
    }
  }
  for (int c = 0; c < 2; ++c) views_[c]->setCoverage(coverage_[c]);
  updateGuidance();
  emit completeChanged();
}

void CalibCapturePage::onViewCaptured(int index) {
  const CalibView& v = wizard_.views()[index];
  if (!v.left_detection.quality.usable || !v.right_detection.quality.usable) {
    last_problem_ = tr("%1 was captured but the target was not found at full resolution; it will not be used.")
                        .arg(QString::fromStdString(v.name));
    updateGuidance();
  }
}

void CalibCapturePage::updateGuidance() {
  const GuidanceProgress p = ComputeProgress(captured_params_);
  const double values[4] = {p.x, p.y, p.size, p.skew};
  for (int i = 0; i < 4; ++i) bars_[i]->setValue(static_cast<int>(std::lround(100 * values[i])));
  hints_ = ComputeHints(found_[0], found_[1], gate_.still(), captured_params_, coverage_[0], wizard_.target().IsPlanar(),
                        wizard_.options().guidance);
  hint_->setText(hintText());
  count_->setText(tr("%n usable view(s)", nullptr, static_cast<int>(captured_params_.size())) +
                  (wizard_.capturing() ? tr(" - capturing...") : QString()));
}

QString CalibCapturePage::hintText() const {
  QStringList lines;
  if (!last_problem_.isEmpty()) lines << last_problem_;
  if (!live_problem_.isEmpty()) lines << live_problem_;
  for (GuidanceHint h : hints_) lines << GuidanceHintText(h);
  return lines.join(QLatin1Char('\n'));
}

bool CalibCapturePage::isComplete() const {
  const int needed = wizard_.target().IsPlanar() ? wizard_.options().calibration.mono.min_views : 1;
  return static_cast<int>(captured_params_.size()) >= needed && !wizard_.capturing();
}

void CalibCapturePage::setAutoCapture(bool on) { auto_capture_->setChecked(on); }
void CalibCapturePage::setScriptedPoses(bool on) { scripted_->setChecked(on); }
bool CalibCapturePage::scriptedPoses() const { return wizard_.simulatedRig() && scripted_->isChecked(); }

bool CalibCapturePage::nextSimulatedPose() {
  if (!wizard_.simulatedRig() || !wizard_.simulatedRig()->targetPlaced()) return false;
  wizard_.simulatedRig()->NextTargetPose();
  return true;
}

}  // namespace fabricqa::ui
