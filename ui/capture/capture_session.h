#pragma once
// One operator's capture sessions: the rig (the two tethered cameras, a folder replay, or the
// simulated one, the device while no pair of cameras is attached; see selectRig), the grade models and the two jobs every specimen becomes. Capture is a
// camera-priority job that writes the pair (and, for the simulated rig, its calib.yaml) into a
// session folder before anything is computed; it then submits the analysis job "Grade <ID>"
// whose stages are GradeJob's. Both run on the queue's workers; the GUI learns how they ended
// from the job snapshots the JobEventBridge delivers, so nothing here blocks the GUI thread.
#include <QObject>
#include <QString>

#include <memory>
#include <mutex>
#include <optional>
#include <map>
#include <string>

#include "core/calib/calibration_check.h"
#include "core/jobs/job_queue.h"
#include "core/pipeline/grade_specimen.h"
#include "core/sim/specimen.h"
#include "core/store/records.h"
#include "ui/capture/rig_choice.h"

namespace fabricqa {
class GphotoApi;
class SimulatedRig;
class StereoRig;
}  // namespace fabricqa

namespace fabricqa::ui {

class JobEventBridge;

struct CaptureSessionOptions {
  std::string db_path;            // empty: ResultsStore::DefaultPath()
  std::string sessions_dir;       // empty: SessionsDir()
  double simulated_scale = 0.5;   // the simulated rig's capture resolution (1 = 3888 x 2592)
  std::string rig_assignment_path;  // empty: DefaultRigAssignmentPath()
  // Set when the database could only be opened read-only: why (shown to the operator); captures
  // and re-grades are refused while it is set.
  std::string read_only_reason;
  std::string calibrations_dir;   // the calibration store; empty: DefaultCalibrationsDir()
  // Settings capture/max_calibration_age_days and capture/refuse_expired_calibration.
  CalibrationCheckOptions calibration_check;
  // What tethered detection talks to; null: the real libgphoto2 (tests pass the scripted fake).
  std::shared_ptr<GphotoApi> gphoto_api;
};

// Where a capture's result goes besides its own specimen record.
struct CaptureTarget {
  std::string test_code;  // the triplicate test (already started) the specimen is captured into
};

// What the analysis job leaves in its snapshot's result when it is done.
struct GradeOutcome {
  std::string specimen_code;
  std::string out_dir;
  std::string db_path;
  std::int64_t measurement_id = 0;
};

class CaptureSession : public QObject {
  Q_OBJECT

 public:
  // `queue` and `events` must outlive the session. Throws Error if the rig cannot be set up.
  CaptureSession(JobQueue& queue, JobEventBridge& events, CaptureSessionOptions options,
                 QObject* parent = nullptr);
  ~CaptureSession() override;

  const CaptureSessionOptions& options() const { return options_; }
  std::string dbPath() const;
  // The active rig. simulated() is true while the simulated rig is active (chosen, or the
  // fallback); simulatedRig() is then that rig, else null.
  bool simulated() const;
  StereoRig& rig() const;
  std::shared_ptr<SimulatedRig> simulatedRig() const;

  // The operator's rig choice; the active rig is the simulated one until it is usable.
  const RigChoice& rigChoice() const { return choice_; }
  // Switches to `choice` off the GUI thread (tethered: detect, pair by the persisted serials and
  // open; folder: scan and open) and emits rigChanged() when the new rig (or the simulated
  // fallback, rigProblem() saying why) is active. Choosing the tethered cameras again rescans.
  // The caller stops live view first. Returns why it cannot switch now (a capture is queued or
  // running, or a switch is under way), or empty when the switch started.
  QString selectRig(const RigChoice& choice);
  // Why selectRig would refuse now, or empty.
  QString rigChangeRefusal() const { return captureBlocksRigChange(); }
  bool rigSwitching() const { return switching_; }
  // What is active, for the operator: "Simulated rig", the two cameras by side, the folder.
  QString rigDescription() const;
  // Why the chosen rig is not the active one (one camera only, a camera claimed by gvfs, no
  // camera, a folder without pairs, ...), what to do; empty when the choice is active.
  QString rigProblem() const { return rig_problem_; }
  // Exchanges left and right of the active tethered or folder rig and remembers it. The reason
  // when refused (simulated rig, a capture under way), else empty; rigChanged() follows.
  QString swapSides();

