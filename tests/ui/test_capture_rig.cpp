// The capture session on the rig the operator chose: two tethered cameras (the scripted
// libgphoto2 fake of the camera tests, no hardware) paired by the serials the rig file
// remembers, swapped by that file or by the swap action; one camera, none, or a camera claimed
// by gvfs (-53) leave the simulated rig active and say why; a real rig without a calibration for
// its serials refuses Capture & Grade; with one, the pair is written from the fake cameras; the
// panel remembers the choice and shows the tethered cameras' live view; a folder is replayed.
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/calib/calibration_store.h"
#include "core/camera/gphoto_errors.h"
#include "core/camera/rig_assignment.h"
#include "core/camera/stereo_rig.h"
#include "core/common/error.h"
#include "core/jobs/job_queue.h"
#include "core/pipeline/simulated_rig.h"
#include "tests/core/camera/camera_test_util.h"
#include "tests/core/camera/scripted_gphoto_api.h"
#include "tests/ui/ui_test_main.h"
#include "ui/capture/capture_panel.h"
#include "ui/capture/capture_session.h"
#include "ui/capture/live_preview.h"
#include "ui/jobs/job_event_bridge.h"

using namespace fabricqa;
using namespace fabricqa::ui;
using fabricqa::testing::GphotoOp;
using fabricqa::testing::ScriptedCamera;
using fabricqa::testing::ScriptedGphotoApi;
namespace fs = std::filesystem;

namespace {

constexpr int kPatienceMs = 8000;

ScriptedCamera Camera(const std::string& serial, const std::string& port) {
  ScriptedCamera c;
  c.serial = serial;
  c.port = port;
  c.widgets = fabricqa::testing::CanonWidgets();
  c.preview_bytes = fabricqa::testing::EncodedImage(".jpg", 96, 64, 1);
  c.capture_bytes = fabricqa::testing::EncodedImage(".jpg", 96, 64, std::stoi(serial));
  return c;
}

const RigChoice kTethered{RigKind::kTethered, {}};

}  // namespace

