// GphotoCamera's threading, retry, reconnection and settings logic, against the scripted fake.
#include <gtest/gtest.h>

#include <thread>

#include "core/camera/gphoto_backend.h"
#include "core/camera/gphoto_camera.h"
#include "core/common/error.h"
#include "tests/core/camera/camera_test_util.h"
#include "tests/core/camera/scripted_gphoto_api.h"

namespace fabricqa {
namespace {

using testing::EncodedImage;
using testing::EventRecorder;
using testing::FrameCounter;
using testing::GphotoOp;
using testing::ScriptedCamera;
using testing::ScriptedGphotoApi;

GphotoCameraOptions FastOptions() {
  GphotoCameraOptions o;
  o.busy_initial_backoff_ms = 1;
  o.reconnect_interval_ms = 1;
  return o;
}

ScriptedCamera Canon(const std::string& serial, const std::string& port) {
  ScriptedCamera c;
  c.serial = serial;
  c.port = port;
  c.widgets = testing::CanonWidgets();
  c.preview_bytes = EncodedImage(".jpg", 64, 48, 1);
  c.capture_bytes = EncodedImage(".jpg", 320, 240, std::stoi(serial));
  return c;
}

std::string ErrorOf(const std::function<void()>& f, ErrorKind* kind = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (kind) *kind = e.kind();
    return e.what();
  }
  return {};
}

TEST(GphotoCamera, OpensAndReadsIdentityFromTheSerialWidget) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  GphotoCamera camera(api, {"Canon EOS 550D", "usb:001,004"}, FastOptions());
  EXPECT_EQ(camera.State(), ConnectionState::kClosed);
  camera.Open();
  EXPECT_EQ(camera.State(), ConnectionState::kConnected);
  const CameraIdentity id = camera.Identity();
  EXPECT_EQ(id.serial, "1001");
  EXPECT_EQ(id.model, "Canon EOS 550D");
  EXPECT_EQ(id.port, "usb:001,004");
  EXPECT_EQ(id.backend, "gphoto2");
  EXPECT_FALSE(id.is_simulated);
  EXPECT_TRUE(camera.SupportsLiveView());
  camera.Close();
  EXPECT_EQ(camera.State(), ConnectionState::kClosed);
  EXPECT_EQ(api->Calls("1001", GphotoOp::kExit), 1);
}

TEST(GphotoCamera, SerialFallsBackToTheSummary) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  ScriptedCamera c = Canon("2002", "usb:001,005");
  c.serial_in_widget = false;
  api->AddCamera(c);
  GphotoCamera camera(api, {c.model, c.port}, FastOptions());
  camera.Open();
  EXPECT_EQ(camera.Identity().serial, "2002");
  EXPECT_EQ(api->Calls("2002", GphotoOp::kSummary), 1);
}

TEST(GphotoCamera, CaptureDownloadsTheFileAndFreesCameraRam) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  const ScriptedCamera c = Canon("1001", "usb:001,004");
  api->AddCamera(c);
  GphotoCamera camera(api, {c.model, c.port}, FastOptions());
  camera.Open();
  const CapturedImage image = camera.Capture();
  EXPECT_EQ(image.bytes, c.capture_bytes);
  EXPECT_EQ(image.original_name, "IMG_0001.JPG");
  // capturetarget is "Internal RAM" on the scripted Canon: the file must not stay on the camera.
  EXPECT_TRUE(api->FilesOnCamera("1001").empty());
  camera.SetSetting("capture_target", "Memory card");
  camera.Capture();
  EXPECT_EQ(api->FilesOnCamera("1001").size(), 1u);
}

TEST(GphotoCamera, BusyTwiceThenSuccessCaptures) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  GphotoCamera camera(api, {"Canon EOS 550D", "usb:001,004"}, FastOptions());
  EventRecorder events;
  camera.SetEventCallback(events.Callback());
  camera.Open();
  api->Script("1001", GphotoOp::kCapture, {gp_result::kCameraBusy, gp_result::kCameraBusy});
  const CapturedImage image = camera.Capture();
  EXPECT_FALSE(image.bytes.empty());
  EXPECT_EQ(api->Calls("1001", GphotoOp::kCapture), 3);
  EXPECT_EQ(events.Count(CameraEventKind::kBusy), 2);
}

