#pragma once
// Schedules jobs on bounded worker pools: one pool for camera work and one for analysis, so that
// a long reconstruction never delays a capture. Any exception a stage throws ends that job as
// failed with the exception's message; nothing a job does can take the process down.
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/jobs/job.h"

namespace fabricqa {

struct JobQueueOptions {
  int analysis_workers = DefaultAnalysisWorkers();  // cores - 1, at least 1
  int camera_workers = 2;                            // one per camera of a stereo rig
  int history_limit = 2000;                          // finished jobs kept for the history view
  int progress_interval_ms = 40;                     // listeners get at most this rate per job

  static int DefaultAnalysisWorkers();
  void Check() const;
};

class JobQueue {
 public:
  using Listener = std::function<void(const JobSnapshot&)>;
  using ListenerId = int;

  explicit JobQueue(JobQueueOptions options = {});
  ~JobQueue();  // Shutdown(): cancels what runs, drops what waits, joins the workers
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  JobId Submit(JobSpec spec);
  // Cooperative: a running job stops at its next progress report or cancellation check; a queued
  // job ends cancelled without running. Returns false if the job is unknown or already finished.
  bool Cancel(JobId id);
  void CancelAll();

  std::optional<JobSnapshot> Snapshot(JobId id) const;
  std::vector<JobSnapshot> Jobs() const;  // unfinished and finished (newest last)
  // Blocks until the job has finished and every listener has had its final snapshot.
  JobSnapshot Wait(JobId id);
  void WaitAll();

  // Listeners run on the worker threads (or the submitting thread for kQueued) with the job's
  // new snapshot; they must be quick and must not call back into the queue's waiting functions.
  ListenerId AddListener(Listener listener);
  void RemoveListener(ListenerId id);

  void Shutdown();
  const JobQueueOptions& options() const { return options_; }

 private:
  struct Entry;
  void WorkerLoop(bool camera_pool);
  void RunJob(const std::shared_ptr<Entry>& entry);
  void Publish(const JobSnapshot& snapshot);
  void Finish(const std::shared_ptr<Entry>& entry, JobState state, const std::string& error,
              ErrorKind kind);
  void TrimHistoryLocked();

  JobQueueOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable work_available_;
  std::condition_variable job_finished_;
  std::deque<std::shared_ptr<Entry>> camera_waiting_;
  std::deque<std::shared_ptr<Entry>> analysis_waiting_;
  std::map<JobId, std::shared_ptr<Entry>> jobs_;
  std::deque<JobId> finished_order_;
  JobId next_id_ = 1;
  bool stopping_ = false;
  std::vector<std::thread> workers_;

  std::mutex listeners_mutex_;
  std::map<ListenerId, Listener> listeners_;
  ListenerId next_listener_ = 1;
};

}  // namespace fabricqa
