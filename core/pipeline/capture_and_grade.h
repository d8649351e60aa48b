#pragma once
// Capture & Grade, headless: one synchronized pair from the rig into the session folder (files
// and sidecar on disk first), then the grade job on it. The GUI runs the same two steps as a
// camera job followed by an analysis job.
#include <memory>
#include <string>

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

// The sidecar's JSON, for the results store.
std::string ReadSidecar(const PairCaptureResult& capture);

}  // namespace fabricqa
