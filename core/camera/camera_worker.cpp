#include "core/camera/camera_worker.h"

#include "core/common/log.h"

namespace fabricqa {

CameraWorker::CameraWorker(std::string name) : name_(std::move(name)) {}

CameraWorker::~CameraWorker() { Stop(); }

void CameraWorker::Start(IdleStep idle) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (thread_.joinable()) return;
  idle_ = std::move(idle);
  stop_ = false;
  thread_ = std::thread([this] { Loop(); });
  thread_id_.store(thread_.get_id());
}

void CameraWorker::Stop() {
  if (OnWorker()) {
    throw Error(ErrorKind::kInternal, name_ + ": a camera worker cannot stop itself");
  }
  std::deque<std::function<void()>> abandoned;
  std::thread worker;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!thread_.joinable()) return;
    stop_ = true;
    worker = std::move(thread_);
  }
  wake_.notify_all();
  worker.join();
  std::lock_guard<std::mutex> lock(mutex_);
  // Destroying the packaged tasks breaks their promises: their callers get "closed" errors.
  abandoned.swap(queue_);
  thread_id_.store(std::thread::id{});
}

bool CameraWorker::stopping() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stop_;
}

void CameraWorker::Enqueue(std::function<void()> command) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_ || !thread_.joinable()) {
      throw Error(ErrorKind::kDevice, name_ + ": the camera is closed");
    }
    queue_.push_back(std::move(command));
  }
  wake_.notify_all();
}

void CameraWorker::Wake() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    woken_ = true;
  }
  wake_.notify_all();
}

bool CameraWorker::SleepOnWorker(std::chrono::milliseconds duration) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (duration.count() > 0) wake_.wait_for(lock, duration, [&] { return stop_; });
  return !stop_;
}

void CameraWorker::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (!queue_.empty()) {
      std::function<void()> command = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      command();  // a packaged task: exceptions go to the caller's future
      lock.lock();
      continue;
    }
    woken_ = false;
    lock.unlock();
    std::optional<std::chrono::milliseconds> next;
    try {
      next = idle_ ? idle_() : std::nullopt;
    } catch (const std::exception& e) {
      FQA_LOG_ERROR << name_ << ": " << e.what();
      next = std::nullopt;
    }
    lock.lock();
    const auto ready = [&] { return stop_ || woken_ || !queue_.empty(); };
    if (!next) {
      wake_.wait(lock, ready);
    } else if (next->count() > 0) {
      wake_.wait_for(lock, *next, ready);
    }
  }
}

}  // namespace fabricqa
