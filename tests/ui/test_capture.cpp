// The operator's workflow end to end on the simulated rig (at quarter resolution): Capture &
// Grade writes the pair, grades it in the queue, stores a row and the results panel shows the
// grades; a used specimen ID is refused before capture; an override needs a reason; exports are
// written from the stored row; the live preview delivers frames on the GUI thread.
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QSignalSpy>
#include <QTabWidget>
#include <QThread>

#include <filesystem>

#include "core/common/paths.h"
#include "core/jobs/job_queue.h"
#include "core/report/result_fields.h"
#include "core/store/results_store.h"
#include "tests/ui/ui_test_main.h"
#include "ui/capture/capture_panel.h"
#include "ui/capture/capture_session.h"
#include "ui/capture/live_preview.h"
#include "ui/i18n/language_manager.h"
#include "ui/main_window.h"
#include "ui/results/history_panel.h"
#include "ui/results/override_dialog.h"
#include "ui/results/result_panel.h"
#include "ui/viewer/surface_viewer.h"

using namespace fabricqa;
using namespace fabricqa::ui;
namespace fs = std::filesystem;

class TestCapture : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    settings_dir_ = std::make_unique<QTemporaryDir>();
    settings_ = std::make_unique<QSettings>(settings_dir_->filePath(QStringLiteral("fabricqa.conf")),
                                            QSettings::IniFormat);
    settings_->setValue(QStringLiteral("general/language"), QStringLiteral("en"));
    settings_->setValue(QStringLiteral("capture/simulated_scale"), 0.25);
    queue_ = std::make_unique<JobQueue>();
    languages_ = std::make_unique<LanguageManager>();
    window_ = std::make_unique<MainWindow>(*queue_, *settings_, *languages_);
    window_->show();
    QVERIFY(window_->capturePanel());
    QVERIFY(window_->captureSession()->simulated());
    // The database is the user's default one, inside the temporary XDG_DATA_HOME of this suite.
    QVERIFY(QString::fromStdString(window_->captureSession()->dbPath()).startsWith(qEnvironmentVariable("XDG_DATA_HOME")));
  }

  void cleanupTestCase() {
    window_.reset();
    queue_.reset();
  }

  // First: the session keeps the models once loaded, so this must run before a grade succeeds.
  void missingModelFailsVisiblyAndKeepsThePair() {
    QTemporaryDir empty_resources;
    qputenv("FABRICQA_RESOURCES", empty_resources.path().toUtf8());
    CapturePanel* panel = window_->capturePanel();
    panel->setSpecimenCode(QStringLiteral("UI-NOMODEL"));
    QSignalSpy failed(window_->captureSession(), &CaptureSession::gradeFailed);
    QVERIFY(panel->captureAndGrade());
    ResultPanel* results = window_->resultPanel();
    QTRY_VERIFY_WITH_TIMEOUT(failed.count() > 0, 600000);
    qunsetenv("FABRICQA_RESOURCES");
    QVERIFY(!results->row().has_value());
    QVERIFY2(results->message().contains(empty_resources.path()), qPrintable(results->message()));
    QVERIFY2(results->message().contains(QStringLiteral("the pair is kept")), qPrintable(results->message()));
    // The Jobs dock lists the failed job with the same message.
    bool failed_job = false;
    for (const JobSnapshot& job : queue_->Jobs()) {
      if (job.name == "Capture UI-NOMODEL" && job.state == JobState::kFailed &&
          job.error.find(empty_resources.path().toStdString()) != std::string::npos) {
        failed_job = true;
      }
    }
    QVERIFY(failed_job);
    QVERIFY(!window_->captureSession()->busy("UI-NOMODEL"));
  }

  void captureAndGradeStoresAndShowsTheGrade() {
    CapturePanel* panel = window_->capturePanel();
    panel->findChild<QLineEdit*>(QStringLiteral("specimenIdEdit"))->setText(QStringLiteral("UI-0001"));
    panel->findChild<QLineEdit*>(QStringLiteral("lotEdit"))->setText(QStringLiteral("LOT-7"));
    panel->findChild<QLineEdit*>(QStringLiteral("operatorEdit"))->setText(QStringLiteral("tester"));
    QVERIFY(panel->simulatedSpecimen().has_value());
    QSignalSpy finished(window_->captureSession(), &CaptureSession::gradeFinished);
    QSignalSpy failed(window_->captureSession(), &CaptureSession::gradeFailed);
    // Enter in the ID field starts, as a barcode scanner's Enter does.
    QTest::keyClick(panel->findChild<QLineEdit*>(QStringLiteral("specimenIdEdit")), Qt::Key_Return);
    QVERIFY(window_->captureSession()->busy("UI-0001"));
    QVERIFY(panel->specimen().code.empty());  // ready for the next scan

    ResultPanel* results = window_->resultPanel();
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() + failed.count() > 0, 800000);
    QVERIFY2(finished.count() == 1 && results->row().has_value(), qPrintable(results->message()));
    QCOMPARE(QString::fromStdString(results->row()->specimen.code), QStringLiteral("UI-0001"));
    QVERIFY(results->gradeText(QStringLiteral("AATCC TM124")).startsWith(QStringLiteral("SA-")));
    QVERIFY(!results->gradeText(QStringLiteral("ASTM D3512")).isEmpty());
    QVERIFY(QFileInfo::exists(results->heightMapPath()));
    if (auto* open3d = results->findChild<QPushButton*>(QStringLiteral("open3dButton"))) QVERIFY(open3d->isEnabled());

    auto store = ResultsStore::Open(ResultsStore::DefaultPath(), SqliteDb::Mode::kReadOnly);
    ResultQuery query;
    query.specimen_code = "UI-0001";
    const auto rows = store->Query(query);
    QCOMPARE(rows.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(rows[0].specimen.lot), QStringLiteral("LOT-7"));
    QVERIFY(fs::exists(rows[0].capture.left_path));
    QVERIFY(fs::exists(rows[0].capture.right_path));
    QVERIFY(fs::exists(fs::path(rows[0].capture.left_path).parent_path() / "calib.yaml"));
    QVERIFY(fs::path(rows[0].capture.left_path).string().rfind(SessionsDir(), 0) == 0);
    // Smoothness, pilling and (with the shipped fuzzing model) the Cotton Inc. fuzzing grade.
    QCOMPARE(rows[0].measurement.grades.size(), std::size_t(3));
    QCOMPARE(QString::fromStdString(rows[0].measurement.grades[2].standard),
             QStringLiteral("Cotton Incorporated fuzzing scale"));

    HistoryPanel* history = window_->historyPanel();
    QVERIFY(history->refresh());
    QCOMPARE(history->table()->rowCount(), 1);
    QCOMPARE(history->table()->item(0, 1)->text(), QStringLiteral("UI-0001"));
  }

  void usedSpecimenIdIsRefusedBeforeCapture() {
    CapturePanel* panel = window_->capturePanel();
    const std::size_t jobs_before = queue_->Jobs().size();
    panel->findChild<QLineEdit*>(QStringLiteral("specimenIdEdit"))->setText(QStringLiteral("UI-0001"));
    QVERIFY(!panel->captureAndGrade());
    QVERIFY2(panel->statusLabel()->text().contains(QStringLiteral("already used")),
             qPrintable(panel->statusLabel()->text()));
    QCOMPARE(queue_->Jobs().size(), jobs_before);
    panel->findChild<QLineEdit*>(QStringLiteral("specimenIdEdit"))->clear();
  }

  void overrideNeedsAReason() {
    ResultPanel* results = window_->resultPanel();
    QVERIFY(results->row().has_value());
    const QString before = results->gradeText(QStringLiteral("ASTM D3512"));
    QString problem;
    QVERIFY(!results->overrideGrade(QStringLiteral("ASTM D3512"), 1.5, QStringLiteral("tester"), QStringLiteral("  "),
                                    &problem));
    QVERIFY(problem.contains(QStringLiteral("reason")));
    QCOMPARE(results->gradeText(QStringLiteral("ASTM D3512")), before);

    OverrideDialog dialog(QStringLiteral("ASTM D3512"), 3, GradesOfStandard("ASTM D3512"), QStringLiteral("tester"));
    dialog.show();
    dialog.accept();
    QVERIFY(dialog.isVisible());
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY(!dialog.findChild<QLabel*>(QStringLiteral("overrideProblem"))->text().isEmpty());
    // A value between the scale's grades is refused, in the dialog and in the panel.
    dialog.findChild<QPlainTextEdit*>(QStringLiteral("overrideReasonEdit"))->setPlainText(QStringLiteral("by eye"));
    dialog.findChild<QDoubleSpinBox*>(QStringLiteral("overrideGradeSpin"))->setValue(3.7);
    dialog.accept();
    QVERIFY(dialog.result() != QDialog::Accepted);
    QVERIFY(dialog.findChild<QLabel*>(QStringLiteral("overrideProblem"))->text().contains(QStringLiteral("3.7")));
    QVERIFY(!results->overrideGrade(QStringLiteral("ASTM D3512"), 3.7, QStringLiteral("tester"), QStringLiteral("by eye"),
                                    &problem));
    QVERIFY(problem.contains(QStringLiteral("3.7")));
    QCOMPARE(results->gradeText(QStringLiteral("ASTM D3512")), before);

    QVERIFY2(results->overrideGrade(QStringLiteral("ASTM D3512"), 1.5, QStringLiteral("tester"),
                                    QStringLiteral("pills hidden by lint, rated by eye"), &problem),
             qPrintable(problem));
    QCOMPARE(results->gradeText(QStringLiteral("ASTM D3512")), QStringLiteral("1.5"));
    auto store = ResultsStore::Open(ResultsStore::DefaultPath(), SqliteDb::Mode::kReadOnly);
    ResultQuery query;
    query.specimen_code = "UI-0001";
    const auto rows = store->Query(query);
    QCOMPARE(rows.size(), std::size_t(1));
    QCOMPARE(rows[0].overrides.size(), std::size_t(1));
    QCOMPARE(rows[0].EffectiveGrade("ASTM D3512"), 1.5);
    // The history shows the effective grade and that it was overridden.
    QTableWidget* history = window_->historyPanel()->table();
    QCOMPARE(history->rowCount(), 1);
    QVERIFY2(history->item(0, 5)->text().startsWith(QStringLiteral("1.5")), qPrintable(history->item(0, 5)->text()));
  }

  void exportsAreWrittenFromTheStoredRow() {
    ResultPanel* results = window_->resultPanel();
    QTemporaryDir out;
    const QString pdf = out.filePath(QStringLiteral("UI-0001.pdf"));
    const QString csv = out.filePath(QStringLiteral("UI-0001.csv"));
    QString problem;
    QVERIFY2(results->exportPdf(pdf, &problem), qPrintable(problem));
    QVERIFY2(results->exportCsv(csv, &problem), qPrintable(problem));
    QFile pdf_file(pdf);
    QVERIFY(pdf_file.open(QIODevice::ReadOnly));
    QVERIFY(pdf_file.read(5) == "%PDF-");
    QFile csv_file(csv);
    QVERIFY(csv_file.open(QIODevice::ReadOnly));
    const QByteArray text = csv_file.readAll();
    QVERIFY(text.contains("UI-0001"));
    QVERIFY(text.contains("LOT-7"));
  }

  void openIn3dShowsTheHeightMap() {
    ResultPanel* results = window_->resultPanel();
    if (!results->findChild<QPushButton*>(QStringLiteral("open3dButton"))) QSKIP("the 3D viewer is not built in");
    // VTK renders through GLX: only on an X server (xvfb-run with QT_QPA_PLATFORM=xcb).
    if (QGuiApplication::platformName() != QLatin1String("xcb")) QSKIP("the 3D viewer needs GLX (xcb platform)");
    QWidget* widget = results->open3d();
    QVERIFY(widget);
    auto* viewer = qobject_cast<SurfaceViewer*>(widget);
    QVERIFY(viewer);
    QVERIFY(QTest::qWaitForWindowExposed(viewer->window()));
    // Loaded on the viewer's thread, with the overlays the grade wrote next to the height map.
    QTRY_VERIFY_WITH_TIMEOUT(viewer->scene().hasSurface() && !viewer->isLoading(), 60000);
    QVERIFY(!viewer->scene().overlays().boundary_px.empty());
    QVERIFY(viewer->scene().overlays().reference_plane.has_value());
    QVERIFY(!viewer->scene().overlays().leveling.empty());
    QVERIFY2(viewer->scene().textured(), "the grade wrote images/surface_photo.jpg, the viewer drapes it");
    const QImage image = viewer->renderImage(QSize(320, 240));
    QCOMPARE(image.size(), QSize(320, 240));
    // Not a blank frame: the surface's colour map spans many colours.
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 4)
      for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
    QVERIFY(colours.size() > 20);
    viewer->window()->close();
  }

  void livePreviewDeliversFramesOnTheGuiThread() {
    LivePreview* preview = window_->capturePanel()->livePreview();
    int off_thread = 0;
    for (int i = 0; i < 2; ++i) {
      connect(preview->camera(i), &CameraPreview::frameShown, this, [&off_thread] {
        if (QThread::currentThread() != qApp->thread()) ++off_thread;
      });
    }
    preview->start();
    QVERIFY(preview->running());
    QTRY_VERIFY_WITH_TIMEOUT(preview->camera(0)->framesShown() >= 3 && preview->camera(1)->framesShown() >= 3, 120000);

    // A capture while live view runs: both go on, and the next specimen is graded as well.
    QSignalSpy finished(window_->captureSession(), &CaptureSession::gradeFinished);
    QSignalSpy failed(window_->captureSession(), &CaptureSession::gradeFailed);
    window_->capturePanel()->setSpecimenCode(QStringLiteral("UI-0002"));
    QVERIFY(window_->capturePanel()->captureAndGrade());
    const std::uint64_t before_capture = preview->camera(1)->framesShown();
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() + failed.count() > 0, 800000);
    QVERIFY2(finished.count() == 1, failed.isEmpty() ? "" : qPrintable(failed.first().at(1).toString()));
    QTRY_VERIFY_WITH_TIMEOUT(preview->camera(1)->framesShown() > before_capture + 2, 120000);
    QCOMPARE(QString::fromStdString(window_->resultPanel()->row()->specimen.code), QStringLiteral("UI-0002"));
    preview->stop();
    QVERIFY(!preview->running());
    QCOMPARE(off_thread, 0);
    QVERIFY(!preview->camera(0)->lastImage().isNull());
    QVERIFY(preview->camera(0)->lastImage().width() > 100);
    // Stopped means stopped: no frame is shown after stop() returned.
    const std::uint64_t shown = preview->camera(0)->framesShown();
    QTest::qWait(300);
    QCOMPARE(preview->camera(0)->framesShown(), shown);
  }

  void historyFiltersAndOpensARowInTheResultsPanel() {
    HistoryPanel* history = window_->historyPanel();
    QVERIFY(history->refresh());
    QCOMPARE(history->table()->rowCount(), 2);  // UI-0001 and UI-0002, newest first
    QCOMPARE(history->table()->item(0, 1)->text(), QStringLiteral("UI-0002"));
    history->findChild<QLineEdit*>(QStringLiteral("historySpecimenEdit"))->setText(QStringLiteral("UI-0001"));
    QVERIFY(history->refresh());
    QCOMPARE(history->table()->rowCount(), 1);
    history->findChild<QLineEdit*>(QStringLiteral("historyLotEdit"))->setText(QStringLiteral("no such lot"));
    QVERIFY(history->refresh());
    QCOMPARE(history->table()->rowCount(), 0);
    history->findChild<QLineEdit*>(QStringLiteral("historyLotEdit"))->clear();
    QVERIFY(history->refresh());
    history->openRow(0);
    QCOMPARE(QString::fromStdString(window_->resultPanel()->row()->specimen.code), QStringLiteral("UI-0001"));
    QCOMPARE(window_->centralTabs()->currentWidget(), static_cast<QWidget*>(window_->resultPanel()));
    QCOMPARE(window_->resultPanel()->gradeText(QStringLiteral("ASTM D3512")), QStringLiteral("1.5"));
  }

 private:
  std::unique_ptr<QTemporaryDir> settings_dir_;
  std::unique_ptr<QSettings> settings_;
  std::unique_ptr<JobQueue> queue_;
  std::unique_ptr<LanguageManager> languages_;
  std::unique_ptr<MainWindow> window_;
};

FABRICQA_QTEST_MAIN(TestCapture)
#include "test_capture.moc"
