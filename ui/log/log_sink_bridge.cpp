#include "ui/log/log_sink_bridge.h"

namespace fabricqa::ui {

LogSinkBridge::LogSinkBridge(QObject* parent) : QObject(parent) {
  qRegisterMetaType<fabricqa::LogRecord>();
  sink_ = AddLogSink([this](const LogRecord& record) { onRecord(record); });
}

LogSinkBridge::~LogSinkBridge() {
  // Sinks run under the logger's lock, so after RemoveLogSink no thread is inside onRecord.
  RemoveLogSink(sink_);
}

void LogSinkBridge::onRecord(const LogRecord& record) {
  bool post = false;
  {
    std::lock_guard lock(mutex_);
    pending_.push_back(record);
    if (pending_.size() > kMaxPending) {
      pending_.pop_front();
      ++dropped_;
    }
    if (!delivery_posted_) {
      delivery_posted_ = true;
      post = true;
    }
  }
  if (post) QMetaObject::invokeMethod(this, &LogSinkBridge::deliverPending, Qt::QueuedConnection);
}

void LogSinkBridge::deliverPending() {
  std::deque<LogRecord> batch;
  int dropped = 0;
  {
    std::lock_guard lock(mutex_);
    batch.swap(pending_);
    dropped = dropped_;
    dropped_ = 0;
    delivery_posted_ = false;
  }
  if (dropped > 0) emit recordsDropped(dropped);
  for (const auto& record : batch) emit recordArrived(record);
}

}  // namespace fabricqa::ui
