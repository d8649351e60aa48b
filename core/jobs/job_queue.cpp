#include "core/jobs/job_queue.h"

#include <algorithm>

#include <opencv2/core.hpp>

#include "core/common/log.h"
#include "core/common/stopwatch.h"

namespace fabricqa {

struct JobQueue::Entry {
  JobSpec spec;
  std::shared_ptr<CancellationToken> token = std::make_shared<CancellationToken>();
  JobSnapshot snapshot;  // guarded by JobQueue::mutex_
  std::any result;       // touched only by the worker running the job
  std::chrono::steady_clock::time_point last_publish{};
  // Set once listeners have had the final snapshot: waiting returns only then, so a waiter never
  // races the last listener call (and may destroy what the listener touches).
  bool final_published = false;
};

int JobQueueOptions::DefaultAnalysisWorkers() {
  const unsigned cores = std::thread::hardware_concurrency();
  return std::max(1, static_cast<int>(cores) - 1);
}

void JobQueueOptions::Check() const {
  CheckOption(analysis_workers >= 1 && analysis_workers <= 256, "analysis_workers", "in [1, 256]");
  CheckOption(camera_workers >= 1 && camera_workers <= 16, "camera_workers", "in [1, 16]");
  CheckOption(history_limit >= 1, "history_limit", "at least 1");
  CheckOption(progress_interval_ms >= 0, "progress_interval_ms", "non-negative");
}

JobQueue::JobQueue(JobQueueOptions options) : options_(options) {
  options_.Check();
  for (int i = 0; i < options_.camera_workers; ++i) workers_.emplace_back([this] { WorkerLoop(true); });
  for (int i = 0; i < options_.analysis_workers; ++i) {
    workers_.emplace_back([this] { WorkerLoop(false); });
  }
}

JobQueue::~JobQueue() { Shutdown(); }

JobId JobQueue::Submit(JobSpec spec) {
  auto entry = std::make_shared<Entry>();
  JobSnapshot snapshot;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) throw Error(ErrorKind::kInternal, "job queue is shutting down; job '" + spec.name + "' not started");
    entry->spec = std::move(spec);
    snapshot.id = next_id_++;
    snapshot.name = entry->spec.name;
    snapshot.priority = entry->spec.priority;
    snapshot.state = JobState::kQueued;
    snapshot.progress.stage_count = static_cast<int>(entry->spec.stages.size());
    if (!entry->spec.stages.empty()) snapshot.progress.stage_label = entry->spec.stages[0].label;
    snapshot.queued_at = std::chrono::system_clock::now();
    entry->snapshot = snapshot;
    jobs_[snapshot.id] = entry;
  }
  // Listeners hear "queued" before any worker can pick the job up, so no listener ever sees a
  // job's events out of order.
  Publish(snapshot);
  {
    std::lock_guard lock(mutex_);
    // Cancelled (or shut down) while the queued event was published: it never runs.
    if (IsFinished(entry->snapshot.state)) return snapshot.id;
    auto& waiting = entry->spec.priority == JobPriority::kCamera ? camera_waiting_ : analysis_waiting_;
    // Interactive work goes ahead of queued batch analysis, FIFO within a priority.
    auto pos = std::find_if(waiting.begin(), waiting.end(), [&](const auto& other) {
      return other->spec.priority > entry->spec.priority;
    });
    waiting.insert(pos, entry);
  }
  work_available_.notify_all();
  return snapshot.id;
}

bool JobQueue::Cancel(JobId id) {
  std::shared_ptr<Entry> queued_entry;
  {
    std::lock_guard lock(mutex_);
    auto it = jobs_.find(id);
    if (it == jobs_.end() || IsFinished(it->second->snapshot.state)) return false;
    it->second->token->Cancel();
    if (it->second->snapshot.state == JobState::kQueued) {
      for (auto* waiting : {&camera_waiting_, &analysis_waiting_}) {
        auto pos = std::find(waiting->begin(), waiting->end(), it->second);
        if (pos != waiting->end()) waiting->erase(pos);
      }
      queued_entry = it->second;
    }
  }
  if (queued_entry) Finish(queued_entry, JobState::kCancelled, "cancelled before it started", ErrorKind::kCancelled);
  return true;
}

