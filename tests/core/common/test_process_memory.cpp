// The process memory policy: after RetainFreedMemory, OpenCV's large buffers are advised for
// transparent huge pages (their first touch is what a cold full-size match pays most for on the
// target VM), and they work and free as before. (Small blocks are not advised, but one may reuse
// a freed large block's memory, so that is not tested.)
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>

#include <opencv2/core.hpp>

#include "core/common/process_memory.h"

namespace fabricqa {
namespace {

TEST(ProcessMemory, LargeMatsAreAdvisedForHugePages) {
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled")) {
    GTEST_SKIP() << "no transparent huge pages in this kernel";
  }
  RetainFreedMemory();
  for (int round = 0; round < 3; ++round) {  // allocate, free, allocate again
    cv::Mat large(2048, 2048, CV_32F, cv::Scalar(1.5f));  // 16 MB
    cv::Mat small(64, 64, CV_32F, cv::Scalar(2.0f));
    cv::Mat copy = large.clone();
    // The middle of the large block lies inside its 2 MB-aligned interior.
    EXPECT_TRUE(AdvisedForHugePages(large.ptr<float>(1024))) << "round " << round;
    EXPECT_TRUE(AdvisedForHugePages(copy.ptr<float>(1024))) << "round " << round;
    EXPECT_DOUBLE_EQ(cv::sum(large)[0], 1.5 * 2048 * 2048);
    EXPECT_DOUBLE_EQ(cv::sum(small)[0], 2.0 * 64 * 64);
  }
}

}  // namespace
}  // namespace fabricqa
