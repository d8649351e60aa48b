#include "ui/jobs/job_event_bridge.h"

#include <utility>

namespace fabricqa::ui {
namespace {

// Queued, then running, then one of the final states; a job only moves forward.
int StateRank(JobState state) {
  if (state == JobState::kQueued) return 0;
  if (state == JobState::kRunning) return 1;
  return 2;
}

}  // namespace

JobEventBridge::JobEventBridge(JobQueue& queue, QObject* parent) : QObject(parent), queue_(queue) {
  qRegisterMetaType<fabricqa::JobSnapshot>();
  listener_ = queue_.AddListener([this](const JobSnapshot& snapshot) { receive(snapshot); });
}

JobEventBridge::~JobEventBridge() {
  // The queue calls listeners under its listener lock, so once RemoveListener returns no worker
  // is inside receive(); a delivery already posted dies with this object.
  queue_.RemoveListener(listener_);
}

void JobEventBridge::receive(const JobSnapshot& snapshot) {
  received_.fetch_add(1, std::memory_order_relaxed);
  bool post = false;
  {
    std::lock_guard lock(mutex_);
    auto [it, inserted] = pending_.try_emplace(snapshot.id, snapshot);
    if (!inserted) {
      if (StateRank(snapshot.state) < StateRank(it->second.state)) return;
      it->second = snapshot;
    }
    if (!delivery_posted_) {
      delivery_posted_ = true;
      post = true;
    }
  }
  if (post) QMetaObject::invokeMethod(this, &JobEventBridge::deliverPending, Qt::QueuedConnection);
}

void JobEventBridge::deliverPending() {
  std::map<JobId, JobSnapshot> batch;
  {
    std::lock_guard lock(mutex_);
    batch.swap(pending_);
    delivery_posted_ = false;
  }
  for (const auto& [id, snapshot] : batch) {
    const int rank = StateRank(snapshot.state);
    auto [it, inserted] = delivered_rank_.try_emplace(id, rank);
    if (!inserted) {
      if (rank < it->second) continue;
      it->second = rank;
    }
    ++delivered_;
    emit jobChanged(snapshot);
  }
}

}  // namespace fabricqa::ui
