#pragma once
// What a job is: a named sequence of stages. Stages are plain functions; the queue only schedules
// them. A stage reports typed progress and checks for cancellation through its JobContext.
#include <any>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/error.h"

namespace fabricqa {

using JobId = std::uint64_t;

// Camera work (live view, capture) runs on its own workers so analysis can never starve it.
enum class JobPriority { kCamera = 0, kInteractive = 1, kAnalysis = 2 };
enum class JobState { kQueued, kRunning, kDone, kCancelled, kFailed };

const char* JobStateName(JobState state);
bool IsFinished(JobState state);

// Thrown by JobContext when the job was cancelled; the queue turns it into JobState::kCancelled.
class JobCancelled : public Error {
 public:
  JobCancelled() : Error(ErrorKind::kCancelled, "cancelled by the user") {}
};

class CancellationToken {
 public:
  void Cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

// The typed progress every stage reports.
struct JobProgress {
  int stage_index = 0;
  int stage_count = 0;
  std::string stage_label;
  double stage_fraction = 0.0;  // 0..1 within the stage
  double fraction = 0.0;        // 0..1 over the whole job (stages weighted)
  std::string message;
};

class JobContext {
 public:
  using ProgressFn = std::function<void(double stage_fraction, const std::string& message)>;
  JobContext(std::shared_ptr<CancellationToken> token, ProgressFn progress, std::any* result)
      : token_(std::move(token)), progress_(std::move(progress)), result_(result) {}

  // Reports progress within the current stage (clamped to 0..1) and throws JobCancelled if the
  // job was cancelled: every progress report is also a cancellation point.
  void Progress(double stage_fraction, const std::string& message = {});
  bool cancelled() const { return token_ && token_->cancelled(); }
  void ThrowIfCancelled() const {
    if (cancelled()) throw JobCancelled();
  }
  const std::shared_ptr<CancellationToken>& token() const { return token_; }
  // The job's result, shared by its stages (a later stage reads what an earlier one stored).
  std::any& result() { return *result_; }

 private:
  std::shared_ptr<CancellationToken> token_;
  ProgressFn progress_;
  std::any* result_;
};

struct JobStage {
  std::string label;
  double weight = 1.0;  // share of the job's overall progress
  std::function<void(JobContext&)> run;
};

struct JobSpec {
  std::string name;
  JobPriority priority = JobPriority::kAnalysis;
  std::vector<JobStage> stages;
};

struct StageTiming {
  std::string label;
  double duration_ms = 0.0;
};

// An immutable picture of a job at one moment: what listeners and the GUI receive.
struct JobSnapshot {
  JobId id = 0;
  std::string name;
  JobPriority priority = JobPriority::kAnalysis;
  JobState state = JobState::kQueued;
  JobProgress progress;
  std::string error;  // the failure's message
  ErrorKind error_kind = ErrorKind::kInternal;
  std::chrono::system_clock::time_point queued_at, started_at, finished_at;
  std::vector<StageTiming> stage_timings;
  std::shared_ptr<const std::any> result;  // set when state == kDone

  double elapsed_ms() const;
};

}  // namespace fabricqa
