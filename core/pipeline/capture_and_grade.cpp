#include "core/pipeline/capture_and_grade.h"

#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {

std::string ReadSidecar(const PairCaptureResult& capture) {
  if (capture.sidecar_path.empty() || !std::filesystem::exists(capture.sidecar_path)) return {};
  return ReadFileBytes(capture.sidecar_path);
}

CaptureAndGradeResult CaptureAndGrade(StereoRig& rig, CaptureAndGradeRequest request, const GradeOptions& options,
                                      std::shared_ptr<const GradeModels> models, const StageProgress& progress,
                                      const CancellationToken* cancel) {
  CaptureAndGradeResult result;
  if (progress) progress(0.0, "capture");
  PairCaptureRequest capture;
  capture.session_dir = request.session_dir;
  capture.calibration_id = request.calibration.meta.id;
  result.capture = rig.CapturePair(capture);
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
