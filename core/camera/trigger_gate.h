#pragma once
// Releases several camera threads at the same instant: each party arrives right before its
// shutter call and all continue together. A party that fails before arriving (camera gone,
// settings refused) abandons its place instead, so the others still trigger and their images
// are kept.
#include <condition_variable>
#include <mutex>

namespace fabricqa {

class TriggerGate {
 public:
  explicit TriggerGate(int parties);
  TriggerGate(const TriggerGate&) = delete;
  TriggerGate& operator=(const TriggerGate&) = delete;

  // Blocks until every party has arrived or abandoned. Each party calls exactly one of
  // ArriveAndWait / Abandon; a party calling the other afterwards is ignored.
  void ArriveAndWait();
  void Abandon();

  int parties() const { return parties_; }

 private:
  void CountOne(std::unique_lock<std::mutex>& lock);

  const int parties_;
  std::mutex mutex_;
  std::condition_variable released_;
  int counted_ = 0;
};

// One party's handle, so that it can abandon safely whether or not it already arrived.
class TriggerGateParty {
 public:
  explicit TriggerGateParty(TriggerGate& gate) : gate_(gate) {}
  ~TriggerGateParty() { Abandon(); }
  TriggerGateParty(const TriggerGateParty&) = delete;
  TriggerGateParty& operator=(const TriggerGateParty&) = delete;

  void ArriveAndWait();
  void Abandon();

 private:
  TriggerGate& gate_;
  std::mutex mutex_;
  bool done_ = false;
};

}  // namespace fabricqa
