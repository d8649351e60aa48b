#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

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

}  // namespace fabricqa
