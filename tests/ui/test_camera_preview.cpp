// The live preview's focus and framing aids, the per-camera settings panel, "same settings on
// both", and a camera that is unplugged or claimed by another process: the view says so and
// recovers by itself. Tethered cameras are GphotoCamera on the scripted libgphoto2 fake of the
// camera tests (no hardware); frames are small.
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QToolButton>

#include <opencv2/imgproc.hpp>

#include "core/camera/gphoto_camera.h"
#include "core/camera/settings_copy.h"
#include "core/camera/simulated_camera_device.h"
#include "tests/core/camera/camera_test_util.h"
#include "tests/core/camera/scripted_gphoto_api.h"
#include "tests/ui/ui_test_main.h"
#include "ui/capture/camera_settings_panel.h"
#include "ui/capture/live_preview.h"
#include "ui/capture/preview_canvas.h"
#include "ui/capture/preview_overlays.h"

using namespace fabricqa;
using namespace fabricqa::ui;
using fabricqa::testing::GphotoOp;
using fabricqa::testing::ScriptedCamera;
using fabricqa::testing::ScriptedGphotoApi;

namespace {

constexpr int kPatienceMs = 15000;

GphotoCameraOptions FastOptions() {
  GphotoCameraOptions o;
  o.busy_initial_backoff_ms = 1;
  o.reconnect_interval_ms = 5;
  return o;
}

ScriptedCamera Scripted(const std::string& serial, const std::string& port, bool nikon = false) {
  ScriptedCamera c;
  c.model = nikon ? "Nikon DSC D7000" : "Canon EOS 550D";
  c.serial = serial;
  c.port = port;
  c.widgets = nikon ? fabricqa::testing::NikonWidgets() : fabricqa::testing::CanonWidgets();
  c.preview_bytes = fabricqa::testing::EncodedImage(".jpg", 96, 64, 1);
  c.capture_bytes = fabricqa::testing::EncodedImage(".jpg", 96, 64, 2);
  return c;
}

std::shared_ptr<GphotoCamera> Open(const std::shared_ptr<ScriptedGphotoApi>& api, const ScriptedCamera& c) {
  auto camera = std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{c.model, c.port}, FastOptions());
  camera->Open();
  return camera;
}

// A black left half and a white right half: one vertical edge at x = width / 2.
cv::Mat HalfAndHalf(int width, int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar::all(0));
  image(cv::Rect(width / 2, 0, width - width / 2, height)).setTo(cv::Scalar::all(255));
  return image;
}

}  // namespace

class TestCameraPreview : public QObject {
  Q_OBJECT

 private slots:
  void peakingTintsOnlyEdgesAboveTheThreshold() {
    PreviewOverlayOptions o;
    o.peaking = true;
    const PreviewFrame edge = MakePreviewFrame(HalfAndHalf(80, 40), o);
    QVERIFY(!edge.peaking.isNull());
    QCOMPARE(edge.peaking.size(), QSize(80, 40));
    // The 3x3 Sobel of a step lights the two columns beside it, on every row.
    QCOMPARE(edge.peaking_pixels, 2 * 40);
    for (int y = 0; y < 40; ++y) {
      for (int x = 0; x < 80; ++x) {
        const bool tinted = qAlpha(edge.peaking.pixel(x, y)) != 0;
        QCOMPARE(tinted, x == 39 || x == 40);
      }
    }
    // A flat frame has nothing in focus; a soft ramp stays under the threshold.
    QCOMPARE(MakePreviewFrame(cv::Mat(40, 80, CV_8UC3, cv::Scalar::all(128)), o).peaking_pixels, 0);
    cv::Mat ramp(40, 80, CV_8UC3);
    for (int x = 0; x < 80; ++x) ramp.col(x).setTo(cv::Scalar::all(x));
    QCOMPARE(MakePreviewFrame(ramp, o).peaking_pixels, 0);
    // Off: no overlay is computed at all.
    QVERIFY(MakePreviewFrame(HalfAndHalf(80, 40)).peaking.isNull());
  }

