// The Qt job adapter and the Jobs dock: snapshots cross from the workers to the GUI thread,
// floods are coalesced, the Cancel button cancels, a failure shows its message.
#include <QTableView>
#include <QThread>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "core/common/error.h"
#include "core/jobs/job_queue.h"
#include "tests/ui/ui_test_main.h"
#include "ui/jobs/job_cancel_delegate.h"
#include "ui/jobs/job_event_bridge.h"
#include "ui/jobs/job_table_model.h"
#include "ui/jobs/jobs_dock.h"

using namespace fabricqa;
using namespace fabricqa::ui;

namespace {

JobSpec TwoStageJob() {
  JobSpec spec;
  spec.name = "two stages";
  for (const char* label : {"first", "second"}) {
    spec.stages.push_back({label, 1.0, [](JobContext& c) {
                             for (int i = 1; i <= 5; ++i) {
                               std::this_thread::sleep_for(std::chrono::milliseconds(10));
                               c.Progress(i / 5.0);
                             }
                           }});
  }
  return spec;
}

}  // namespace

class TestJobAdapter : public QObject {
  Q_OBJECT

 private slots:
  void deliversSnapshotsOnTheGuiThread() {
    JobQueue queue;
    std::atomic<int> published_off_gui{0};
    const auto gui_thread_id = std::this_thread::get_id();
    queue.AddListener([&](const JobSnapshot& s) {
      if (s.state == JobState::kRunning && std::this_thread::get_id() != gui_thread_id) ++published_off_gui;
    });
    JobEventBridge bridge(queue);
    std::vector<JobState> states;
    bool all_on_gui = true;
    connect(&bridge, &JobEventBridge::jobChanged, this, [&](const JobSnapshot& s) {
      all_on_gui = all_on_gui && QThread::currentThread() == qApp->thread();
      states.push_back(s.state);
    });
    const JobId id = queue.Submit(TwoStageJob());
    QTRY_VERIFY_WITH_TIMEOUT(!states.empty() && states.back() == JobState::kDone, 10000);
    QVERIFY(published_off_gui.load() > 0);  // the queue really called from a worker
    QVERIFY(all_on_gui);
    QCOMPARE(queue.Snapshot(id)->state, JobState::kDone);
  }

  void coalescesAProgressFlood() {
    JobQueueOptions options;
    options.progress_interval_ms = 0;  // the queue forwards every report
    JobQueue queue(options);
    JobEventBridge bridge(queue);
    std::vector<JobSnapshot> delivered;
    connect(&bridge, &JobEventBridge::jobChanged, this,
            [&](const JobSnapshot& s) { delivered.push_back(s); });
    constexpr int kReports = 20000;
    JobSpec spec;
    spec.name = "flood";
    spec.stages.push_back({"flood", 1.0, [](JobContext& c) {
                             for (int i = 1; i <= kReports; ++i) c.Progress(double(i) / kReports);
                           }});
    const JobId id = queue.Submit(std::move(spec));
    // The GUI thread does not run its event loop while the job floods: everything the workers
    // publish meanwhile must collapse into the one pending delivery.
    queue.Wait(id);
    QVERIFY(bridge.receivedCount() >= kReports);
    QTRY_COMPARE(delivered.size(), std::size_t{1});
    QCoreApplication::processEvents();
    QCOMPARE(delivered.size(), std::size_t{1});
    QCOMPARE(delivered[0].state, JobState::kDone);
    QCOMPARE(delivered[0].progress.fraction, 1.0);
    QCOMPARE(bridge.deliveredCount(), std::uint64_t{1});
  }

