#pragma once
// Subscribes to the shared log (the one the log file gets) and hands its records to the GUI
// thread. The sink runs inside the logger's lock on whatever thread logged, so it only copies the
// record into a mailbox and posts one queued delivery; it never logs, never blocks on the GUI and
// never touches widgets. A runaway producer cannot grow the mailbox without bound: past
// kMaxPending records the oldest are dropped and the GUI is told how many.
#include <QObject>

#include <deque>
#include <mutex>

#include "core/common/log.h"

Q_DECLARE_METATYPE(fabricqa::LogRecord)

namespace fabricqa::ui {

class LogSinkBridge : public QObject {
  Q_OBJECT

 public:
  explicit LogSinkBridge(QObject* parent = nullptr);
  ~LogSinkBridge() override;

  static constexpr std::size_t kMaxPending = 20000;

 signals:
  void recordArrived(const fabricqa::LogRecord& record);
  void recordsDropped(int count);

 private:
  void onRecord(const LogRecord& record);  // any thread, inside the logger's lock
  void deliverPending();                   // GUI thread

  LogSinkId sink_ = 0;
  std::mutex mutex_;
  std::deque<LogRecord> pending_;  // guarded by mutex_
  int dropped_ = 0;                // guarded by mutex_
  bool delivery_posted_ = false;   // guarded by mutex_
};

}  // namespace fabricqa::ui
