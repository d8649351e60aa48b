#pragma once
// Carries job events from the queue's worker threads to the GUI thread. The core listener only
// copies the snapshot into a per-job mailbox and, when no delivery is pending, posts one queued
// call; the GUI thread then emits the newest snapshot of every job that changed. A flood of
// progress reports therefore costs the GUI one update per job per event-loop turn, and a job's
// final state is never lost: a snapshot that is older than what the job's mailbox holds or what
// the GUI already got (a later state, say the queue's kQueued event published by the submitting
// thread after a fast worker already reported the job finished) is dropped, so a job never
// moves backwards from finished to queued or running. Nothing here blocks a worker on the GUI
// thread.
#include <QObject>

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>

#include "core/jobs/job_queue.h"
#include "ui/jobs/job_snapshot_metatype.h"

namespace fabricqa::ui {

class JobEventBridge : public QObject {
  Q_OBJECT

 public:
  // Create on the GUI thread; `queue` must outlive the bridge.
  explicit JobEventBridge(JobQueue& queue, QObject* parent = nullptr);
  ~JobEventBridge() override;

  JobQueue& queue() const { return queue_; }
  // Snapshots the queue published vs. snapshots emitted on the GUI thread (the difference is what
  // coalescing saved).
  std::uint64_t receivedCount() const { return received_.load(); }
  std::uint64_t deliveredCount() const { return delivered_; }

  // What the queue listener calls, on any thread; public so tests can replay event orders the
  // scheduler only produces now and then.
  void receive(const JobSnapshot& snapshot);

 signals:
  void jobChanged(const fabricqa::JobSnapshot& snapshot);

 private:
  void deliverPending();  // GUI thread

  JobQueue& queue_;
  JobQueue::ListenerId listener_ = 0;
  std::mutex mutex_;
  std::map<JobId, JobSnapshot> pending_;  // guarded by mutex_
  bool delivery_posted_ = false;          // guarded by mutex_
  std::atomic<std::uint64_t> received_{0};
  std::uint64_t delivered_ = 0;
  std::map<JobId, int> delivered_rank_;  // GUI thread: how far each job has got
};

}  // namespace fabricqa::ui
