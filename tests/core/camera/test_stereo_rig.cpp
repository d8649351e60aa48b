// StereoRig: sides by serial, synchronized capture, what is saved when a camera or the disk fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/camera/gphoto_camera.h"
#include "core/camera/simulated_camera_device.h"
#include "core/camera/stereo_rig.h"
#include "core/camera/trigger_gate.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "tests/core/camera/camera_test_util.h"
#include "tests/core/camera/scripted_gphoto_api.h"

namespace fabricqa {
namespace {

namespace fs = std::filesystem;
using testing::GphotoOp;
using testing::ScriptedCamera;
using testing::ScriptedGphotoApi;
using testing::TempDir;

std::shared_ptr<SimulatedCameraDevice> Sim(const std::string& serial, int seed) {
  SimulatedCameraOptions options;
  options.serial = serial;
  CameraSetting iso;
  iso.name = iso.key = "iso";
  iso.value = "100";
  iso.choices = {"100", "200"};
  options.settings = {iso};
  return std::make_shared<SimulatedCameraDevice>(
      [seed](const SimulatedFrameRequest& r) {
        cv::Mat m(r.full_resolution ? 120 : 30, r.full_resolution ? 160 : 40, CV_8UC3);
        cv::RNG rng(seed);
        rng.fill(m, cv::RNG::UNIFORM, 0, 255);
        return m;
      },
      options);
}

ScriptedCamera Canon(const std::string& serial, const std::string& port) {
  ScriptedCamera c;
  c.serial = serial;
  c.port = port;
  c.widgets = testing::CanonWidgets();
  c.preview_bytes = testing::EncodedImage(".jpg", 32, 24, 1);
  c.capture_bytes = testing::EncodedImage(".jpg", 96, 64, std::stoi(serial));
  return c;
}

GphotoCameraOptions Fast() {
  GphotoCameraOptions o;
  o.busy_initial_backoff_ms = 1;
  o.reconnect_interval_ms = 1;
  return o;
}

std::vector<std::string> FilesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A device that records when it reached the trigger gate and when it was released.
class RecordingDevice : public CameraDevice {
 public:
  explicit RecordingDevice(std::string serial) { id_.backend = "test"; id_.serial = std::move(serial); }
  CameraIdentity Identity() const override { return id_; }
  ConnectionState State() const override { return ConnectionState::kConnected; }
  void Open() override {}
  void Close() override {}
  bool SupportsLiveView() const override { return false; }
  LiveFrame CaptureLiveFrame() override { ThrowDevice("none"); }
  void StartLiveView(LiveFrameCallback) override { ThrowDevice("none"); }
  void StopLiveView() override {}
  bool LiveViewRunning() const override { return false; }
  CapturedImage Capture(TriggerGateParty* trigger) override {
    arrived = std::chrono::steady_clock::now();
    trigger->ArriveAndWait();
    CapturedImage image;
    image.trigger_time = released = std::chrono::steady_clock::now();
    image.wall_time = std::chrono::system_clock::now();
    image.bytes = "raw bytes of " + id_.serial;
    image.original_name = "X.RAW";
    return image;
  }
  std::vector<CameraSetting> ListSettings() override { return {}; }
  void SetSetting(const std::string&, const std::string&) override {}
  void SetEventCallback(CameraEventCallback) override {}
  std::chrono::steady_clock::time_point arrived, released;

 private:
  CameraIdentity id_;
};

TEST(StereoRig, CapturesAPairWithSidecarBeforeAnythingElse) {
  TempDir config("rigcfg"), session("session");
  auto a = Sim("sim-left", 1), b = Sim("sim-right", 2);
  StereoRig rig(a, b, (config.path() / "rig.json").string());
  const PairCaptureResult r = rig.CapturePair({session.str(), "", "calib-42"});
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.pair_name, "pair_0001");
  EXPECT_GE(r.skew_ms, 0.0);
  EXPECT_EQ(FilesIn(session.path()),
            (std::vector<std::string>{"pair_0001.json", "pair_0001_left.png", "pair_0001_right.png"}));
  // The files are the cameras' bytes: the left one decodes to the left camera's image.
  const cv::Mat left = cv::imread((session.path() / "pair_0001_left.png").string(), cv::IMREAD_COLOR);
  cv::Mat expected(120, 160, CV_8UC3);
  cv::RNG rng(1);
  rng.fill(expected, cv::RNG::UNIFORM, 0, 255);
  ASSERT_EQ(left.size(), expected.size());
  EXPECT_EQ(cv::norm(left, expected, cv::NORM_INF), 0.0);

