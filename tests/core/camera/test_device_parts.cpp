// The smaller pieces: EXIF capture time, setting names and checks, the simulated device.
#include <gtest/gtest.h>

#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "core/camera/camera_settings.h"
#include "core/camera/camera_worker.h"
#include "core/camera/exif_time.h"
#include "core/camera/gphoto_errors.h"
#include "core/camera/simulated_camera_device.h"
#include "core/common/error.h"
#include "tests/core/camera/camera_test_util.h"

namespace fabricqa {
namespace {

// A TIFF block with IFD0 -> Exif IFD -> DateTimeOriginal, in either byte order.
std::string TiffWithDate(bool little, const std::string& date) {
  std::string t;
  const auto u16 = [&](unsigned v) {
    if (little) { t += char(v & 0xFF); t += char(v >> 8); } else { t += char(v >> 8); t += char(v & 0xFF); }
  };
  const auto u32 = [&](unsigned v) {
    if (little) { u16(v & 0xFFFF); u16(v >> 16); } else { u16(v >> 16); u16(v & 0xFFFF); }
  };
  t += little ? "II" : "MM";
  u16(42);
  u32(8);
  u16(1);  // IFD0: one entry, the Exif IFD pointer
  u16(0x8769); u16(4); u32(1); u32(26);
  u32(0);
  u16(1);  // Exif IFD at 26: DateTimeOriginal
  u16(0x9003); u16(2); u32(20); u32(44);
  u32(0);
  t += date;
  t += '\0';
  return t;
}

std::string JpegWithExif(const std::string& tiff) {
  const std::string jpeg = testing::EncodedImage(".jpg", 16, 16, 1);
  const std::size_t length = 2 + 6 + tiff.size();
  std::string out = "\xFF\xD8\xFF\xE1";
  out += char(length >> 8);
  out += char(length & 0xFF);
  out += std::string("Exif\0\0", 6) + tiff;
  return out + jpeg.substr(2);
}

TEST(ExifTime, ReadsDateTimeOriginalFromJpegAndTiffBasedRaws) {
  const std::string little = JpegWithExif(TiffWithDate(true, "2026:12:13 00:31:07"));
  EXPECT_EQ(ReadExifCaptureTime(little), "2026-12-13T00:31:07");
  // Still a valid JPEG after the EXIF segment went in.
  EXPECT_FALSE(cv::imdecode(std::vector<uchar>(little.begin(), little.end()), cv::IMREAD_COLOR).empty());
  EXPECT_EQ(ReadExifCaptureTime(JpegWithExif(TiffWithDate(false, "2025:01:02 03:04:05"))),
            "2025-01-02T03:04:05");
  EXPECT_EQ(ReadExifCaptureTime(TiffWithDate(true, "2024:06:30 23:59:58")), "2024-06-30T23:59:58");
}

TEST(ExifTime, NothingForFilesWithoutIt) {
  EXPECT_EQ(ReadExifCaptureTime(testing::EncodedImage(".jpg", 16, 16, 1)), "");
  EXPECT_EQ(ReadExifCaptureTime(testing::EncodedImage(".png", 16, 16, 1)), "");
  EXPECT_EQ(ReadExifCaptureTime(""), "");
  EXPECT_EQ(ReadExifCaptureTime(JpegWithExif(TiffWithDate(true, "0000:00:00 00:00:00"))), "");
  // Truncated in the middle of the EXIF block: no crash, no time.
  const std::string cut = JpegWithExif(TiffWithDate(true, "2026:12:13 00:31:07")).substr(0, 30);
  EXPECT_EQ(ReadExifCaptureTime(cut), "");
}

TEST(CameraSettings, CanonicalNamesAndDriverKeys) {
  EXPECT_EQ(FindCanonicalSetting("f-number")->name, "aperture");
  EXPECT_EQ(FindCanonicalSetting("shutterspeed2")->name, "shutter_speed");
  EXPECT_EQ(FindCanonicalSetting("imagequality")->name, "image_format");
  EXPECT_EQ(FindCanonicalSetting("focusmode2")->name, "focus_mode");
  EXPECT_EQ(FindCanonicalSetting("capture_target")->driver_keys.front(), "capturetarget");
  EXPECT_EQ(FindCanonicalSetting("colorspace"), nullptr);
  CameraSetting range;
  range.name = "exposure";
  range.kind = CameraSetting::Kind::kRange;
  range.min = -3;
  range.max = 3;
  EXPECT_NO_THROW(CheckSettingValue(range, "1.5", "cam"));
  EXPECT_THROW(CheckSettingValue(range, "4", "cam"), Error);
  EXPECT_THROW(CheckSettingValue(range, "abc", "cam"), Error);
  CameraSetting locked;
  locked.name = "serial";
  locked.read_only = true;
  EXPECT_THROW(CheckSettingValue(locked, "1", "cam"), Error);
}

TEST(GphotoErrors, MessagesSayWhatToDo) {
  EXPECT_EQ(ClassifyGphotoResult(-53), GphotoFailure::kClaimed);
  EXPECT_EQ(ClassifyGphotoResult(-110), GphotoFailure::kBusy);
  EXPECT_EQ(ClassifyGphotoResult(-52), GphotoFailure::kGone);
  EXPECT_EQ(ClassifyGphotoResult(-7), GphotoFailure::kGone);
  EXPECT_EQ(ClassifyGphotoResult(-6), GphotoFailure::kUnsupported);
  EXPECT_EQ(ClassifyGphotoResult(0), GphotoFailure::kNone);
  const std::string claimed = DescribeGphotoFailure(-53, "Could not claim", "opening", "cam X");
  EXPECT_NE(claimed.find("gio mount -s gphoto2"), std::string::npos);
  EXPECT_NE(claimed.find("cam X"), std::string::npos);
  EXPECT_NE(claimed.find("-53"), std::string::npos);
}

TEST(SimulatedCameraDevice, StreamsPreviewsCapturesLosslesslyAndPassesSettings) {
  std::mutex seen_mutex;
  std::vector<SimulatedFrameRequest> seen;
  SimulatedCameraOptions options;
  options.serial = "sim-left";
  options.preview_max_width_px = 50;
  CameraSetting iso;
  iso.name = iso.key = "iso";
  iso.value = "100";
  iso.choices = {"100", "400"};
  options.settings = {iso};
  SimulatedCameraDevice device(
      [&](const SimulatedFrameRequest& r) {
        {
          std::lock_guard<std::mutex> lock(seen_mutex);
          seen.push_back(r);
        }
        cv::Mat m(r.full_resolution ? 80 : 20, r.full_resolution ? 100 : 25, CV_8UC3,
                  cv::Scalar(r.settings.at("iso") == "400" ? 200 : 10, 20, 30));
        return m;
      },
      options);
  EXPECT_TRUE(device.Identity().is_simulated);
  EXPECT_EQ(device.Identity().backend, "simulated");
  EXPECT_NE(device.Identity().Describe().find("simulated"), std::string::npos);
  EXPECT_THROW(device.Capture(), Error);  // not open yet
  device.Open();
  testing::FrameCounter frames;
  device.StartLiveView(frames.Callback());
  ASSERT_TRUE(frames.WaitFor(3));
  device.StopLiveView();
  EXPECT_EQ(frames.last_size(), cv::Size(25, 20));
  device.SetSetting("iso", "400");
  EXPECT_THROW(device.SetSetting("iso", "800"), Error);
  const CapturedImage image = device.Capture();
  const cv::Mat decoded =
      cv::imdecode(std::vector<uchar>(image.bytes.begin(), image.bytes.end()), cv::IMREAD_COLOR);
  ASSERT_EQ(decoded.size(), cv::Size(100, 80));
  EXPECT_EQ(decoded.at<cv::Vec3b>(0, 0), cv::Vec3b(200, 20, 30));
  EXPECT_EQ(image.original_name.substr(image.original_name.size() - 4), ".png");
  std::lock_guard<std::mutex> lock(seen_mutex);
  EXPECT_TRUE(seen.back().full_resolution);
  EXPECT_FALSE(seen.front().full_resolution);
  EXPECT_EQ(seen.front().preview_max_width_px, 50);
}

TEST(CameraWorker, RunsCommandsInOrderOnOneThreadAndCarriesErrorsBack) {
  CameraWorker worker("test worker");
  worker.Start(nullptr);
  std::vector<int> order;
  std::thread::id worker_thread;
  worker.Run([&] { order.push_back(1); worker_thread = std::this_thread::get_id(); });
  EXPECT_EQ(worker.Run([&] { order.push_back(2); return 40 + 2; }), 42);
  // A command calling Run again runs inline instead of deadlocking.
  worker.Run([&] { worker.Run([&] { order.push_back(3); }); });
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  EXPECT_NE(worker_thread, std::this_thread::get_id());
  try {
    worker.Run([]() -> int { ThrowUsage("no such setting"); });
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_STREQ(e.what(), "no such setting");
  }
  worker.Stop();
  try {
    worker.Run([] {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kDevice);
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos);
  }
}

}  // namespace
}  // namespace fabricqa
