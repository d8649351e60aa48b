// "Nothing is lost": a writer process killed with SIGKILL in the middle of storing measurements
// leaves a consistent database in which every stored measurement is complete.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/store/results_store.h"

namespace fabricqa {

TEST(ResultsStoreCrash, KillDuringWritesLeavesEveryStoredMeasurementComplete) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / "fqa_store_tests" / "killed.sqlite";
  fs::create_directories(path.parent_path());
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  {
    auto store = ResultsStore::Open(path.string());
    SpecimenRecord s;
    s.code = "K-1";
    CaptureRecord c;
    c.specimen_id = store->AddSpecimen(s);
    c.left_path = c.right_path = "x.png";
    store->AddCapture(c);
  }
  for (int round = 0; round < 3; ++round) {
    int pipe_fd[2];
    ASSERT_EQ(pipe(pipe_fd), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(pipe_fd[0]);
      auto store = ResultsStore::Open(path.string());
      for (int i = 0;; ++i) {
        MeasurementRecord m;
        m.capture_id = 1;
        m.software_version = "crash-test";
        m.result_json = std::string(2000, 'r');
        for (int f = 0; f < 40; ++f) m.features["f" + std::to_string(f)] = f + i;
        for (int g = 0; g < 3; ++g) m.grades.push_back({0, "standard " + std::to_string(g), 3.0, 3.1, "m"});
        store->AddMeasurement(m);
        if (i == 5) (void)!write(pipe_fd[1], "x", 1);  // tell the parent writes are under way
      }
    }
    close(pipe_fd[1]);
    char ready = 0;
    ASSERT_EQ(read(pipe_fd[0], &ready, 1), 1);
    close(pipe_fd[0]);
    std::this_thread::sleep_for(std::chrono::milliseconds(37 + 23 * round));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));

    auto store = ResultsStore::Open(path.string());
    std::string problem;
    EXPECT_TRUE(store->CheckIntegrity(&problem)) << problem;
    const auto measurements = store->MeasurementsOfCapture(1);
    EXPECT_GE(measurements.size(), 6u * (round + 1));
    for (const auto& m : measurements) {
      ASSERT_EQ(m.features.size(), 40u) << "measurement " << m.id << " is incomplete";
      ASSERT_EQ(m.grades.size(), 3u) << "measurement " << m.id << " is incomplete";
    }
  }
}

}  // namespace fabricqa
