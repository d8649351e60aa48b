#pragma once
// The matcher's bookkeeping: its thread count for the call, and the time, CPU time and page
// faults of every stage (on a shared 2-core machine the wall time of a stage also measures the
// neighbours, and first touches of fresh memory cost ~2.5 ms of CPU per 1000 pages on the
// reference VM, so the log gives all three).
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/common/stopwatch.h"

namespace fabricqa::stereo {

// cv::setNumThreads is process-wide: restores the caller's setting on the way out.
class ThreadScope {
 public:
  explicit ThreadScope(int threads);
  ~ThreadScope();
  ThreadScope(const ThreadScope&) = delete;
  ThreadScope& operator=(const ThreadScope&) = delete;

 private:
  int previous_;
  bool active_;
};

// Process CPU time (all threads), ms.
double ProcessCpuMs();
// Minor page faults so far.
long ProcessMinorFaults();

// Lap(stage) appends the wall time since the last lap to `out` and the CPU time and page faults
// to the text the matcher logs.
class StageClock {
 public:
  explicit StageClock(std::vector<std::pair<std::string, double>>& out);
  void Lap(const std::string& stage);
  std::string CpuText() const { return cpu_text_.str(); }
  std::string FaultText() const { return fault_text_.str(); }

 private:
  std::vector<std::pair<std::string, double>>& out_;
  Stopwatch watch_;
  double cpu_start_;
  long faults_start_;
  std::ostringstream cpu_text_, fault_text_;
};

}  // namespace fabricqa::stereo