TEST(GphotoCamera, BusyForeverGivesAClearErrorAfterBoundedRetries) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  GphotoCameraOptions options = FastOptions();
  options.busy_max_tries = 5;
  GphotoCamera camera(api, {"Canon EOS 550D", "usb:001,004"}, options);
  camera.Open();
  api->FailAlways("1001", GphotoOp::kCapture, gp_result::kCameraBusy);
  ErrorKind kind{};
  const std::string message = ErrorOf([&] { camera.Capture(); }, &kind);
  EXPECT_EQ(kind, ErrorKind::kDevice);
  EXPECT_NE(message.find("busy"), std::string::npos) << message;
  EXPECT_NE(message.find("5 tries"), std::string::npos) << message;
  EXPECT_NE(message.find("serial 1001"), std::string::npos) << message;
  EXPECT_EQ(api->Calls("1001", GphotoOp::kCapture), 5);
  EXPECT_EQ(camera.State(), ConnectionState::kConnected);  // busy is not gone
}

TEST(GphotoCamera, ClaimedByGvfsTellsHowToFreeIt) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  api->FailAlways("1001", GphotoOp::kOpen, gp_result::kIoUsbClaim);
  GphotoCamera camera(api, {"Canon EOS 550D", "usb:001,004"}, FastOptions());
  ErrorKind kind{};
  const std::string message = ErrorOf([&] { camera.Open(); }, &kind);
  EXPECT_EQ(kind, ErrorKind::kDevice);
  EXPECT_NE(message.find("gvfs-gphoto2-volume-monitor"), std::string::npos) << message;
  EXPECT_NE(message.find("gio mount -s gphoto2"), std::string::npos) << message;
  EXPECT_NE(message.find("usb:001,004"), std::string::npos) << message;
  EXPECT_EQ(camera.State(), ConnectionState::kClosed);
  // Once freed, the same object opens.
  api->FailAlways("1001", GphotoOp::kOpen, 0);
  camera.Open();
  EXPECT_EQ(camera.State(), ConnectionState::kConnected);
}

TEST(GphotoCamera, UnpluggedDuringLiveViewReconnectsBySerialAndResumes) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  GphotoCamera camera(api, {"Canon EOS 550D", "usb:001,004"}, FastOptions());
  EventRecorder events;
  camera.SetEventCallback(events.Callback());
  camera.Open();
  // The cable is pulled while the 5th preview frame is transferred.
  api->SetHook([&](GphotoOp op, const std::string& serial, int call) {
    if (op == GphotoOp::kPreview && serial == "1001" && call == 5) api->Unplug("1001");
  });
  FrameCounter frames;
  camera.StartLiveView(frames.Callback());
  ASSERT_TRUE(events.WaitFor(CameraEventKind::kDisconnected));
  EXPECT_EQ(frames.count(), 4);
  EXPECT_EQ(camera.State(), ConnectionState::kDisconnected);
  EXPECT_TRUE(camera.LiveViewRunning());  // still wanted: resumes on its own
  // Captures are refused with a clear message while it is away.
  const std::string message = ErrorOf([&] { camera.Capture(); });
  EXPECT_NE(message.find("disconnected"), std::string::npos) << message;
  // Plugged back into another port: found again by serial.
  api->Plug("1001", "usb:002,007");
  ASSERT_TRUE(events.WaitFor(CameraEventKind::kReconnected));
  ASSERT_TRUE(frames.WaitFor(10));
  EXPECT_EQ(camera.State(), ConnectionState::kConnected);
  EXPECT_EQ(camera.Identity().port, "usb:002,007");
  EXPECT_EQ(frames.last_size(), cv::Size(64, 48));
  camera.StopLiveView();
  const int after_stop = frames.count();
  EXPECT_FALSE(camera.Capture().bytes.empty());  // capture works on the new port
  EXPECT_EQ(frames.count(), after_stop);  // no frame is delivered after StopLiveView returned
  EXPECT_EQ(events.Count(CameraEventKind::kDisconnected), 1);
}

