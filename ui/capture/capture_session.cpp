#include "ui/capture/capture_session.h"

#include <algorithm>
#include <filesystem>

#include "core/calib/calibration_store.h"
#include "core/calib/stereo_calibration.h"
#include "core/camera/gphoto_backend.h"
#include "core/camera/rig_assignment.h"
#include "core/camera/stereo_rig.h"
#include "core/common/atomic_file.h"
#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/paths.h"
#include "core/grade/model_registry.h"
#include "core/pipeline/capture_and_grade.h"
#include "core/pipeline/grade_job.h"
#include "core/pipeline/simulated_rig.h"
#include "core/store/results_store.h"
#include "ui/capture/off_gui.h"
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
  StereoCalibration calibration;  // chosen when the capture was queued
  bool write_calib = false;       // the simulated rig's exact calibration: written beside the pair
  bool complete = false;
};

}  // namespace

struct CaptureSession::ActiveRig {
  std::shared_ptr<SimulatedRig> sim;  // null for a tethered or folder rig
  std::shared_ptr<StereoRig> rig;
};

struct CaptureSession::Shared {
  // GUI thread only; a capture job holds the rig it was queued on instead.
  std::shared_ptr<ActiveRig> active;
  std::shared_ptr<ActiveRig> simulated;  // kept while another rig is active: the fallback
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
  auto simulated = std::make_shared<ActiveRig>();
  simulated->sim = std::make_shared<SimulatedRig>(sim);
  simulated->rig = std::make_shared<StereoRig>(simulated->sim->left_device(), simulated->sim->right_device(),
                                               options_.rig_assignment_path);
  shared_->simulated = simulated;
  shared_->active = simulated;
  connect(&events, &JobEventBridge::jobChanged, this, &CaptureSession::onJobChanged);
}

CaptureSession::~CaptureSession() = default;

bool CaptureSession::simulated() const { return shared_->active->sim != nullptr; }
StereoRig& CaptureSession::rig() const { return *shared_->active->rig; }
std::shared_ptr<SimulatedRig> CaptureSession::simulatedRig() const { return shared_->active->sim; }

namespace {

QString Camera(const CameraDevice& device) { return QString::fromStdString(device.Identity().Describe()); }

}  // namespace

QString CaptureSession::rigDescription() const {
  const StereoRig& active = rig();
  if (simulated()) return tr("Simulated rig (renders simulated specimens; not a real measurement)");
  if (choice_.kind == RigKind::kFolder) {
    return tr("Folder replay: %1 (left %2, right %3)")
        .arg(QString::fromStdString(choice_.folder), Camera(active.left()), Camera(active.right()));
  }
  return tr("Tethered cameras: left %1, right %2").arg(Camera(active.left()), Camera(active.right()));
}

QString CaptureSession::captureBlocksRigChange() const {
  if (switching_) return tr("The rig is being set up; wait a moment.");
  if (captures_pending_ > 0) {
    return tr("%n capture(s) are queued or running on this rig; change the rig when they are saved.", nullptr,
              captures_pending_);
  }
  return {};
}

QString CaptureSession::selectRig(const RigChoice& choice) {
  const QString blocked = captureBlocksRigChange();
  if (!blocked.isEmpty()) return blocked;
  if (choice.kind == RigKind::kFolder && choice.folder.empty()) return tr("Choose the folder to replay first.");
  switching_ = true;
  // Real cameras are closed before anything probes them again (a rescan opens the same USB
  // devices); the simulated rig stays ready as the fallback.
  std::shared_ptr<ActiveRig> old = shared_->active->sim ? nullptr : shared_->active;
  RunOffGui(
      this,
      [old, choice, api = options_.gphoto_api, path = options_.rig_assignment_path] {
        if (old) {
          old->rig->left().Close();
          old->rig->right().Close();
        }
        if (choice.kind == RigKind::kSimulated) {
          RigOpening none;
          none.outcome = RigOpening::Outcome::kOpened;
          return none;
        }
        return OpenChosenRig(choice, api, path);
      },
      [this, choice](std::optional<RigOpening> opening, const QString& error) {
        if (!opening) {
          opening.emplace();
          opening->error = error.toStdString();
        }
        installRig(choice, std::move(*opening));
      });
  return {};
}

