// The main of every GoogleTest binary: each test process gets a temp folder of its own.
// ctest runs every test case as its own process and, with -j, cases of one binary side by side;
// fixtures that use a fixed name under the temp folder then deleted each other's files
// (CaptureCalibrationTest failed 3 of its 5 cases under `ctest -j2`). TMPDIR steers
// std::filesystem::temp_directory_path() and, through TEST_TMPDIR, ::testing::TempDir(), in this
// process and in the programs it starts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path own = fs::temp_directory_path() / ("fqa_test_" + std::to_string(::getpid()));
  std::error_code ec;
  fs::create_directories(own, ec);
  if (!ec) {
    ::setenv("TMPDIR", own.c_str(), 1);
    ::setenv("TEST_TMPDIR", (own.string() + "/").c_str(), 1);
  }
  ::testing::InitGoogleTest(&argc, argv);
  const int result = RUN_ALL_TESTS();
  if (!ec) fs::remove_all(own, ec);
  return result;
}
