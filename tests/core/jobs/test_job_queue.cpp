#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include "core/jobs/job_queue.h"

namespace fabricqa {
namespace {

using namespace std::chrono_literals;

JobStage Stage(std::string label, std::function<void(JobContext&)> run, double weight = 1.0) {
  return JobStage{std::move(label), weight, std::move(run)};
}

// Spins with progress reports until cancelled or `limit` passes; each report is a cancellation
// point, so a cancelled job leaves quickly.
void BusyUntilCancelled(JobContext& ctx, std::chrono::milliseconds limit = 20s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    ctx.Progress(0.5, "working");
    std::this_thread::sleep_for(1ms);
  }
}

}  // namespace

TEST(JobQueue, RunsStagesInOrderAndReturnsTheResult) {
  JobQueue queue;
  std::vector<std::string> order;
  JobSpec spec{"two stages", JobPriority::kAnalysis,
               {Stage("first", [&](JobContext& ctx) { order.push_back("first"); ctx.result() = 20; }),
                Stage("second", [&](JobContext& ctx) {
                  order.push_back("second");
                  ctx.result() = std::any_cast<int>(ctx.result()) + 22;
                })}};
  const JobId id = queue.Submit(spec);
  const JobSnapshot done = queue.Wait(id);
  EXPECT_EQ(done.state, JobState::kDone);
  ASSERT_TRUE(done.result);
  EXPECT_EQ(std::any_cast<int>(*done.result), 42);
  EXPECT_EQ(order, (std::vector<std::string>{"first", "second"}));
  ASSERT_EQ(done.stage_timings.size(), 2u);
  EXPECT_EQ(done.stage_timings[1].label, "second");
  EXPECT_DOUBLE_EQ(done.progress.fraction, 1.0);
}

TEST(JobQueue, CancellationMidStageStopsTheJob) {
  JobQueue queue;
  std::atomic<bool> started{false}, second_ran{false};
  const JobId id = queue.Submit({"long", JobPriority::kAnalysis,
                                 {Stage("spin", [&](JobContext& ctx) {
                                    started = true;
                                    BusyUntilCancelled(ctx);
                                  }),
                                  Stage("never", [&](JobContext&) { second_ran = true; })}});
  while (!started) std::this_thread::sleep_for(1ms);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(queue.Cancel(id));
  const JobSnapshot s = queue.Wait(id);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  EXPECT_EQ(s.state, JobState::kCancelled);
  EXPECT_NE(s.error.find("spin"), std::string::npos);
  EXPECT_FALSE(second_ran);
  EXPECT_FALSE(queue.Cancel(id));  // already finished
}

TEST(JobQueue, ExceptionsBecomeFailedJobsWithTheirMessage) {
  JobQueue queue;
  const JobId typed = queue.Submit({"typed", JobPriority::kAnalysis,
                                    {Stage("read", [](JobContext&) { ThrowBadInput("file 'x.png' is corrupt"); })}});
  const JobId plain = queue.Submit({"plain", JobPriority::kAnalysis,
                                    {Stage("compute", [](JobContext&) { throw std::runtime_error("boom"); })}});
  const JobId weird = queue.Submit({"weird", JobPriority::kAnalysis, {Stage("odd", [](JobContext&) { throw 7; })}});
  JobSnapshot a = queue.Wait(typed), b = queue.Wait(plain), c = queue.Wait(weird);
  EXPECT_EQ(a.state, JobState::kFailed);
  EXPECT_EQ(a.error_kind, ErrorKind::kBadInput);
  EXPECT_EQ(a.error, "file 'x.png' is corrupt");
  EXPECT_EQ(b.state, JobState::kFailed);
  EXPECT_NE(b.error.find("boom"), std::string::npos);
  EXPECT_NE(b.error.find("compute"), std::string::npos);
  EXPECT_EQ(c.state, JobState::kFailed);
  // The queue still works after failures.
  EXPECT_EQ(queue.Wait(queue.Submit({"after", JobPriority::kAnalysis, {Stage("ok", [](JobContext&) {})}})).state,
            JobState::kDone);
}