class TestCaptureRig : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
    api_ = std::make_shared<ScriptedGphotoApi>();
    queue_ = std::make_unique<JobQueue>();
    events_ = std::make_unique<JobEventBridge>(*queue_);
  }

  void cleanup() {
    panel_.reset();
    session_.reset();
    events_.reset();
    queue_.reset();
    api_.reset();
    dir_.reset();
  }

  void twoCamerasArePairedByTheRememberedSerials() {
    api_->AddCamera(Camera("1001", "usb:001,004"));
    api_->AddCamera(Camera("2002", "usb:001,005"));
    // The sides the CLI (or an earlier session) remembered: 2002 is the left camera, although it
    // sorts after 1001 and sits on the later port.
    WriteRigAssignments(Path("rig.json"), {{"2002", "1001", "Canon EOS 550D", "Canon EOS 550D"}});
    MakeSession();
    QVERIFY(session_->simulated());
    QVERIFY(Switch(kTethered));
    QVERIFY2(session_->rigProblem().isEmpty(), qPrintable(session_->rigProblem()));
    QVERIFY(!session_->simulated());
    QVERIFY(session_->simulatedRig() == nullptr);
    QCOMPARE(session_->rig().left().Identity().serial, std::string("2002"));
    QCOMPARE(session_->rig().right().Identity().serial, std::string("1001"));
    QVERIFY2(session_->rigDescription().contains(QStringLiteral("Tethered")), qPrintable(session_->rigDescription()));

    // The file says the other order: a rescan takes it.
    WriteRigAssignments(Path("rig.json"), {{"1001", "2002", "Canon EOS 550D", "Canon EOS 550D"}});
    QVERIFY(Switch(kTethered));
    QCOMPARE(session_->rig().left().Identity().serial, std::string("1001"));
    QCOMPARE(session_->rig().right().Identity().serial, std::string("2002"));

    // The swap action exchanges them and remembers it in the same file.
    QSignalSpy changed(session_.get(), &CaptureSession::rigChanged);
    QVERIFY(session_->swapSides().isEmpty());
    QCOMPARE(changed.count(), 1);
    QCOMPARE(session_->rig().left().Identity().serial, std::string("2002"));
    const std::vector<RigAssignment> rigs = ReadRigAssignments(Path("rig.json"));
    const RigAssignment* stored = FindRigAssignment(rigs, "1001", "2002");
    QVERIFY(stored != nullptr);
    QCOMPARE(stored->left_key, std::string("2002"));

    // Back to the simulated rig: the cameras are closed.
    QVERIFY(Switch({RigKind::kSimulated, {}}));
    QVERIFY(session_->simulated());
    QVERIFY(session_->rigProblem().isEmpty());
  }

  void aRealRigWithoutItsCalibrationIsRefused() {
    api_->AddCamera(Camera("1001", "usb:001,004"));
    api_->AddCamera(Camera("2002", "usb:001,005"));
    MakeSession();
    StereoCalibration calibration = session_->simulatedRig()->Calibration();
    QVERIFY(Switch(kTethered));
    QVERIFY(!session_->simulated());
    const CaptureCalibration chosen = session_->captureCalibration();
    QVERIFY(chosen.check.refused());
    const QString refusal = QString::fromStdString(chosen.check.refusal);
    QVERIFY2(refusal.contains(QStringLiteral("1001")) && refusal.contains(QStringLiteral("2002")), qPrintable(refusal));
    QVERIFY2(refusal.contains(QStringLiteral("Calibrate the Rig")), qPrintable(refusal));
    SpecimenRecord specimen;
    specimen.code = "REAL-1";
    QVERIFY_THROWS_EXCEPTION(Error, session_->start(specimen, std::nullopt));
    QCOMPARE(api_->Calls("1001", GphotoOp::kCapture), 0);

    // Calibrated for these serials (sides as the rig has them): the pair comes from the cameras.
    calibration.meta.id = "20261212T000000Z-tethered";
    calibration.meta.created_utc = "2026-12-12T00:00:00Z";
    calibration.meta.left_serial = session_->rig().left().Identity().serial;
    calibration.meta.right_serial = session_->rig().right().Identity().serial;
    SaveAndActivateCalibration(Path("calibrations"), calibration);
    QVERIFY2(!session_->captureCalibration().check.refused(), session_->captureCalibration().check.refusal.c_str());
    QSignalSpy saved(session_.get(), &CaptureSession::captureSaved);
    QSignalSpy failed(session_.get(), &CaptureSession::gradeFailed);
    session_->start(specimen, std::nullopt);
    // Grading these tiny random pictures may fail; the capture itself must have been saved.
    QTRY_VERIFY_WITH_TIMEOUT(saved.count() > 0 || failed.count() > 0, kPatienceMs);
    QCOMPARE(api_->Calls("1001", GphotoOp::kCapture), 1);
    QCOMPARE(api_->Calls("2002", GphotoOp::kCapture), 1);
    std::string sidecar;
    for (const auto& entry : fs::recursive_directory_iterator(Path("sessions"))) {
      if (entry.path().extension() != ".json" || entry.path().filename().string().rfind("pair_", 0) != 0) continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      sidecar = text.str();
    }
    QVERIFY2(sidecar.find("\"1001\"") != std::string::npos && sidecar.find("\"2002\"") != std::string::npos,
             sidecar.c_str());
    QVERIFY(sidecar.find("20261212T000000Z-tethered") != std::string::npos);
    queue_->WaitAll();
  }

  void oneCameraSaysSoAndStaysSimulated() {
    api_->AddCamera(Camera("1001", "usb:001,004"));
    MakeSession();
    QVERIFY(Switch(kTethered));
    QVERIFY(session_->simulated());
    QCOMPARE(session_->rigChoice().kind, RigKind::kTethered);
    const QString problem = session_->rigProblem();
    QVERIFY2(problem.contains(QStringLiteral("Only one camera")) && problem.contains(QStringLiteral("1001")) &&
                 problem.contains(QStringLiteral("second")),
             qPrintable(problem));
    QVERIFY2(session_->rigDescription().contains(QStringLiteral("Simulated rig")), qPrintable(session_->rigDescription()));
  }

  void noCameraIsTheSimulatedRigLabelledSimulated() {
    MakeSession();
    QVERIFY(Switch(kTethered));
    QVERIFY(session_->simulated());
    QVERIFY2(session_->rigProblem().contains(QStringLiteral("No tethered camera")), qPrintable(session_->rigProblem()));
    QVERIFY(session_->rigDescription().contains(QStringLiteral("Simulated rig")));
    QVERIFY(session_->rig().left().Identity().is_simulated);
  }

  void aCameraClaimedByGvfsShowsTheAdvice() {
    api_->AddCamera(Camera("1001", "usb:001,004"));
    api_->AddCamera(Camera("2002", "usb:001,005"));
    api_->FailAlways("2002", GphotoOp::kOpen, gp_result::kIoUsbClaim);
    MakeSession();
    QVERIFY(Switch(kTethered));
    QVERIFY(session_->simulated());
    const QString problem = session_->rigProblem();
    QVERIFY2(problem.contains(QString::fromStdString(GvfsClaimHint())), qPrintable(problem));
    QVERIFY2(problem.contains(QStringLiteral("-53")), qPrintable(problem));

    // Freed: Rescan pairs them.
    api_->FailAlways("2002", GphotoOp::kOpen, gp_result::kOk);
    QVERIFY(Switch(kTethered));
    QVERIFY2(!session_->simulated(), qPrintable(session_->rigProblem()));
  }

  void thePanelRemembersTheChoiceAndShowsTheCameras() {
    api_->AddCamera(Camera("1001", "usb:001,004"));
    api_->AddCamera(Camera("2002", "usb:001,005"));
    MakeSession();
    QSettings settings(QString::fromStdString(Path("fabricqa.conf")), QSettings::IniFormat);
    settings.setValue(QStringLiteral("capture/device"), QStringLiteral("gphoto2"));
    QSignalSpy changed(session_.get(), &CaptureSession::rigChanged);
    panel_ = std::make_unique<CapturePanel>(*session_, settings);
    QVERIFY(session_->rigSwitching());
    QVERIFY(changed.wait(kPatienceMs));
    QVERIFY(!session_->simulated());
    QVERIFY(panel_->simulatedSpecimenBox()->isHidden());
    QCOMPARE(panel_->rigCombo()->currentIndex(), static_cast<int>(RigKind::kTethered));
    QVERIFY(panel_->swapButton()->isEnabled());
    QVERIFY2(panel_->rigStatus()->text().contains(QStringLiteral("1001")), qPrintable(panel_->rigStatus()->text()));
    LivePreview* preview = panel_->livePreview();
    QVERIFY(preview->camera(0)->device() == session_->rig().left_device());
    QVERIFY(preview->camera(1)->device() == session_->rig().right_device());
    preview->start();
    QTRY_VERIFY_WITH_TIMEOUT(preview->camera(0)->framesShown() > 0 && preview->camera(1)->framesShown() > 0, kPatienceMs);
    QVERIFY(api_->Calls("1001", GphotoOp::kPreview) > 0);

    // Simulated rig chosen: live view of the cameras stops, the choice is remembered.
    QVERIFY(panel_->chooseRig({RigKind::kSimulated, {}}));
    QVERIFY(!preview->running());
    QVERIFY(changed.wait(kPatienceMs));
    QVERIFY(session_->simulated());
    QCOMPARE(settings.value(QStringLiteral("capture/device")).toString(), QStringLiteral("simulated"));
    QVERIFY(!panel_->simulatedSpecimenBox()->isHidden());
    QVERIFY(!panel_->swapButton()->isEnabled());
    QVERIFY(preview->camera(0)->device()->Identity().is_simulated);
    QVERIFY2(panel_->rigStatus()->text().contains(QStringLiteral("Simulated rig")), qPrintable(panel_->rigStatus()->text()));
    const int previews = api_->Calls("1001", GphotoOp::kPreview);
    QTest::qWait(100);
    QCOMPARE(api_->Calls("1001", GphotoOp::kPreview), previews);  // closed: no more frames asked for
  }

  void aFolderIsReplayedAndABadOneSaysWhy() {
    MakeSession();
    const fs::path folder = fs::path(Path("archive"));
    fs::create_directories(folder);
    for (const char* side : {"left", "right"}) {
      std::ofstream out(folder / (std::string(side) + "_0001.jpg"), std::ios::binary);
      out << fabricqa::testing::EncodedImage(".jpg", 96, 64, 3);
    }
    QVERIFY(Switch({RigKind::kFolder, folder.string()}));
    QVERIFY2(session_->rigProblem().isEmpty(), qPrintable(session_->rigProblem()));
    QVERIFY(!session_->simulated());
    QVERIFY2(session_->rigDescription().contains(QStringLiteral("Folder replay")), qPrintable(session_->rigDescription()));
    QCOMPARE(session_->rigChoice().DeviceName(), "folder:" + folder.string());
    // Not calibrated for the folder's devices: refused like any real rig.
    QVERIFY(session_->captureCalibration().check.refused());

    const fs::path empty = fs::path(Path("empty"));
    fs::create_directories(empty);
    QVERIFY(Switch({RigKind::kFolder, empty.string()}));
    QVERIFY(session_->simulated());
    QVERIFY2(session_->rigProblem().contains(QStringLiteral("cannot be replayed")), qPrintable(session_->rigProblem()));
  }

  void deviceNamesAreTheClis() {
    QCOMPARE((RigChoice{RigKind::kTethered, {}}.DeviceName()), std::string("gphoto2"));
    QCOMPARE((RigChoice{RigKind::kSimulated, {}}.DeviceName()), std::string("simulated"));
    QCOMPARE((RigChoice{RigKind::kFolder, "/data/pairs"}.DeviceName()), std::string("folder:/data/pairs"));
    QVERIFY(RigChoice::FromDeviceName("folder:/data/pairs") == (RigChoice{RigKind::kFolder, "/data/pairs"}));
    QVERIFY(!RigChoice::FromDeviceName("folder:").has_value());
    QVERIFY(!RigChoice::FromDeviceName("webcam").has_value());
  }

 private:
  std::string Path(const char* name) const { return dir_->filePath(QString::fromLatin1(name)).toStdString(); }

  void MakeSession() {
    CaptureSessionOptions options;
    options.db_path = Path("results.db");
    options.sessions_dir = Path("sessions");
    options.calibrations_dir = Path("calibrations");
    options.rig_assignment_path = Path("rig.json");
    options.simulated_scale = 0.125;
    options.gphoto_api = api_;
    session_ = std::make_unique<CaptureSession>(*queue_, *events_, options);
  }

  // Starts the switch and waits until it is done.
  bool Switch(const RigChoice& choice) {
    QSignalSpy changed(session_.get(), &CaptureSession::rigChanged);
    const QString refused = session_->selectRig(choice);
    if (!refused.isEmpty()) {
      qWarning("refused: %s", qPrintable(refused));
      return false;
    }
    return changed.wait(kPatienceMs) && !session_->rigSwitching();
  }

  std::unique_ptr<QTemporaryDir> dir_;
  std::shared_ptr<ScriptedGphotoApi> api_;
  std::unique_ptr<JobQueue> queue_;
  std::unique_ptr<JobEventBridge> events_;
  std::unique_ptr<CaptureSession> session_;
  std::unique_ptr<CapturePanel> panel_;
};

FABRICQA_QTEST_MAIN(TestCaptureRig)
#include "test_capture_rig.moc"