void CaptureSession::installRig(const RigChoice& choice, RigOpening opening) {
  switching_ = false;
  choice_ = choice;
  rig_problem_.clear();
  using Outcome = RigOpening::Outcome;
  if (opening.rig) {
    auto active = std::make_shared<ActiveRig>();
    active->rig = std::move(opening.rig);
    shared_->active = active;
  } else {
    shared_->active = shared_->simulated;
    const QString why = QString::fromStdString(opening.error);
    QString found;
    for (const ProbedCamera& camera : opening.cameras) {
      if (camera.error.empty()) found = QString::fromStdString(camera.identity.Describe());
    }
    switch (choice.kind == RigKind::kSimulated ? Outcome::kOpened : opening.outcome) {
      case Outcome::kOpened: break;
      case Outcome::kNoCamera:
        // The camera layer's sentence starts with the same news; keep only its advice.
        rig_problem_ = tr("No tethered camera detected: %1")
                           .arg(QString::fromStdString(GphotoBackend::NoCameraMessage())
                                    .remove(QStringLiteral("no camera detected by libgphoto2: ")));
        break;
      case Outcome::kOneCamera:
        rig_problem_ = tr("Only one camera detected: %1. The stereo rig needs a second camera: connect and switch "
                          "on the second one, then Rescan.")
                           .arg(found);
        break;
      case Outcome::kCameraUnusable:
        rig_problem_ = tr("A camera was detected but cannot be used: %1. Then Rescan.").arg(why);
        break;
      case Outcome::kFailed:
        rig_problem_ = choice.kind == RigKind::kFolder
                           ? tr("The folder %1 cannot be replayed: %2").arg(QString::fromStdString(choice.folder), why)
                           : tr("The tethered cameras cannot be used: %1").arg(why);
        break;
    }
    if (!rig_problem_.isEmpty()) {
      // The camera layer's messages end without a full stop.
      if (!rig_problem_.endsWith(QLatin1Char('.'))) rig_problem_ += QLatin1Char('.');
      rig_problem_ += QLatin1Char(' ') + tr("Using the simulated rig until then.");
    }
  }
  if (rig_problem_.isEmpty()) {
    FQA_LOG_INFO << "rig: " << rigDescription().toStdString();
  } else {
    FQA_LOG_WARNING << "rig '" << choice.DeviceName() << "': " << rig_problem_.toStdString();
  }
  emit rigChanged();
}

QString CaptureSession::swapSides() {
  if (simulated()) return tr("The simulated rig's sides are fixed; swapping is for tethered cameras and folders.");
  const QString blocked = captureBlocksRigChange();
  if (!blocked.isEmpty()) return blocked;
  try {
    rig().Swap();
  } catch (const Error& e) {
    return QString::fromUtf8(e.what());
  }
  FQA_LOG_INFO << "rig sides swapped: left " << rig().left().Identity().Describe() << ", right "
               << rig().right().Identity().Describe() << " (remembered in " << rig().assignment_path() << ")";
  emit rigChanged();
  return {};
}

std::string CaptureSession::calibrationsDir() const {
  return options_.calibrations_dir.empty() ? DefaultCalibrationsDir() : options_.calibrations_dir;
}

void CaptureSession::setCalibrationCheck(const CalibrationCheckOptions& options) {
  options.Check();
  options_.calibration_check = options;
}

CaptureCalibration CaptureSession::captureCalibration() const {
  return ChooseRigCalibration(rig(), simulatedRig().get(), calibrationsDir(), "",
                              options_.calibration_check);
}

CaptureCalibration CaptureSession::calibrationToCapture(const std::string& code) const {
  CaptureCalibration chosen = captureCalibration();
  if (chosen.check.refused()) {
    FQA_LOG_WARNING << "specimen " << code << ": capture refused: " << chosen.check.refusal;
    ThrowBadInput(chosen.check.refusal);
  }
  if (!chosen.check.note.empty()) FQA_LOG_INFO << "specimen " << code << ": " << chosen.check.note;
  for (const std::string& warning : chosen.check.warnings) {
    FQA_LOG_WARNING << "specimen " << code << ": calibration warning: " << warning;
  }
  FQA_LOG_INFO << "specimen " << code << ": calibration " << chosen.calibration.meta.id
               << (chosen.path.empty() ? std::string() : " (" + chosen.path + ")");
  return chosen;
}

std::string CaptureSession::dbPath() const {
  return options_.db_path.empty() ? ResultsStore::DefaultPath() : options_.db_path;
}

QString RegradeJobName(const std::string& code) {
  return CaptureSession::tr("Re-grade %1").arg(QString::fromStdString(code));
}

namespace {

// The grade job of a pair already on disk, as the queue runs it: GradeJob's stages, the job
// held by every stage, the outcome in the snapshot's result.
void SubmitGradeJob(JobQueue& queue, std::shared_ptr<GradeJob> job, const std::string& name) {
  JobSpec grade;
  grade.name = name;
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
    ctx.result() = GradeOutcome{in.specimen.code, in.out_dir, in.db_path, job->output().measurement_id};
  };
  queue.Submit(std::move(grade));
}

