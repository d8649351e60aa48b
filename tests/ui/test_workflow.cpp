// Issue 9's remaining workflows. Plain parts first (no rig): the startup decision on read-only,
// damaged and foreign database files; the manager's export through the job queue, with its
// message for an empty range; the repeatability view of stored repetitions. Then end to end on
// the simulated rig at 1/6 resolution: a triplicate test of 3 specimens and its grade, a
// repeatability study of 2 repetitions with its table, a used specimen ID offering a re-grade,
// and a re-grade from the history that keeps the old result.
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>

#include <sqlite3.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/jobs/job_queue.h"
#include "core/report/csv_report.h"
#include "core/store/results_store.h"
#include "core/store/schema.h"
#include "tests/ui/ui_test_main.h"
#include "ui/capture/capture_panel.h"
#include "ui/capture/capture_session.h"
#include "ui/i18n/language_manager.h"
#include "ui/jobs/job_event_bridge.h"
#include "ui/main_window.h"
#include "ui/results/database_check.h"
#include "ui/results/export_dialog.h"
#include "ui/results/history_panel.h"
#include "ui/results/repeatability_dialog.h"
#include "ui/results/result_panel.h"
#include "ui/results/workflow_links.h"

using namespace fabricqa;
using namespace fabricqa::ui;
namespace fs = std::filesystem;

namespace {

void AddGraded(ResultsStore& store, const std::string& code, const std::string& lot, double sa,
               const std::string& study = {}) {
  SpecimenRecord s;
  s.code = code;
  s.lot = lot;
  s.test_method = "AATCC TM124";
  std::int64_t id = 0;
  if (const auto existing = store.FindSpecimen(code)) id = existing->id;
  else id = store.AddSpecimen(s);
  CaptureRecord c;
  c.specimen_id = id;
  c.left_path = "/x/l.png";
  c.right_path = "/x/r.png";
  c.left_sha256 = std::string(64, 'a');
  c.right_sha256 = std::string(64, 'b');
  c.study = study;
  MeasurementRecord m;
  m.capture_id = store.AddCapture(c);
  m.software_version = "test";
  m.valid_fraction = 0.95;
  m.result_json = "{}";
  m.features = {{"wrinkle.amplitude_mm", sa / 10}};
  m.grades = {{0, "AATCC TM124", sa, sa, "m"}, {0, "ASTM D3512", 4, {}, "p"}};
  store.AddMeasurement(m);
}

std::string Pdftotext(const QString& pdf) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(("pdftotext -layout '" + pdf.toStdString() + "' -").c_str(), "r"),
                                             pclose);
  std::string out;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe.get())) out.append(buffer, n);
  return out;
}

}  // namespace

class TestWorkflow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void startupDecisionForEachKindOfFile() {
    const std::string missing = dir_.filePath(QStringLiteral("missing.sqlite")).toStdString();
    QCOMPARE(CheckDatabase(missing, true).state, DatabaseCheck::State::kCreate);
    QCOMPARE(CheckDatabase(missing, false).state, DatabaseCheck::State::kUnusable);

    const std::string good = dir_.filePath(QStringLiteral("good.sqlite")).toStdString();
    AddGraded(*ResultsStore::Open(good), "G-1", "L", 3);
    QCOMPARE(CheckDatabase(good, true).state, DatabaseCheck::State::kOk);
    const DatabaseCheck read_only = CheckDatabase(good, false);
    QCOMPARE(read_only.state, DatabaseCheck::State::kReadOnly);
    QVERIFY(read_only.problem.find("read-only") != std::string::npos);
    QVERIFY(read_only.problem.find(good) != std::string::npos);

    const std::string garbage = dir_.filePath(QStringLiteral("garbage.sqlite")).toStdString();
    const std::string bytes(8192, '\x5a');
    WriteFileAtomically(garbage, bytes);
    const DatabaseCheck damaged = CheckDatabase(garbage, true);
    QCOMPARE(damaged.state, DatabaseCheck::State::kUnusable);
    QVERIFY2(damaged.problem.find(garbage) != std::string::npos, damaged.problem.c_str());
    QCOMPARE(ReadFileBytes(garbage), bytes);  // examined, not touched

