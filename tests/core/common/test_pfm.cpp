#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <opencv2/core.hpp>

#include "core/common/error.h"
#include "core/common/pfm.h"

namespace fabricqa {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fqa_test_" + name)).string();
}

}  // namespace

TEST(Pfm, RoundTripOneAndThreeChannels) {
  cv::Mat one(7, 5, CV_32FC1);
  cv::randu(one, -100, 100);
  one.at<float>(2, 3) = INFINITY;
  WritePfm(TempPath("one.pfm"), one);
  cv::Mat back = ReadPfm(TempPath("one.pfm"));
  ASSERT_EQ(back.type(), CV_32FC1);
  ASSERT_EQ(back.size(), one.size());
  for (int r = 0; r < one.rows; ++r)
    for (int c = 0; c < one.cols; ++c) EXPECT_EQ(back.at<float>(r, c), one.at<float>(r, c));

  cv::Mat three(4, 6, CV_32FC3, cv::Scalar(1, 2, 3));
  three.at<cv::Vec3f>(3, 5) = cv::Vec3f(NAN, 5, 6);
  WritePfm(TempPath("three.pfm"), three);
  back = ReadPfm(TempPath("three.pfm"));
  ASSERT_EQ(back.type(), CV_32FC3);
  EXPECT_TRUE(std::isnan(back.at<cv::Vec3f>(3, 5)[0]));
  EXPECT_EQ(back.at<cv::Vec3f>(0, 0), cv::Vec3f(1, 2, 3));
}

TEST(Pfm, RowsAreStoredBottomToTop) {
  cv::Mat m(2, 1, CV_32FC1);
  m.at<float>(0, 0) = 1.0f;  // top row
  m.at<float>(1, 0) = 2.0f;
  WritePfm(TempPath("order.pfm"), m);
  std::ifstream in(TempPath("order.pfm"), std::ios::binary);
  std::string header((std::istreambuf_iterator<char>(in)), {});
  float first = 0;
  std::memcpy(&first, header.data() + header.size() - 8, 4);
  EXPECT_EQ(first, 2.0f);
}

TEST(Pfm, FileIsTheHeaderThenTheRowsBottomToTop) {
  // A view into a larger map (rows not contiguous) with more rows than one writev call takes.
  cv::Mat big(1500, 9, CV_32FC3);
  cv::randu(big, -1000, 1000);
  big.at<cv::Vec3f>(700, 3) = cv::Vec3f(NAN, INFINITY, -0.0f);
  const cv::Mat view = big(cv::Rect(2, 1, 5, 1400));
  ASSERT_FALSE(view.isContinuous());
  const std::string path = TempPath("layout.pfm");
  WritePfm(path, view);
  std::string expected = "PF\n5 1400\n-1.0\n";
  for (int r = view.rows - 1; r >= 0; --r) expected.append(reinterpret_cast<const char*>(view.ptr(r)), 5 * 3 * 4);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(bytes.size(), expected.size());
  EXPECT_TRUE(bytes == expected);
}

TEST(Pfm, CorruptFilesAreBadInput) {
  const std::string path = TempPath("bad.pfm");
  for (const std::string content : {"P6\n1 1\n255\n", "Pf\n10 10\n-1.0\nabc", "Pf\nx y\n-1\n"}) {
    std::ofstream(path, std::ios::binary) << content;
    try {
      ReadPfm(path);
      FAIL() << content;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
  }
  EXPECT_THROW(ReadPfm(TempPath("does_not_exist.pfm")), Error);
}

}  // namespace fabricqa
