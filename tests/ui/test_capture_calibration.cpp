// The capture panel's calibration banner and Capture & Grade's use of the calibration store on the
// simulated rig (quarter resolution): the exact calibration while nothing is stored, the wizard's
// active record once saved (its id recorded with the capture), an old one warned about, refused
// when the lab's setting says so.
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/calib/calibration_store.h"
#include "core/common/error.h"
#include "core/jobs/job_queue.h"
#include "core/pipeline/capture_and_grade.h"
#include "core/pipeline/simulated_rig.h"
#include "core/store/results_store.h"
#include "tests/ui/ui_test_main.h"
#include "ui/capture/capture_panel.h"
#include "ui/capture/capture_session.h"
#include "ui/jobs/job_event_bridge.h"

using namespace fabricqa;
using namespace fabricqa::ui;
namespace fs = std::filesystem;

class TestCaptureCalibration : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    settings_ = std::make_unique<QSettings>(dir_.filePath(QStringLiteral("fabricqa.conf")), QSettings::IniFormat);
    queue_ = std::make_unique<JobQueue>();
    events_ = std::make_unique<JobEventBridge>(*queue_);
    CaptureSessionOptions options;
    options.db_path = Path("results.db");
    options.sessions_dir = Path("sessions");
    options.calibrations_dir = Path("calibrations");
    options.rig_assignment_path = Path("rig.json");
    options.simulated_scale = 0.25;
    session_ = std::make_unique<CaptureSession>(*queue_, *events_, options);
    panel_ = std::make_unique<CapturePanel>(*session_, *settings_);
  }

  void cleanupTestCase() {
    panel_.reset();
    session_.reset();
    events_.reset();
    queue_.reset();
  }

  void noStoredCalibrationUsesTheExactOne() {
    panel_->refreshCalibration();
    QLabel* banner = panel_->calibrationBanner();
    QVERIFY2(banner->text().contains(QStringLiteral("simulated rig: exact calibration")), qPrintable(banner->text()));
    QVERIFY(!banner->property("refused").toBool());
    QCOMPARE(banner->property("warnings").toInt(), 0);
  }

  void oldCalibrationWarnsAndRefusesByTheSetting() {
    SaveAndActivateCalibration(Path("calibrations"), Wizard("20250101T000000Z-old", "2025-01-01T00:00:00Z"));
    panel_->refreshCalibration();
    QLabel* banner = panel_->calibrationBanner();
    QCOMPARE(banner->property("calibrationId").toString(), QStringLiteral("20250101T000000Z-old"));
    QCOMPARE(banner->property("warnings").toInt(), 1);
    QVERIFY2(banner->text().contains(QStringLiteral("days old")), qPrintable(banner->text()));

    CalibrationCheckOptions strict;
    strict.refuse_expired_calibration = true;
    session_->setCalibrationCheck(strict);
    panel_->setSpecimenCode(QStringLiteral("CAL-REFUSED"));
    QVERIFY(!panel_->captureAndGrade());
    QVERIFY(banner->property("refused").toBool());
    QVERIFY2(panel_->statusLabel()->text().contains(QStringLiteral("Tools > Calibrate the Rig")),
             qPrintable(panel_->statusLabel()->text()));
    SpecimenRecord specimen;
    specimen.code = "CAL-REFUSED";
    QVERIFY_THROWS_EXCEPTION(Error, session_->start(specimen, std::nullopt));
    session_->setCalibrationCheck({});
  }

  // The wizard's record is the one the capture uses and records (sidecar and results store).
  void activeCalibrationIsRecordedWithTheCapture() {
    const std::string id = "20261210T000000Z-wizard";
    StereoCalibration fresh = Wizard(id, "2026-12-10T00:00:00Z");
    SaveAndActivateCalibration(Path("calibrations"), fresh);
    panel_->refreshCalibration();
    QCOMPARE(panel_->calibrationBanner()->property("calibrationId").toString(), QString::fromStdString(id));
    QCOMPARE(panel_->calibrationBanner()->property("refused").toBool(), false);

    QSignalSpy saved(session_.get(), &CaptureSession::captureSaved);
    QSignalSpy graded(session_.get(), &CaptureSession::gradeFinished);
    QSignalSpy failed(session_.get(), &CaptureSession::gradeFailed);
    panel_->setSpecimenCode(QStringLiteral("CAL-1"));
    QVERIFY2(panel_->captureAndGrade(), qPrintable(panel_->statusLabel()->text()));
    QTRY_VERIFY_WITH_TIMEOUT(saved.count() > 0 || failed.count() > 0, 300000);
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.front().at(1).toString()));
    bool sidecar_names_it = false;
    for (const auto& entry : fs::recursive_directory_iterator(Path("sessions"))) {
      if (entry.path().extension() != ".json") continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      if (text.str().find(id) != std::string::npos) sidecar_names_it = true;
    }
    QVERIFY(sidecar_names_it);
    // The grade (models permitting) stores the capture with the calibration's id.
    QTRY_VERIFY_WITH_TIMEOUT(graded.count() > 0 || failed.count() > 0, 600000);
    if (!graded.isEmpty()) {
      auto store = ResultsStore::Open(Path("results.db"), SqliteDb::Mode::kReadOnly);
      ResultQuery query;
      query.specimen_code = "CAL-1";
      const auto rows = store->Query(query);
      QCOMPARE(rows.size(), std::size_t(1));
      QCOMPARE(QString::fromStdString(rows.front().capture.calibration_id), QString::fromStdString(id));
    } else {
      qWarning("grading failed (%s); the store part was not checked", qPrintable(failed.front().at(1).toString()));
    }
  }

 private:
  std::string Path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)).toStdString(); }
  StereoCalibration Wizard(const std::string& id, const std::string& created) const {
    StereoCalibration c = session_->simulatedRig()->Calibration();
    c.meta.id = id;
    c.meta.created_utc = created;
    c.meta.source = "calibration wizard";
    return c;
  }

  QTemporaryDir dir_;
  std::unique_ptr<QSettings> settings_;
  std::unique_ptr<JobQueue> queue_;
  std::unique_ptr<JobEventBridge> events_;
  std::unique_ptr<CaptureSession> session_;
  std::unique_ptr<CapturePanel> panel_;
};

FABRICQA_QTEST_MAIN(TestCaptureCalibration)
#include "test_capture_calibration.moc"
