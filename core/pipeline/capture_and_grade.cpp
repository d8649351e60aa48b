#include "core/pipeline/capture_and_grade.h"

#include <filesystem>
#include <future>

#include "core/common/atomic_file.h"
#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/pipeline/simulated_rig.h"

namespace fabricqa {

std::string ReadSidecar(const PairCaptureResult& capture) {
  if (capture.sidecar_path.empty() || !std::filesystem::exists(capture.sidecar_path)) return {};
  return ReadFileBytes(capture.sidecar_path);
}

RigIdentityForCalibration RigIdentity(const StereoRig& rig, const SimulatedRig* simulated) {
  RigIdentityForCalibration id;
  id.left_serial = rig.left().Identity().serial;
  id.right_serial = rig.right().Identity().serial;
  id.simulated = simulated != nullptr;
  if (simulated) id.image_size = simulated->Calibration().image_size;
  return id;
}

StereoCalibration SimulatedExactCalibration(const SimulatedRig& simulated) {
  StereoCalibration c = simulated.Calibration();
  c.meta.id = "simulated-rig-" + std::to_string(c.image_size.width);
  c.meta.source = "simulated rig (exact)";
  c.meta.created_utc = UtcNowIso8601();
  return c;
}

CaptureCalibration ChooseRigCalibration(const StereoRig& rig, const SimulatedRig* simulated,
                                        const std::string& calibrations_dir, const std::string& explicit_path,
                                        const CalibrationCheckOptions& options,
                                        std::chrono::system_clock::time_point now) {
  const RigIdentityForCalibration identity = RigIdentity(rig, simulated);
  if (explicit_path.empty()) {
    std::optional<StereoCalibration> exact;
    if (simulated) exact = SimulatedExactCalibration(*simulated);
    return ChooseCaptureCalibration(calibrations_dir, identity, exact, now, options);
  }
  options.Check();
  CaptureCalibration out;
  out.calibration = ReadCalibration(explicit_path);  // a named file that does not read is the user's error
  out.calibration.Validate(explicit_path);
  out.path = explicit_path;
  out.check = CheckCaptureCalibration(out.calibration, "", identity, now, options, /*explicit_calibration=*/true);
  if (!out.check.refused() && !identity.image_size.empty() && identity.image_size != out.calibration.image_size) {
    out.calibration = out.calibration.ForImageSize(identity.image_size);
  }
  return out;
}

CaptureAndGradeResult CaptureAndGrade(StereoRig& rig, CaptureAndGradeRequest request, const GradeOptions& options,
                                      std::shared_ptr<const GradeModels> models, const StageProgress& progress,
                                      const CancellationToken* cancel) {
  CaptureAndGradeResult result;
  if (progress) progress(0.0, "capture");
  // The rectification maps depend on the calibration only: made while the cameras deliver and
  // the files are written (~0.2 s CPU at full resolution, cached for the grade job's rectify).
  std::future<void> prepared = std::async(std::launch::async, [&calibration = request.calibration, &options] {
    PrepareRectification(calibration, options.reconstruct);
  });
  PairCaptureRequest capture;
  capture.session_dir = request.session_dir;
  capture.calibration_id = request.calibration.meta.id;
  result.capture = rig.CapturePair(capture);
  prepared.get();
  if (!result.capture.complete) ThrowDevice(result.capture.message);

  GradeJobInput input = std::move(request.grade);
  input.left_path = result.capture.left.path;
  input.right_path = result.capture.right.path;
  input.calibration = request.calibration;
  input.calibration_path = request.calibration_path;
  input.captured_utc = result.capture.left.trigger_time;
  input.sidecar_json = ReadSidecar(result.capture);
  input.pair_complete = result.capture.complete;
  if (input.out_dir.empty()) {
    input.out_dir = (std::filesystem::path(request.session_dir) / (result.capture.pair_name + "_result")).string();
  }
  result.job = std::make_unique<GradeJob>(std::move(input), options, std::move(models));
  result.job->RunAll(
      [&](double f, const std::string& stage) {
        if (progress) progress(0.1 + 0.9 * f, stage);
      },
      cancel);
  return result;
}

}  // namespace fabricqa
