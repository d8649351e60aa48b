// The fixed command-line interface of CONTRACTS.md, checked on the built fabricqa-cli as a
// script would use it: exit codes, exactly one JSON object on stdout, one `error:` line on
// stderr for a failure, the files each command promises, and nothing that looks complete left
// behind by a failed run. One quarter-scale simulated pair serves every case.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/atomic_file.h"
#include "core/common/json.h"
#include "core/common/pfm.h"
#include "core/store/results_store.h"
#include "tests/app/cli_runner.h"

namespace fabricqa {
namespace {
namespace fs = std::filesystem;
using test::CliRun;

class CliContract : public ::testing::Test {
 protected:
  static fs::path dir_;

  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("fqa_cli_contract_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const CliRun sim = Run({"simulate", "--scene", "pilling", "--grade", "2", "--scale", "0.25", "--seed", "7",
                            "--out", (dir_ / "sim").string()});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static CliRun Run(const std::vector<std::string>& args) { return test::RunCli(args, (dir_ / "scratch").string()); }
  static std::string Sim(const std::string& name) { return (dir_ / "sim" / name).string(); }
  static std::string Path(const std::string& name) { return (dir_ / name).string(); }

  // Exactly one JSON object on stdout.
  static Json Summary(const CliRun& run) {
    const Json j = Json::Parse(run.out);
    EXPECT_TRUE(j.is_object()) << run.out;
    return j;
  }

  // A failure: the expected exit code, one `error:` line that names `mentions`, no summary.
  static void ExpectFailure(const CliRun& run, int exit_code, const std::string& mentions) {
    EXPECT_EQ(run.exit_code, exit_code) << run.err;
    const auto lines = run.ErrorLines();
    ASSERT_EQ(lines.size(), 1u) << run.err;
    EXPECT_NE(lines[0].find(mentions), std::string::npos) << lines[0];
    EXPECT_TRUE(run.out.empty()) << run.out;
  }

  // No output file of a run that failed may look complete, and no temp file may stay.
  static void ExpectNoResultFiles(const fs::path& out) {
    if (!fs::exists(out)) return;
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      ADD_FAILURE() << "a failed run left " << e.path();
    }
  }
};
fs::path CliContract::dir_;

std::string WriteImage(const fs::path& path, const cv::Mat& image) {
  EXPECT_TRUE(cv::imwrite(path.string(), image));
  return path.string();
}

TEST_F(CliContract, UsageErrorsExitTwoWithOneErrorLine) {
  ExpectFailure(Run({"no-such-command"}), 2, "no-such-command");
  ExpectFailure(Run({"reconstruct", "--left", Sim("left.png")}), 2, "--right");
  ExpectFailure(Run({"match", "--left", Sim("left.png"), "--right", Sim("right.png"), "--min-disparity", "50",
                     "--max-disparity", "10", "--out", Path("usage.pfm")}),
                2, "--max-disparity");
  ExpectFailure(Run({"reconstruct", "--left", Sim("left.png"), "--right", Sim("right.png"), "--calib",
                     Sim("calib.yaml"), "--out", Path("usage"), "--no-such-option", "1"}),
                2, "--no-such-option");
  EXPECT_FALSE(fs::exists(Path("usage.pfm")));
}

TEST_F(CliContract, SimulateWritesPairCalibrationAndTruth) {
  for (const char* name : {"left.png", "right.png", "calib.yaml", "truth/height.pfm", "truth/depth_left.pfm",
                           "truth/pills.json"}) {
    EXPECT_TRUE(fs::is_regular_file(Sim(name))) << name;
  }
  const cv::Mat left = cv::imread(Sim("left.png"));
  EXPECT_EQ(left.cols, 972);
  EXPECT_EQ(left.rows, 648);
  cv::FileStorage calib(Sim("calib.yaml"), cv::FileStorage::READ);
  ASSERT_TRUE(calib.isOpened());
  EXPECT_EQ(static_cast<int>(calib["image_width"]), 972);
  for (const char* key : {"K1", "D1", "K2", "D2", "R", "T"}) EXPECT_FALSE(calib[key].empty()) << key;
}