void JobQueue::CancelAll() {
  std::vector<JobId> ids;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, entry] : jobs_) {
      if (!IsFinished(entry->snapshot.state)) ids.push_back(id);
    }
  }
  for (JobId id : ids) Cancel(id);
}

std::optional<JobSnapshot> JobQueue::Snapshot(JobId id) const {
  std::lock_guard lock(mutex_);
  auto it = jobs_.find(id);
  if (it == jobs_.end()) return std::nullopt;
  return it->second->snapshot;
}

std::vector<JobSnapshot> JobQueue::Jobs() const {
  std::lock_guard lock(mutex_);
  std::vector<JobSnapshot> out;
  out.reserve(jobs_.size());
  for (const auto& [id, entry] : jobs_) out.push_back(entry->snapshot);
  return out;
}

JobSnapshot JobQueue::Wait(JobId id) {
  std::unique_lock lock(mutex_);
  auto it = jobs_.find(id);
  if (it == jobs_.end()) throw Error(ErrorKind::kInternal, "Wait: unknown job id " + std::to_string(id));
  auto entry = it->second;
  job_finished_.wait(lock, [&] { return entry->final_published; });
  return entry->snapshot;
}

void JobQueue::WaitAll() {
  std::unique_lock lock(mutex_);
  job_finished_.wait(lock, [&] {
    return std::all_of(jobs_.begin(), jobs_.end(), [](const auto& kv) { return kv.second->final_published; });
  });
}

JobQueue::ListenerId JobQueue::AddListener(Listener listener) {
  std::lock_guard lock(listeners_mutex_);
  const ListenerId id = next_listener_++;
  listeners_[id] = std::move(listener);
  return id;
}

void JobQueue::RemoveListener(ListenerId id) {
  std::lock_guard lock(listeners_mutex_);
  listeners_.erase(id);
}

void JobQueue::Shutdown() {
  std::vector<std::shared_ptr<Entry>> dropped;
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && workers_.empty()) return;
    stopping_ = true;
    for (auto* waiting : {&camera_waiting_, &analysis_waiting_}) {
      dropped.insert(dropped.end(), waiting->begin(), waiting->end());
      waiting->clear();
    }
    for (auto& [id, entry] : jobs_) entry->token->Cancel();
  }
  for (auto& entry : dropped) Finish(entry, JobState::kCancelled, "cancelled: the application is shutting down", ErrorKind::kCancelled);
  work_available_.notify_all();
  for (auto& t : workers_) {
    if (t.joinable()) t.join();
  }
  workers_.clear();
}

void JobQueue::WorkerLoop(bool camera_pool) {
  // Analysis code parallelises with OpenCV's pool; job workers themselves stay single-threaded
  // in OpenCV so two jobs do not oversubscribe the cores.
  while (true) {
    std::shared_ptr<Entry> entry;
    {
      std::unique_lock lock(mutex_);
      auto& waiting = camera_pool ? camera_waiting_ : analysis_waiting_;
      work_available_.wait(lock, [&] { return stopping_ || !waiting.empty(); });
      if (stopping_) return;
      entry = waiting.front();
      waiting.pop_front();
      entry->snapshot.state = JobState::kRunning;
      entry->snapshot.started_at = std::chrono::system_clock::now();
    }
    RunJob(entry);
  }
}

