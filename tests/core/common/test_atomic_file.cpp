#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndLeavesNoTempFiles) {
  const fs::path dir = fs::temp_directory_path() / "fqa_atomic_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteFileAtomically((dir / "a.txt").string(), "hello");
  WriteFileAtomically((dir / "a.txt").string(), "replaced");
  EXPECT_EQ(ReadFileBytes((dir / "a.txt").string()), "replaced");
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++count;
  }
  EXPECT_EQ(count, 1);
}

TEST(AtomicFile, ReadOnlyFolderIsAClearErrorAndKeepsTheOldFile) {
  if (geteuid() == 0) {
    // root ignores directory permissions; use a path under a file instead, which fails for all.
    const fs::path file = fs::temp_directory_path() / "fqa_not_a_dir";
    WriteFileAtomically(file.string(), "x");
    try {
      WriteFileAtomically((file / "child.txt").string(), "data");
      FAIL();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      EXPECT_NE(std::string(e.what()).find("child.txt"), std::string::npos);
    }
    return;
  }
  const fs::path dir = fs::temp_directory_path() / "fqa_readonly_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteFileAtomically((dir / "keep.txt").string(), "old");
  chmod(dir.c_str(), 0555);
  EXPECT_THROW(WriteFileAtomically((dir / "keep.txt").string(), "new"), Error);
  chmod(dir.c_str(), 0755);
  EXPECT_EQ(ReadFileBytes((dir / "keep.txt").string()), "old");
}

TEST(AtomicFile, UnwritableLocationIsAClearError) {
  // /proc accepts no new files, for root too.
  try {
    WriteFileAtomically("/proc/fqa_cannot_write_here", "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/fqa_cannot_write_here"), std::string::npos);
  }
}

TEST(AtomicFile, PiecesAreWrittenInOrderAsOneFile) {
  const fs::path dir = fs::temp_directory_path() / "fqa_atomic_pieces";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // More pieces than one writev call takes (IOV_MAX is 1024 on Linux), empty ones among them,
  // and one large piece: the file is their concatenation, whatever the kernel writes per call.
  std::vector<std::string> storage;
  for (int i = 0; i < 3000; ++i) storage.push_back(i % 7 == 0 ? std::string() : std::to_string(i) + ",");
  storage.push_back(std::string(5 << 20, 'x'));
  storage.push_back("end");
  std::vector<std::string_view> pieces(storage.begin(), storage.end());
  std::string expected;
  for (const auto& s : storage) expected += s;
  const std::string path = (dir / "pieces.bin").string();
  WriteFileAtomically(path, pieces);
  EXPECT_EQ(ReadFileBytes(path), expected);
  WriteFileAtomically(path, std::vector<std::string_view>{});
  EXPECT_EQ(ReadFileBytes(path), "");
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++count;
  }
  EXPECT_EQ(count, 1);
  fs::remove_all(dir);
}

}  // namespace fabricqa
