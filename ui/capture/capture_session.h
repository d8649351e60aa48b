#pragma once
// One operator's capture sessions: the rig (the simulated one, the default device while no
// camera is attached), the grade models and the two jobs every specimen becomes. Capture is a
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

#include "core/jobs/job_queue.h"
#include "core/pipeline/grade_specimen.h"
#include "core/sim/specimen.h"
#include "core/store/records.h"

namespace fabricqa {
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
  bool simulated() const;
  StereoRig& rig() const;
  std::shared_ptr<SimulatedRig> simulatedRig() const;

  // Why `code` cannot be used (empty, stored already, or in progress in this session), or an
  // empty string when it is free.
  QString checkSpecimenCode(const std::string& code) const;

  // Queues the capture of `specimen` (the simulated rig first places `simulated`). Throws
  // Error(kBadInput) with the operator's message when the specimen ID cannot be used. Returns
  // the capture job's id.
  JobId start(const SpecimenRecord& specimen, const std::optional<sim::SpecimenSpec>& simulated);

  bool busy(const std::string& code) const { return in_progress_.count(code) > 0; }

 signals:
  void captureSaved(const QString& code);
  void gradeFinished(const QString& code, const QString& db_path);
  // The capture or the grading failed; `message` is the job's error.
  void gradeFailed(const QString& code, const QString& message);

 private:
  // What the jobs use; they hold it, so a job still running when the session is gone is safe.
  struct Shared;

  void onJobChanged(const JobSnapshot& snapshot);

  JobQueue& queue_;
  CaptureSessionOptions options_;
  std::shared_ptr<Shared> shared_;
  // GUI thread: specimen ID -> the names its capture and grade jobs were given (translated once,
  // at submission, so a language switch while they run cannot lose them).
  struct JobNames {
    std::string capture, grade;
  };
  std::map<std::string, JobNames> in_progress_;
};

QString CaptureJobName(const std::string& code);
QString GradeJobName(const std::string& code);

}  // namespace fabricqa::ui
