#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "core/common/json.h"
#include "core/grade/model_registry.h"

namespace fabricqa {
namespace {
namespace fs = std::filesystem;

class ModelRegistryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("fqa_registry_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "shipped");
    // The legacy activated smoothness file is looked for under the config folder.
    setenv("XDG_CONFIG_HOME", (root_ / "config").c_str(), 1);
    Write(root_ / "shipped" / "smoothness_tm124_v1.json", "{\"shipped\": 1}");
    Write(root_ / "shipped" / "pilling_astm_v1.json", "{\"shipped\": 1}");
    Write(root_ / "shipped" / "pilling_astm_v1_features.csv", "not a model");
  }
  void TearDown() override { fs::remove_all(root_); }
  static void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  ModelRegistry Registry() const { return ModelRegistry((root_ / "user").string(), (root_ / "shipped").string()); }
  fs::path root_;
};

TEST_F(ModelRegistryTest, FallsBackToTheNewestShippedFile) {
  Write(root_ / "shipped" / "pilling_astm_v3.json", "{}");
  const ModelRegistry r = Registry();
  EXPECT_EQ(fs::path(r.ActivePath("astm")).filename(), "pilling_astm_v3.json");
  EXPECT_EQ(fs::path(r.ActivePath("tm124")).filename(), "smoothness_tm124_v1.json");
  EXPECT_EQ(r.NextVersion("astm"), 4);
  const auto installed = r.Installed("astm");
  ASSERT_EQ(installed.size(), 2u);  // the features CSV is no model
  EXPECT_EQ(installed[0].version, 1);
  EXPECT_FALSE(installed[0].active);
  EXPECT_TRUE(installed[1].active);
  EXPECT_TRUE(installed[1].shipped);
}

TEST_F(ModelRegistryTest, InstallWritesANewVersionAndKeepsTheOldOneActivatable) {
  ModelRegistry r = Registry();
  const std::string shipped = r.ActivePath("tm124");
  ASSERT_EQ(r.NextVersion("tm124"), 2);
  const InstalledModel m = r.Install("tm124", 2, "{\"fitted\": 2}");
  EXPECT_EQ(fs::path(m.path).filename(), "smoothness_tm124_v2.json");
  EXPECT_EQ(fs::path(m.path).parent_path(), fs::absolute(root_ / "user"));
  EXPECT_TRUE(fs::equivalent(r.ActivePath("tm124"), m.path));
  EXPECT_EQ(Json::ReadFile(m.path).Find("fitted")->AsInt(), 2);
  // Another scale is untouched.
  EXPECT_EQ(fs::path(r.ActivePath("astm")).filename(), "pilling_astm_v1.json");
  // Versions are never reused.
  EXPECT_THROW(r.Install("tm124", 2, "{}"), Error);
  EXPECT_EQ(r.NextVersion("tm124"), 3);
  const auto installed = r.Installed("tm124");
  ASSERT_EQ(installed.size(), 2u);
  EXPECT_TRUE(installed[1].active);
  EXPECT_FALSE(installed[1].shipped);

  // Back to the shipped one: the fitted file stays.
  const std::string previous = r.Activate("tm124", shipped);
  EXPECT_TRUE(fs::equivalent(previous, m.path));
  EXPECT_TRUE(fs::equivalent(r.ActivePath("tm124"), shipped));
  EXPECT_TRUE(fs::exists(m.path));
  const Json registry = Json::ReadFile(r.registry_path());
  EXPECT_EQ(registry.Find("history")->AsArray().size(), 2u);
}

TEST_F(ModelRegistryTest, AFileThatFailsValidationIsRemovedAndTheActiveModelStays) {
  ModelRegistry r = Registry();
  const std::string before = r.ActivePath("astm");
  const auto reject = [](const std::string& path) { ThrowBadInput("'" + path + "' is corrupt"); };
  EXPECT_THROW(r.Install("astm", 2, "garbage", reject), Error);
  EXPECT_FALSE(fs::exists(root_ / "user" / "pilling_astm_v2.json"));
  EXPECT_EQ(r.ActivePath("astm"), before);
  EXPECT_EQ(r.NextVersion("astm"), 2);

  r.Install("astm", 2, "{}");
  const std::string v2 = r.ActivePath("astm");
  EXPECT_THROW(r.Activate("astm", before, reject), Error);
  EXPECT_EQ(r.ActivePath("astm"), v2);
  EXPECT_THROW(r.Activate("astm", (root_ / "missing.json").string()), Error);
  EXPECT_EQ(r.ActivePath("astm"), v2);
}

TEST_F(ModelRegistryTest, ALegacyActivatedSmoothnessFileIsUsedUntilTheRegistryNamesOne) {
  fs::create_directories(root_ / "config" / "fabricqa" / "models");
  const fs::path legacy = root_ / "config" / "fabricqa" / "models" / "smoothness_tm124.json";
  Write(legacy, "{}");
  ModelRegistry r = Registry();
  EXPECT_TRUE(fs::equivalent(r.ActivePath("tm124"), legacy));
  const auto installed = r.Installed("tm124");
  ASSERT_EQ(installed.size(), 2u);
  EXPECT_EQ(installed[0].version, 0);  // not versioned, listed first
  EXPECT_TRUE(installed[0].active);
  const InstalledModel m = r.Install("tm124", r.NextVersion("tm124"), "{}");
  EXPECT_EQ(m.version, 2);
  EXPECT_TRUE(fs::equivalent(r.ActivePath("tm124"), m.path));
}

TEST_F(ModelRegistryTest, AdoptCopiesOutsideFilesAndReactivatesInstalledOnes) {
  ModelRegistry r = Registry();
  const std::string shipped = r.ActivePath("astm");
  Write(root_ / "scratch.json", "{\"scratch\": true}");
  const InstalledModel copy = r.Adopt("astm", (root_ / "scratch.json").string());
  EXPECT_EQ(copy.version, 2);
  EXPECT_TRUE(copy.active);
  fs::remove(root_ / "scratch.json");
  EXPECT_TRUE(fs::equivalent(r.ActivePath("astm"), copy.path));
  const InstalledModel back = r.Adopt("astm", shipped);
  EXPECT_EQ(back.version, 1);
  EXPECT_TRUE(back.shipped);
  EXPECT_TRUE(fs::equivalent(r.ActivePath("astm"), shipped));
  EXPECT_EQ(r.Installed("astm").size(), 2u);  // no second copy of the shipped file
}

TEST_F(ModelRegistryTest, AMissingActiveFileFallsBackToShipped) {
  ModelRegistry r = Registry();
  const InstalledModel m = r.Install("astm", 2, "{}");
  fs::remove(m.path);
  EXPECT_EQ(fs::path(r.ActivePath("astm")).filename(), "pilling_astm_v1.json");
}

TEST_F(ModelRegistryTest, UnknownScaleAndNoModelAtAllAreClearErrors) {
  const ModelRegistry r = Registry();
  try {
    r.ActivePath("nope");
    FAIL() << "unknown scale accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_NE(std::string(e.what()).find("tm124"), std::string::npos);
  }
  try {
    r.ActivePath("fuzz");
    FAIL() << "a scale without any model file has an active path";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("fuzzing_cotton_v<N>.json"), std::string::npos);
  }
}

TEST_F(ModelRegistryTest, ACorruptRegistryFileIsReportedNotIgnored) {
  fs::create_directories(root_ / "user");
  Write(root_ / "user" / "registry.json", "{ not json");
  EXPECT_THROW(Registry().ActivePath("tm124"), Error);
  Write(root_ / "user" / "registry.json", "{\"format\": \"something else\"}");
  EXPECT_THROW(Registry().ActivePath("tm124"), Error);
}

TEST(ModelFileVersion, OnlyTheVersionedNamesCount) {
  const ModelScaleInfo& s = GetModelScaleInfo("astm");
  EXPECT_EQ(ModelFileVersion(s, "pilling_astm_v12.json"), 12);
  EXPECT_EQ(ModelFileVersion(s, "pilling_astm_v1_features.csv"), 0);
  EXPECT_EQ(ModelFileVersion(s, "pilling_astm_vx.json"), 0);
  EXPECT_EQ(ModelFileVersion(s, "smoothness_tm124_v2.json"), 0);
  EXPECT_EQ(ModelFileName(s, 7), "pilling_astm_v7.json");
}

}  // namespace
}  // namespace fabricqa
