#include "core/jobs/job.h"

#include <algorithm>

namespace fabricqa {

const char* JobStateName(JobState state) {
  switch (state) {
    case JobState::kQueued: return "queued";
    case JobState::kRunning: return "running";
    case JobState::kDone: return "done";
    case JobState::kCancelled: return "cancelled";
    case JobState::kFailed: return "failed";
  }
  return "?";
}

bool IsFinished(JobState state) {
  return state == JobState::kDone || state == JobState::kCancelled || state == JobState::kFailed;
}

void JobContext::Progress(double stage_fraction, const std::string& message) {
  ThrowIfCancelled();
  if (progress_) progress_(std::clamp(stage_fraction, 0.0, 1.0), message);
}

double JobSnapshot::elapsed_ms() const {
  if (state == JobState::kQueued) return 0.0;
  const auto end = IsFinished(state) ? finished_at : std::chrono::system_clock::now();
  return std::chrono::duration<double, std::milli>(end - started_at).count();
}

}  // namespace fabricqa
