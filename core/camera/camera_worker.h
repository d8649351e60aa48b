#pragma once
// The one thread that talks to one camera. Other threads hand it commands and wait for their
// result; between commands it runs an idle step (the live-view loop, reconnection attempts).
// libgphoto2 forbids sharing a Camera between threads, and this makes that structural: only
// code running on the worker ever touches the camera.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <atomic>
#include <future>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <variant>

#include "core/common/error.h"

namespace fabricqa {

class CameraWorker {
 public:
  // What the idle step wants next: nullopt = nothing to do until a command or Wake();
  // a duration = run the idle step again after it (zero: straight away).
  using IdleStep = std::function<std::optional<std::chrono::milliseconds>()>;

  explicit CameraWorker(std::string name);
  ~CameraWorker();  // Stop()
  CameraWorker(const CameraWorker&) = delete;
  CameraWorker& operator=(const CameraWorker&) = delete;

  void Start(IdleStep idle);
  // Runs queued commands still pending as cancelled (their callers get an Error) and joins.
  void Stop();

  // Runs `command` on the worker and returns its result (or rethrows its exception). Called on
  // the worker itself it runs inline, so commands may call each other.
  template <typename F>
  auto Run(F command) -> std::invoke_result_t<F> {
    using R = std::invoke_result_t<F>;
    if (OnWorker()) return command();
    // Failures cross threads as kind + message, never as exception_ptr: the exception object
    // would be shared by two threads through libstdc++'s uninstrumented reference count.
    using Value = std::conditional_t<std::is_void_v<R>, std::monostate, R>;
    using Outcome = std::variant<Value, Failure>;
    auto promise = std::make_shared<std::promise<Outcome>>();
    std::future<Outcome> future = promise->get_future();
    Enqueue([promise, command = std::move(command)]() mutable {
      Failure failure;
      try {
        if constexpr (std::is_void_v<R>) {
          command();
          promise->set_value(Outcome(std::in_place_index<0>));
        } else {
          promise->set_value(Outcome(std::in_place_index<0>, command()));
        }
        return;
      } catch (const Error& e) {
        failure = {e.kind(), e.what()};
      } catch (const std::exception& e) {
        failure = {ErrorKind::kInternal, e.what()};
      }
      promise->set_value(Outcome(std::in_place_index<1>, std::move(failure)));
    });
    Outcome outcome = Wait(future);
    if (outcome.index() == 1) {
      const Failure& f = std::get<1>(outcome);
      throw Error(f.kind, f.message);
    }
    if constexpr (!std::is_void_v<R>) return std::move(std::get<0>(outcome));
  }

  // Makes the idle step run again (e.g. live view was switched on).
  void Wake();
  // Waits on the worker for `duration` unless Stop() is called; false if stopping.
  bool SleepOnWorker(std::chrono::milliseconds duration);
  bool OnWorker() const { return std::this_thread::get_id() == thread_id_.load(); }
  bool stopping() const;

 private:
  struct Failure {
    ErrorKind kind = ErrorKind::kInternal;
    std::string message;
  };
  // A command dropped by Stop() never sets its promise: its caller gets "closed" instead.
  template <typename T>
  T Wait(std::future<T>& future) {
    try {
      return future.get();
    } catch (const std::future_error&) {
      throw Error(ErrorKind::kDevice, name_ + ": the camera was closed before the request ran");
    }
  }
  void Enqueue(std::function<void()> command);
  void Loop();

  const std::string name_;
  IdleStep idle_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> queue_;
  bool stop_ = false;
  bool woken_ = false;
  std::thread thread_;
  std::atomic<std::thread::id> thread_id_{};
};

}  // namespace fabricqa