    const std::string foreign = dir_.filePath(QStringLiteral("foreign.sqlite")).toStdString();
    sqlite3* db = nullptr;
    QCOMPARE(sqlite3_open(foreign.c_str(), &db), SQLITE_OK);
    QCOMPARE(sqlite3_exec(db, "CREATE TABLE invoices (id INTEGER)", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    QCOMPARE(CheckDatabase(foreign, true).state, DatabaseCheck::State::kUnusable);

    // A version 1 file is upgraded when writable, so it is fine; read-only it cannot be read.
    const std::string v1 = dir_.filePath(QStringLiteral("v1.sqlite")).toStdString();
    QCOMPARE(sqlite3_open(v1.c_str(), &db), SQLITE_OK);
    sqlite3_exec(db, "CREATE TABLE schema_version (version INTEGER NOT NULL, applied_utc TEXT NOT NULL)", nullptr,
                 nullptr, nullptr);
    QCOMPARE(sqlite3_exec(db, kMigrations[0], nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_exec(db, "INSERT INTO schema_version VALUES (1, 'x')", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    QCOMPARE(CheckDatabase(v1, true).state, DatabaseCheck::State::kOk);
    QCOMPARE(CheckDatabase(v1, false).state, DatabaseCheck::State::kUnusable);
  }

  void damagedFileIsMovedAsideNeverOverwritten() {
    const std::string path = dir_.filePath(QStringLiteral("aside.sqlite")).toStdString();
    WriteFileAtomically(path, "first damaged file");
    WriteFileAtomically(path + "-wal", "its wal");
    const std::string first = MoveDatabaseAside(path);
    QVERIFY(!fs::exists(path));
    QCOMPARE(ReadFileBytes(first), std::string("first damaged file"));
    QCOMPARE(ReadFileBytes(first + "-wal"), std::string("its wal"));
    WriteFileAtomically(path, "second damaged file");
    const std::string second = MoveDatabaseAside(path);
    QVERIFY(second != first);
    QCOMPARE(ReadFileBytes(first), std::string("first damaged file"));
    QCOMPARE(ReadFileBytes(second), std::string("second damaged file"));
    // The new database can be created where the damaged one was.
    QCOMPARE(ResultsStore::Open(path)->schema_version(), ResultsStore::kSchemaVersion);
  }

  void managerExportRunsInTheQueueAndSaysWhenNothingMatches() {
    const QString db = dir_.filePath(QStringLiteral("export.sqlite"));
    {
      auto store = ResultsStore::Open(db.toStdString());
      AddGraded(*store, "E-1", "LOT-A", 3.0);
      AddGraded(*store, "E-2", "LOT-A", 3.5);
      AddGraded(*store, "E-3", "LOT-B", 2.0);
    }
    JobQueue queue;
    JobEventBridge events(queue);
    ResultQuery initial;
    initial.lot = "NO-SUCH-LOT";
    ExportDialog dialog(queue, events, db, ReportOptions{}, initial);
    dialog.setOutput(dir_.path(), QStringLiteral("summary"));
    QSignalSpy finished(&dialog, &ExportDialog::exportFinished);
    QVERIFY(dialog.startExport());
    QVERIFY(dialog.running());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QVERIFY2(dialog.statusText().contains(QStringLiteral("no graded specimens match lot NO-SUCH-LOT")),
             qPrintable(dialog.statusText()));
    QVERIFY(!QFileInfo::exists(dialog.pdfPath()));

    ResultQuery lot_a;
    lot_a.lot = "LOT-A";
    lot_a.test_method = "AATCC TM124";
    dialog.setQuery(lot_a);
    QVERIFY(dialog.startExport());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 60000);
    QVERIFY2(finished.at(1).at(0).toBool(), qPrintable(dialog.statusText()));
    const std::string text = Pdftotext(dialog.pdfPath());
    for (const char* required : {"Summary Report", "E-1", "E-2", "lot LOT-A, method AATCC TM124"}) {
      QVERIFY2(text.find(required) != std::string::npos, required);
    }
    QVERIFY(text.find("E-3") == std::string::npos);
    const auto csv = ParseCsv(ReadFileBytes(dialog.csvPath().toStdString()));
    QCOMPARE(csv.size(), std::size_t(3));  // header + 2
    // Both files came from a job of the queue.
    bool export_job = false;
    for (const JobSnapshot& job : queue.Jobs()) {
      if (job.name.find("Export report") == 0 && job.state == JobState::kDone) export_job = true;
    }
    QVERIFY(export_job);
  }

  void repeatabilityDialogShowsTheSpread() {
    const QString db = dir_.filePath(QStringLiteral("study.sqlite"));
    {
      auto store = ResultsStore::Open(db.toStdString());
      for (double sa : {3.0, 3.5, 3.0, 3.5}) AddGraded(*store, "R-1", "L", sa, "RS-1");
      AddGraded(*store, "R-1", "L", 1.0);  // not a repetition of the study
    }
    RepeatabilityDialog dialog(db, QStringLiteral("RS-1"), ReportOptions{});
    QVERIFY2(dialog.load(), qPrintable(dialog.statusText()));
    QCOMPARE(dialog.study().repetitions, 4);
    QCOMPARE(dialog.table()->item(0, 0)->text(), QStringLiteral("AATCC TM124 grade"));
    QCOMPARE(dialog.table()->item(0, 2)->text(), QStringLiteral("3.2500"));
    QCOMPARE(dialog.table()->item(0, 4)->text(), QStringLiteral("0.5000"));
    const QString csv = dir_.filePath(QStringLiteral("study.csv"));
    QVERIFY(dialog.exportCsv(csv));
    QCOMPARE(ParseCsv(ReadFileBytes(csv.toStdString())).size(), std::size_t(1 + dialog.table()->rowCount()));
    RepeatabilityDialog none(db, QStringLiteral("RS-NONE"), ReportOptions{});
    QVERIFY(!none.load());
    QVERIFY(none.statusText().contains(QStringLiteral("at least 2")));
  }

  void readOnlyDatabaseDisablesCapturesWithTheReason() {
    JobQueue queue;
    JobEventBridge events(queue);
    CaptureSessionOptions options;
    options.db_path = dir_.filePath(QStringLiteral("ro.sqlite")).toStdString();
    options.simulated_scale = 1.0 / 6;
    options.read_only_reason = "the results database 'ro.sqlite' is read-only for this user";
    CaptureSession session(queue, events, options);
    QSettings settings(dir_.filePath(QStringLiteral("ro.conf")), QSettings::IniFormat);
    CapturePanel panel(session, settings);
    QVERIFY(!panel.findChild<QPushButton*>(QStringLiteral("captureButton"))->isEnabled());
    QVERIFY(panel.statusLabel()->text().contains(QStringLiteral("read-only")));
    panel.setSpecimenCode(QStringLiteral("RO-1"));
    QVERIFY(!panel.captureAndGrade());
    QVERIFY(panel.statusLabel()->text().contains(QStringLiteral("Captures are disabled")));
    QVERIFY(panel.regradeButton()->isHidden());
    QVERIFY(session.startTest("T-RO", "AATCC TM124").contains(QStringLiteral("read-only")));
    QVERIFY_THROWS_EXCEPTION(Error, session.regrade(1, "RO-1"));
    QVERIFY(queue.Jobs().empty());
  }

  // ---- end to end on the simulated rig ----

  void openWindow() {
    settings_ = std::make_unique<QSettings>(dir_.filePath(QStringLiteral("fabricqa.conf")), QSettings::IniFormat);
    settings_->setValue(QStringLiteral("general/language"), QStringLiteral("en"));
    // 1/6 of the sensor (648 x 432): seven grades stay quick; the grading itself is what
    // test_ui_capture checks at quarter scale.
    settings_->setValue(QStringLiteral("capture/simulated_scale"), 1.0 / 6);
    queue_ = std::make_unique<JobQueue>();
    languages_ = std::make_unique<LanguageManager>();
    window_ = std::make_unique<MainWindow>(*queue_, *settings_, *languages_);
    QVERIFY(window_->capturePanel());
    QVERIFY(window_->findChild<WorkflowLinks*>());
  }

  void triplicateTestGradesThreeSpecimens() {
    CapturePanel* panel = window_->capturePanel();
    panel->setMode(CapturePanel::Mode::kTriplicate);
    panel->setSpecimenCode(QStringLiteral("TRI-1"));
    QVERIFY(!panel->captureAndGrade());  // no test started yet
    QVERIFY(panel->statusLabel()->text().contains(QStringLiteral("Start a test first")));
    QVERIFY(panel->startTest(QStringLiteral("T-100")));
    QVERIFY(!panel->startTest(QStringLiteral("T-100")));  // the ID is taken now
    QVERIFY(panel->startTest(QStringLiteral("T-101")));
    QSignalSpy finished(window_->captureSession(), &CaptureSession::gradeFinished);
    QSignalSpy failed(window_->captureSession(), &CaptureSession::gradeFailed);
    for (const char* code : {"TRI-1", "TRI-2", "TRI-3"}) {
      panel->setSpecimenCode(QString::fromLatin1(code));
      QVERIFY2(panel->captureAndGrade(), qPrintable(panel->statusLabel()->text()));
    }
    QCOMPARE(panel->testSpecimensQueued(), 3);
    panel->setSpecimenCode(QStringLiteral("TRI-4"));
    QVERIFY(!panel->captureAndGrade());  // a test has 3 specimens
    panel->setSpecimenCode(QString());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() + failed.count() == 3, 600000);
    QCOMPARE(failed.count(), 0);

    auto store = ResultsStore::Open(ResultsStore::DefaultPath(), SqliteDb::Mode::kReadOnly);
    const auto test = store->GetTest("T-101");
    QVERIFY(test);
    QCOMPARE(test->specimen_ids.size(), std::size_t(3));
    QCOMPARE(test->test_method, std::string("AATCC TM124"));
    ResultPanel* results = window_->resultPanel();
    QVERIFY(results->showSpecimen(QString::fromStdString(ResultsStore::DefaultPath()), QStringLiteral("TRI-3")));
    const QString line = results->testGradeText();
    QVERIFY2(line.contains(QStringLiteral("Test T-101 (3 of 3")), qPrintable(line));
    for (const char* code : {"TRI-1", "TRI-2", "TRI-3"}) QVERIFY2(line.contains(QLatin1String(code)), qPrintable(line));
    // The test grade is the mean of the three, to the nearest tenth (AATCC TM124).
    ResultQuery q;
    q.test_code = "T-101";
    std::vector<double> grades;
    for (const auto& row : store->Query(q)) grades.push_back(row.EffectiveGrade("AATCC TM124"));
    QCOMPARE(grades.size(), std::size_t(3));
    const double expected = std::round((grades[0] + grades[1] + grades[2]) / 3 * 10) / 10;
    QVERIFY2(line.contains(QStringLiteral("<b>%1</b>").arg(FormatGrade("AATCC TM124", expected))), qPrintable(line));
    panel->setMode(CapturePanel::Mode::kSingle);
  }

  void repeatabilityStudyReportsTheSpread() {
    CapturePanel* panel = window_->capturePanel();
    panel->setMode(CapturePanel::Mode::kRepeatability);
    panel->setRepetitions(2);
    panel->setSpecimenCode(QStringLiteral("REP-1"));
    QSignalSpy study(window_->captureSession(), &CaptureSession::studyFinished);
    QVERIFY2(panel->captureAndGrade(), qPrintable(panel->statusLabel()->text()));
    QTRY_VERIFY_WITH_TIMEOUT(study.count() == 1, 600000);
    QCOMPARE(study.at(0).at(2).toInt(), 0);  // no repetition failed
    QCOMPARE(study.at(0).at(0).toString(), panel->lastStudy());
    RepeatabilityDialog* dialog = window_->findChild<WorkflowLinks*>()->repeatabilityDialog();
    QVERIFY(dialog);
    QCOMPARE(dialog->study().repetitions, 2);
    QVERIFY(dialog->table()->rowCount() > 3);
    // One specimen, two captures re-placed (the simulated placement differs), both in the study.
    auto store = ResultsStore::Open(ResultsStore::DefaultPath(), SqliteDb::Mode::kReadOnly);
    ResultQuery q;
    q.study = panel->lastStudy().toStdString();
    const auto rows = store->Query(q);
    QCOMPARE(rows.size(), std::size_t(2));
    QCOMPARE(rows[0].specimen.id, rows[1].specimen.id);
    QVERIFY(rows[0].capture.left_sha256 != rows[1].capture.left_sha256);
    const auto a = CaptureSession::Replaced(sim::SpecimenSpec{}, 0), b = CaptureSession::Replaced(sim::SpecimenSpec{}, 1);
    QVERIFY(a.tilt_deg != b.tilt_deg && a.seed == b.seed);
    const QString pdf = dir_.filePath(QStringLiteral("rep.pdf"));
    QVERIFY(dialog->exportPdf(pdf));
    QVERIFY(Pdftotext(pdf).find("REP-1") != std::string::npos);
    dialog->close();
    panel->setMode(CapturePanel::Mode::kSingle);
  }

  void usedIdOffersReGradeAndHistoryReGradeKeepsTheOldResult() {
    CapturePanel* panel = window_->capturePanel();
    panel->setSpecimenCode(QStringLiteral("TRI-1"));
    QVERIFY(!panel->captureAndGrade());
    QVERIFY(panel->statusLabel()->text().contains(QStringLiteral("already used")));
    QVERIFY(panel->statusLabel()->text().contains(QStringLiteral("new ID")));
    QVERIFY(!panel->regradeButton()->isHidden());
    QSignalSpy finished(window_->captureSession(), &CaptureSession::gradeFinished);
    QSignalSpy failed(window_->captureSession(), &CaptureSession::gradeFailed);
    QVERIFY(panel->regradeRefusedSpecimen());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() + failed.count() == 1, 600000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.at(0).at(1).toString()));

    // From the history: select TRI-2 and re-grade it.
    HistoryPanel* history = window_->historyPanel();
    QVERIFY(history->refresh());
    int row = -1;
    for (int i = 0; i < history->table()->rowCount(); ++i) {
      if (history->table()->item(i, 1)->text() == QLatin1String("TRI-2")) row = i;
    }
    QVERIFY(row >= 0);
    QCOMPARE(history->table()->item(row, 7)->text(), QStringLiteral("T-101"));  // Test / study
    history->table()->selectRow(row);
    QCOMPARE(history->selectedRow(), row);
    history->findChild<QPushButton*>(QStringLiteral("historyRegradeButton"))->click();
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() + failed.count() == 2, 600000);
    QCOMPARE(failed.count(), 0);

    auto store = ResultsStore::Open(ResultsStore::DefaultPath(), SqliteDb::Mode::kReadOnly);
    for (const char* code : {"TRI-1", "TRI-2"}) {
      ResultQuery all;
      all.specimen_code = code;
      all.latest_only = false;
      const auto rows = store->Query(all);
      QCOMPARE(rows.size(), std::size_t(2));  // the old result and the re-grade
      QCOMPARE(rows[0].capture.id, rows[1].capture.id);
      QCOMPARE(rows[1].measurement.regrade_of, rows[0].measurement.id);
    }
    QVERIFY(window_->resultPanel()->findChild<QLabel*>(QStringLiteral("regradeNote")));
    // The test still has its three specimens, graded once each in the history.
    QCOMPARE(store->GetTest("T-101")->specimen_ids.size(), std::size_t(3));
  }

  void cleanupTestCase() {
    window_.reset();
    queue_.reset();
  }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<QSettings> settings_;
  std::unique_ptr<JobQueue> queue_;
  std::unique_ptr<LanguageManager> languages_;
  std::unique_ptr<MainWindow> window_;
};

FABRICQA_QTEST_MAIN(TestWorkflow)
#include "test_workflow.moc"
