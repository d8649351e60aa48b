// Capture & Grade's choice of calibration on a rig (the simulated one, whose cameras report
// serials sim-left / sim-right): the calibration store's active record for these cameras, the
// exact calibration when none is stored, an explicit file over both.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/calib/calibration_store.h"
#include "core/camera/stereo_rig.h"
#include "core/pipeline/capture_and_grade.h"
#include "core/pipeline/simulated_rig.h"

namespace fabricqa {
namespace {
namespace fs = std::filesystem;

class CaptureCalibrationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / "fqa_capture_calibration";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    SimulatedRigOptions options;
    options.rig.scale = 0.25;
    sim_ = std::make_unique<SimulatedRig>(options);
    rig_ = std::make_unique<StereoRig>(sim_->left_device(), sim_->right_device(), (dir_ / "rig.json").string());
    now_ = *ParseIso8601Utc("2026-12-13T00:00:00Z");
  }
  void TearDown() override { fs::remove_all(dir_); }

  StereoCalibration Wizard(const std::string& id, const std::string& created) const {
    StereoCalibration c = sim_->Calibration();
    c.meta.id = id;
    c.meta.created_utc = created;
    c.meta.source = "calibration wizard";
    return c;
  }
  std::string Store() const { return (dir_ / "calibrations").string(); }

  fs::path dir_;
  std::unique_ptr<SimulatedRig> sim_;
  std::unique_ptr<StereoRig> rig_;
  std::chrono::system_clock::time_point now_;
};

TEST_F(CaptureCalibrationTest, RigIdentityHasTheSerialsAndCaptureSize) {
  const RigIdentityForCalibration id = RigIdentity(*rig_, sim_.get());
  EXPECT_EQ(id.left_serial, "sim-left");
  EXPECT_EQ(id.right_serial, "sim-right");
  EXPECT_TRUE(id.simulated);
  EXPECT_EQ(id.image_size, sim_->Calibration().image_size);
}

TEST_F(CaptureCalibrationTest, NoStoredCalibrationUsesTheExactOne) {
  const CaptureCalibration c = ChooseRigCalibration(*rig_, sim_.get(), Store(), "", {}, now_);
  ASSERT_FALSE(c.check.refused());
  EXPECT_EQ(c.check.source, CalibrationSource::kSimulatedExact);
  EXPECT_NE(c.check.note.find("simulated rig: exact calibration"), std::string::npos);
  EXPECT_EQ(c.calibration.meta.id, "simulated-rig-" + std::to_string(sim_->Calibration().image_size.width));
  EXPECT_TRUE(c.path.empty());
  EXPECT_NEAR(c.calibration.K1(0, 0), sim_->Calibration().K1(0, 0), 1e-9);
}

TEST_F(CaptureCalibrationTest, TheWizardsActiveRecordIsUsedAndOldOnesWarn) {
  SaveAndActivateCalibration(Store(), Wizard("20260801T000000Z", "2026-08-01T00:00:00Z"));
  CaptureCalibration c = ChooseRigCalibration(*rig_, sim_.get(), Store(), "", {}, now_);
  ASSERT_FALSE(c.check.refused());
  EXPECT_EQ(c.check.source, CalibrationSource::kActive);
  EXPECT_EQ(c.calibration.meta.id, "20260801T000000Z");
  EXPECT_EQ(fs::path(c.path), fs::path(Store()) / "20260801T000000Z.yaml");
  ASSERT_EQ(c.check.warnings.size(), 1u);  // 134 days > 90
  EXPECT_NE(c.check.warnings[0].find("days old"), std::string::npos);

  CalibrationCheckOptions strict;
  strict.refuse_expired_calibration = true;
  EXPECT_TRUE(ChooseRigCalibration(*rig_, sim_.get(), Store(), "", strict, now_).check.refused());

  SaveAndActivateCalibration(Store(), Wizard("20261210T000000Z", "2026-12-10T00:00:00Z"));
  c = ChooseRigCalibration(*rig_, sim_.get(), Store(), "", strict, now_);
  EXPECT_EQ(c.calibration.meta.id, "20261210T000000Z");
  EXPECT_TRUE(c.check.warnings.empty()) << c.check.Message();
}

TEST_F(CaptureCalibrationTest, ACalibrationAtAnotherSizeRefusesTheCapture) {
  StereoCalibration other = Wizard("20261210T000000Z", "2026-12-10T00:00:00Z");
  other.image_size = cv::Size(other.image_size.width + 10, other.image_size.height);
  SaveAndActivateCalibration(Store(), other);
  const CaptureCalibration c = ChooseRigCalibration(*rig_, sim_.get(), Store(), "", {}, now_);
  ASSERT_TRUE(c.check.refused());
  EXPECT_NE(c.check.refusal.find("Tools > Calibrate the Rig"), std::string::npos) << c.check.refusal;
}

TEST_F(CaptureCalibrationTest, AnExplicitFileOverridesTheStore) {
  SaveAndActivateCalibration(Store(), Wizard("20261210T000000Z", "2026-12-10T00:00:00Z"));
  StereoCalibration named = Wizard("lab-2025", "2025-01-01T00:00:00Z");
  named.meta.left_serial = "A1";
  named.meta.right_serial = "B2";
  const std::string path = (dir_ / "named.yaml").string();
  WriteCalibration(path, named);
  CalibrationCheckOptions strict;
  strict.refuse_expired_calibration = true;  // the user chose the file: age is only a warning
  const CaptureCalibration c = ChooseRigCalibration(*rig_, sim_.get(), Store(), path, strict, now_);
  ASSERT_FALSE(c.check.refused());
  EXPECT_EQ(c.check.source, CalibrationSource::kExplicit);
  EXPECT_EQ(c.calibration.meta.id, "lab-2025");
  EXPECT_EQ(c.path, path);
  ASSERT_EQ(c.check.warnings.size(), 2u) << c.check.Message();  // serials and age
  EXPECT_NE(c.check.Message().find("A1 / B2"), std::string::npos);
  EXPECT_NE(c.check.Message().find("sim-left / sim-right"), std::string::npos);
}

}  // namespace
}  // namespace fabricqa
