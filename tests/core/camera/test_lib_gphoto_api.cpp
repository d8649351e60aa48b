// The real libgphoto2 wrapper on what this machine has: no camera attached, and libgphoto2's
// "Directory Browse" driver, which opens a folder as a camera, lists and downloads its files but
// cannot capture or preview.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "core/camera/gphoto_backend.h"
#include "core/camera/gphoto_camera.h"
#include "core/camera/lib_gphoto_api.h"
#include "core/common/error.h"
#include "tests/core/camera/camera_test_util.h"

namespace fabricqa {
namespace {

using testing::TempDir;

constexpr const char* kDirectoryDriver = "Directory Browse";

// A machine with a camera plugged in says so, so that these tests do not misreport it.
bool CameraMayBeAttached() { return std::getenv("FABRICQA_CAMERA_ATTACHED") != nullptr; }

TEST(LibGphotoApi, NoCameraAttachedDetectsNothing) {
  if (CameraMayBeAttached()) GTEST_SKIP() << "FABRICQA_CAMERA_ATTACHED is set";
  LibGphotoApi api;
  std::vector<GphotoDetectedCamera> cameras{{"stale", "entry"}};
  EXPECT_EQ(api.Autodetect(&cameras), gp_result::kOk);
  EXPECT_TRUE(cameras.empty());
  // Detection twice (the port list is refreshed) still works.
  EXPECT_EQ(api.Autodetect(&cameras), gp_result::kOk);
  EXPECT_TRUE(cameras.empty());
}

TEST(LibGphotoApi, NoCameraAttachedGivesAnEmptyListAndAClearMessageOnOpen) {
  if (CameraMayBeAttached()) GTEST_SKIP() << "FABRICQA_CAMERA_ATTACHED is set";
  GphotoBackend backend;
  EXPECT_TRUE(backend.Enumerate().empty());
  EXPECT_TRUE(backend.Probe().empty());
  try {
    backend.RequireCameras(2);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kDevice);
    const std::string message = e.what();
    EXPECT_NE(message.find("no camera detected"), std::string::npos) << message;
    EXPECT_NE(message.find("PTP"), std::string::npos) << message;
  }
  // Opening a USB port where nothing is plugged in names the port.
  GphotoCamera camera(SharedLibGphotoApi(), {"Canon EOS 550D", "usb:999,999"});
  try {
    camera.Open();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kDevice);
    EXPECT_NE(std::string(e.what()).find("usb:999,999"), std::string::npos) << e.what();
  }
  EXPECT_EQ(camera.State(), ConnectionState::kClosed);
}

class DirectoryBrowse : public ::testing::Test {
 protected:
  void SetUp() override {
    jpeg_ = testing::EncodedImage(".jpg", 64, 40, 7);
    std::ofstream(folder_.path() / "IMG_0001.JPG", std::ios::binary) << jpeg_;
    port_ = "disk:" + folder_.str();
  }
  TempDir folder_{"dirbrowse"};
  std::string jpeg_;
  std::string port_;
};

TEST_F(DirectoryBrowse, OpensListsAndDownloadsButCannotCapture) {
  LibGphotoApi api;
  std::unique_ptr<GphotoSession> session;
  ASSERT_EQ(api.OpenCamera(kDirectoryDriver, port_, &session), gp_result::kOk);
  ASSERT_TRUE(session);
  std::vector<std::string> files;
  ASSERT_EQ(api.ListFiles(*session, "/", &files), gp_result::kOk);
  EXPECT_EQ(files, std::vector<std::string>{"IMG_0001.JPG"});
  GphotoFile file;
  ASSERT_EQ(api.FileGet(*session, "/", "IMG_0001.JPG", &file), gp_result::kOk);
  EXPECT_EQ(file.bytes, jpeg_);
  GphotoAbilities abilities;
  ASSERT_EQ(api.GetAbilities(*session, &abilities), gp_result::kOk);
  EXPECT_FALSE(abilities.can_capture_image);
  EXPECT_FALSE(abilities.can_capture_preview);
  std::string folder, name;
  EXPECT_EQ(api.Capture(*session, &folder, &name), gp_result::kNotSupported);
  GphotoFile preview;
  EXPECT_EQ(api.CapturePreview(*session, &preview), gp_result::kNotSupported);
  EXPECT_EQ(api.ResultText(gp_result::kNotSupported), "Unsupported operation");
  EXPECT_EQ(api.ExitCamera(*session), gp_result::kOk);
}

TEST_F(DirectoryBrowse, CaptureThroughGphotoCameraBecomesAClearMessage) {
  GphotoCamera camera(SharedLibGphotoApi(), {kDirectoryDriver, port_});
  camera.Open();
  EXPECT_EQ(camera.State(), ConnectionState::kConnected);
  EXPECT_EQ(camera.Identity().serial, "");  // the driver has none: known by its port
  EXPECT_EQ(camera.Identity().Key(), "gphoto2:" + port_);
  EXPECT_FALSE(camera.SupportsLiveView());
  try {
    camera.Capture();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kDevice);
    const std::string message = e.what();
    EXPECT_NE(message.find("does not support"), std::string::npos) << message;
    EXPECT_NE(message.find("no remote capture"), std::string::npos) << message;
    EXPECT_NE(message.find(kDirectoryDriver), std::string::npos) << message;
    EXPECT_NE(message.find("-6"), std::string::npos) << message;
  }
  EXPECT_EQ(camera.State(), ConnectionState::kConnected);  // unsupported is not "gone"
  try {
    camera.StartLiveView([](const LiveFrame&) {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no live view"), std::string::npos) << e.what();
  }
  // No configuration either: reading settings fails with the operation named.
  try {
    camera.ListSettings();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("reading the settings"), std::string::npos) << e.what();
  }
  camera.Close();
}

}  // namespace
}  // namespace fabricqa