  void cancelButtonCancelsARunningJob() {
    JobQueue queue;
    JobEventBridge bridge(queue);
    JobTableModel model;
    connect(&bridge, &JobEventBridge::jobChanged, &model, &JobTableModel::upsert);
    JobsDock dock(&model, queue);
    dock.resize(1000, 300);
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));

    JobSpec spec;
    spec.name = "long";
    spec.stages.push_back({"waiting for cancel", 1.0, [](JobContext& c) {
                             for (int i = 0; i < 2000; ++i) {  // ends done after ~10 s if never cancelled
                               std::this_thread::sleep_for(std::chrono::milliseconds(5));
                               c.Progress(i / 2000.0);
                             }
                           }});
    const JobId id = queue.Submit(std::move(spec));
    QTRY_VERIFY(model.rowOf(id) >= 0 && model.jobAt(model.rowOf(id)).state == JobState::kRunning);

    QTableView* view = dock.view();
    const QModelIndex cancel = model.index(model.rowOf(id), JobTableModel::kCancel);
    QCOMPARE(cancel.data().toString(), QStringLiteral("Cancel"));
    const QPoint centre = JobCancelDelegate::buttonRect(view->visualRect(cancel)).center();
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, centre);

    QTRY_COMPARE_WITH_TIMEOUT(model.jobAt(model.rowOf(id)).state, JobState::kCancelled, 5000);
    QCOMPARE(queue.Snapshot(id)->state, JobState::kCancelled);
    QVERIFY(!model.index(model.rowOf(id), JobTableModel::kCancel).data(JobTableModel::kCancellableRole).toBool());
  }

  void failedJobShowsItsErrorText() {
    JobQueue queue;
    JobEventBridge bridge(queue);
    JobTableModel model;
    connect(&bridge, &JobEventBridge::jobChanged, &model, &JobTableModel::upsert);
    JobsDock dock(&model, queue);
    const std::string message = "calib.yaml has no 'baseline_mm'; recalibrate the rig";
    JobSpec spec;
    spec.name = "failing";
    spec.stages.push_back({"read calibration", 1.0, [&](JobContext&) { ThrowBadInput(message); }});
    const JobId id = queue.Submit(std::move(spec));
    QTRY_VERIFY(model.rowOf(id) >= 0 && model.jobAt(model.rowOf(id)).state == JobState::kFailed);

    const int row = model.rowOf(id);
    QAbstractItemModel* shown = dock.view()->model();
    QCOMPARE(shown->index(row, JobTableModel::kError).data().toString(), QString::fromStdString(message));
    QCOMPARE(shown->index(row, JobTableModel::kState).data().toString(), QStringLiteral("Failed"));
    QCOMPARE(shown->index(row, JobTableModel::kName).data().toString(), QStringLiteral("failing"));
    QVERIFY(!shown->index(row, JobTableModel::kCancel).data(JobTableModel::kCancellableRole).toBool());
  }

  void aStaleSnapshotNeverUndoesAFinishedJob() {
    // JobQueue::Submit publishes kQueued from the submitting thread after waking a worker, so a
    // fast job can report kFailed first; the bridge must keep the job failed.
    JobQueue queue;
    JobEventBridge bridge(queue);
    std::vector<JobState> delivered;
    connect(&bridge, &JobEventBridge::jobChanged, this,
            [&](const JobSnapshot& s) { delivered.push_back(s.state); });
    JobSnapshot failed;
    failed.id = 1000;
    failed.state = JobState::kFailed;
    failed.error = "stage threw";
    JobSnapshot queued = failed;
    queued.state = JobState::kQueued;
    queued.error.clear();

    bridge.receive(failed);  // both in one mailbox
    bridge.receive(queued);
    QCoreApplication::processEvents();
    QCOMPARE(delivered, std::vector<JobState>{JobState::kFailed});

    bridge.receive(queued);  // after the final state was delivered
    QCoreApplication::processEvents();
    QCOMPARE(delivered, std::vector<JobState>{JobState::kFailed});

    JobSnapshot other = queued;  // other jobs are unaffected
    other.id = 1001;
    bridge.receive(other);
    QCoreApplication::processEvents();
    QCOMPARE(delivered.size(), std::size_t{2});
  }

  void finishedJobsCanBeCleared() {
    JobQueue queue;
    JobEventBridge bridge(queue);
    JobTableModel model;
    connect(&bridge, &JobEventBridge::jobChanged, &model, &JobTableModel::upsert);
    const JobId id = queue.Submit(TwoStageJob());
    QTRY_VERIFY(model.rowOf(id) >= 0 && model.jobAt(model.rowOf(id)).state == JobState::kDone);
    QCOMPARE(model.summary().done, 1);
    model.removeFinished();
    QCOMPARE(model.rowCount(), 0);
  }
};

FABRICQA_QTEST_MAIN(TestJobAdapter)
#include "test_job_adapter.moc"