GradeOptions OptionsFor(const SpecimenRecord& specimen) {
  GradeOptions options;
  options.pilling_standard = specimen.test_method == "AATCC TM124" || specimen.test_method.empty()
                                 ? std::string("ASTM D3512")
                                 : specimen.test_method;
  return options;
}

}  // namespace

QString CaptureSession::checkSpecimenCode(const std::string& code) const {
  if (code.empty()) return tr("Enter or scan a specimen ID first.");
  if (!options_.read_only_reason.empty()) {
    return tr("Captures are disabled: %1").arg(QString::fromStdString(options_.read_only_reason));
  }
  if (busy(code)) {
    return tr("Specimen ID \"%1\" is being captured or graded right now; use a new ID.")
        .arg(QString::fromStdString(code));
  }
  const std::string db = dbPath();
  std::error_code ec;
  if (!fs::exists(db, ec)) return {};
  try {
    auto store = ResultsStore::Open(db, SqliteDb::Mode::kReadOnly);
    if (store->FindSpecimen(code)) {
      return tr("Specimen ID \"%1\" is already used in %2; every specimen needs its own ID. Scan or type a new "
                "ID, or re-grade the stored capture of \"%1\" with the current model.")
          .arg(QString::fromStdString(code), QString::fromStdString(db));
    }
  } catch (const Error& e) {
    return tr("The results database cannot be read: %1").arg(QString::fromUtf8(e.what()));
  }
  return {};
}

bool CaptureSession::specimenStored(const std::string& code) const { return latestCapture(code) > 0; }

std::int64_t CaptureSession::latestCapture(const std::string& code) const {
  std::error_code ec;
  if (code.empty() || !fs::exists(dbPath(), ec)) return 0;
  try {
    auto store = ResultsStore::Open(dbPath(), SqliteDb::Mode::kReadOnly);
    ResultQuery query;
    query.specimen_code = code;
    const auto rows = store->Query(query);
    return rows.empty() ? 0 : rows.back().capture.id;
  } catch (const Error&) {
    return 0;
  }
}

bool CaptureSession::busy(const std::string& code) const {
  for (const auto& [key, names] : in_progress_) {
    if (names.code == code) return true;
  }
  return false;
}

QString CaptureSession::startTest(const std::string& test_code, const std::string& test_method) {
  if (test_code.empty()) return tr("Enter a test ID first.");
  if (!options_.read_only_reason.empty()) {
    return tr("Tests cannot be started: %1").arg(QString::fromStdString(options_.read_only_reason));
  }
  try {
    auto store = ResultsStore::Open(dbPath());
    if (store->GetTest(test_code)) {
      return tr("Test ID \"%1\" is already used; give the new test its own ID.").arg(QString::fromStdString(test_code));
    }
    store->AddTest({0, test_code, test_method, "", {}});
  } catch (const Error& e) {
    return QString::fromUtf8(e.what());
  }
  FQA_LOG_INFO << "test " << test_code << " (" << test_method << ") started";
  return {};
}

JobId CaptureSession::start(const SpecimenRecord& specimen, const std::optional<sim::SpecimenSpec>& simulated,
                            const CaptureTarget& target) {
  const QString problem = checkSpecimenCode(specimen.code);
  if (!problem.isEmpty()) ThrowBadInput(problem.toStdString());
  if (simulated) simulated->Check();
  if (switching_ && !this->simulated()) ThrowBadInput(tr("The rig is being set up; wait a moment.").toStdString());
  const CaptureCalibration calibration = calibrationToCapture(specimen.code);
  const JobNames names{CaptureJobName(specimen.code).toStdString(), GradeJobName(specimen.code).toStdString(),
                       specimen.code, ""};
  return submitCapture(specimen, simulated, target, "", specimen.code, names, calibration);
}

sim::SpecimenSpec CaptureSession::Replaced(const sim::SpecimenSpec& base, int index) {
  // Placing a specimen by hand never lands it twice the same way: a little tilt and drape, the
  // fabric itself (the seed) unchanged. The first repetition is the specimen as entered.
  static constexpr double kTiltDeg[] = {0, 0.6, -0.5, 0.3, -0.8, 0.9, -0.2};
  static constexpr double kDrapeMm[] = {0, 0.25, 0.1, 0.4, 0.15, 0.3, 0.05};
  constexpr int kPlacements = sizeof kTiltDeg / sizeof kTiltDeg[0];
  sim::SpecimenSpec spec = base;
  spec.tilt_deg = base.tilt_deg + kTiltDeg[index % kPlacements];
  spec.drape_mm = base.drape_mm + kDrapeMm[index % kPlacements];
  return spec;
}

