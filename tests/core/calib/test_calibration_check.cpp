#include "core/calib/calibration_check.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/calib/calibration_store.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

using std::chrono::hours;

std::chrono::system_clock::time_point At(const std::string& iso) {
  const auto t = ParseIso8601Utc(iso);
  EXPECT_TRUE(t.has_value()) << iso;
  return t.value_or(std::chrono::system_clock::time_point{});
}

StereoCalibration Calib(const std::string& id, const std::string& created, const std::string& left = "L1",
                        const std::string& right = "R1", cv::Size size = {1944, 1296}) {
  StereoCalibration c;
  c.image_size = size;
  c.K1 = c.K2 = cv::Matx33d(4000, 0, size.width / 2.0, 0, 4000, size.height / 2.0, 0, 0, 1);
  c.T = cv::Vec3d(-300, 0, 0);
  c.rms = 0.2;
  c.meta.id = id;
  c.meta.created_utc = created;
  c.meta.left_serial = left;
  c.meta.right_serial = right;
  return c;
}

RigIdentityForCalibration RealRig(cv::Size size = {1944, 1296}) { return {"L1", "R1", false, size}; }

TEST(CalibrationCheck, ParsesOurTimestamps) {
  EXPECT_EQ(At("2026-12-13T00:00:00Z") - At("2026-12-12T00:00:00.500Z"), hours(24));
  EXPECT_FALSE(ParseIso8601Utc("").has_value());
  EXPECT_FALSE(ParseIso8601Utc("13/12/2026").has_value());
  EXPECT_FALSE(ParseIso8601Utc("2026-13-01T00:00:00Z").has_value());
}

TEST(CalibrationCheck, RealRigWithoutCalibrationIsRefusedWithTheWayOut) {
  const CalibrationCheck c = CheckCaptureCalibration(std::nullopt, "", RealRig(), At("2026-12-13T00:00:00Z"), {});
  ASSERT_TRUE(c.refused());
  EXPECT_NE(c.refusal.find("Tools > Calibrate the Rig"), std::string::npos) << c.refusal;
  EXPECT_NE(c.refusal.find("L1 / R1"), std::string::npos) << c.refusal;
  EXPECT_EQ(c.source, CalibrationSource::kNone);
}

TEST(CalibrationCheck, SimulatedRigWithoutCalibrationUsesItsExactOne) {
  const RigIdentityForCalibration sim{"sim-left", "sim-right", true, {1944, 1296}};
  const CalibrationCheck c = CheckCaptureCalibration(std::nullopt, "", sim, At("2026-12-13T00:00:00Z"), {});
  EXPECT_FALSE(c.refused());
  EXPECT_TRUE(c.warnings.empty());
  EXPECT_EQ(c.source, CalibrationSource::kSimulatedExact);
  EXPECT_NE(c.note.find("simulated rig: exact calibration"), std::string::npos);
}

TEST(CalibrationCheck, FreshMatchingCalibrationIsUsedSilently) {
  const CalibrationCheck c =
      CheckCaptureCalibration(Calib("c1", "2026-12-01T10:00:00Z"), "", RealRig(), At("2026-12-13T10:00:00Z"), {});
  EXPECT_FALSE(c.refused());
  EXPECT_TRUE(c.warnings.empty()) << c.Message();
  EXPECT_EQ(c.source, CalibrationSource::kActive);
  EXPECT_NEAR(c.age_days, 12.0, 1e-9);
}

TEST(CalibrationCheck, OldCalibrationWarnsOrRefusesByTheLabsSetting) {
  CalibrationCheckOptions options;
  options.max_calibration_age_days = 90;
  const auto calib = Calib("c-old", "2026-08-01T00:00:00Z");
  const auto now = At("2026-12-13T00:00:00Z");  // 134 days later
  CalibrationCheck c = CheckCaptureCalibration(calib, "", RealRig(), now, options);
  EXPECT_FALSE(c.refused());
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("134 days old"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("limit 90 days"), std::string::npos) << c.warnings[0];

  options.refuse_expired_calibration = true;
  c = CheckCaptureCalibration(calib, "", RealRig(), now, options);
  ASSERT_TRUE(c.refused());
  EXPECT_NE(c.refusal.find("c-old"), std::string::npos);

  // Just inside the limit: nothing to say.
  c = CheckCaptureCalibration(calib, "", RealRig(), At("2026-10-29T23:00:00Z"), options);
  EXPECT_FALSE(c.refused());
  EXPECT_TRUE(c.warnings.empty()) << c.Message();
}

