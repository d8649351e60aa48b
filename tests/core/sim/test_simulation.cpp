#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/error.h"
#include "core/common/image_io.h"
#include "core/common/json.h"
#include "core/common/pfm.h"
#include "core/sim/simulation.h"
#include "core/surface/height_map.h"

namespace fabricqa::sim {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fqa_sim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(Simulation, WritesImagesCalibrationAndTruth) {
  SimulationSpec spec;
  spec.scene = "wrinkle";
  spec.specimen.wrinkle_severity = 0.7;
  spec.specimen.pilling_grade = 3;
  spec.rig.scale = 0.125;
  spec.truth_spacing_mm = 0.5;
  spec.seed = 12;
  const fs::path dir = FreshDir("wrinkle");
  const Json summary = WriteSimulation(spec, dir.string());
  EXPECT_EQ(summary.At("image_size")[0].AsInt(), 486);
  for (const char* f : {"left.png", "right.png", "calib.yaml", "truth/height.pfm", "truth/height.json",
                        "truth/xyz_left.pfm", "truth/depth_left.pfm", "truth/pills.json", "truth/wrinkles.json",
                        "truth/scene.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  // No temporary files left behind.
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  const StereoCalibration calib = ReadCalibration((dir / "calib.yaml").string());
  RigSpec rig_spec = spec.rig;
  rig_spec.seed = spec.seed;
  const StereoCalibration exact = VirtualRig(rig_spec).Calibration();
  EXPECT_LT(cv::norm(calib.K1 - exact.K1), 1e-9);
  EXPECT_LT(cv::norm(calib.T - exact.T), 1e-9);
  const cv::Mat left = ReadImage((dir / "left.png").string(), -1);
  EXPECT_EQ(left.size(), calib.image_size);
  const cv::Mat xyz = ReadPfm((dir / "truth/xyz_left.pfm").string());
  EXPECT_EQ(xyz.size(), calib.image_size);
  EXPECT_EQ(xyz.channels(), 3);

  const HeightMap map = ReadHeightMap((dir / "truth/height.pfm").string(), (dir / "truth/height.json").string());
  SpecimenSpec s = spec.specimen;
  s.seed = spec.seed;
  const Specimen specimen = GenerateSpecimen(s);
  const cv::Point2d p = map.PlanePoint(100, 80);
  EXPECT_NEAR(map.height_mm.at<float>(80, 100), specimen.Height(p.x, p.y), 1e-5);
  // The map's pose puts its points where the left camera sees them.
  const cv::Vec3d X = map.ToLeftCamera(100, 80, specimen.Height(p.x, p.y));
  const cv::Vec3d expected = VirtualRig(rig_spec).left().ToCamera({p.x, p.y, -specimen.Height(p.x, p.y)});
  EXPECT_LT(cv::norm(X - expected), 1e-6);

  const Json pills = Json::ReadFile((dir / "truth/pills.json").string());
  EXPECT_EQ(pills.At("count").AsInt(), static_cast<int>(specimen.pills().size()));
  EXPECT_GT(pills.At("count").AsInt(), 0);
  const Json wrinkles = Json::ReadFile((dir / "truth/wrinkles.json").string());
  EXPECT_EQ(wrinkles.At("wrinkles").size(), specimen.wrinkles().size());
  EXPECT_GT(wrinkles.At("density_mm_per_cm2").AsDouble(), 0);
  fs::remove_all(dir);
}

TEST(Simulation, CalibrationViewsComeWithTheirPoses) {
  SimulationSpec spec;
  spec.scene = "calib";
  spec.target = SimTargetSpec::DefaultFor("acircles");
  spec.views = 2;
  spec.rig.scale = 0.125;
  const fs::path dir = FreshDir("calib");
  WriteSimulation(spec, dir.string());
  for (const char* f : {"left_01.png", "right_01.png", "left_02.png", "right_02.png", "truth/target_poses.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const Json poses = Json::ReadFile((dir / "truth/target_poses.json").string());
  ASSERT_EQ(poses.At("views").size(), 2u);
  EXPECT_EQ(poses.At("object_points_mm").size(), 44u);
  EXPECT_EQ(poses.At("views")[0].At("image_points_left").size(), 44u);
  fs::remove_all(dir);
}

TEST(Simulation, UnwritableOutputIsBadInput) {
  SimulationSpec spec;
  spec.rig.scale = 0.125;
  try {
    WriteSimulation(spec, "/proc/fabricqa-cannot-write-here");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("/proc/fabricqa-cannot-write-here"), std::string::npos);
  }
}

}  // namespace
}  // namespace fabricqa::sim
