#pragma once
// Capture & Grade, headless: one synchronized pair from the rig into the session folder (files
// and sidecar on disk first), then the grade job on it. The GUI runs the same two steps as a
// camera job followed by an analysis job.
#include <memory>
#include <string>

#include <chrono>

#include "core/calib/calibration_check.h"
#include "core/calib/stereo_calibration.h"
#include "core/camera/stereo_rig.h"
#include "core/pipeline/grade_job.h"

namespace fabricqa {

struct CaptureAndGradeRequest {
  std::string session_dir;          // the pair's files go here
  StereoCalibration calibration;    // the rig's active calibration
  std::string calibration_path;
  GradeJobInput grade;              // out_dir, db_path, specimen, report paths (pair paths are filled in)
};

struct CaptureAndGradeResult {
  PairCaptureResult capture;
  std::unique_ptr<GradeJob> job;  // holds the output
};

// Throws Error(kDevice) when the pair is incomplete (the kept image stays on disk and is named
// in the message), and whatever the grade job throws.
CaptureAndGradeResult CaptureAndGrade(StereoRig& rig, CaptureAndGradeRequest request, const GradeOptions& options,
                                      std::shared_ptr<const GradeModels> models, const StageProgress& progress = {},
                                      const CancellationToken* cancel = nullptr);

class SimulatedRig;

// The rig as the calibration check sees it: the assigned sides' serials; for the simulated rig
// also its capture size (a real camera's is known only after a capture).
RigIdentityForCalibration RigIdentity(const StereoRig& rig, const SimulatedRig* simulated);

// The simulated rig's exact calibration as a record: id "simulated-rig-<width>" (one per capture
// resolution, so stored records never disagree), source "simulated rig (exact)", dated now.
StereoCalibration SimulatedExactCalibration(const SimulatedRig& simulated);

// The calibration a capture on `rig` uses (calibration_check.h): the file `explicit_path` when
// given (CLI --calib; its age and serials are checked as warnings), else the active record of
// `calibrations_dir` that belongs to these cameras, else on the simulated rig its exact one.
// Never throws for a missing or unusable calibration: the check's refusal says why.
CaptureCalibration ChooseRigCalibration(const StereoRig& rig, const SimulatedRig* simulated,
                                        const std::string& calibrations_dir, const std::string& explicit_path,
                                        const CalibrationCheckOptions& options,
                                        std::chrono::system_clock::time_point now = std::chrono::system_clock::now());

// The sidecar's JSON, for the results store.
std::string ReadSidecar(const PairCaptureResult& capture);

}  // namespace fabricqa