void JobQueue::RunJob(const std::shared_ptr<Entry>& entry) {
  const auto& stages = entry->spec.stages;
  double total_weight = 0;
  for (const auto& s : stages) total_weight += std::max(0.0, s.weight);
  if (total_weight <= 0) total_weight = 1;
  double done_weight = 0;

  for (std::size_t i = 0; i < stages.size(); ++i) {
    const JobStage& stage = stages[i];
    const double stage_weight = std::max(0.0, stage.weight);
    {
      std::lock_guard lock(mutex_);
      auto& p = entry->snapshot.progress;
      p.stage_index = static_cast<int>(i);
      p.stage_label = stage.label;
      p.stage_fraction = 0;
      p.fraction = done_weight / total_weight;
      p.message.clear();
    }
    Publish(Snapshot(entry->snapshot.id).value());

    auto on_progress = [&, stage_weight, done_weight](double f, const std::string& message) {
      JobSnapshot copy;
      {
        std::lock_guard lock(mutex_);
        auto& p = entry->snapshot.progress;
        p.stage_fraction = f;
        p.fraction = (done_weight + f * stage_weight) / total_weight;
        if (!message.empty()) p.message = message;
        const auto now = std::chrono::steady_clock::now();
        if (now - entry->last_publish < std::chrono::milliseconds(options_.progress_interval_ms)) return;
        entry->last_publish = now;
        copy = entry->snapshot;
      }
      Publish(copy);
    };
    JobContext context(entry->token, on_progress, &entry->result);
    Stopwatch watch;
    try {
      context.ThrowIfCancelled();
      if (stage.run) stage.run(context);
      context.ThrowIfCancelled();
    } catch (const JobCancelled&) {
      {
        std::lock_guard lock(mutex_);
        entry->snapshot.stage_timings.push_back({stage.label, watch.ElapsedMs()});
      }
      Finish(entry, JobState::kCancelled, "cancelled during '" + stage.label + "'", ErrorKind::kCancelled);
      return;
    } catch (const Error& e) {
      {
        std::lock_guard lock(mutex_);
        entry->snapshot.stage_timings.push_back({stage.label, watch.ElapsedMs()});
      }
      Finish(entry, JobState::kFailed, std::string(e.what()), e.kind());
      return;
    } catch (const cv::Exception& e) {
      Finish(entry, JobState::kFailed, "OpenCV error in '" + stage.label + "': " + e.what(), ErrorKind::kInternal);
      return;
    } catch (const std::exception& e) {
      Finish(entry, JobState::kFailed, "'" + stage.label + "' failed: " + e.what(), ErrorKind::kInternal);
      return;
    } catch (...) {
      Finish(entry, JobState::kFailed, "'" + stage.label + "' failed with an unknown exception", ErrorKind::kInternal);
      return;
    }
    {
      std::lock_guard lock(mutex_);
      entry->snapshot.stage_timings.push_back({stage.label, watch.ElapsedMs()});
    }
    done_weight += stage_weight;
  }
  Finish(entry, JobState::kDone, {}, ErrorKind::kInternal);
}

void JobQueue::Finish(const std::shared_ptr<Entry>& entry, JobState state, const std::string& error,
                      ErrorKind kind) {
  JobSnapshot copy;
  {
    std::lock_guard lock(mutex_);
    auto& s = entry->snapshot;
    s.state = state;
    s.finished_at = std::chrono::system_clock::now();
    if (s.started_at.time_since_epoch().count() == 0) s.started_at = s.finished_at;
    if (state == JobState::kDone) {
      s.progress.fraction = 1.0;
      s.progress.stage_fraction = 1.0;
      s.result = std::make_shared<const std::any>(std::move(entry->result));
    } else {
      s.error = error;
      s.error_kind = kind;
    }
    finished_order_.push_back(s.id);
    TrimHistoryLocked();
    copy = s;
  }
  if (state == JobState::kFailed) FQA_LOG_ERROR << "job '" << copy.name << "' failed: " << error;
  Publish(copy);
  {
    std::lock_guard lock(mutex_);
    entry->final_published = true;
  }
  job_finished_.notify_all();
}

void JobQueue::TrimHistoryLocked() {
  while (static_cast<int>(finished_order_.size()) > options_.history_limit) {
    jobs_.erase(finished_order_.front());
    finished_order_.pop_front();
  }
}

void JobQueue::Publish(const JobSnapshot& snapshot) {
  std::lock_guard lock(listeners_mutex_);
  for (auto& [id, listener] : listeners_) {
    try {
      listener(snapshot);
    } catch (const std::exception& e) {
      FQA_LOG_WARNING << "job listener threw: " << e.what();
    }
  }
}

}  // namespace fabricqa
