// The calibration wizard end to end on the simulated rig at 1/6 of the reference resolution:
// choose and print a chessboard, let the scripted simulated operator present it while the wizard
// auto-captures still, new views (detection and calibration run on the rendered images), compute
// in the job queue, drop a view and recompute, save and activate.
#include <QLabel>
#include <QAction>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

#include <filesystem>
#include <fstream>

#include "core/calib/calibration_store.h"
#include "core/camera/camera_device.h"
#include "core/jobs/job_queue.h"
#include "core/pipeline/simulated_rig.h"
#include "tests/ui/ui_test_main.h"
#include "ui/calib/calib_capture_page.h"
#include "ui/calib/calib_review_page.h"
#include "ui/calib/calib_wizard.h"
#include "ui/i18n/language_manager.h"
#include "ui/main_window.h"

using namespace fabricqa;
using namespace fabricqa::ui;

class TestCalibWizard : public QObject {
  Q_OBJECT

 private slots:
  void simulatedRigCalibratesEndToEnd() {
    QTemporaryDir dir;
    SimulatedRigOptions rig_options;
    rig_options.rig.scale = 1.0 / 6;      // captures 648 x 432
    rig_options.preview_scale = 1.0 / 8;  // live frames 486 x 324
    rig_options.render.target_supersampling = 2;
    rig_options.live_fps = 5;             // the guidance needs a few frames a second
    auto rig = std::make_shared<SimulatedRig>(rig_options);
    rig->left_device()->Open();
    rig->right_device()->Open();
    JobQueue queue;
    CalibWizardOptions options;
    options.calibrations_dir = dir.filePath(QStringLiteral("calibrations")).toStdString();
    options.simulated_poses = 12;
    options.preview_detection_interval_ms = 300;
    CalibWizard wizard(queue, rig->left_device(), rig->right_device(), rig, options);
    wizard.show();

    // Page 1: the target, and its printable PDF.
    TargetSpec chess = TargetSpec::DefaultFor(TargetType::kChessboard);
    chess.spacing = 15;
    wizard.setTarget(chess);
    const QString pdf = dir.filePath(QStringLiteral("target.pdf"));
    QCOMPARE(wizard.printTarget(pdf), QString());
    std::ifstream in(pdf.toStdString(), std::ios::binary);
    std::string head(5, '\0');
    in.read(head.data(), 5);
    QCOMPARE(QString::fromStdString(head), QStringLiteral("%PDF-"));
    TargetSpec huge = chess;
    huge.cols = 40, huge.rows = 40, huge.spacing = 100;
    wizard.setTarget(huge);
    QVERIFY(!wizard.printTarget(dir.filePath(QStringLiteral("huge.pdf"))).isEmpty());  // does not fit the paper
    wizard.setTarget(chess);

    // Page 2: live guidance and auto-capture while the simulated target steps through its poses.
    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibWizard::kCapturePage));
    CalibCapturePage* capture = wizard.capturePage();
    QVERIFY(capture->live());
    QVERIFY(rig->targetPlaced());
    QTRY_VERIFY_WITH_TIMEOUT(capture->detectionsDone() > 0, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(capture->view(0)->pointsShown() == chess.PointCount(), 60000);
    const int wanted = 4;
    int last_count = 0;
    for (int round = 0; round < 40 && static_cast<int>(wizard.views().size()) < wanted; ++round) {
      // A pose that adds nothing is never captured: then step the simulated operator on by hand.
      if (!QTest::qWaitFor([&] { return static_cast<int>(wizard.views().size()) > last_count; }, 5000) &&
          !wizard.capturing()) {
        QVERIFY(capture->nextSimulatedPose());
      }
      last_count = static_cast<int>(wizard.views().size());
    }
    qInfo("views captured: %d, preview detections: %d", last_count, capture->detectionsDone());
    QTRY_VERIFY_WITH_TIMEOUT(!wizard.capturing(), 60000);
    QVERIFY(static_cast<int>(wizard.views().size()) >= wanted);
    for (const CalibView& v : wizard.views()) {
      QVERIFY2(v.left_detection.quality.usable, v.left_detection.quality.reason.c_str());
      QVERIFY2(v.right_detection.quality.usable, v.right_detection.quality.reason.c_str());
      QCOMPARE(v.left.size(), cv::Size(648, 432));
    }
    // The guidance saw the views: bars moved, cells covered, hints given.
    QVERIFY(capture->progress().x > 0);
    QVERIFY(capture->coverage(0).CoveredFraction() > 0.2);
    QVERIFY(!capture->hintText().isEmpty());
    QVERIFY(capture->isComplete());

    // Page 3: compute in the queue, then review.
    QSignalSpy computed(&wizard, &CalibWizard::computed);
    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibWizard::kReviewPage));
    QVERIFY(!capture->live());
    QTRY_VERIFY_WITH_TIMEOUT(computed.count() == 1, 120000);
    QVERIFY(wizard.result().has_value());
    const StereoCalibration truth = rig->Calibration();
    const StereoCalibration& first = wizard.result()->calibration;
    QCOMPARE(int(wizard.result()->report.pair_names.size()), int(wizard.views().size()));
    QVERIFY2(std::abs(first.K1(0, 0) / truth.K1(0, 0) - 1) < 0.01, qPrintable(QString::number(first.K1(0, 0))));
    QVERIFY2(std::abs(first.baseline_mm() / truth.baseline_mm() - 1) < 0.01, qPrintable(QString::number(first.baseline_mm())));
    CalibReviewPage* review = wizard.reviewPage();
    QCOMPARE(review->chartCategoryCount(), int(wizard.views().size()));
    QVERIFY(review->parameters()->rowCount() >= 9);
    QVERIFY(review->parameters()->item(0, 1)->text().contains(QChar(0x00b1)));  // fx with its sigma
    QVERIFY(review->verticalError()->text().contains(QStringLiteral("px RMS")));
    QVERIFY(!wizard.rectifiedPreview().isNull());
    QVERIFY(review->isComplete());

    // Drop a view (what a click on its bars does): recomputed without it.
    const int n = static_cast<int>(wizard.views().size());
    review->toggleView(1);
    QVERIFY(wizard.views()[1].dropped);
    QTRY_VERIFY_WITH_TIMEOUT(computed.count() == 2, 120000);
    QCOMPARE(int(wizard.result()->report.pair_names.size()), n - 1);
    for (const std::string& name : wizard.result()->report.pair_names) QVERIFY(name != wizard.views()[1].name);
    QCOMPARE(review->chartCategoryCount(), n);  // the dropped view stays on the chart, marked

    // Page 4: save and activate.
    QVERIFY(ActiveCalibrationId(options.calibrations_dir).empty());
    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibWizard::kSavePage));
    auto* save = wizard.findChild<QPushButton*>(QStringLiteral("saveCalibration"));
    QVERIFY(save && save->isEnabled());
    QSignalSpy saved(&wizard, &CalibWizard::saved);
    save->click();
    QCOMPARE(saved.count(), 1);
    const std::string id = wizard.result()->calibration.meta.id;
    QCOMPARE(QString::fromStdString(ActiveCalibrationId(options.calibrations_dir)), QString::fromStdString(id));
    QVERIFY(std::filesystem::exists(wizard.savedPath().toStdString()));
    const StereoCalibration active = *ReadActiveCalibration(options.calibrations_dir);
    QCOMPARE(active.meta.source, std::string("calibration wizard"));
    QCOMPARE(active.meta.views.size(), std::size_t(n - 1));

    // Closing puts the specimen back on the simulated table.
    wizard.accept();
    QVERIFY(!rig->targetPlaced());
  }

  void toolsMenuOpensTheWizardOnTheSessionRig() {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("fabricqa.conf")), QSettings::IniFormat);
    settings.setValue(QStringLiteral("general/language"), QStringLiteral("en"));
    settings.setValue(QStringLiteral("capture/simulated_scale"), 0.125);
    JobQueue queue;
    LanguageManager languages;
    MainWindow window(queue, settings, languages);
    auto* action = window.findChild<QAction*>(QStringLiteral("calibrateAction"));
    QVERIFY(action);
    QVERIFY(!action->text().isEmpty());
    action->trigger();
    auto* wizard = window.findChild<CalibWizard*>();
    QVERIFY(wizard);
    QTRY_VERIFY(wizard->isVisible());
    QVERIFY(wizard->simulatedRig());
    QCOMPARE(wizard->currentId(), int(CalibWizard::kTargetPage));
    wizard->reject();
  }
};

FABRICQA_QTEST_MAIN(TestCalibWizard)
#include "test_calib_wizard.moc"