std::string CaptureSession::startRepeatability(const SpecimenRecord& specimen,
                                               const std::optional<sim::SpecimenSpec>& simulated, int repetitions) {
  if (repetitions < 2) ThrowBadInput(tr("A repeatability study needs at least 2 repetitions.").toStdString());
  const QString problem = checkSpecimenCode(specimen.code);
  if (!problem.isEmpty()) ThrowBadInput(problem.toStdString());
  if (simulated) simulated->Check();
  if (switching_ && !this->simulated()) ThrowBadInput(tr("The rig is being set up; wait a moment.").toStdString());
  const CaptureCalibration calibration = calibrationToCapture(specimen.code);
  std::string stamp = UtcNowIso8601().substr(0, 19);
  stamp.erase(std::remove_if(stamp.begin(), stamp.end(), [](char c) { return c == '-' || c == ':'; }), stamp.end());
  const std::string study = "RS-" + specimen.code + "-" + stamp;
  studies_[study] = {repetitions, 0};
  for (int i = 0; i < repetitions; ++i) {
    const QString of = QStringLiteral(" (%1/%2)").arg(i + 1).arg(repetitions);
    const JobNames names{(CaptureJobName(specimen.code) + of).toStdString(),
                         (GradeJobName(specimen.code) + of).toStdString(), specimen.code, study};
    std::optional<sim::SpecimenSpec> placed;
    if (simulated) placed = Replaced(*simulated, i);
    submitCapture(specimen, placed, {}, study, specimen.code + "#" + std::to_string(i + 1), names, calibration);
  }
  FQA_LOG_INFO << "repeatability study " << study << ": " << repetitions << " captures of " << specimen.code << " queued";
  return study;
}

JobId CaptureSession::regrade(std::int64_t capture_id, const std::string& specimen_code) {
  if (!options_.read_only_reason.empty()) {
    ThrowBadInput(tr("Re-grading is disabled: %1").arg(QString::fromStdString(options_.read_only_reason)).toStdString());
  }
  if (busy(specimen_code)) {
    ThrowBadInput(tr("Specimen \"%1\" is being graded right now; wait until it is done.")
                      .arg(QString::fromStdString(specimen_code))
                      .toStdString());
  }
  const std::string key = "regrade:" + std::to_string(capture_id);
  const JobNames names{(tr("Prepare re-grade %1").arg(QString::fromStdString(specimen_code))).toStdString(),
                       RegradeJobName(specimen_code).toStdString(), specimen_code, ""};
  in_progress_[key] = names;
  JobSpec prepare;
  prepare.name = names.capture;
  prepare.priority = JobPriority::kAnalysis;
  const std::string db_path = dbPath();
  prepare.stages.push_back({"read and check the pair", 1, [queue = &queue_, shared = shared_, db_path, capture_id,
                                                           grade_name = names.grade](JobContext&) {
                              std::string stamp = UtcNowIso8601().substr(0, 19);
                              stamp.erase(std::remove_if(stamp.begin(), stamp.end(),
                                                         [](char c) { return c == '-' || c == ':'; }),
                                          stamp.end());
                              // Beside the old result, never over it.
                              auto store = ResultsStore::Open(db_path, SqliteDb::Mode::kReadOnly);
                              const auto capture = store->GetCapture(capture_id);
                              if (!capture) ThrowBadInput("capture " + std::to_string(capture_id) + " is gone");
                              store.reset();
                              const std::string out_dir =
                                  (fs::path(capture->left_path).parent_path() / ("regrade-" + stamp)).string();
                              GradeJobInput input = RegradeJobInput(db_path, capture_id, out_dir);
                              const GradeOptions options = OptionsFor(input.specimen);
                              auto job = std::make_shared<GradeJob>(std::move(input), options, shared->Models(options));
                              SubmitGradeJob(*queue, std::move(job), grade_name);
                            }});
  return queue_.Submit(std::move(prepare));
}