TEST(GphotoCamera, CaptureInterleavesWithLiveViewOnTheCameraThread) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  GphotoCamera camera(api, {"Canon EOS 550D", "usb:001,004"}, FastOptions());
  camera.Open();
  FrameCounter frames;
  camera.StartLiveView(frames.Callback());
  ASSERT_TRUE(frames.WaitFor(3));
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(camera.Capture().bytes.empty());
  camera.SetSetting("iso", "400");
  EXPECT_EQ(api->WidgetValue("1001", "iso"), "400");
  const int before = frames.count();
  ASSERT_TRUE(frames.WaitFor(before + 3));  // live view carried on after the captures
  camera.StopLiveView();
  // Every call on this camera came from one thread, and not from this one.
  const auto threads = api->ThreadsUsing("1001");
  EXPECT_EQ(threads.size(), 1u);
  EXPECT_EQ(threads.count(std::this_thread::get_id()), 0u);
}

TEST(GphotoCamera, CameraWithoutLiveViewSaysSoAndStillCaptures) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  ScriptedCamera c = Canon("3003", "usb:001,006");
  c.model = "Nikon DSC D3200";
  c.can_preview = false;
  c.widgets = testing::NikonWidgets();
  api->AddCamera(c);
  GphotoCamera camera(api, {c.model, c.port}, FastOptions());
  camera.Open();
  EXPECT_FALSE(camera.SupportsLiveView());
  std::string message = ErrorOf([&] { camera.StartLiveView([](const LiveFrame&) {}); });
  EXPECT_NE(message.find("no live view"), std::string::npos) << message;
  EXPECT_FALSE(camera.LiveViewRunning());
  message = ErrorOf([&] { camera.CaptureLiveFrame(); });
  EXPECT_NE(message.find("no live view"), std::string::npos) << message;
  EXPECT_EQ(api->Calls("3003", GphotoOp::kPreview), 0);
  EXPECT_FALSE(camera.Capture().bytes.empty());
}

TEST(GphotoCamera, TwoCamerasOfTheSameModelAreToldApartBySerial) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  api->AddCamera(Canon("1002", "usb:001,005"));
  GphotoBackend backend(api, FastOptions());
  const auto probed = backend.Probe();
  ASSERT_EQ(probed.size(), 2u);
  EXPECT_EQ(probed[0].identity.model, probed[1].identity.model);
  EXPECT_NE(probed[0].identity.serial, probed[1].identity.serial);

  auto a = backend.CreateCamera({"Canon EOS 550D", "usb:001,004"}, "1001");
  auto b = backend.CreateCamera({"Canon EOS 550D", "usb:001,005"}, "1002");
  EventRecorder a_events;
  a->SetEventCallback(a_events.Callback());
  a->Open();
  b->Open();
  // Camera A is unplugged; while it is away its re-detection sees B (same model) and must leave
  // it alone: B is owned by another worker.
  api->Unplug("1001");
  const std::string message = ErrorOf([&] { a->Capture(); });
  EXPECT_NE(message.find("serial 1001"), std::string::npos) << message;
  ASSERT_TRUE(a_events.WaitFor(CameraEventKind::kDisconnected));
  const int b_opens = api->Calls("1002", GphotoOp::kOpen);
  EXPECT_FALSE(b->Capture().bytes.empty());
  api->Plug("1001", "usb:001,009");
  ASSERT_TRUE(a_events.WaitFor(CameraEventKind::kReconnected));
  EXPECT_EQ(a->Identity().serial, "1001");
  EXPECT_EQ(a->Identity().port, "usb:001,009");
  EXPECT_EQ(b->Identity().port, "usb:001,005");
  EXPECT_EQ(api->Calls("1002", GphotoOp::kOpen), b_opens);
  EXPECT_EQ(b->State(), ConnectionState::kConnected);
}

TEST(GphotoCamera, RefusesAnotherCameraThanTheExpectedSerial) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1002", "usb:001,004"));
  GphotoCamera camera(api, {"Canon EOS 550D", "usb:001,004"}, FastOptions(), nullptr, "1001");
  const std::string message = ErrorOf([&] { camera.Open(); });
  EXPECT_NE(message.find("'1002'"), std::string::npos) << message;
  EXPECT_NE(message.find("'1001'"), std::string::npos) << message;
  EXPECT_EQ(camera.State(), ConnectionState::kClosed);
}