  const Json sidecar = Json::ReadFile(r.sidecar_path);
  EXPECT_EQ(sidecar.At("format").AsString(), "fabricqa-capture-pair");
  EXPECT_TRUE(sidecar.At("complete").AsBool());
  EXPECT_EQ(sidecar.At("calibration_id").AsString(), "calib-42");
  EXPECT_DOUBLE_EQ(sidecar.At("skew_ms").AsDouble(), r.skew_ms);
  EXPECT_EQ(sidecar.At("left").At("camera").At("serial").AsString(), "sim-left");
  EXPECT_EQ(sidecar.At("right").At("camera").At("serial").AsString(), "sim-right");
  EXPECT_TRUE(sidecar.At("left").At("camera").At("simulated").AsBool());
  EXPECT_EQ(sidecar.At("left").At("file").AsString(), "pair_0001_left.png");
  EXPECT_EQ(sidecar.At("left").At("settings").At("iso").AsString(), "100");
  EXPECT_TRUE(sidecar.At("right").At("error").is_null());
  EXPECT_FALSE(sidecar.At("left").At("trigger_time").AsString().empty());

  const PairCaptureResult second = rig.CapturePair({session.str(), "", ""});
  EXPECT_EQ(second.pair_name, "pair_0002");
  EXPECT_THROW(rig.CapturePair({session.str(), "pair_0001", ""}), Error);
}

TEST(StereoRig, BothTriggersAreReleasedOnlyAfterBothArrived) {
  TempDir config("rigcfg"), session("session");
  auto a = std::make_shared<RecordingDevice>("A"), b = std::make_shared<RecordingDevice>("B");
  StereoRig rig(a, b, (config.path() / "rig.json").string());
  for (int i = 0; i < 5; ++i) {
    const PairCaptureResult r = rig.CapturePair({session.str(), "", ""});
    ASSERT_TRUE(r.complete);
    EXPECT_GE(a->released, b->arrived);
    EXPECT_GE(b->released, a->arrived);
    const double measured = std::abs(std::chrono::duration<double, std::milli>(a->released - b->released).count());
    EXPECT_DOUBLE_EQ(r.skew_ms, measured);
  }
  EXPECT_EQ(ReadFileBytes((session.path() / "pair_0001_left.raw").string()), "raw bytes of A");
}

TEST(StereoRig, UnpluggedDuringCaptureKeepsTheOtherImageAndNamesTheCamera) {
  TempDir config("rigcfg"), session("session");
  auto api = std::make_shared<ScriptedGphotoApi>();
  const ScriptedCamera left = Canon("1001", "usb:001,004"), right = Canon("1002", "usb:001,005");
  api->AddCamera(left);
  api->AddCamera(right);
  auto claims = std::make_shared<GphotoPortClaims>();
  auto a = std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{left.model, left.port}, Fast(), claims);
  auto b = std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{right.model, right.port}, Fast(), claims);
  StereoRig rig(a, b, (config.path() / "rig.json").string());
  ASSERT_EQ(rig.right().Identity().serial, "1002");
  api->SetHook([&](GphotoOp op, const std::string& serial, int) {
    if (op == GphotoOp::kCapture && serial == "1002") api->Unplug("1002");
  });
  const PairCaptureResult r = rig.CapturePair({session.str(), "", ""});
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(r.left.saved);
  EXPECT_FALSE(r.right.saved);
  EXPECT_EQ(ReadFileBytes(r.left.path), left.capture_bytes);
  EXPECT_EQ(FilesIn(session.path()), (std::vector<std::string>{"pair_0001.json", "pair_0001_left.jpg"}));
  EXPECT_NE(r.message.find("right camera"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("serial 1002"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("disconnected"), std::string::npos) << r.message;
  const Json sidecar = Json::ReadFile(r.sidecar_path);
  EXPECT_FALSE(sidecar.At("complete").AsBool());
  EXPECT_TRUE(sidecar.At("skew_ms").is_null());
  EXPECT_TRUE(sidecar.At("right").At("file").is_null());
  EXPECT_NE(sidecar.At("right").At("error").AsString().find("disconnected"), std::string::npos);
  EXPECT_EQ(sidecar.At("left").At("file").AsString(), "pair_0001_left.jpg");
  EXPECT_EQ(b->State(), ConnectionState::kDisconnected);
}

TEST(StereoRig, ReadOnlySessionFolderFailsBeforeAnyShutterFires) {
  TempDir config("rigcfg"), scratch("scratch");
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  api->AddCamera(Canon("1002", "usb:001,005"));
  auto claims = std::make_shared<GphotoPortClaims>();
  auto a = std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,004"}, Fast(), claims);
  auto b = std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,005"}, Fast(), claims);
  StereoRig rig(a, b, (config.path() / "rig.json").string());
  // A folder below a regular file cannot exist, whoever runs the test (root ignores modes).
  const fs::path blocker = scratch.path() / "not-a-folder";
  std::ofstream(blocker) << "x";
  try {
    rig.CapturePair({(blocker / "session").string(), "", ""});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    const std::string message = e.what();
    EXPECT_NE(message.find("session folder"), std::string::npos) << message;
    EXPECT_NE(message.find("Nothing was captured"), std::string::npos) << message;
  }
  EXPECT_EQ(api->Calls("1001", GphotoOp::kCapture), 0);
  EXPECT_EQ(api->Calls("1002", GphotoOp::kCapture), 0);
}

// The disk fills while the image of `failing_side` ("_left" / "_right") is written: the capture
// fails naming `reason` and nothing of the pair stays in the session folder.
void ExpectDiskFullKeepsNothing(const std::string& failing_side, const std::string& reason) {
  TempDir config("rigcfg"), session("session");
  StereoRig rig(Sim("s1", 1), Sim("s2", 2), (config.path() / "rig.json").string());
  rig.SetFileWriter([failing_side](const std::string& path, std::string_view bytes) {
    if (path.find(failing_side) != std::string::npos) {
      ThrowBadInput("cannot write '" + path + "': No space left on device (nothing was saved)");
    }
    WriteFileAtomically(path, bytes);
  });
  try {
    rig.CapturePair({session.str(), "", ""});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(reason), std::string::npos) << message;
    EXPECT_NE(message.find("Nothing of this pair was kept"), std::string::npos) << message;
  }
  EXPECT_TRUE(FilesIn(session.path()).empty()) << failing_side;  // no image, no sidecar
}