  // Why `code` cannot be used (empty, stored already, or in progress in this session), or an
  // empty string when it is free.
  QString checkSpecimenCode(const std::string& code) const;
  // True when `code` is refused only because it is stored already (re-grading it is the offer).
  bool specimenStored(const std::string& code) const;
  // Why nothing can be stored (the database is read-only), or empty.
  QString readOnlyReason() const { return QString::fromStdString(options_.read_only_reason); }

  // The calibration a capture would use now (calibration_check.h): the store's active record
  // for the rig's cameras, else on the simulated rig its exact one; the check says what to warn
  // about or why a capture is refused. Reads the store each time (the wizard may have saved one).
  CaptureCalibration captureCalibration() const;
  void setCalibrationCheck(const CalibrationCheckOptions& options);
  std::string calibrationsDir() const;

  // Queues the capture of `specimen` (the simulated rig first places `simulated`). Throws
  // Error(kBadInput) with the operator's message when the specimen ID cannot be used or the
  // calibration check refuses the capture (its warnings go to the log). Returns the capture
  // job's id.
  JobId start(const SpecimenRecord& specimen, const std::optional<sim::SpecimenSpec>& simulated,
              const CaptureTarget& target = {});

  // A repeatability study: `repetitions` captures of the same specimen, each graded, the specimen
  // placed on the table again before each (the simulated rig: the same fabric, seed unchanged,
  // with another tilt and drape). Returns the study's ID (also on every capture in the store);
  // studyFinished() follows when every repetition has ended.
  std::string startRepeatability(const SpecimenRecord& specimen, const std::optional<sim::SpecimenSpec>& simulated,
                                 int repetitions);
  // The placement of repetition `index` (0-based) of a study of `base` on the simulated rig.
  static sim::SpecimenSpec Replaced(const sim::SpecimenSpec& base, int index);

  // Starts a triplicate test (stored at once). The operator's message when refused, else empty.
  QString startTest(const std::string& test_code, const std::string& test_method);

  // Grades stored capture `capture_id` again with the models loaded now; the old result stays.
  // The work (reading and checking the pair) runs in the queue; gradeFinished() follows.
  JobId regrade(std::int64_t capture_id, const std::string& specimen_code);
  // The newest capture of a stored specimen, 0 if none.
  std::int64_t latestCapture(const std::string& code) const;

  bool busy(const std::string& code) const;

 signals:
  void captureSaved(const QString& code);
  void gradeFinished(const QString& code, const QString& db_path);
  // The capture or the grading failed; `message` is the job's error.
  void gradeFailed(const QString& code, const QString& message);
  // Every repetition of repeatability study `study` has ended; `failed` of them failed.
  void studyFinished(const QString& study, const QString& db_path, int failed);
  // Another rig is active, or its sides were swapped, or a switch ended with rigProblem().
  void rigChanged();

 private:
  // What the jobs use; they hold it, so a job still running when the session is gone is safe.
  struct Shared;
  // One rig and, for the simulated one, its renderer; captures hold the one they were queued on.
  struct ActiveRig;
  void installRig(const RigChoice& choice, RigOpening opening);
  QString captureBlocksRigChange() const;

  void onJobChanged(const JobSnapshot& snapshot);
  struct JobNames;
  JobId submitCapture(const SpecimenRecord& specimen, const std::optional<sim::SpecimenSpec>& simulated,
                      const CaptureTarget& target, const std::string& study, const std::string& key,
                      const JobNames& names, const CaptureCalibration& calibration);
  // The calibration for a capture about to be queued; throws Error(kBadInput) when refused.
  CaptureCalibration calibrationToCapture(const std::string& code) const;
  void studyEnded(const std::string& study, bool failed);

  JobQueue& queue_;
  CaptureSessionOptions options_;
  std::shared_ptr<Shared> shared_;
  // GUI thread: specimen ID -> the names its capture and grade jobs were given (translated once,
  // at submission, so a language switch while they run cannot lose them).
  struct JobNames {
    std::string capture, grade;
    std::string code, study;
  };
  // Keyed by the specimen ID, or ID and repetition for a study, or the capture for a re-grade.
  std::map<std::string, JobNames> in_progress_;
  struct StudyProgress {
    int remaining = 0, failed = 0;
  };
  std::map<std::string, StudyProgress> studies_;
  RigChoice choice_{RigKind::kSimulated, {}};
  bool switching_ = false;
  QString rig_problem_;
  int captures_pending_ = 0;  // capture jobs queued or running (their rig must stay open)
};

QString CaptureJobName(const std::string& code);
QString GradeJobName(const std::string& code);
QString RegradeJobName(const std::string& code);

}  // namespace fabricqa::ui
