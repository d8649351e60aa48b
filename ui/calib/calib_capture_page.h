#pragma once
// Wizard page 2: both cameras live with the detected target points drawn on them and an overlay
// of the image cells target points have covered so far; X / Y / size / skew bars (ROS'
// camera_calibration), hints ("tilt more", "move to the uncovered area"), and auto-capture when
// the target is still and the view adds coverage. Detection runs on a worker thread on shrunk
// preview frames; the GUI thread only paints. On the simulated rig the target is held by a
// scripted sequence of poses that steps on after each capture.
#include <QImage>
#include <QWizardPage>

#include <array>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/view_guidance.h"

class QCheckBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;

namespace fabricqa::ui {

class CalibWizard;

// One camera's live picture with the detection and the coverage drawn over it.
class CalibPreviewView : public QWidget {
  Q_OBJECT

 public:
  explicit CalibPreviewView(QWidget* parent = nullptr);
  void setFrame(const QImage& frame);
  void setDetection(const std::vector<cv::Point2f>& points, bool found, QSize frame_size);
  void setCoverage(const CoverageGrid& coverage);
  const QImage& frame() const { return frame_; }
  int pointsShown() const { return static_cast<int>(points_.size()); }

 protected:
  void paintEvent(QPaintEvent* event) override;
  QSize sizeHint() const override { return {480, 320}; }

 private:
  QImage frame_;
  std::vector<QPointF> points_;
  QSize points_frame_size_;
  bool found_ = false;
  CoverageGrid coverage_;
};

class CalibCapturePage : public QWizardPage {
  Q_OBJECT

 public:
  explicit CalibCapturePage(CalibWizard& wizard);
  ~CalibCapturePage() override;

  void initializePage() override;
  bool isComplete() const override;
  void stopLive();
  bool live() const { return live_; }

  // Test and UI hooks.
  void setAutoCapture(bool on);
  void setScriptedPoses(bool on);  // simulated rig: next pose after each capture
  bool scriptedPoses() const;
  bool nextSimulatedPose();
  int detectionsDone() const { return detections_done_; }
  std::vector<GuidanceHint> hints() const { return hints_; }
  GuidanceProgress progress() const { return ComputeProgress(captured_params_); }
  const CoverageGrid& coverage(int camera) const { return coverage_[camera]; }
  CalibPreviewView* view(int camera) const { return views_[camera]; }
  QString hintText() const;

 signals:
  void detected();  // a preview pair was analysed (GUI thread)

 private:
  struct Worker;
  struct LiveResult {
    QImage frames[2];
    TargetDetection detections[2];
  };
  void startLive();
  void onLiveResult(const std::shared_ptr<LiveResult>& result);
  void onViewsChanged();
  void onViewCaptured(int index);
  void updateGuidance();

  CalibWizard& wizard_;
  std::shared_ptr<Worker> worker_;
  bool live_ = false;
  AutoCaptureGate gate_;
  std::vector<ViewParams> captured_params_;
  CoverageGrid coverage_[2];   // on the preview frames' pixel grid
  QSize preview_size_[2];
  bool found_[2] = {false, false};
  std::vector<GuidanceHint> hints_;
  int detections_done_ = 0;
  QString last_problem_;  // from a capture or the simulated rig
  QString live_problem_;  // why the preview does not show the target

  CalibPreviewView* views_[2];
  QProgressBar* bars_[4];
  QLabel* hint_;
  QLabel* count_;
  QCheckBox* auto_capture_;
  QCheckBox* scripted_;
  QPushButton* capture_;
  QPushButton* next_pose_;
  QPushButton* clear_;
  QListWidget* list_;
};

QString GuidanceHintText(GuidanceHint hint);

}  // namespace fabricqa::ui
