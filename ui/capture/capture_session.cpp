#include "ui/capture/capture_session.h"

#include <algorithm>
#include <filesystem>

#include "core/calib/stereo_calibration.h"
#include "core/camera/rig_assignment.h"
#include "core/camera/stereo_rig.h"
#include "core/common/atomic_file.h"
#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/paths.h"
#include "core/grade/model_registry.h"
#include "core/pipeline/grade_job.h"
#include "core/pipeline/simulated_rig.h"
#include "core/store/results_store.h"
#include "ui/jobs/job_event_bridge.h"

namespace fabricqa::ui {
namespace fs = std::filesystem;
namespace {

// A specimen ID as a folder name: scanners deliver what is printed on the label, which may hold
// slashes or spaces.
std::string FolderSafe(const std::string& code) {
  std::string out = code;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '_' || c == '.';
    if (!ok) c = '_';
  }
  return out.empty() ? std::string("specimen") : out;
}

// "2026-12-13T01:45:31.123Z" -> "2026-12-13" and "014531".
std::pair<std::string, std::string> DateAndTime(const std::string& iso) {
  std::string date = iso.substr(0, 10);
  std::string time = iso.size() >= 19 ? iso.substr(11, 8) : std::string("000000");
  time.erase(std::remove(time.begin(), time.end(), ':'), time.end());
  return {date, time};
}

struct CaptureStep {
  std::string session_dir, left, right, calib, sidecar_json, captured_utc;
  bool complete = false;
};

}  // namespace

struct CaptureSession::Shared {
  std::shared_ptr<SimulatedRig> sim_rig;
  std::shared_ptr<StereoRig> rig;
  std::mutex capture_mutex;  // one specimen on the (simulated) table at a time
  std::mutex models_mutex;
  std::shared_ptr<const GradeModels> models;  // guarded by models_mutex

  std::shared_ptr<const GradeModels> Models(const GradeOptions& options) {
    std::lock_guard lock(models_mutex);
    // Loaded on the first grade and kept until Tools > Grade Models activates another one; a model
    // that was missing is looked for again next time.
    if (!models || !StillActive(*models, options)) models = std::make_shared<const GradeModels>(GradeModels::Load(options));
    return models;
  }

  static bool StillActive(const GradeModels& loaded, const GradeOptions& options) {
    try {
      const ModelRegistry registry;
      return (!options.smoothness_model.empty() || registry.ActivePath("tm124") == loaded.smoothness_path) &&
             (!options.pilling_model.empty() || registry.ActivePath("astm") == loaded.pilling_path);
    } catch (const Error&) {
      return false;  // Load says what is wrong
    }
  }
};

QString CaptureJobName(const std::string& code) {
  return CaptureSession::tr("Capture %1").arg(QString::fromStdString(code));
}
QString GradeJobName(const std::string& code) {
  return CaptureSession::tr("Grade %1").arg(QString::fromStdString(code));
}

CaptureSession::CaptureSession(JobQueue& queue, JobEventBridge& events, CaptureSessionOptions options,
                               QObject* parent)
    : QObject(parent), queue_(queue), options_(std::move(options)), shared_(std::make_shared<Shared>()) {
  SimulatedRigOptions sim;
  sim.rig.scale = options_.simulated_scale;
  sim.Check();
  shared_->sim_rig = std::make_shared<SimulatedRig>(sim);
  shared_->rig = std::make_shared<StereoRig>(shared_->sim_rig->left_device(), shared_->sim_rig->right_device(),
                                             options_.rig_assignment_path);
  connect(&events, &JobEventBridge::jobChanged, this, &CaptureSession::onJobChanged);
}

CaptureSession::~CaptureSession() = default;

bool CaptureSession::simulated() const { return shared_->sim_rig != nullptr; }
StereoRig& CaptureSession::rig() const { return *shared_->rig; }
std::shared_ptr<SimulatedRig> CaptureSession::simulatedRig() const { return shared_->sim_rig; }

std::string CaptureSession::dbPath() const {
  return options_.db_path.empty() ? ResultsStore::DefaultPath() : options_.db_path;
}

QString CaptureSession::checkSpecimenCode(const std::string& code) const {
  if (code.empty()) return tr("Enter or scan a specimen ID first.");
  if (in_progress_.count(code)) {
    return tr("Specimen ID \"%1\" is being captured or graded right now; use a new ID.")
        .arg(QString::fromStdString(code));
  }
  const std::string db = dbPath();
  std::error_code ec;
  if (!fs::exists(db, ec)) return {};
  try {
    auto store = ResultsStore::Open(db, SqliteDb::Mode::kReadOnly);
    if (store->FindSpecimen(code)) {
      return tr("Specimen ID \"%1\" is already used in %2; every specimen needs its own ID.")
          .arg(QString::fromStdString(code), QString::fromStdString(db));
    }
  } catch (const Error& e) {
    return tr("The results database cannot be read: %1").arg(QString::fromUtf8(e.what()));
  }
  return {};
}

