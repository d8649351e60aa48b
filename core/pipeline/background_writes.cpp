#include "core/pipeline/background_writes.h"

#include <exception>

namespace fabricqa {

BackgroundWrites::~BackgroundWrites() {
  for (auto& f : pending_) {
    if (f.valid()) f.wait();
  }
}

void BackgroundWrites::Start(std::function<void()> write) {
  pending_.push_back(std::async(std::launch::async, std::move(write)));
}

void BackgroundWrites::Wait() {
  std::vector<std::future<void>> pending = std::move(pending_);
  pending_.clear();
  std::exception_ptr first;
  for (auto& f : pending) {
    try {
      f.get();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

}  // namespace fabricqa
