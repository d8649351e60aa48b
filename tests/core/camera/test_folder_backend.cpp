// Folder replay: pairing rules, each rejection reason, and replay through the rig.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/camera/folder_backend.h"
#include "core/camera/folder_pairs.h"
#include "core/camera/stereo_rig.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "tests/core/camera/camera_test_util.h"

namespace fabricqa {
namespace {

namespace fs = std::filesystem;
using testing::EncodedImage;
using testing::TempDir;

void Put(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReasonFor(const FolderScan& scan, const std::string& file) {
  for (const auto& r : scan.rejected) {
    if (fs::path(r.path).filename() == file) return r.reason;
  }
  return "<not rejected>";
}

TEST(FolderPairs, NamingRules) {
  struct Case {
    const char* name;
    bool parsed, left;
    const char* key;
  };
  const Case cases[] = {
      {"left_001.jpg", true, true, "001"},   {"RIGHT_001.JPG", true, false, "001"},
      {"Left-3.png", true, true, "3"},       {"left7.tif", true, true, "7"},
      {"left.tif", true, true, ""},          {"001_left.jpg", true, true, "001"},
      {"pair_0001_right.png", true, false, "pair_0001"},
      {"L001.jpg", true, true, "001"},       {"r_3.jpg", true, false, "3"},
      {"scan_L.jpg", true, true, "scan"},    {"IMG7R.jpg", true, false, "img7"},
      {"leftover.jpg", false, false, ""},    {"lab01.jpg", false, false, ""},
      {"vial.jpg", false, false, ""},        {"IMG_0042.JPG", false, false, ""},
  };
  for (const auto& c : cases) {
    bool left = false;
    std::string key;
    EXPECT_EQ(ParsePairName(c.name, &left, &key), c.parsed) << c.name;
    if (!c.parsed) continue;
    EXPECT_EQ(left, c.left) << c.name;
    EXPECT_EQ(key, c.key) << c.name;
  }
}

TEST(FolderPairs, PairsValidImagesAndRejectsEachBadOneWithItsReason) {
  TempDir dir("folder");
  const fs::path d = dir.path();
  Put(d / "left_001.jpg", EncodedImage(".jpg", 64, 48, 1));
  Put(d / "right_001.jpg", EncodedImage(".jpg", 64, 48, 2));
  Put(d / "002_L.png", EncodedImage(".png", 64, 48, 3));
  Put(d / "002_R.png", EncodedImage(".png", 64, 48, 4));
  Put(d / "L003.tif", EncodedImage(".tif", 32, 24, 5));
  Put(d / "R003.tif", EncodedImage(".tif", 32, 24, 6));
  Put(d / "left_010.jpg", EncodedImage(".jpg", 64, 48, 7));      // no partner
  Put(d / "left_011.jpg", "this is not a jpeg at all");           // corrupt (and its partner)
  Put(d / "right_011.jpg", EncodedImage(".jpg", 64, 48, 8));
  std::string truncated = EncodedImage(".jpg", 64, 48, 9);
  truncated.resize(truncated.size() / 2);
  Put(d / "left_012.jpg", truncated);                             // truncated copy
  Put(d / "right_012.jpg", EncodedImage(".jpg", 64, 48, 10));
  Put(d / "left_013.png", EncodedImage(".png", 64, 48, 11));      // sizes differ
  Put(d / "right_013.png", EncodedImage(".png", 60, 48, 12));
  Put(d / "left_014.jpg", EncodedImage(".jpg", 64, 48, 13));      // ambiguous key 014 on the left
  Put(d / "014_left.jpg", EncodedImage(".jpg", 64, 48, 14));
  Put(d / "right_014.jpg", EncodedImage(".jpg", 64, 48, 15));
  Put(d / "IMG_0042.jpg", EncodedImage(".jpg", 64, 48, 16));      // says no side
  Put(d / "left_015.cr2", "II*\0raw");                             // raw
  Put(d / "right_015.cr2", "II*\0raw");
  Put(d / "empty_L.jpg", "");
  Put(d / "empty_R.jpg", EncodedImage(".jpg", 64, 48, 17));
  Put(d / "notes.txt", "ignored");
  Put(d / "pair_0001.json", "{}");

  const FolderScan scan = ScanFolderPairs(d.string());
  ASSERT_EQ(scan.pairs.size(), 3u);
  EXPECT_EQ(scan.pairs[0].key, "001");
  EXPECT_EQ(scan.pairs[1].key, "002");
  EXPECT_EQ(scan.pairs[2].key, "003");
  EXPECT_EQ(fs::path(scan.pairs[2].left_path).filename(), "L003.tif");
  EXPECT_EQ(scan.pairs[2].width, 32);

  EXPECT_NE(ReasonFor(scan, "left_010.jpg").find("no right image"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "left_011.jpg").find("truncated"), std::string::npos)
      << ReasonFor(scan, "left_011.jpg");
  EXPECT_NE(ReasonFor(scan, "right_011.jpg").find("left image left_011.jpg was rejected"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "left_012.jpg").find("truncated"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "left_013.png").find("differ in size (64x48 vs 60x48)"), std::string::npos)
      << ReasonFor(scan, "left_013.png");
  EXPECT_NE(ReasonFor(scan, "right_013.png").find("differ in size"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "left_014.jpg").find("ambiguous"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "014_left.jpg").find("ambiguous"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "right_014.jpg").find("ambiguous"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "IMG_0042.jpg").find("neither left nor right"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "left_015.cr2").find("raw"), std::string::npos);
  EXPECT_NE(ReasonFor(scan, "empty_L.jpg").find("empty file"), std::string::npos);
  EXPECT_EQ(ReasonFor(scan, "notes.txt"), "<not rejected>");  // not an image: not listed
  EXPECT_EQ(scan.rejected.size(), 15u);
}

TEST(FolderPairs, UndecodableButCompleteLookingFileIsCorrupt) {
  TempDir dir("folder");
  // Ends like a JPEG but is garbage inside.
  Put(dir.path() / "left_1.jpg", std::string("\xFF\xD8garbage garbage\xFF\xD9", 19));
  Put(dir.path() / "right_1.jpg", EncodedImage(".jpg", 16, 16, 1));
  const FolderScan scan = ScanFolderPairs(dir.str());
  EXPECT_TRUE(scan.pairs.empty());
  EXPECT_NE(ReasonFor(scan, "left_1.jpg").find("cannot be decoded"), std::string::npos)
      << ReasonFor(scan, "left_1.jpg");
}

TEST(FolderPairs, MissingFolderIsBadInput) {
  try {
    ScanFolderPairs("/nonexistent/fabricqa/folder");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/fabricqa/folder"), std::string::npos);
  }
}

TEST(FolderBackend, ReplaysPairsInOrderThroughTheRig) {
  TempDir dir("folder"), config("rigcfg"), session("session");
  const std::string l1 = EncodedImage(".jpg", 64, 48, 1), r1 = EncodedImage(".jpg", 64, 48, 2);
  const std::string l2 = EncodedImage(".jpg", 64, 48, 3), r2 = EncodedImage(".jpg", 64, 48, 4);
  Put(dir.path() / "a_left.jpg", l1);
  Put(dir.path() / "a_right.jpg", r1);
  Put(dir.path() / "b_left.jpg", l2);
  Put(dir.path() / "b_right.jpg", r2);
  FolderBackend backend(dir.str());
  const auto devices = backend.Enumerate();
  ASSERT_EQ(devices.size(), 2u);
  EXPECT_EQ(devices[0].identity.serial, "folder-left");
  auto [left, right] = backend.CreateRig();
  // Handed over the wrong way round: the rig still puts folder-left on the left.
  StereoRig rig(right, left, (config.path() / "rig.json").string());
  EXPECT_EQ(rig.left().Identity().serial, "folder-left");
  const auto first = rig.CapturePair({session.str(), "", ""});
  const auto second = rig.CapturePair({session.str(), "", ""});
  const auto third = rig.CapturePair({session.str(), "", ""});
  ASSERT_TRUE(first.complete && second.complete && third.complete);
  EXPECT_EQ(ReadFileBytes(first.left.path), l1);
  EXPECT_EQ(ReadFileBytes(first.right.path), r1);
  EXPECT_EQ(ReadFileBytes(second.left.path), l2);
  EXPECT_EQ(ReadFileBytes(second.right.path), r2);
  EXPECT_EQ(ReadFileBytes(third.left.path), l1);  // starts again after the last pair
  EXPECT_EQ(first.left.original_name, "a_left.jpg");
  EXPECT_TRUE(left->ListSettings().empty());
  EXPECT_THROW(left->SetSetting("iso", "100"), Error);
  // The session it wrote replays as a folder itself.
  EXPECT_EQ(ScanFolderPairs(session.str()).pairs.size(), 3u);
}

TEST(FolderBackend, LiveViewShowsTheNextPairScaledDown) {
  TempDir dir("folder");
  Put(dir.path() / "L1.png", EncodedImage(".png", 400, 300, 1));
  Put(dir.path() / "R1.png", EncodedImage(".png", 400, 300, 2));
  FolderReplayOptions options;
  options.preview_max_width_px = 100;
  FolderBackend backend(dir.str(), options);
  auto [left, right] = backend.CreateRig();
  const LiveFrame frame = left->CaptureLiveFrame();
  EXPECT_EQ(frame.image_bgr.size(), cv::Size(100, 75));
  testing::FrameCounter frames;
  right->StartLiveView(frames.Callback());
  ASSERT_TRUE(frames.WaitFor(2));
  right->StopLiveView();
  EXPECT_EQ(frames.last_size(), cv::Size(100, 75));
}

TEST(FolderBackend, FolderWithoutPairsSaysWhyEachImageWasRejected) {
  TempDir dir("folder");
  Put(dir.path() / "left_1.jpg", EncodedImage(".jpg", 16, 16, 1));
  Put(dir.path() / "photo.jpg", EncodedImage(".jpg", 16, 16, 2));
  FolderBackend backend(dir.str());
  EXPECT_TRUE(backend.Enumerate().empty());
  try {
    backend.CreateRig();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    const std::string message = e.what();
    EXPECT_NE(message.find("2 image(s) rejected"), std::string::npos) << message;
    EXPECT_NE(message.find("left_1.jpg: no right image"), std::string::npos) << message;
    EXPECT_NE(message.find("photo.jpg: its name says neither"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace fabricqa
