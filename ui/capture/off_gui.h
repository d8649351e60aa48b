#pragma once
// Runs a blocking camera call (reading or changing settings: the device marshals it to its own
// thread and waits) on a pool thread, and hands the outcome back to `receiver` on the GUI thread.
// The GUI never waits for a camera. If `receiver` is gone by then, the outcome is dropped.
#include <QCoreApplication>
#include <QMetaObject>
#include <QPointer>
#include <QString>
#include <QThreadPool>

#include <exception>
#include <memory>
#include <optional>
#include <utility>

namespace fabricqa::ui {

// `work` returns a value (copied to the GUI thread); `done(std::optional<R>, QString error)`
// runs on the GUI thread with the value, or nullopt and the error message.
template <typename Receiver, typename Work, typename Done>
void RunOffGui(Receiver* receiver, Work work, Done done) {
  using R = decltype(work());
  // Made on the GUI thread; dereferenced only there (inside the queued call).
  QPointer<Receiver> guard(receiver);
  QThreadPool::globalInstance()->start([guard, work = std::move(work), done = std::move(done)]() mutable {
    auto value = std::make_shared<std::optional<R>>();
    QString error;
    try {
      value->emplace(work());
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    // qApp outlives every window, so the call is queued safely even if the receiver is gone.
    QMetaObject::invokeMethod(
        QCoreApplication::instance(),
        [guard, done = std::move(done), value, error]() mutable {
          if (guard) done(std::move(*value), error);
        },
        Qt::QueuedConnection);
  });
}

}  // namespace fabricqa::ui
