#pragma once
// The calibration wizard: choose (and print) a target -> capture views with live guidance ->
// compute in the job queue -> review (per-view errors, drop a view and recompute, parameters with
// their standard deviations, the rectified pair) -> save and activate. The previously active
// calibration stays active unless the new one is saved and reads back.
//
// The wizard holds the captured views and the last result; the pages show and drive them. Jobs
// post their outcome back through a guarded mailbox, so a job still running when the wizard is
// closed is harmless.
#include <QWizard>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/stereo_calibrator.h"
#include "core/calib/targets.h"
#include "core/calib/view_guidance.h"
#include "core/jobs/job_queue.h"

namespace fabricqa {
class CameraDevice;
class SimulatedRig;
}  // namespace fabricqa

namespace fabricqa::ui {

class CalibCapturePage;
class CalibReviewPage;
class CalibSavePage;
class CalibTargetPage;

struct CalibWizardOptions {
  std::string calibrations_dir;       // empty: DefaultCalibrationsDir()
  int preview_detection_width_px = 800;  // preview frames are shrunk to this width for detection
  // Pause between two preview detections: guidance needs a few per second, not every frame, and
  // the other core stays free for captures and the queue.
  int preview_detection_interval_ms = 100;
  GuidanceOptions guidance;
  CalibrationOptions calibration;
  int simulated_poses = 16;           // the simulated rig's scripted sequence
  std::uint64_t simulated_seed = 7;
};

// One captured pair at full resolution and what the detector found in it.
struct CalibView {
  std::string name;
  cv::Mat left, right;
  TargetDetection left_detection, right_detection;
  bool dropped = false;               // left out of the calibration by the user
};

class CalibWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kTargetPage, kCapturePage, kReviewPage, kSavePage };

  // `queue` must outlive the wizard. `simulated` is the rig behind the devices when they are the
  // simulated ones (it is made to hold the target), else null. Devices must be open.
  CalibWizard(JobQueue& queue, std::shared_ptr<CameraDevice> left, std::shared_ptr<CameraDevice> right,
              std::shared_ptr<SimulatedRig> simulated, CalibWizardOptions options = {}, QWidget* parent = nullptr);
  ~CalibWizard() override;

  const CalibWizardOptions& options() const { return options_; }
  std::shared_ptr<CameraDevice> device(int camera) const { return camera == 0 ? left_ : right_; }
  const std::shared_ptr<SimulatedRig>& simulatedRig() const { return simulated_; }
  JobQueue& queue() const { return queue_; }

  TargetSpec target() const;
  void setTarget(const TargetSpec& spec);   // also fills the target page's fields
  // Writes the printable PDF of the current target; returns an error message or empty.
  QString printTarget(const QString& path, const QString& paper = QStringLiteral("a4")) const;

  // Captured views.
  const std::vector<CalibView>& views() const { return views_; }
  int usedViewCount() const;
  // Queues a full-resolution capture of both cameras (camera priority); the outcome arrives as
  // viewCaptured or captureFailed. Returns the job id.
  JobId captureView();
  bool capturing() const { return capture_job_ != 0; }
  void clearViews();

  // Queues the calibration of the views not dropped (analysis priority); computed or
  // computeFailed follow, progress arrives as computeProgress.
  JobId compute();
  bool computing() const { return compute_job_ != 0; }
  // What a click on a view's bar does: drop it (or take it back) and recompute.
  void setViewDropped(int index, bool dropped);
  const std::optional<StereoCalibrationResult>& result() const { return result_; }
  // Rectified first used pair side by side with horizontal lines (made by the compute job).
  const QImage& rectifiedPreview() const { return rectified_preview_; }

  // Saves the result as a new versioned record and makes it active; returns its path. Throws
  // Error when there is no result or anything fails (the active calibration is then unchanged).
  QString saveAndActivate();
  QString savedPath() const { return saved_path_; }
  std::string calibrationsDir() const;

  CalibTargetPage* targetPage() const { return target_page_; }
  CalibCapturePage* capturePage() const { return capture_page_; }
  CalibReviewPage* reviewPage() const { return review_page_; }

 signals:
  void viewCaptured(int index);
  void captureFailed(const QString& message);
  void computeProgress(double fraction, const QString& stage);
  void computed();
  void computeFailed(const QString& message);
  void saved(const QString& path);
  void viewsChanged();

 protected:
  void done(int result) override;

 private:
  struct Mailbox {
    std::mutex mutex;
    CalibWizard* wizard = nullptr;  // null once the wizard is gone
  };
  template <typename F>
  static void Post(const std::shared_ptr<Mailbox>& mailbox, F&& f);
  void onCaptured(CalibView view, JobId job);
  void onComputed(std::shared_ptr<StereoCalibrationResult> result, QImage preview, std::vector<int> used, JobId job);
  void onFailed(bool capture, const QString& message, JobId job);
  void restoreSimulatedSpecimen();

  JobQueue& queue_;
  std::shared_ptr<CameraDevice> left_, right_;
  std::shared_ptr<SimulatedRig> simulated_;
  CalibWizardOptions options_;
  std::shared_ptr<Mailbox> mailbox_;
  TargetSpec target_;
  std::vector<CalibView> views_;
  std::optional<StereoCalibrationResult> result_;
  std::vector<int> result_views_;   // input view index of each view the result was computed from
  QImage rectified_preview_;
  QString saved_path_;
  JobId capture_job_ = 0, compute_job_ = 0;
  bool recompute_pending_ = false;

  CalibTargetPage* target_page_;
  CalibCapturePage* capture_page_;
  CalibReviewPage* review_page_;
  CalibSavePage* save_page_;
};

}  // namespace fabricqa::ui
