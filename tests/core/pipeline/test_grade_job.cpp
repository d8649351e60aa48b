// The grade job writes its files on threads of their own while it goes on measuring: the files
// must still be exactly the maps it reports, all of them must be there before result.json, and a
// file that cannot be written must fail the job with a message naming it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "core/camera/stereo_rig.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/pfm.h"
#include "core/pipeline/background_writes.h"
#include "core/pipeline/capture_and_grade.h"
#include "core/pipeline/simulated_rig.h"
#include "core/store/results_store.h"

namespace fabricqa {
namespace {
namespace fs = std::filesystem;

bool SameBits(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  const std::size_t row_bytes = static_cast<std::size_t>(a.cols) * a.elemSize();
  for (int r = 0; r < a.rows; ++r) {
    if (std::memcmp(a.ptr(r), b.ptr(r), row_bytes) != 0) return false;  // NaN-safe, unlike ==
  }
  return true;
}

class GradeJobTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    SimulatedRigOptions options;
    options.rig.scale = 0.25;
    sim_ = new SimulatedRig(options);
    sim::SpecimenSpec specimen;
    specimen.wrinkle_severity = 0.45;
    specimen.pilling_grade = 3;
    sim_->Place(specimen);
    models_ = new std::shared_ptr<const GradeModels>(std::make_shared<const GradeModels>(GradeModels::Load({})));
  }
  static void TearDownTestSuite() {
    delete sim_;
    delete models_;
  }
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / "fqa_grade_job";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    rig_ = std::make_unique<StereoRig>(sim_->left_device(), sim_->right_device(), (dir_ / "rig.json").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  CaptureAndGradeRequest Request(const fs::path& out) const {
    CaptureAndGradeRequest request;
    request.session_dir = dir_.string();
    request.calibration = sim_->Calibration();
    request.calibration.meta.id = "test-grade-job";
    request.grade.out_dir = out.string();
    request.grade.db_path = (dir_ / "results.sqlite").string();
    request.grade.specimen.code = "GJ-" + out.filename().string();
    return request;
  }

  static SimulatedRig* sim_;
  static std::shared_ptr<const GradeModels>* models_;
  fs::path dir_;
  std::unique_ptr<StereoRig> rig_;
};

SimulatedRig* GradeJobTest::sim_ = nullptr;
std::shared_ptr<const GradeModels>* GradeJobTest::models_ = nullptr;

TEST_F(GradeJobTest, FilesWrittenMeanwhileAreTheReportedMaps) {
  const fs::path out = dir_ / "out";
  const CaptureAndGradeResult result = CaptureAndGrade(*rig_, Request(out), GradeOptions{}, *models_);
  const GradeJobOutput& o = result.job->output();
  EXPECT_GT(o.measurement_id, 0);
  EXPECT_TRUE(SameBits(ReadPfm((out / "xyz_left.pfm").string()), o.reconstruction.xyz_left));
  EXPECT_TRUE(SameBits(ReadPfm((out / "disparity.pfm").string()), o.reconstruction.disparity));
  const HeightMap height = ReadHeightMap((out / "height.pfm").string(), (out / "height.json").string());
  EXPECT_TRUE(SameBits(height.height_mm, o.reconstruction.height.height_mm));
  EXPECT_DOUBLE_EQ(height.spacing_mm, o.reconstruction.height.spacing_mm);

  // The same maps written by the plain (waited-for) writers give the same bytes.
  const fs::path again = dir_ / "again";
  WriteReconstruction(again.string(), o.reconstruction, GradeOptions{}.reconstruct.mesh_step);
  for (const char* name : {"xyz_left.pfm", "disparity.pfm", "height.pfm", "height.json", "surface.ply"}) {
    EXPECT_TRUE(ReadFileBytes((out / name).string()) == ReadFileBytes((again / name).string())) << name;
  }

  // Every picture result.json names is there and decodes.
  const Json& artifacts = o.measurement.result.At("artifacts");
  for (const char* key : {"photo", "range_map", "wrinkle_map", "pill_map", "surface_photo"}) {
    const std::string path = artifacts.At(key).AsString();
    EXPECT_FALSE(cv::imread(path, cv::IMREAD_UNCHANGED).empty()) << key << ": " << path;
  }
  EXPECT_TRUE(fs::exists(out / "result.json"));
  EXPECT_TRUE(fs::exists(out / "overlays.json"));
  EXPECT_TRUE(o.summary.At("timings_ms").Find("files_wait") != nullptr);
  // No temporary files left behind.
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST_F(GradeJobTest, AFileThatCannotBeWrittenFailsTheJobNamingIt) {
  // surface.ply cannot replace a folder of that name: its write fails on the writer's thread
  // while wrinkles and pills are measured.
  const fs::path out = dir_ / "blocked";
  fs::create_directories(out / "surface.ply" / "in_the_way");
  try {
    CaptureAndGrade(*rig_, Request(out), GradeOptions{}, *models_);
    FAIL() << "the job succeeded although surface.ply could not be written";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find((out / "surface.ply").string()), std::string::npos) << e.what();
  }
  // Not reported as a result: no result.json, nothing stored.
  EXPECT_FALSE(fs::exists(out / "result.json"));
  EXPECT_TRUE(fs::is_directory(out / "surface.ply"));
  const std::string db = (dir_ / "results.sqlite").string();
  if (fs::exists(db)) {
    EXPECT_TRUE(ResultsStore::Open(db)->Query(ResultQuery{}).empty());
  }
}

TEST_F(GradeJobTest, SimulatedCapturesAreUncompressedTiffOrPngOnRequest) {
  // Uncompressed: a real camera hands over its file, so the simulator should not spend the
  // grade's time on encoding (nor the grade on decoding); both formats are lossless.
  const PairCaptureResult tiff = rig_->CapturePair({(dir_ / "tiff").string(), "", ""});
  const cv::Size size = sim_->Calibration().image_size;
  for (const SideCapture* side : {&tiff.left, &tiff.right}) {
    EXPECT_EQ(fs::path(side->path).extension(), ".tiff");
    EXPECT_GE(fs::file_size(side->path), static_cast<std::uintmax_t>(size.area()) * 3);
    const cv::Mat image = cv::imread(side->path, cv::IMREAD_UNCHANGED);
    EXPECT_EQ(image.type(), CV_8UC3);
    EXPECT_EQ(image.size(), size);
  }
  SimulatedRigOptions options;
  options.rig.scale = 0.25;
  options.png_captures = true;
  SimulatedRig png_sim(options);
  StereoRig png_rig(png_sim.left_device(), png_sim.right_device(), (dir_ / "png_rig.json").string());
  const PairCaptureResult png = png_rig.CapturePair({(dir_ / "png").string(), "", ""});
  EXPECT_EQ(fs::path(png.left.path).extension(), ".png");
  EXPECT_EQ(cv::imread(png.left.path, cv::IMREAD_UNCHANGED).size(), size);
}

TEST(BackgroundWrites, WaitThrowsTheFirstFailureAfterAllFinished) {
  BackgroundWrites writes;
  std::atomic<int> finished{0};
  writes.Start([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ++finished;
  });
  writes.Start([] { ThrowBadInput("cannot write 'first.pfm'"); });
  writes.Start([] { ThrowBadInput("cannot write 'second.pfm'"); });
  writes.Start([&] { ++finished; });
  try {
    writes.Wait();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("first.pfm"), std::string::npos) << e.what();
  }
  EXPECT_EQ(finished.load(), 2);
  EXPECT_FALSE(writes.pending());
  writes.Wait();  // nothing left: returns
}

}  // namespace
}  // namespace fabricqa