  void loupeShowsLiveViewPixelsAtOneAndTwoToOne() {
    QImage frame(100, 60, QImage::Format_RGB888);
    for (int y = 0; y < 60; ++y) {
      for (int x = 0; x < 100; ++x) frame.setPixel(x, y, qRgb(x, y, (x * 7 + y) & 255));
    }
    const QImage one = LoupeCrop(frame, QPointF(0.5, 0.5), 1, 20);
    QCOMPARE(one.size(), QSize(20, 20));
    QCOMPARE(LoupeSourceRect(frame.size(), QPointF(0.5, 0.5), 1, 20), QRect(40, 20, 20, 20));
    QCOMPARE(one.pixel(0, 0), frame.pixel(40, 20));
    QCOMPARE(one.pixel(19, 19), frame.pixel(59, 39));
    const QImage two = LoupeCrop(frame, QPointF(0.5, 0.5), 2, 20);
    QCOMPARE(two.size(), QSize(20, 20));
    const QRect src = LoupeSourceRect(frame.size(), QPointF(0.5, 0.5), 2, 20);
    QCOMPARE(src, QRect(45, 25, 10, 10));
    for (int y = 0; y < 20; ++y) {
      for (int x = 0; x < 20; ++x) QCOMPARE(two.pixel(x, y), frame.pixel(src.x() + x / 2, src.y() + y / 2));
    }
    // At the border the crop moves inwards instead of leaving the frame.
    QCOMPARE(LoupeSourceRect(frame.size(), QPointF(0, 0), 1, 20), QRect(0, 0, 20, 20));
    QCOMPARE(LoupeSourceRect(frame.size(), QPointF(1, 1), 1, 20), QRect(80, 40, 20, 20));
  }

  void overlaysFollowTheTogglesWhileStreaming() {
    SimulatedCameraOptions so;
    so.serial = "sim-test";
    so.live_fps = 60;
    auto device = std::make_shared<SimulatedCameraDevice>(
        [](const SimulatedFrameRequest&) { return HalfAndHalf(120, 80); }, so);
    CameraPreview view(device, QStringLiteral("left"));
    view.resize(400, 400);
    static_cast<QWidget&>(view).show();  // CameraPreview::show(frame) hides it
    view.start();
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() >= 1, kPatienceMs);
    QVERIFY(view.lastFrame().peaking.isNull());
    QVERIFY(view.lastFrame().loupe.isNull());
    QVERIFY(view.stateMessage().isEmpty());

    // The toolbar buttons switch the overlays; the next frames carry them.
    view.findChild<QToolButton*>(QStringLiteral("peakingButton"))->click();
    view.findChild<QToolButton*>(QStringLiteral("loupeButton"))->click();
    QVERIFY(view.overlayOptions().peaking && view.overlayOptions().loupe);
    QTRY_VERIFY_WITH_TIMEOUT(!view.lastFrame().peaking.isNull() && !view.lastFrame().loupe.isNull(), kPatienceMs);
    QCOMPARE(view.lastFrame().peaking_pixels, 2 * 80);
    // Above the step's gradient (4 x 255 = 1020 at most on this frame, 1000 is the control's top):
    // still the same two columns; the control feeds the option the camera thread reads.
    view.findChild<QSpinBox*>(QStringLiteral("peakingThreshold"))->setValue(1000);
    QCOMPARE(view.overlayOptions().peaking_threshold, 1000);

    // A click on the picture moves the loupe to that point of the frame.
    PreviewCanvas* canvas = view.canvas();
    const QRectF shown = canvas->imageRect();
    QVERIFY(!shown.isEmpty());
    const QPoint quarter = (shown.topLeft() + QPointF(shown.width() * 0.25, shown.height() * 0.75)).toPoint();
    QTest::mouseClick(canvas, Qt::LeftButton, {}, quarter);
    QVERIFY(std::abs(view.overlayOptions().loupe_center.x() - 0.25) < 0.02);
    QVERIFY(std::abs(view.overlayOptions().loupe_center.y() - 0.75) < 0.02);
    auto* zoom = view.findChild<QComboBox*>(QStringLiteral("loupeZoomCombo"));
    zoom->setCurrentIndex(1);
    emit zoom->activated(1);
    QCOMPARE(view.overlayOptions().loupe_zoom, 2);
    const QRect expected = LoupeSourceRect(QSize(120, 80), QPointF(0.25, 0.75), 2, view.overlayOptions().loupe_size_px);
    QTRY_COMPARE_WITH_TIMEOUT(view.lastFrame().loupe_source, expected, kPatienceMs);

    auto* grid = view.findChild<QComboBox*>(QStringLiteral("gridCombo"));
    emit grid->activated(2);
    QCOMPARE(view.overlayOptions().grid, PreviewGrid::kFine);