TEST(GphotoCamera, SettingsMapCanonAndNikonKeysToCanonicalNames) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  ScriptedCamera nikon = Canon("4004", "usb:001,008");
  nikon.model = "Nikon DSC D7000";
  nikon.widgets = testing::NikonWidgets();
  api->AddCamera(nikon);
  GphotoCamera canon_camera(api, {"Canon EOS 550D", "usb:001,004"}, FastOptions());
  GphotoCamera nikon_camera(api, {nikon.model, nikon.port}, FastOptions());
  canon_camera.Open();
  nikon_camera.Open();
  const std::vector<std::string> canonical = {"aperture", "shutter_speed", "iso", "white_balance",
                                              "image_format", "capture_target", "focus_mode"};
  for (GphotoCamera* camera : {&canon_camera, &nikon_camera}) {
    const auto settings = camera->ListSettings();
    ASSERT_EQ(settings.size(), canonical.size());
    for (std::size_t i = 0; i < canonical.size(); ++i) {
      EXPECT_EQ(settings[i].name, canonical[i]);
      EXPECT_FALSE(settings[i].choices.empty());
    }
  }
  const auto nikon_settings = nikon_camera.ListSettings();
  EXPECT_EQ(nikon_settings[0].key, "f-number");
  EXPECT_EQ(nikon_settings[1].key, "shutterspeed2");
  EXPECT_EQ(nikon_settings[4].key, "imagequality");
  EXPECT_EQ(nikon_settings[6].key, "focusmode2");

  canon_camera.SetSetting("aperture", "11");
  nikon_camera.SetSetting("aperture", "f/11");
  nikon_camera.SetSetting("shutter_speed", "1/125");
  nikon_camera.SetSetting("focusmode2", "MF");  // the driver's own key works too
  EXPECT_EQ(api->WidgetValue("1001", "aperture"), "11");
  EXPECT_EQ(api->WidgetValue("4004", "f-number"), "f/11");
  EXPECT_EQ(api->WidgetValue("4004", "shutterspeed2"), "1/125");
  EXPECT_EQ(api->WidgetValue("4004", "focusmode2"), "MF");

  ErrorKind kind{};
  std::string message = ErrorOf([&] { nikon_camera.SetSetting("aperture", "f/1.2"); }, &kind);
  EXPECT_EQ(kind, ErrorKind::kUsage);
  EXPECT_NE(message.find("f/5.6, f/8, f/11"), std::string::npos) << message;
  message = ErrorOf([&] { nikon_camera.SetSetting("colour_space", "sRGB"); }, &kind);
  EXPECT_EQ(kind, ErrorKind::kUsage);
  EXPECT_NE(message.find("no setting 'colour_space'"), std::string::npos) << message;
}

TEST(GphotoCamera, ClosingWithLiveViewRunningStopsCleanly) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  FrameCounter frames;
  {
    GphotoCamera camera(api, {"Canon EOS 550D", "usb:001,004"}, FastOptions());
    camera.Open();
    camera.StartLiveView(frames.Callback());
    ASSERT_TRUE(frames.WaitFor(2));
  }  // destroyed while streaming
  const int after = frames.count();
  EXPECT_EQ(api->Calls("1001", GphotoOp::kExit), 1);
  EXPECT_EQ(frames.count(), after);
}

TEST(GphotoCamera, UndecodableLiveViewStopsWithAReason) {
  auto api = std::make_shared<ScriptedGphotoApi>();
  ScriptedCamera c = Canon("1001", "usb:001,004");
  c.preview_bytes = "not a jpeg";
  api->AddCamera(c);
  GphotoCameraOptions options = FastOptions();
  options.live_view_max_bad_frames = 3;
  GphotoCamera camera(api, {c.model, c.port}, options);
  EventRecorder events;
  camera.SetEventCallback(events.Callback());
  camera.Open();
  camera.StartLiveView([](const LiveFrame&) {});
  ASSERT_TRUE(events.WaitFor(CameraEventKind::kLiveViewStopped));
  EXPECT_FALSE(camera.LiveViewRunning());
  EXPECT_EQ(api->Calls("1001", GphotoOp::kPreview), 3);
  EXPECT_NE(events.Events().back().message.find("cannot be decoded"), std::string::npos);
}

}  // namespace
}  // namespace fabricqa
