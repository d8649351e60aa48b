#include "ui/jobs/job_event_bridge.h"

#include <utility>

namespace fabricqa::ui {

JobEventBridge::JobEventBridge(JobQueue& queue, QObject* parent) : QObject(parent), queue_(queue) {
  qRegisterMetaType<fabricqa::JobSnapshot>();
  listener_ = queue_.AddListener([this](const JobSnapshot& snapshot) { onQueueEvent(snapshot); });
}

JobEventBridge::~JobEventBridge() {
  // The queue calls listeners under its listener lock, so once RemoveListener returns no worker
  // is inside onQueueEvent; a delivery already posted dies with this object.
  queue_.RemoveListener(listener_);
}

void JobEventBridge::onQueueEvent(const JobSnapshot& snapshot) {
  received_.fetch_add(1, std::memory_order_relaxed);
  bool post = false;
  {
    std::lock_guard lock(mutex_);
    pending_[snapshot.id] = snapshot;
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
    ++delivered_;
    emit jobChanged(snapshot);
  }
}

}  // namespace fabricqa::ui