JobId CaptureSession::submitCapture(const SpecimenRecord& specimen, const std::optional<sim::SpecimenSpec>& simulated,
                                    const CaptureTarget& target, const std::string& study, const std::string& key,
                                    const JobNames& names, const CaptureCalibration& calibration) {
  const std::string captured_utc = UtcNowIso8601();
  const auto [date, time] = DateAndTime(captured_utc);
  const std::string sessions = options_.sessions_dir.empty() ? SessionsDir() : options_.sessions_dir;
  std::string folder = FolderSafe(specimen.code) + "-" + time;
  if (key != specimen.code) folder += "-" + FolderSafe(key.substr(key.find('#') + 1));
  const std::string session_dir = (fs::path(sessions) / date / folder).string();
  const std::string db_path = dbPath();
  in_progress_[key] = names;

  JobSpec capture;
  capture.name = names.capture;
  capture.priority = JobPriority::kCamera;
  // The stages share what the capture produced; the queue keeps the stage functions alive.
  auto step = std::make_shared<CaptureStep>();
  step->session_dir = session_dir;
  step->captured_utc = captured_utc;
  step->calibration = calibration.calibration;
  step->calib = calibration.path;
  step->write_calib = calibration.path.empty();
  // The rig the calibration was chosen for, even if the operator switches rigs meanwhile.
  capture.stages.push_back({"capture", 3, [shared = shared_, active = shared_->active, step, simulated,
                                           specimen](JobContext& ctx) {
                              std::lock_guard lock(shared->capture_mutex);
                              fs::create_directories(step->session_dir);
                              if (simulated && active->sim) active->sim->Place(*simulated);
                              ctx.Progress(0.1, "releasing both shutters");
                              PairCaptureRequest request{step->session_dir, "", step->calibration.meta.id};
                              const PairCaptureResult pair = active->rig->CapturePair(request);
                              if (!pair.complete) ThrowMeasurement(pair.message);
                              step->left = pair.left.path;
                              step->right = pair.right.path;
                              step->complete = pair.complete;
                              step->sidecar_json = ReadFileBytes(pair.sidecar_path);
                              if (step->write_calib) {
                                // The exact calibration of the simulated rig, next to the pair it belongs to.
                                step->calib = (fs::path(step->session_dir) / "calib.yaml").string();
                                WriteCalibration(step->calib, step->calibration);
                              }
                              FQA_LOG_INFO << "specimen " << specimen.code << ": pair saved in " << step->session_dir;
                            }});
  capture.stages.push_back({"queue grading", 0.2, [queue = &queue_, shared = shared_, step, specimen, db_path, target,
                                                    study, grade_name = names.grade](JobContext&) {
                              const GradeOptions options = OptionsFor(specimen);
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
                              input.calibration = step->calibration;
                              input.out_dir = (fs::path(step->session_dir) / "result").string();
                              input.db_path = db_path;
                              input.specimen = specimen;
                              input.captured_utc = step->captured_utc;
                              input.sidecar_json = step->sidecar_json;
                              input.pair_complete = step->complete;
                              input.test_code = target.test_code;
                              input.study = study;
                              SubmitGradeJob(*queue, std::make_shared<GradeJob>(std::move(input), options, models),
                                             grade_name);
                            }});
  const JobId id = queue_.Submit(std::move(capture));
  ++captures_pending_;
  FQA_LOG_INFO << "specimen " << specimen.code << ": capture queued into " << session_dir;
  return id;
}

void CaptureSession::studyEnded(const std::string& study, bool failed) {
  auto it = studies_.find(study);
  if (it == studies_.end()) return;
  if (failed) ++it->second.failed;
  if (--it->second.remaining > 0) return;
  const int failures = it->second.failed;
  studies_.erase(it);
  emit studyFinished(QString::fromStdString(study), QString::fromStdString(dbPath()), failures);
}

void CaptureSession::onJobChanged(const JobSnapshot& snapshot) {
  if (!IsFinished(snapshot.state)) return;
  for (auto it = in_progress_.begin(); it != in_progress_.end(); ++it) {
    const JobNames names = it->second;
    const QString qcode = QString::fromStdString(names.code);
    const bool is_capture = snapshot.name == names.capture;
    const bool is_grade = snapshot.name == names.grade;
    if (!is_capture && !is_grade) continue;
    if (is_capture && it->first.rfind("regrade:", 0) != 0) captures_pending_ = std::max(0, captures_pending_ - 1);
    if (snapshot.state != JobState::kDone) {
      in_progress_.erase(it);
      const QString why = snapshot.state == JobState::kCancelled ? tr("cancelled") : QString::fromStdString(snapshot.error);
      emit gradeFailed(qcode, is_capture ? tr("Capture failed: %1").arg(why) : tr("Grading failed: %1").arg(why));
      if (!names.study.empty()) studyEnded(names.study, true);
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
    if (!names.study.empty()) studyEnded(names.study, false);
    return;
  }
}

}  // namespace fabricqa::ui