TEST(CalibrationCheck, OtherSerialsWarnNamingBothPairs) {
  const RigIdentityForCalibration rig{"L2", "R1", false, {1944, 1296}};
  const CalibrationCheck c =
      CheckCaptureCalibration(Calib("c1", "2026-12-10T00:00:00Z"), "", rig, At("2026-12-13T00:00:00Z"), {});
  EXPECT_FALSE(c.refused());
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("L1 / R1"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("L2 / R1"), std::string::npos) << c.warnings[0];

  const RigIdentityForCalibration swapped{"R1", "L1", false, {1944, 1296}};
  const CalibrationCheck s =
      CheckCaptureCalibration(Calib("c1", "2026-12-10T00:00:00Z"), "", swapped, At("2026-12-13T00:00:00Z"), {});
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("swapped"), std::string::npos) << s.warnings[0];
}

TEST(CalibrationCheck, SimulatedRigIgnoresAnotherRigsCalibration) {
  const RigIdentityForCalibration sim{"sim-left", "sim-right", true, {1944, 1296}};
  const auto now = At("2026-12-13T00:00:00Z");
  const CalibrationCheck other = CheckCaptureCalibration(Calib("real", "2026-12-10T00:00:00Z"), "", sim, now, {});
  EXPECT_EQ(other.source, CalibrationSource::kSimulatedExact);
  EXPECT_NE(other.note.find("real"), std::string::npos) << other.note;
  const CalibrationCheck own =
      CheckCaptureCalibration(Calib("wizard", "2026-12-10T00:00:00Z", "sim-left", "sim-right"), "", sim, now, {});
  EXPECT_EQ(own.source, CalibrationSource::kActive);
  EXPECT_TRUE(own.warnings.empty()) << own.Message();
}

TEST(CalibrationCheck, OtherImageSizeIsRefusedButAnExactDownScaleIsNot) {
  const auto now = At("2026-12-13T00:00:00Z");
  const auto calib = Calib("c1", "2026-12-10T00:00:00Z", "L1", "R1", {3888, 2592});
  const CalibrationCheck wrong = CheckCaptureCalibration(calib, "", RealRig({3000, 2000}), now, {});
  ASSERT_TRUE(wrong.refused());
  EXPECT_NE(wrong.refusal.find("3888 x 2592"), std::string::npos) << wrong.refusal;
  EXPECT_NE(wrong.refusal.find("3000 x 2000"), std::string::npos) << wrong.refusal;
  EXPECT_FALSE(CheckCaptureCalibration(calib, "", RealRig({1944, 1296}), now, {}).refused());
  EXPECT_FALSE(CheckCaptureCalibration(calib, "", RealRig({}), now, {}).refused());  // size not known yet
}

TEST(CalibrationCheck, OptionsAreChecked) {
  CalibrationCheckOptions options;
  EXPECT_NO_THROW(options.Check());
  OptionSet set("calibration check");
  options.Describe(set);
  options.max_calibration_age_days = 0;
  EXPECT_THROW(options.Check(), Error);
  options.max_calibration_age_days = std::nan("");
  EXPECT_THROW(options.Check(), Error);
}

TEST(CalibrationCheck, ChoosesTheStoresActiveRecord) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "fqa_calibration_check_store";
  fs::remove_all(dir);
  const RigIdentityForCalibration sim{"sim-left", "sim-right", true, {1944, 1296}};
  auto exact = Calib("simulated-rig-1", "", "sim-left", "sim-right");
  const auto now = At("2026-12-13T00:00:00Z");

  CaptureCalibration none = ChooseCaptureCalibration(dir.string(), sim, exact, now, {});
  EXPECT_EQ(none.check.source, CalibrationSource::kSimulatedExact);
  EXPECT_EQ(none.calibration.meta.id, "simulated-rig-1");
  EXPECT_TRUE(none.path.empty());

  SaveAndActivateCalibration(dir.string(), Calib("20261201T000000Z-wizard", "2026-12-01T00:00:00Z", "sim-left",
                                                 "sim-right"));
  CaptureCalibration stored = ChooseCaptureCalibration(dir.string(), sim, exact, now, {});
  EXPECT_EQ(stored.check.source, CalibrationSource::kActive);
  EXPECT_EQ(stored.calibration.meta.id, "20261201T000000Z-wizard");
  EXPECT_EQ(fs::path(stored.path), dir / "20261201T000000Z-wizard.yaml");

  // A pointer to a missing record: the real rig is refused with the reason, the simulated one
  // falls back and warns.
  fs::remove(dir / "20261201T000000Z-wizard.yaml");
  const CaptureCalibration broken = ChooseCaptureCalibration(dir.string(), RealRig(), std::nullopt, now, {});
  EXPECT_TRUE(broken.check.refused());
  const CaptureCalibration sim_broken = ChooseCaptureCalibration(dir.string(), sim, exact, now, {});
  EXPECT_EQ(sim_broken.check.source, CalibrationSource::kSimulatedExact);
  EXPECT_EQ(sim_broken.check.warnings.size(), 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fabricqa