TEST(StereoRig, DiskFullWhileSavingLeavesNothingOfThePair) {
  ExpectDiskFullKeepsNothing("_right", "No space left on device");  // the left image is removed again
}

TEST(StereoRig, DiskFullOnTheLeftImageRemovesTheRightWrittenMeanwhile) {
  // The two images are written at the same time: the right one is complete when the left fails,
  // and goes again.
  ExpectDiskFullKeepsNothing("_left", "the left image");
}

TEST(StereoRig, BothCamerasFailingIsAnErrorNamingBoth) {
  TempDir config("rigcfg"), session("session");
  auto api = std::make_shared<ScriptedGphotoApi>();
  api->AddCamera(Canon("1001", "usb:001,004"));
  api->AddCamera(Canon("1002", "usb:001,005"));
  auto claims = std::make_shared<GphotoPortClaims>();
  auto a = std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,004"}, Fast(), claims);
  auto b = std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,005"}, Fast(), claims);
  StereoRig rig(a, b, (config.path() / "rig.json").string());
  api->FailAlways("1001", GphotoOp::kCapture, -1);
  api->FailAlways("1002", GphotoOp::kCapture, gp_result::kCameraBusy);
  try {
    rig.CapturePair({session.str(), "", ""});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kDevice);
    const std::string message = e.what();
    EXPECT_NE(message.find("serial 1001"), std::string::npos) << message;
    EXPECT_NE(message.find("serial 1002"), std::string::npos) << message;
    EXPECT_NE(message.find("busy"), std::string::npos) << message;
  }
  EXPECT_TRUE(FilesIn(session.path()).empty());
}

