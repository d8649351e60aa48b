#pragma once
// Carries job events from the queue's worker threads to the GUI thread. The core listener only
// copies the snapshot into a per-job mailbox and, when no delivery is pending, posts one queued
// call; the GUI thread then emits the newest snapshot of every job that changed. A flood of
// progress reports therefore costs the GUI one update per job per event-loop turn, and a job's
// final state is never lost because it is always the last snapshot written to its mailbox.
// Nothing here blocks a worker on the GUI thread.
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

 signals:
  void jobChanged(const fabricqa::JobSnapshot& snapshot);

 private:
  void onQueueEvent(const JobSnapshot& snapshot);  // any thread
  void deliverPending();                           // GUI thread

  JobQueue& queue_;
  JobQueue::ListenerId listener_ = 0;
  std::mutex mutex_;
  std::map<JobId, JobSnapshot> pending_;  // guarded by mutex_
  bool delivery_posted_ = false;          // guarded by mutex_
  std::atomic<std::uint64_t> received_{0};
  std::uint64_t delivered_ = 0;
};

}  // namespace fabricqa::ui