JobId CaptureSession::start(const SpecimenRecord& specimen_in, const std::optional<sim::SpecimenSpec>& simulated) {
  SpecimenRecord specimen = specimen_in;
  const QString problem = checkSpecimenCode(specimen.code);
  if (!problem.isEmpty()) ThrowBadInput(problem.toStdString());
  if (simulated) simulated->Check();

  const std::string captured_utc = UtcNowIso8601();
  const auto [date, time] = DateAndTime(captured_utc);
  const std::string sessions = options_.sessions_dir.empty() ? SessionsDir() : options_.sessions_dir;
  const std::string session_dir = (fs::path(sessions) / date / (FolderSafe(specimen.code) + "-" + time)).string();
  const std::string db_path = dbPath();
  const JobNames names{CaptureJobName(specimen.code).toStdString(), GradeJobName(specimen.code).toStdString()};
  in_progress_[specimen.code] = names;

  JobSpec capture;
  capture.name = names.capture;
  capture.priority = JobPriority::kCamera;
  // The stages share what the capture produced; the queue keeps the stage functions alive.
  auto step = std::make_shared<CaptureStep>();
  step->session_dir = session_dir;
  step->captured_utc = captured_utc;
  capture.stages.push_back({"capture", 3, [shared = shared_, step, simulated, specimen](JobContext& ctx) {
                              std::lock_guard lock(shared->capture_mutex);
                              fs::create_directories(step->session_dir);
                              StereoCalibration calibration = shared->sim_rig->Calibration();
                              if (simulated) shared->sim_rig->Place(*simulated);
                              ctx.Progress(0.1, "releasing both shutters");
                              PairCaptureRequest request{step->session_dir, "", calibration.meta.id};
                              const PairCaptureResult pair = shared->rig->CapturePair(request);
                              if (!pair.complete) ThrowMeasurement(pair.message);
                              step->left = pair.left.path;
                              step->right = pair.right.path;
                              step->complete = pair.complete;
                              step->sidecar_json = ReadFileBytes(pair.sidecar_path);
                              // The exact calibration of the simulated rig, next to the pair it belongs to.
                              step->calib = (fs::path(step->session_dir) / "calib.yaml").string();
                              WriteCalibration(step->calib, calibration);
                              FQA_LOG_INFO << "specimen " << specimen.code << ": pair saved in " << step->session_dir;
                            }});
  capture.stages.push_back({"queue grading", 0.2, [queue = &queue_, shared = shared_, step, specimen, db_path, grade_name = names.grade](JobContext&) {
                              GradeOptions options;
                              options.pilling_standard =
                                  specimen.test_method == "AATCC TM124" || specimen.test_method.empty()
                                      ? std::string("ASTM D3512")
                                      : specimen.test_method;
                              std::shared_ptr<const GradeModels> models;
                              try {
                                models = shared->Models(options);
                              } catch (const Error& e) {
                                throw Error(e.kind(), std::string(e.what()) + " (the pair is kept in " +
                                                          step->session_dir + "; nothing was graded)");
                              }
                              GradeJobInput input;
                              input.left_path = step->left;
                              input.right_path = step->right;
                              input.calibration_path = step->calib;
                              input.calibration = ReadCalibration(step->calib);
                              input.out_dir = (fs::path(step->session_dir) / "result").string();
                              input.db_path = db_path;
                              input.specimen = specimen;
                              input.captured_utc = step->captured_utc;
                              input.sidecar_json = step->sidecar_json;
                              input.pair_complete = step->complete;
                              auto job = std::make_shared<GradeJob>(std::move(input), options, models);
                              JobSpec grade;
                              grade.name = grade_name;
                              grade.priority = JobPriority::kAnalysis;
                              grade.stages = job->Stages();
                              // Every stage holds the job (its state lives there) until the queue drops the spec.
                              for (JobStage& stage : grade.stages) {
                                stage.run = [job, run = std::move(stage.run)](JobContext& ctx) { run(ctx); };
                              }
                              JobStage& last = grade.stages.back();
                              last.run = [job, run = std::move(last.run)](JobContext& ctx) {
                                run(ctx);
                                const GradeJobInput& in = job->input();
                                ctx.result() = GradeOutcome{in.specimen.code, in.out_dir, in.db_path,
                                                            job->output().measurement_id};
                              };
                              queue->Submit(std::move(grade));
                            }});
  const JobId id = queue_.Submit(std::move(capture));
  FQA_LOG_INFO << "specimen " << specimen.code << ": capture queued into " << session_dir;
  return id;
}

void CaptureSession::onJobChanged(const JobSnapshot& snapshot) {
  if (!IsFinished(snapshot.state)) return;
  for (auto it = in_progress_.begin(); it != in_progress_.end(); ++it) {
    const std::string code = it->first;
    const QString qcode = QString::fromStdString(code);
    const bool is_capture = snapshot.name == it->second.capture;
    const bool is_grade = snapshot.name == it->second.grade;
    if (!is_capture && !is_grade) continue;
    if (snapshot.state != JobState::kDone) {
      in_progress_.erase(it);
      const QString why = snapshot.state == JobState::kCancelled ? tr("cancelled") : QString::fromStdString(snapshot.error);
      emit gradeFailed(qcode, is_capture ? tr("Capture failed: %1").arg(why) : tr("Grading failed: %1").arg(why));
      return;
    }
    if (is_capture) {
      emit captureSaved(qcode);
      return;
    }
    in_progress_.erase(it);
    QString db = QString::fromStdString(dbPath());
    if (snapshot.result) {
      if (const auto* outcome = std::any_cast<GradeOutcome>(snapshot.result.get())) {
        db = QString::fromStdString(outcome->db_path);
      }
    }
    emit gradeFinished(qcode, db);
    return;
  }
}

}  // namespace fabricqa::ui
