#include "core/camera/trigger_gate.h"

#include "core/common/error.h"

namespace fabricqa {

TriggerGate::TriggerGate(int parties) : parties_(parties) {
  if (parties < 1) throw Error(ErrorKind::kInternal, "a trigger gate needs at least one party");
}

void TriggerGate::CountOne(std::unique_lock<std::mutex>& lock) {
  (void)lock;
  ++counted_;
  if (counted_ >= parties_) released_.notify_all();
}

void TriggerGate::ArriveAndWait() {
  std::unique_lock<std::mutex> lock(mutex_);
  CountOne(lock);
  released_.wait(lock, [&] { return counted_ >= parties_; });
}

void TriggerGate::Abandon() {
  std::unique_lock<std::mutex> lock(mutex_);
  CountOne(lock);
}

void TriggerGateParty::ArriveAndWait() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    done_ = true;
  }
  gate_.ArriveAndWait();
}

void TriggerGateParty::Abandon() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    done_ = true;
  }
  gate_.Abandon();
}

}  // namespace fabricqa
