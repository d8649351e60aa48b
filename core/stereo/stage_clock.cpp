#include "core/stereo/stage_clock.h"

#include <sys/resource.h>

#include <opencv2/core.hpp>

namespace fabricqa::stereo {

ThreadScope::ThreadScope(int threads) : previous_(cv::getNumThreads()), active_(threads > 0) {
  if (active_) cv::setNumThreads(threads);
}

ThreadScope::~ThreadScope() {
  if (active_) cv::setNumThreads(previous_);
}

double ProcessCpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
         (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

long ProcessMinorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

StageClock::StageClock(std::vector<std::pair<std::string, double>>& out)
    : out_(out), cpu_start_(ProcessCpuMs()), faults_start_(ProcessMinorFaults()) {}

void StageClock::Lap(const std::string& stage) {
  out_.emplace_back(stage, watch_.ElapsedMs());
  watch_.Restart();
  const double cpu = ProcessCpuMs();
  const long faults = ProcessMinorFaults();
  cpu_text_ << " " << stage << "=" << static_cast<long>(cpu - cpu_start_);
  fault_text_ << " " << stage << "=" << faults - faults_start_;
  cpu_start_ = cpu;
  faults_start_ = faults;
}

}  // namespace fabricqa::stereo