TEST(StereoRig, SidesFollowSerialsNotPortsArePersistedAndSwapped) {
  TempDir config("rigcfg");
  const std::string path = (config.path() / "sub" / "rig.json").string();
  {
    auto api = std::make_shared<ScriptedGphotoApi>();
    api->AddCamera(Canon("2002", "usb:001,004"));
    api->AddCamera(Canon("1001", "usb:001,005"));
    auto claims = std::make_shared<GphotoPortClaims>();
    StereoRig rig(std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,004"}, Fast(), claims),
                  std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,005"}, Fast(), claims),
                  path);
    // A new rig: the smaller serial goes left until the operator says otherwise.
    EXPECT_EQ(rig.left().Identity().serial, "1001");
    ASSERT_EQ(ReadRigAssignments(path).size(), 1u);
    EXPECT_EQ(ReadRigAssignments(path)[0].left_key, "1001");
    rig.Swap();
    EXPECT_EQ(rig.left().Identity().serial, "2002");
    ASSERT_EQ(ReadRigAssignments(path).size(), 1u);
    EXPECT_EQ(ReadRigAssignments(path)[0].left_key, "2002");
    EXPECT_EQ(ReadRigAssignments(path)[0].right_key, "1001");
    // Another rig (a folder replay, the simulator) is remembered beside it, not instead of it.
    StereoRig other(Sim("sim-b", 1), Sim("sim-a", 2), path);
    other.Swap();
    EXPECT_EQ(ReadRigAssignments(path).size(), 2u);
  }
  {
    // Next session, cables swapped between the USB ports: the sides stay with the serials.
    auto api = std::make_shared<ScriptedGphotoApi>();
    api->AddCamera(Canon("1001", "usb:001,004"));
    api->AddCamera(Canon("2002", "usb:001,005"));
    auto claims = std::make_shared<GphotoPortClaims>();
    StereoRig rig(std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,004"}, Fast(), claims),
                  std::make_shared<GphotoCamera>(api, GphotoDetectedCamera{"Canon EOS 550D", "usb:001,005"}, Fast(), claims),
                  path);
    EXPECT_EQ(rig.left().Identity().serial, "2002");
    EXPECT_EQ(rig.left().Identity().port, "usb:001,005");
    EXPECT_EQ(rig.right().Identity().serial, "1001");
  }
  {
    // One camera replaced: the known one keeps its side, the new one takes the other.
    StereoRig rig(Sim("9009", 1), Sim("1001", 2), path);
    EXPECT_EQ(rig.right().Identity().serial, "1001");
    EXPECT_EQ(rig.left().Identity().serial, "9009");
  }
  {
    // The simulated rig kept its own swapped sides through all that.
    StereoRig rig(Sim("sim-a", 1), Sim("sim-b", 2), path);
    EXPECT_EQ(rig.left().Identity().serial, "sim-b");
    EXPECT_EQ(ReadRigAssignments(path).size(), 2u);  // 9009/1001 replaced 2002/1001
  }
}

TEST(StereoRig, TwoCamerasWithTheSameSerialAreRefused) {
  TempDir config("rigcfg");
  try {
    StereoRig rig(Sim("same", 1), Sim("same", 2), (config.path() / "rig.json").string());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kDevice);
    EXPECT_NE(std::string(e.what()).find("cannot be told apart"), std::string::npos);
  }
}

TEST(StereoRig, CorruptAssignmentFileIsNamed) {
  TempDir config("rigcfg");
  const std::string path = (config.path() / "rig.json").string();
  std::ofstream(path) << "{\"rigs\": [{\"left\": 3}]}";
  try {
    StereoRig rig(Sim("a", 1), Sim("b", 2), path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(TriggerGate, AnAbandonedPartyReleasesTheOthers) {
  TriggerGate gate(3);
  std::atomic<int> released{0};
  std::thread t1([&] { TriggerGateParty p(gate); p.ArriveAndWait(); ++released; });
  std::thread t2([&] { TriggerGateParty p(gate); p.ArriveAndWait(); ++released; });
  {
    TriggerGateParty failing(gate);
    failing.Abandon();
    failing.ArriveAndWait();  // ignored: it already abandoned, and must not block
  }
  t1.join();
  t2.join();
  EXPECT_EQ(released.load(), 2);
}

}  // namespace
}  // namespace fabricqa
