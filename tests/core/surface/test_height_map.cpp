#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/error.h"
#include "core/surface/height_map.h"

namespace fabricqa {

TEST(HeightMap, RoundTripsWithPose) {
  HeightMap map;
  map.height_mm = cv::Mat(30, 40, CV_32FC1, cv::Scalar(0.25f));
  map.height_mm.at<float>(3, 4) = NAN;
  map.spacing_mm = 0.2;
  map.origin_mm = {-4, -3};
  map.plane_to_left_t = {1, 2, 350};
  const auto dir = std::filesystem::temp_directory_path();
  WriteHeightMap((dir / "fqa_h.pfm").string(), (dir / "fqa_h.json").string(), map);
  const HeightMap back = ReadHeightMap((dir / "fqa_h.pfm").string(), (dir / "fqa_h.json").string());
  EXPECT_EQ(back.cols(), 40);
  EXPECT_DOUBLE_EQ(back.spacing_mm, 0.2);
  EXPECT_DOUBLE_EQ(back.origin_mm.x, -4);
  EXPECT_NEAR(back.valid_fraction(), 1.0 - 1.0 / 1200, 1e-12);
  const cv::Vec3d p = back.ToLeftCamera(10, 5, 0.25);
  EXPECT_NEAR(p[0], -4 + 2 + 1, 1e-12);
  EXPECT_NEAR(p[1], -3 + 1 + 2, 1e-12);
  EXPECT_NEAR(p[2], 350 - 0.25, 1e-12);  // heights point towards the camera
}

}  // namespace fabricqa