TEST(JobQueue, ThousandShortJobsAllFinish) {
  JobQueue queue;
  std::atomic<int> ran{0};
  std::atomic<int> finished_events{0};
  queue.AddListener([&](const JobSnapshot& s) {
    if (IsFinished(s.state)) ++finished_events;
  });
  std::vector<JobId> ids;
  for (int i = 0; i < 1000; ++i) {
    ids.push_back(queue.Submit({"short " + std::to_string(i), i % 3 == 0 ? JobPriority::kCamera : JobPriority::kAnalysis,
                                {Stage("tick", [&](JobContext& ctx) {
                                  ctx.Progress(1.0);
                                  ++ran;
                                })}}));
  }
  queue.WaitAll();
  EXPECT_EQ(ran.load(), 1000);
  EXPECT_EQ(finished_events.load(), 1000);
  for (JobId id : ids) EXPECT_EQ(queue.Snapshot(id)->state, JobState::kDone);
}

TEST(JobQueue, CameraWorkIsNotStarvedByAnalysis) {
  JobQueueOptions options;
  options.analysis_workers = 1;
  JobQueue queue(options);
  std::atomic<bool> analysis_running{false};
  std::vector<JobId> analysis;
  for (int i = 0; i < 4; ++i) {
    analysis.push_back(queue.Submit({"analysis", JobPriority::kAnalysis, {Stage("busy", [&](JobContext& ctx) {
                                       analysis_running = true;
                                       BusyUntilCancelled(ctx);
                                     })}}));
  }
  while (!analysis_running) std::this_thread::sleep_for(1ms);
  // The only analysis worker is busy for 20 s and three more jobs wait; the capture runs now.
  const JobId capture = queue.Submit({"capture", JobPriority::kCamera, {Stage("trigger", [](JobContext&) {})}});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(queue.Wait(capture).state, JobState::kDone);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  EXPECT_EQ(queue.Snapshot(analysis[0])->state, JobState::kRunning);
  queue.CancelAll();
  for (JobId id : analysis) EXPECT_EQ(queue.Wait(id).state, JobState::kCancelled);
}

TEST(JobQueue, InteractiveJobsGoAheadOfQueuedAnalysis) {
  JobQueueOptions options;
  options.analysis_workers = 1;
  JobQueue queue(options);
  std::atomic<bool> gate_open{false}, blocker_started{false};
  std::mutex order_mutex;
  std::vector<std::string> order;
  auto record = [&](std::string name) {
    return Stage(name, [&, name](JobContext&) {
      std::lock_guard lock(order_mutex);
      order.push_back(name);
    });
  };
  queue.Submit({"blocker", JobPriority::kAnalysis, {Stage("wait", [&](JobContext& ctx) {
                  blocker_started = true;
                  while (!gate_open) ctx.Progress(0.1);
                })}});
  while (!blocker_started) std::this_thread::sleep_for(1ms);
  queue.Submit({"batch", JobPriority::kAnalysis, {record("batch")}});
  queue.Submit({"interactive", JobPriority::kInteractive, {record("interactive")}});
  gate_open = true;
  queue.WaitAll();
  EXPECT_EQ(order, (std::vector<std::string>{"interactive", "batch"}));
}

