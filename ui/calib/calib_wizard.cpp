#include "ui/calib/calib_wizard.h"

#include <QMetaObject>

#include <algorithm>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/calibration_store.h"
#include "core/calib/rectification.h"
#include "core/calib/target_pdf.h"
#include "core/camera/camera_device.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/jobs/job.h"
#include "core/pipeline/simulated_rig.h"
#include "ui/calib/calib_capture_page.h"
#include "ui/calib/calib_review_page.h"
#include "ui/calib/calib_target_page.h"

namespace fabricqa::ui {
namespace {

cv::Mat DecodeCapture(const CapturedImage& image, const std::string& camera) {
  const std::vector<uchar> bytes(image.bytes.begin(), image.bytes.end());
  cv::Mat decoded = bytes.empty() ? cv::Mat() : cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (decoded.empty()) {
    throw Error(ErrorKind::kBadInput, "the " + camera + " camera's picture " + image.original_name +
                                          " cannot be decoded (calibration needs JPEG, PNG or TIFF captures; "
                                          "set the camera to JPEG)");
  }
  return decoded;
}

// Both rectified images side by side, at most 1600 px wide, with a line every 40 px: a point and
// its match must sit on the same line.
QImage RectifiedPreview(const StereoCalibration& calibration, const cv::Mat& left, const cv::Mat& right) {
  const Rectification rect = ComputeRectification(calibration, left.size(), calibration.rectification.alpha);
  cv::Mat rl, rr, pair;
  rect.RectifyPair(left, right, rl, rr);
  cv::hconcat(rl, rr, pair);
  const double f = std::min(1.0, 1600.0 / pair.cols);
  if (f < 1) cv::resize(pair, pair, cv::Size(), f, f, cv::INTER_AREA);
  cv::cvtColor(pair, pair, pair.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
  for (int y = 20; y < pair.rows; y += 40) cv::line(pair, {0, y}, {pair.cols - 1, y}, cv::Scalar(0, 255, 0), 1);
  return QImage(pair.data, pair.cols, pair.rows, static_cast<int>(pair.step), QImage::Format_RGB888).copy();
}

}  // namespace

template <typename F>
void CalibWizard::Post(const std::shared_ptr<Mailbox>& mailbox, F&& f) {
  std::lock_guard lock(mailbox->mutex);
  // Posting under the lock: the wizard cannot be destroyed in between, and Qt drops events of an
  // object that is deleted before they are delivered.
  if (mailbox->wizard) QMetaObject::invokeMethod(mailbox->wizard, std::forward<F>(f), Qt::QueuedConnection);
}

CalibWizard::CalibWizard(JobQueue& queue, std::shared_ptr<CameraDevice> left, std::shared_ptr<CameraDevice> right,
                         std::shared_ptr<SimulatedRig> simulated, CalibWizardOptions options, QWidget* parent)
    : QWizard(parent),
      queue_(queue),
      left_(std::move(left)),
      right_(std::move(right)),
      simulated_(std::move(simulated)),
      options_(std::move(options)),
      mailbox_(std::make_shared<Mailbox>()) {
  mailbox_->wizard = this;
  setObjectName(QStringLiteral("calibWizard"));
  setWindowTitle(tr("Calibrate the rig"));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnLastPage, true);
  // Defaults that fit the reference rig's common field of view (about 227 x 185 mm) with room to
  // tilt, so the first try works on the simulated rig and on the real one.
  target_ = TargetSpec::DefaultFor(TargetType::kChessboard);
  target_.spacing = 15;
  target_page_ = new CalibTargetPage(*this);
  capture_page_ = new CalibCapturePage(*this);
  review_page_ = new CalibReviewPage(*this);
  save_page_ = new CalibSavePage(*this);
  setPage(kTargetPage, target_page_);
  setPage(kCapturePage, capture_page_);
  setPage(kReviewPage, review_page_);
  setPage(kSavePage, save_page_);
  setStartId(kTargetPage);
  connect(this, &QWizard::currentIdChanged, this, [this](int id) {
    if (id != kCapturePage) capture_page_->stopLive();
  });
  resize(1200, 800);
}

CalibWizard::~CalibWizard() {
  {
    std::lock_guard lock(mailbox_->mutex);
    mailbox_->wizard = nullptr;
  }
  capture_page_->stopLive();
  restoreSimulatedSpecimen();
}

void CalibWizard::done(int result) {
  capture_page_->stopLive();
  restoreSimulatedSpecimen();
  QWizard::done(result);
}

void CalibWizard::restoreSimulatedSpecimen() {
  // The specimen goes back on the simulated table: Capture & Grade must not see the target.
  if (simulated_ && simulated_->targetPlaced()) simulated_->Place(simulated_->placed());
}

TargetSpec CalibWizard::target() const { return target_; }

void CalibWizard::setTarget(const TargetSpec& spec) {
  spec.Check();
  if (!views_.empty() && spec.Text() != target_.Text()) clearViews();
  target_ = spec;
  target_page_->showTarget(spec);
}

QString CalibWizard::printTarget(const QString& path, const QString& paper) const {
  try {
    WriteTargetPdf(path.toStdString(), target_, ParsePaperSize(paper.toStdString()));
    FQA_LOG_INFO << "printable target " << target_.Text() << " written to " << path.toStdString();
    return {};
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
}

int CalibWizard::usedViewCount() const {
  return static_cast<int>(std::count_if(views_.begin(), views_.end(), [](const CalibView& v) { return !v.dropped; }));
}

void CalibWizard::clearViews() {
  views_.clear();
  result_.reset();
  result_views_.clear();
  rectified_preview_ = QImage();
  emit viewsChanged();
}

JobId CalibWizard::captureView() {
  if (capture_job_ != 0) return capture_job_;
  const TargetSpec spec = target_;
  const auto left = left_, right = right_;
  const auto simulated = simulated_;
  const bool step_pose = capture_page_->scriptedPoses();
  const auto mailbox = mailbox_;
  const std::string name = "view " + std::to_string(views_.size() + 1);
  // The job finds its own id in the snapshot; the wizard matches it on arrival.
  auto id = std::make_shared<JobId>(0);
  JobSpec job;
  job.name = tr("Calibration: capture %1").arg(QString::fromStdString(name)).toStdString();
  job.priority = JobPriority::kCamera;
  job.stages.push_back({tr("Capture and detect").toStdString(), 1.0, [=](JobContext& ctx) {
    try {
      CalibView view;
      view.name = name;
      ctx.Progress(0.0, "left camera");
      view.left = DecodeCapture(left->Capture(), "left");
      ctx.Progress(0.3, "right camera");
      view.right = DecodeCapture(right->Capture(), "right");
      ctx.Progress(0.6, "detecting the target");
      cv::parallel_for_(cv::Range(0, 2), [&](const cv::Range& r) {
        for (int c = r.start; c < r.end; ++c) {
          (c == 0 ? view.left_detection : view.right_detection) = DetectTarget(c == 0 ? view.left : view.right, spec);
        }
      });
      // The scripted "operator" of the simulated rig moves the target once the pair is taken.
      if (step_pose && simulated->targetPlaced()) simulated->NextTargetPose();
      Post(mailbox, [mailbox, view, id] {
        if (mailbox->wizard) mailbox->wizard->onCaptured(view, *id);
      });
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      Post(mailbox, [mailbox, message, id] {
        if (mailbox->wizard) mailbox->wizard->onFailed(true, message, *id);
      });
      throw;
    }
  }});
  capture_job_ = queue_.Submit(std::move(job));
  *id = capture_job_;
  return capture_job_;
}

void CalibWizard::onCaptured(CalibView view, JobId job) {
  if (job != capture_job_) return;
  capture_job_ = 0;
  views_.push_back(std::move(view));
  const int index = static_cast<int>(views_.size()) - 1;
  emit viewsChanged();
  emit viewCaptured(index);
}

void CalibWizard::onFailed(bool capture, const QString& message, JobId job) {
  if (capture && job == capture_job_) {
    capture_job_ = 0;
    emit captureFailed(message);
  } else if (!capture && job == compute_job_) {
    compute_job_ = 0;
    result_.reset();
    emit computeFailed(message);
    if (recompute_pending_) {
      recompute_pending_ = false;
      compute();
    }
  }
}

JobId CalibWizard::compute() {
  if (compute_job_ != 0) {
    // A drop during a computation: compute again once it is over, with the views as they are then.
    recompute_pending_ = true;
    return compute_job_;
  }
  std::vector<TargetDetection> left, right;
  std::vector<std::string> names;
  std::vector<int> used;
  for (int i = 0; i < static_cast<int>(views_.size()); ++i) {
    if (views_[i].dropped) continue;
    left.push_back(views_[i].left_detection);
    right.push_back(views_[i].right_detection);
    names.push_back(views_[i].name);
    used.push_back(i);
  }
  std::vector<cv::Mat> first_pair;
  for (int i : used) {
    if (views_[i].left_detection.quality.usable && views_[i].right_detection.quality.usable) {
      first_pair = {views_[i].left, views_[i].right};
      break;
    }
  }
  const TargetSpec spec = target_;
  CalibrationOptions options = options_.calibration;
  if (left_) options.left_serial = left_->Identity().serial;
  if (right_) options.right_serial = right_->Identity().serial;
  const auto mailbox = mailbox_;
  auto id = std::make_shared<JobId>(0);
  JobSpec job;
  job.name = tr("Calibration: compute (%n view(s))", nullptr, static_cast<int>(used.size())).toStdString();
  job.priority = JobPriority::kAnalysis;
  job.stages.push_back({tr("Calibrate").toStdString(), 1.0, [=](JobContext& ctx) {
    try {
      auto result = std::make_shared<StereoCalibrationResult>(
          CalibrateStereo(left, right, names, names, spec, options, [&](double f, const std::string& stage) {
            ctx.Progress(0.9 * f, stage);
            const QString s = QString::fromStdString(stage);
            Post(mailbox, [mailbox, f, s] {
              if (mailbox->wizard) emit mailbox->wizard->computeProgress(0.9 * f, s);
            });
          }));
      result->calibration.meta.source = "calibration wizard";
      QImage preview;
      if (!first_pair.empty()) {
        ctx.Progress(0.92, "rectifying a pair");
        preview = RectifiedPreview(result->calibration, first_pair[0], first_pair[1]);
      }
      Post(mailbox, [mailbox, result, preview, used, id] {
        if (mailbox->wizard) mailbox->wizard->onComputed(result, preview, used, *id);
      });
    } catch (const std::exception& e) {
      const QString message = QString::fromStdString(e.what());
      Post(mailbox, [mailbox, message, id] {
        if (mailbox->wizard) mailbox->wizard->onFailed(false, message, *id);
      });
      throw;
    }
  }});
  compute_job_ = queue_.Submit(std::move(job));
  *id = compute_job_;
  return compute_job_;
}

void CalibWizard::onComputed(std::shared_ptr<StereoCalibrationResult> result, QImage preview, std::vector<int> used,
                             JobId job) {
  if (job != compute_job_) return;
  compute_job_ = 0;
  if (recompute_pending_) {
    recompute_pending_ = false;
    compute();
    return;
  }
  result_ = std::move(*result);
  result_views_ = std::move(used);
  rectified_preview_ = std::move(preview);
  saved_path_.clear();
  emit computed();
}

void CalibWizard::setViewDropped(int index, bool dropped) {
  if (index < 0 || index >= static_cast<int>(views_.size()) || views_[index].dropped == dropped) return;
  views_[index].dropped = dropped;
  emit viewsChanged();
  compute();
}

QString CalibWizard::saveAndActivate() {
  if (!result_) throw Error(ErrorKind::kUsage, "there is no calibration to save yet; compute it first");
  const std::string path = SaveAndActivateCalibration(calibrationsDir(), result_->calibration);
  saved_path_ = QString::fromStdString(path);
  FQA_LOG_INFO << "calibration " << result_->calibration.meta.id << " saved to " << path << " and made active";
  emit saved(saved_path_);
  return saved_path_;
}

std::string CalibWizard::calibrationsDir() const {
  return options_.calibrations_dir.empty() ? DefaultCalibrationsDir() : options_.calibrations_dir;
}

}  // namespace fabricqa::ui