TEST_F(CliContract, ReconstructWritesTheContractFiles) {
  const fs::path out = dir_ / "rec";
  const CliRun run = Run({"reconstruct", "--left", Sim("left.png"), "--right", Sim("right.png"), "--calib",
                          Sim("calib.yaml"), "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json summary = Summary(run);
  const double valid = summary.At("valid_fraction").AsDouble();
  EXPECT_GT(valid, 0.7);
  EXPECT_LE(valid, 1.0);
  EXPECT_EQ(summary.At("plane").At("normal").size(), 3u);
  EXPECT_TRUE(summary.At("plane").At("offset").is_number());
  EXPECT_TRUE(summary.At("timings_ms").is_object());
  EXPECT_EQ(summary.At("image_size")[0].AsInt(), 972);

  // xyz_left.pfm: 3 channels at the ORIGINAL left grid, left camera frame in mm, NaN unknown.
  const cv::Mat xyz = ReadPfm((out / "xyz_left.pfm").string());
  ASSERT_EQ(xyz.type(), CV_32FC3);
  EXPECT_EQ(xyz.size(), cv::Size(972, 648));
  const cv::Vec3f centre = xyz.at<cv::Vec3f>(324, 486);
  ASSERT_TRUE(std::isfinite(centre[2]));
  EXPECT_GT(centre[2], 250.f);  // the specimen lies ~350 mm in front of the left camera
  EXPECT_LT(centre[2], 450.f);
  const cv::Mat disparity = ReadPfm((out / "disparity.pfm").string());
  EXPECT_EQ(disparity.type(), CV_32FC1);
  const Json height = Json::ReadFile((out / "height.json").string());
  EXPECT_GT(height.At("spacing_mm").AsDouble(), 0.0);
  const cv::Mat height_map = ReadPfm((out / "height.pfm").string());
  EXPECT_FALSE(height_map.empty());
  std::ifstream ply(out / "surface.ply", std::ios::binary);
  std::string magic, format;
  std::getline(ply, magic);
  std::getline(ply, format);
  EXPECT_EQ(magic, "ply");
  EXPECT_EQ(format.rfind("format binary_", 0), 0u) << format;
}

TEST_F(CliContract, ReconstructBadInputExitsThreeAndWritesNothing) {
  const cv::Mat left = cv::imread(Sim("left.png")), right = cv::imread(Sim("right.png"));
  const std::string calib = Sim("calib.yaml");
  const auto reconstruct = [&](const std::string& l, const std::string& r, const std::string& c,
                               const std::string& out) {
    return Run({"reconstruct", "--left", l, "--right", r, "--calib", c, "--out", Path(out)});
  };
  // Missing image.
  ExpectFailure(reconstruct(Path("missing.png"), Sim("right.png"), calib, "bad_missing"), 3, "missing.png");
  ExpectNoResultFiles(Path("bad_missing"));
  // Not an image.
  { std::ofstream(Path("garbage.png")) << "not a png"; }
  ExpectFailure(reconstruct(Path("garbage.png"), Sim("right.png"), calib, "bad_garbage"), 3, "garbage.png");
  ExpectNoResultFiles(Path("bad_garbage"));
  // The two images differ in size.
  const std::string cropped = WriteImage(dir_ / "cropped.png", right(cv::Rect(0, 0, 900, 600)).clone());
  ExpectFailure(reconstruct(Sim("left.png"), cropped, calib, "bad_sizes"), 3, "900 x 600");
  ExpectNoResultFiles(Path("bad_sizes"));
  // A calibration for another image size (900 x 600 is no integer down-scale of 972 x 648).
  cv::Mat small_left, small_right;
  cv::resize(left, small_left, {900, 600});
  cv::resize(right, small_right, {900, 600});
  ExpectFailure(reconstruct(WriteImage(dir_ / "l900.png", small_left), WriteImage(dir_ / "r900.png", small_right),
                            calib, "bad_calib_size"),
                3, "972");
  ExpectNoResultFiles(Path("bad_calib_size"));
  // Left and right exchanged.
  ExpectFailure(reconstruct(Sim("right.png"), Sim("left.png"), calib, "bad_swapped"), 3, "swapped");
  ExpectNoResultFiles(Path("bad_swapped"));
  // A corrupt calibration file.
  { std::ofstream(Path("broken.yaml")) << "%YAML:1.0\nK1: [1, 2\n"; }
  ExpectFailure(reconstruct(Sim("left.png"), Sim("right.png"), Path("broken.yaml"), "bad_calib"), 3, "broken.yaml");
  ExpectNoResultFiles(Path("bad_calib"));
}

TEST_F(CliContract, UntexturedPairCannotBeMeasured) {
  const cv::Mat grey(648, 972, CV_8UC3, cv::Scalar(128, 128, 128));
  const std::string blank = WriteImage(dir_ / "blank.png", grey);
  const CliRun run = Run({"reconstruct", "--left", blank, "--right", blank, "--calib", Sim("calib.yaml"), "--out",
                          Path("blank_rec")});
  EXPECT_EQ(run.exit_code, 4) << run.err;
  ASSERT_EQ(run.ErrorLines().size(), 1u) << run.err;
  EXPECT_NE(run.ErrorLines()[0].find("texture"), std::string::npos) << run.err;
  // valid_fraction is reported also when the measurement fails (issue 5, as `match` does).
  const Json summary = Summary(run);
  EXPECT_LT(summary.At("valid_fraction").AsDouble(), 0.1);
  ExpectNoResultFiles(Path("blank_rec"));
}

TEST_F(CliContract, GradeWritesResultJsonWithTheContractFields) {
  const fs::path out = dir_ / "graded";
  const CliRun run = Run({"grade", "--left", Sim("left.png"), "--right", Sim("right.png"), "--calib",
                          Sim("calib.yaml"), "--out", out.string(), "--db", Path("results.sqlite")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Summary(run);
  const Json result = Json::ReadFile((out / "result.json").string());
  const Json& wrinkle = result.At("wrinkle");
  for (const char* key : {"amplitude_mm", "sharpness", "density_mm_per_cm2"}) {
    EXPECT_TRUE(wrinkle.At(key).is_number()) << key;
  }
  EXPECT_EQ(wrinkle.At("grade").At("standard").AsString(), "AATCC TM124");
  const double sa = wrinkle.At("grade").At("value").AsDouble();
  EXPECT_GE(sa, 1.0);
  EXPECT_LE(sa, 5.0);
  const Json& pilling = result.At("pilling");
  for (const char* key : {"Rq_mm", "Sk", "tp", "Np", "Sa_mm2", "Ha_mm"}) {
    EXPECT_TRUE(pilling.At(key).is_number()) << key;
  }
  EXPECT_EQ(pilling.At("grade").At("standard").AsString(), "ASTM D3512");
  const double grade = pilling.At("grade").At("value").AsDouble();
  EXPECT_GE(grade, 1.0);
  EXPECT_LE(grade, 5.0);
  ASSERT_GT(result.At("pills").size(), 0u);
  for (std::size_t i = 0; i < result.At("pills").size(); ++i) {
    const Json& pill = result.At("pills")[i];
    const double u = pill.At("left_px")[0].AsDouble(), v = pill.At("left_px")[1].AsDouble();
    EXPECT_TRUE(u >= 0 && u < 972 && v >= 0 && v < 648) << u << ", " << v;
    EXPECT_GT(pill.At("area_mm2").AsDouble(), 0.0);
    EXPECT_GT(pill.At("height_mm").AsDouble(), 0.0);
  }
  EXPECT_GT(result.At("specimen_area_cm2").AsDouble(), 50.0);
  EXPECT_TRUE(result.At("timings_ms").is_object());
  EXPECT_TRUE(fs::is_regular_file(out / "xyz_left.pfm"));  // and what reconstruct writes
  // A quarter-scale pair gives a 0.40 mm height map, too coarse for the grades: result.json says so.
  const Json& warnings = result.At("warnings");
  ASSERT_TRUE(warnings.is_array());
  ASSERT_EQ(warnings.size(), 1u) << warnings.Dump();
  EXPECT_NE(warnings[0].AsString().find("not reliable"), std::string::npos) << warnings.Dump();
  EXPECT_NE(run.err.find("warning"), std::string::npos) << run.err;  // and the log
}

TEST_F(CliContract, ReportForAnEmptyDateRangeIsBadInputAndWritesNoFiles) {
  ResultsStore::Open(Path("empty.sqlite"));  // a database of its own: each test runs alone under ctest
  const CliRun run = Run({"report", "--db", Path("empty.sqlite"), "--from", "2001-01-01", "--to", "2001-01-02",
                          "--pdf", Path("empty.pdf"), "--csv", Path("empty.csv")});
  ExpectFailure(run, 3, "2001-01-01");
  EXPECT_FALSE(fs::exists(Path("empty.pdf")));
  EXPECT_FALSE(fs::exists(Path("empty.csv")));
}

TEST_F(CliContract, CaptureGradePairsTheCamerasInTheSharedRigFile) {
  // The simulated pair replayed from a folder is a real rig to capture-grade. Without a stored
  // calibration for it the capture is refused, but the rig was paired first: in the rig file that
  // `capture` and the GUI use (<config dir>/rig.json), not in the session folder.
  const fs::path folder = Path("rig_replay");
  fs::create_directories(folder);
  fs::copy_file(Sim("left.png"), folder / "left_0001.png", fs::copy_options::overwrite_existing);
  fs::copy_file(Sim("right.png"), folder / "right_0001.png", fs::copy_options::overwrite_existing);
  const fs::path scratch = Path("rig_scratch");
  fs::remove_all(scratch);
  const fs::path session = Path("rig_session");
  const CliRun refused = test::RunCli({"capture-grade", "--device", "folder:" + folder.string(), "--out",
                                       session.string(), "--db", Path("rig.sqlite"), "--specimen-id", "RIG-1"},
                                      scratch.string());
  ExpectFailure(refused, 3, "No calibration");
  const fs::path shared = scratch / "config" / "fabricqa" / "rig.json";
  ASSERT_TRUE(fs::is_regular_file(shared)) << refused.err;
  const Json rigs = Json::Parse(ReadFileBytes(shared.string()));
  EXPECT_NE(rigs.Dump().find("folder-left"), std::string::npos) << rigs.Dump();
  EXPECT_FALSE(fs::exists(session / "rig.json"));
  // `capture` finds the same file.
  const CliRun capture = test::RunCli({"capture", "--device", "folder:" + folder.string(), "--out",
                                       Path("rig_capture")},
                                      scratch.string());
  ASSERT_EQ(capture.exit_code, 0) << capture.err;
  EXPECT_EQ(fs::path(Summary(capture).At("rig_file").AsString()), shared);
  // --rig-file names another one, as for capture.
  const fs::path other = Path("other_rig.json");
  fs::remove(other);
  ExpectFailure(test::RunCli({"capture-grade", "--device", "folder:" + folder.string(), "--rig-file", other.string(),
                              "--out", session.string(), "--db", Path("rig.sqlite"), "--specimen-id", "RIG-2"},
                             scratch.string()),
                3, "No calibration");
  EXPECT_TRUE(fs::is_regular_file(other));
}

TEST_F(CliContract, MissingCameraIsADeviceError) {
  // libgphoto2 finds no camera on this machine (none is attached in CI either).
  // libgphoto2's usb1 port driver leaks libusb's device list on a machine without USB devices and
  // then unloads itself, so a sanitizer build's leak check would turn exit 5 into its own code
  // (the camera tests suppress it in-process, tests/core/camera/scripted_gphoto_api.cpp).
  const CliRun run = test::RunCli({"capture-grade", "--device", "gphoto2", "--out", Path("session"), "--db",
                                   Path("results.sqlite"), "--specimen-id", "X1"},
                                  (dir_ / "scratch").string(), {"ASAN_OPTIONS=detect_leaks=0"});
  if (run.exit_code == 0) GTEST_SKIP() << "a camera is attached";
  ExpectFailure(run, 5, "camera");
}

}  // namespace
}  // namespace fabricqa