TEST(JobQueue, ProgressIsTypedAndWeighted) {
  JobQueueOptions options;
  options.progress_interval_ms = 0;
  JobQueue queue(options);
  std::mutex m;
  std::vector<JobProgress> seen;
  queue.AddListener([&](const JobSnapshot& s) {
    if (s.state == JobState::kRunning) {
      std::lock_guard lock(m);
      seen.push_back(s.progress);
    }
  });
  const JobId id = queue.Submit({"weighted", JobPriority::kAnalysis,
                                 {Stage("small", [](JobContext& ctx) { ctx.Progress(0.5, "half"); }, 1.0),
                                  Stage("big", [](JobContext& ctx) { ctx.Progress(0.5, "half of big"); }, 3.0)}});
  queue.Wait(id);
  std::lock_guard lock(m);
  bool found_small = false, found_big = false;
  for (const auto& p : seen) {
    if (p.stage_label == "small" && p.message == "half") {
      EXPECT_NEAR(p.fraction, 0.125, 1e-9);
      EXPECT_EQ(p.stage_count, 2);
      found_small = true;
    }
    if (p.stage_label == "big" && p.message == "half of big") {
      EXPECT_NEAR(p.fraction, 0.25 + 0.375, 1e-9);
      EXPECT_EQ(p.stage_index, 1);
      found_big = true;
    }
  }
  EXPECT_TRUE(found_small);
  EXPECT_TRUE(found_big);
}

TEST(JobQueue, ShutdownWhileBusyCancelsJoinsAndDoesNotHang) {
  std::vector<JobId> ids;
  std::atomic<int> started{0};
  const auto t0 = std::chrono::steady_clock::now();
  {
    JobQueue queue;
    for (int i = 0; i < 10; ++i) {
      ids.push_back(queue.Submit({"busy", i % 2 ? JobPriority::kCamera : JobPriority::kAnalysis,
                                  {Stage("spin", [&](JobContext& ctx) {
                                    ++started;
                                    BusyUntilCancelled(ctx);
                                  })}}));
    }
    while (started == 0) std::this_thread::sleep_for(1ms);
    queue.Shutdown();
    for (JobId id : ids) EXPECT_EQ(queue.Snapshot(id)->state, JobState::kCancelled);
    EXPECT_THROW(queue.Submit({"late", JobPriority::kAnalysis, {}}), Error);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s);
}

TEST(JobQueue, CancellingAQueuedJobNeverRunsIt) {
  JobQueueOptions options;
  options.analysis_workers = 1;
  JobQueue queue(options);
  std::atomic<bool> gate{false}, ran{false}, blocker_started{false};
  queue.Submit({"blocker", JobPriority::kAnalysis, {Stage("wait", [&](JobContext& ctx) {
                  blocker_started = true;
                  while (!gate) ctx.Progress(0);
                })}});
  while (!blocker_started) std::this_thread::sleep_for(1ms);
  const JobId queued = queue.Submit({"queued", JobPriority::kAnalysis, {Stage("x", [&](JobContext&) { ran = true; })}});
  EXPECT_TRUE(queue.Cancel(queued));
  gate = true;
  queue.WaitAll();
  EXPECT_FALSE(ran);
  EXPECT_EQ(queue.Snapshot(queued)->state, JobState::kCancelled);
}

TEST(JobQueue, OptionsAreChecked) {
  JobQueueOptions bad;
  bad.analysis_workers = 0;
  EXPECT_THROW(JobQueue queue(bad), Error);
  EXPECT_GE(JobQueueOptions::DefaultAnalysisWorkers(), 1);
}

}  // namespace fabricqa

namespace fabricqa {

TEST(JobQueue, ListenersSeeEveryJobsEventsInOrder) {
  JobQueue queue;
  std::mutex m;
  std::map<JobId, std::vector<JobState>> seen;
  queue.AddListener([&](const JobSnapshot& s) {
    std::lock_guard lock(m);
    seen[s.id].push_back(s.state);
  });
  for (int i = 0; i < 300; ++i) {
    queue.Submit({"instant failure", JobPriority::kAnalysis,
                  {JobStage{"fail", 1.0, [](JobContext&) { throw std::runtime_error("at once"); }}}});
  }
  queue.WaitAll();
  std::lock_guard lock(m);
  ASSERT_EQ(seen.size(), 300u);
  for (const auto& [id, states] : seen) {
    ASSERT_FALSE(states.empty());
    EXPECT_EQ(states.front(), JobState::kQueued) << "job " << id;
    EXPECT_EQ(states.back(), JobState::kFailed) << "job " << id;
  }
}

}  // namespace fabricqa