    view.findChild<QToolButton*>(QStringLiteral("peakingButton"))->click();
    QTRY_VERIFY_WITH_TIMEOUT(view.lastFrame().peaking.isNull(), kPatienceMs);
    view.stop();
  }

  void unpluggedCameraShowsWhyAndComesBack() {
    auto api = std::make_shared<ScriptedGphotoApi>();
    api->AddCamera(Scripted("2001", "usb:001,004"));
    auto camera = Open(api, Scripted("2001", "usb:001,004"));
    CameraPreview view(camera, QStringLiteral("left"));
    static_cast<QWidget&>(view).show();  // CameraPreview::show(frame) hides it
    view.start();
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() >= 2, kPatienceMs);
    QVERIFY(view.stateMessage().isEmpty());

    api->Unplug("2001");
    QTRY_COMPARE_WITH_TIMEOUT(view.connectionState(), ConnectionState::kDisconnected, kPatienceMs);
    QTRY_VERIFY_WITH_TIMEOUT(view.stateMessage().contains(QStringLiteral("Camera disconnected")), kPatienceMs);
    // The state is polled, the camera's reason comes with its (queued) event: it may follow the
    // generic "stopped answering" by a moment.
    QTRY_VERIFY2_WITH_TIMEOUT(view.stateMessage().contains(QStringLiteral("disconnected during live view")),
                              qPrintable(view.stateMessage()), kPatienceMs);
    QVERIFY(view.stateMessage().contains(QStringLiteral("USB cable")));
    const std::uint64_t before = view.framesShown();

    // Plugged into another port: found by its serial, live view resumes, the banner goes.
    api->Plug("2001", "usb:001,009");
    QTRY_COMPARE_WITH_TIMEOUT(view.connectionState(), ConnectionState::kConnected, kPatienceMs);
    QTRY_VERIFY_WITH_TIMEOUT(view.stateMessage().isEmpty(), kPatienceMs);
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() >= before + 2, kPatienceMs);
    QCOMPARE(QString::fromStdString(camera->Identity().port), QStringLiteral("usb:001,009"));
    QVERIFY(view.running());
    view.stop();
  }

  void cameraClaimedByAnotherProcessSaysHowToFreeIt() {
    auto api = std::make_shared<ScriptedGphotoApi>();
    api->AddCamera(Scripted("2002", "usb:001,005"));
    api->FailAlways("2002", GphotoOp::kOpen, gp_result::kIoUsbClaim);
    auto camera = std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,005"},
                                                 FastOptions());
    CameraPreview view(camera, QStringLiteral("right"));
    static_cast<QWidget&>(view).show();  // CameraPreview::show(frame) hides it
    view.start();  // must not throw: the view shows the failure
    QVERIFY(!view.running());
    QVERIFY2(view.stateMessage().contains(QStringLiteral("cannot be opened")), qPrintable(view.stateMessage()));
    QVERIFY2(view.stateMessage().contains(QStringLiteral("gio mount -s gphoto2")), qPrintable(view.stateMessage()));

    // gvfs lets go: the view's periodic retry opens it and live view starts, no restart needed.
    api->FailAlways("2002", GphotoOp::kOpen, 0);
    QTRY_VERIFY_WITH_TIMEOUT(view.running(), kPatienceMs);
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() >= 1, kPatienceMs);
    QVERIFY(view.stateMessage().isEmpty());
    view.stop();
  }

  void settingsPanelOffersTheCamerasChoicesAndSetsThem() {
    auto api = std::make_shared<ScriptedGphotoApi>();
    api->AddCamera(Scripted("2003", "usb:001,006"));
    auto camera = Open(api, Scripted("2003", "usb:001,006"));
    CameraSettingsPanel panel(camera);
    QSignalSpy settled(&panel, &CameraSettingsPanel::settled);
    panel.refresh();
    QVERIFY(panel.busy());  // the GUI does not wait for the camera
    QTRY_VERIFY_WITH_TIMEOUT(!panel.busy(), kPatienceMs);
    QCOMPARE(settled.count(), 1);
    QCOMPARE(panel.settings().size(), std::size_t{7});
    auto* aperture = qobject_cast<QComboBox*>(panel.editor(QStringLiteral("aperture")));
    QVERIFY(aperture);
    QStringList items;
    for (int i = 0; i < aperture->count(); ++i) items << aperture->itemText(i);
    QCOMPARE(items, (QStringList{"5.6", "8", "11", "16"}));
    QCOMPARE(aperture->currentText(), QStringLiteral("8"));

    aperture->setCurrentIndex(2);
    emit aperture->activated(2);
    QTRY_VERIFY_WITH_TIMEOUT(!panel.busy() && settled.count() == 2, kPatienceMs);
    QCOMPARE(api->WidgetValue("2003", "aperture"), std::string("11"));
    QVERIFY2(panel.status().contains(QStringLiteral("is now 11")), qPrintable(panel.status()));
    // The set ran on the camera's worker thread, never on this (the GUI) thread.
    QVERIFY(!api->ThreadsUsing("2003").count(std::this_thread::get_id()));

    // A value the camera does not offer: refused, and the panel says so.
    panel.apply(QStringLiteral("iso"), QStringLiteral("12800"));
    QTRY_VERIFY_WITH_TIMEOUT(!panel.busy() && settled.count() == 3, kPatienceMs);
    QVERIFY2(panel.status().contains(QStringLiteral("did not take")), qPrintable(panel.status()));
    QCOMPARE(api->WidgetValue("2003", "iso"), std::string("100"));
  }

  void simulatedCameraShowsSettingsAsNotOffered() {
    SimulatedCameraOptions so;
    so.serial = "sim-panel";
    auto device = std::make_shared<SimulatedCameraDevice>(
        [](const SimulatedFrameRequest&) { return HalfAndHalf(16, 16); }, so);
    device->Open();
    CameraSettingsPanel panel(device);
    panel.refresh();
    QTRY_VERIFY_WITH_TIMEOUT(!panel.busy(), kPatienceMs);
    QVERIFY(!panel.editor(QStringLiteral("aperture")));
    auto* none = panel.findChild<QLabel*>(QStringLiteral("unavailable_iso"));
    QVERIFY(none);
    QVERIFY(none->text().contains(QStringLiteral("simulated rig")));
  }

  void sameSettingsOnBothCopiesWhatBothOfferAndReportsTheRest() {
    auto api = std::make_shared<ScriptedGphotoApi>();
    api->AddCamera(Scripted("3001", "usb:002,001"));
    api->AddCamera(Scripted("3002", "usb:002,002", /*nikon=*/true));
    auto canon = Open(api, Scripted("3001", "usb:002,001"));
    auto nikon = Open(api, Scripted("3002", "usb:002,002", true));

    // The core function: ISO 100 and capture target "Internal RAM" are valid on the Nikon;
    // "8" is not one of its f-numbers, "Auto" not one of its white balances, and so on.
    const SettingsCopyReport direct = CopyCommonSettings(*canon, *nikon);
    QCOMPARE(direct.copied(), 2);
    QCOMPARE(direct.not_copied(), 4);  // shutter speed was equal already
    QCOMPARE(api->WidgetValue("3002", "iso"), std::string("100"));
    QCOMPARE(api->WidgetValue("3002", "capturetarget"), std::string("Internal RAM"));
    QCOMPARE(api->WidgetValue("3002", "f-number"), std::string("f/8"));
    QVERIFY(direct.Summary().find("aperture: ") != std::string::npos);
    QVERIFY(direct.Summary().find("f/5.6") != std::string::npos);  // the choices it does offer

    // Through the button: off the GUI thread, with the report shown.
    api->AddCamera(Scripted("3003", "usb:002,003"));
    auto canon2 = Open(api, Scripted("3003", "usb:002,003"));
    canon->SetSetting("aperture", "16");
    canon->SetSetting("white_balance", "Daylight");
    LivePreview preview(canon, canon2);
    QSignalSpy done(&preview, &LivePreview::copyFinished);
    preview.findChild<QPushButton*>(QStringLiteral("sameSettingsButton"))->click();
    QVERIFY(done.wait(kPatienceMs));
    QCOMPARE(api->WidgetValue("3003", "aperture"), std::string("16"));
    QCOMPARE(api->WidgetValue("3003", "whitebalance"), std::string("Daylight"));
    QVERIFY2(preview.copyReport().contains(QStringLiteral("same settings")), qPrintable(preview.copyReport()));
  }
};

FABRICQA_QTEST_MAIN(TestCameraPreview)
#include "test_camera_preview.moc"
