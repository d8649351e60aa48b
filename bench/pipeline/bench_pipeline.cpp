// End-to-end accuracy and speed on the simulated rig, where the truth is exact:
// - surface: reconstructed heights against the specimen's height function (RMS over the
//   specimen seen by both cameras, valid share of those pixels), ours beside OpenCV StereoSGBM
//   run on the same rectified pair through the same triangulation;
// - Capture & Grade: wall time from the trigger to the stored grade.
// Prints markdown tables (docs/benchmarks.md "End to end").
#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/pfm.h"
#include "core/common/process_memory.h"
#include "core/common/stopwatch.h"
#include "core/pipeline/capture_and_grade.h"
#include "core/pipeline/reconstruct.h"
#include "core/pipeline/simulated_rig.h"
#include "core/sim/renderer.h"
#include "core/sim/simulation.h"
#include "core/sim/surface_score.h"
#include "core/store/results_store.h"
#include "core/surface/triangulation.h"
#include "bench/pipeline/sgbm_peer.h"

using namespace fabricqa;
using bench::CpuMs;
using bench::SgbmDisparity;

namespace {

using sim::ScoreSurfaceAgainstTruth;
using sim::SurfaceScore;


// Error map for looking at where the error is: PFM (mm; NaN = not scored, +inf = hole) and a
// PNG (grey = |error| / 0.2 mm, red = hole, black = not scored).
void DumpErrorMap(const std::string& dir, const std::string& name, const cv::Mat& error) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  WritePfm((fs::path(dir) / (name + ".pfm")).string(), error);
  cv::Mat png(error.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (int r = 0; r < error.rows; ++r) {
    for (int c = 0; c < error.cols; ++c) {
      const float e = error.at<float>(r, c);
      if (std::isnan(e)) continue;
      if (std::isinf(e)) {
        png.at<cv::Vec3b>(r, c) = cv::Vec3b(0, 0, 255);
        continue;
      }
      const auto g = static_cast<uchar>(std::min(255.0f, 40.0f + std::abs(e) / 0.2f * 215.0f));
      png.at<cv::Vec3b>(r, c) = cv::Vec3b(g, g, g);
    }
  }
  cv::imwrite((fs::path(dir) / (name + ".png")).string(), png);
}

// Where the holes on the specimen are: counts by the distance of the right camera's view of the
// point from the right image's nearest border (px at this scale), so border losses show apart
// from holes in the middle.
std::string HolesByRightBorderDistance(const cv::Mat& error_map, const cv::Mat& truth_xyz, const sim::VirtualRig& rig) {
  const cv::Matx33d Rt = rig.world_to_left_R().t();
  const cv::Vec3d t = rig.world_to_left_t();
  const int edges[] = {16, 32, 64, 1 << 30};
  long counts[4] = {0, 0, 0, 0};
  for (int r = 0; r < error_map.rows; ++r) {
    for (int c = 0; c < error_map.cols; ++c) {
      if (!std::isinf(error_map.at<float>(r, c))) continue;
      const cv::Point2d pr = rig.right().Project(Rt * (cv::Vec3d(truth_xyz.at<cv::Vec3f>(r, c)) - t));
      const double d = std::min({pr.x, pr.y, rig.image_size().width - 1 - pr.x, rig.image_size().height - 1 - pr.y});
      for (int b = 0; b < 4; ++b) {
        if (d < edges[b]) {
          ++counts[b];
          break;
        }
      }
    }
  }
  return "holes by distance from the right image's border: <16 px " + std::to_string(counts[0]) + ", 16-32 " +
         std::to_string(counts[1]) + ", 32-64 " + std::to_string(counts[2]) + ", >= 64 " + std::to_string(counts[3]);
}

// Where the height error is: RMS and holes of the scored pixels by their distance from the left
// image's nearest border and, apart, from the right image's (the right camera's view of the
// truth), px at this scale. The coarse pyramid levels see only part of a window near either.
std::string ErrorByBorderDistance(const cv::Mat& error_map, const cv::Mat& truth_xyz, const sim::VirtualRig& rig) {
  const cv::Matx33d Rt = rig.world_to_left_R().t();
  const cv::Vec3d t = rig.world_to_left_t();
  const cv::Size size = rig.image_size();
  const int edges[] = {16, 32, 64, 128, 1 << 30};
  struct Band {
    long n = 0, holes = 0;
    double sq = 0;
  } left[5], right[5];
  const auto add = [&](Band* bands, double d, float e) {
    int b = 0;
    while (d >= edges[b]) ++b;
    ++bands[b].n;
    if (std::isinf(e)) ++bands[b].holes;
    else bands[b].sq += double(e) * e;
  };
  for (int r = 0; r < error_map.rows; ++r) {
    for (int c = 0; c < error_map.cols; ++c) {
      const float e = error_map.at<float>(r, c);
      if (std::isnan(e)) continue;
      const cv::Point2d pr = rig.right().Project(Rt * (cv::Vec3d(truth_xyz.at<cv::Vec3f>(r, c)) - t));
      add(left, std::min({c, r, size.width - 1 - c, size.height - 1 - r}), e);
      add(right, std::min({pr.x, pr.y, size.width - 1 - pr.x, size.height - 1 - pr.y}), e);
    }
  }
  const char* names[] = {"<16", "16-32", "32-64", "64-128", ">=128"};
  std::string text;
  for (const auto& [which, bands] : {std::pair{"left", left}, std::pair{"right", right}}) {
    text += std::string("by distance from the ") + which + " image's border (px: pixels / holes / RMS mm):";
    for (int b = 0; b < 5; ++b) {
      const long n = bands[b].n - bands[b].holes;
      char cell[96];
      std::snprintf(cell, sizeof cell, " %s %ld / %ld / %.3f;", names[b], bands[b].n, bands[b].holes,
                    n ? std::sqrt(bands[b].sq / n) : 0.0);
      text += cell;
    }
    text += "\n";
  }
  return text;
}

}  // namespace

// Usage: fabricqa-bench-pipeline [SCALE [CASE_INDEX|-1 [DUMP_DIR] | cg [SPECIMENS]]]; CASE_INDEX
// -1 = all, DUMP_DIR: error maps of every case there; capture-and-grade timing (SPECIMENS graded
// one after the other, 3 by default) when all cases run, or alone with "cg" (the surface cases
// with SGBM cost minutes of CPU at full resolution).
// FABRICQA_BENCH_SEED=N renders the specimens of seed N instead of 5 (the same four cases).
int main(int argc, char** argv) {
  // The same memory policy as fabricqa and fabricqa-cli, so Capture & Grade is timed as they run it.
  fabricqa::RetainFreedMemory();
  const double scale = argc > 1 ? std::atof(argv[1]) : 0.5;
  const bool grade_only = argc > 2 && std::string(argv[2]) == "cg";
  const int only_case = argc > 2 && !grade_only ? std::atoi(argv[2]) : -1;
  const std::string dump_dir = argc > 3 && !grade_only ? argv[3] : "";
  const int reps = grade_only && argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  std::printf("## End to end (simulated rig, scale %.3g)\n\n", scale);
  std::printf("| specimen | method | valid | height RMS mm | median abs mm | p95 abs mm | match ms (wall / CPU) |\n|---|---|---|---|---|---|---|\n");
  struct Case {
    std::string name, texture;
    double severity, grade;
  };
  const Case cases[] = {{"wrinkled SA~3, plain weave", "plain_weave", 0.5, 5},
                        {"pilled grade 2, knit", "knit", 0.0, 2},
                        {"wrinkled + pilled, print", "print", 0.4, 3},
                        {"smooth, denim", "denim", 0.0, 5}};
  for (int case_index = 0; case_index < (grade_only ? 0 : 4); ++case_index) {
    if (only_case >= 0 && case_index != only_case) continue;
    const Case& c = cases[case_index];
    sim::SimulationSpec spec;
    spec.scene = "wrinkle";
    spec.rig.scale = scale;
    spec.specimen.texture = c.texture;
    spec.specimen.wrinkle_severity = c.severity;
    spec.specimen.pilling_grade = c.grade;
    spec.seed = 5;
    if (const char* seed = std::getenv("FABRICQA_BENCH_SEED")) spec.seed = std::strtoull(seed, nullptr, 10);
    spec = spec.Seeded();
    const sim::VirtualRig rig(spec.rig);
    const auto scene = sim::BuildSpecimenScene(spec, rig);
    const sim::Renderer renderer(rig, spec.render);
    const sim::RenderedPair pair = renderer.RenderPair(*scene, 17);
    ReconstructOptions options;
    Reconstruction rec;
    cv::Mat right_rect;
    ReconstructRectify(pair.left.image, pair.right.image, rig.Calibration(), options, rec, right_rect);
    Stopwatch w;
    const double cpu0 = CpuMs();
    ReconstructMatch(right_rect, options, rec, {}, nullptr);
    const double ours_ms = w.ElapsedMs(), ours_cpu = CpuMs() - cpu0;
    ReconstructSurface(rig.Calibration(), options, rec);
    cv::Mat error_map;
    const SurfaceScore ours = ScoreSurfaceAgainstTruth(rec.xyz_left, pair.left.xyz, scene->specimen(), rig, &error_map);
    if (!dump_dir.empty()) {
      std::filesystem::create_directories(dump_dir);
      // Disparity error (ours minus the truth's) on the original left grid, px.
      const Rectification& R = rec.rectification;
      cv::Mat de(pair.left.xyz.size(), CV_32F, cv::Scalar(NAN));
      for (int r = 0; r < de.rows; ++r)
        for (int col = 0; col < de.cols; ++col) {
          const cv::Vec3f tp = pair.left.xyz.at<cv::Vec3f>(r, col);
          if (!std::isfinite(tp[2]) || !std::isfinite(error_map.at<float>(r, col))) continue;
          const cv::Vec3d q = R.R1 * cv::Vec3d(tp);
          const cv::Vec3d a = R.P1 * cv::Vec4d(q[0], q[1], q[2], 1), b = R.P2 * cv::Vec4d(q[0], q[1], q[2], 1);
          const double xl = a[0] / a[2], yl = a[1] / a[2], xr = b[0] / b[2];
          const int ix = int(std::lround(xl)), iy = int(std::lround(yl));
          if (ix < 0 || iy < 0 || ix >= rec.disparity.cols || iy >= rec.disparity.rows) continue;
          de.at<float>(r, col) = rec.disparity.at<float>(iy, ix) - float(xl - xr);
        }
      WritePfm(dump_dir + "/case" + std::to_string(case_index) + "_disp_error.pfm", de);
      DumpErrorMap(dump_dir, "case" + std::to_string(case_index) + "_proposed", error_map);
      WritePfm(dump_dir + "/case" + std::to_string(case_index) + "_disparity.pfm", rec.disparity);
      cv::imwrite(dump_dir + "/case" + std::to_string(case_index) + "_left_rect.png", rec.left_rectified);
      cv::imwrite(dump_dir + "/case" + std::to_string(case_index) + "_right_rect.png", right_rect);
    }
    std::printf("| %s | proposed | %.3f | %.4f | %.4f | %.4f | %.0f / %.0f |\n", c.name.c_str(), ours.valid,
                ours.rms_mm, ours.median_abs_mm, ours.p95_abs_mm, ours_ms, ours_cpu);
    std::fprintf(stderr, "%s: rectified %d x %d; %.4f of the specimen pixels (left image, off the rim) are seen by "
                 "the right camera too (valid's denominator)\n", c.name.c_str(), rec.left_rectified.cols,
                 rec.left_rectified.rows, ours.right_visible);
    std::fprintf(stderr, "%s: %s\n", c.name.c_str(), HolesByRightBorderDistance(error_map, pair.left.xyz, rig).c_str());
    std::fprintf(stderr, "%s", ErrorByBorderDistance(error_map, pair.left.xyz, rig).c_str());
    // FABRICQA_BENCH_SKIP_SGBM=1: ours only (SGBM costs ~20 s of CPU per full-resolution case).
    if (const char* skip = std::getenv("FABRICQA_BENCH_SKIP_SGBM"); skip && std::string(skip) == "1") continue;
    double sgbm_ms = 0, sgbm_cpu = 0;
    Reconstruction peer = rec;
    peer.disparity =
        SgbmDisparity(rec.left_rectified, right_rect, rec.min_disparity, rec.max_disparity, &sgbm_ms, &sgbm_cpu);
    ReconstructSurface(rig.Calibration(), options, peer);
    const SurfaceScore theirs = ScoreSurfaceAgainstTruth(peer.xyz_left, pair.left.xyz, scene->specimen(), rig);
    std::printf("| %s | OpenCV SGBM 3-way | %.3f | %.4f | %.4f | %.4f | %.0f / %.0f |\n", c.name.c_str(),
                theirs.valid, theirs.rms_mm, theirs.median_abs_mm, theirs.p95_abs_mm, sgbm_ms, sgbm_cpu);
    std::fflush(stdout);
  }
  if (only_case >= 0) return 0;

  // Capture & Grade timing: trigger to stored grade, on the simulated rig with its renders
  // cached (a real camera delivers the files; rendering is not part of the measured path).
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "fqa_bench_capture_grade";
  fs::remove_all(dir);
  SimulatedRigOptions rig_options;
  rig_options.rig.scale = scale;
  SimulatedRig simulated(rig_options);
  sim::SpecimenSpec specimen;
  specimen.wrinkle_severity = 0.45;
  specimen.pilling_grade = 3;
  simulated.Place(specimen);
  SimulatedFrameRequest warm;
  warm.full_resolution = true;
  simulated.Frame(0, warm);
  simulated.Frame(1, warm);
  StereoRig rig(simulated.left_device(), simulated.right_device(), (dir / "rig.json").string());
  GradeOptions grade_options;
  auto models = std::make_shared<const GradeModels>(GradeModels::Load(grade_options));
  // Several specimens in one process, as an operator grades them one after the other: the first
  // grows the heap to its peak (page faults, ~1.5 ms CPU per MB on the target VM), the others
  // reuse it (RetainFreedMemory).
  struct StageTime {
    std::string stage;
    double wall_start, cpu_start;
  };
  struct Run {
    double wall, cpu;
    std::vector<std::pair<std::string, std::pair<double, double>>> stages;  // wall, CPU
    Json timings;
  };
  std::vector<Run> runs;
  for (int run = 0; run < reps; ++run) {
    CaptureAndGradeRequest request;
    request.session_dir = (dir / ("session" + std::to_string(run + 1))).string();
    request.calibration = simulated.Calibration();
    request.calibration.meta.id = "bench";
    request.grade.db_path = (dir / "results.sqlite").string();
    request.grade.specimen.code = "BENCH-" + std::to_string(run + 1);
    // Wall and process CPU per job stage, from the progress reports: a stage whose CPU is well
    // below twice its wall time leaves a core idle (what overlapping can win back).
    std::vector<StageTime> stage_times;
    Stopwatch w;
    const double cpu0 = CpuMs();
    const auto on_progress = [&](double, const std::string& label) {
      const std::string stage = label.substr(0, label.find(':'));
      if (stage != "done" && (stage_times.empty() || stage_times.back().stage != stage)) {
        stage_times.push_back({stage, w.ElapsedMs(), CpuMs() - cpu0});
      }
    };
    const auto result = CaptureAndGrade(rig, request, grade_options, models, on_progress);
    Run r{w.ElapsedMs(), CpuMs() - cpu0, {}, result.job->output().summary.At("timings_ms")};
    for (std::size_t i = 0; i < stage_times.size(); ++i) {
      const bool last = i + 1 == stage_times.size();
      const double wall_end = last ? r.wall : stage_times[i + 1].wall_start;
      const double cpu_end = last ? r.cpu : stage_times[i + 1].cpu_start;
      r.stages.push_back({stage_times[i].stage,
                          {wall_end - stage_times[i].wall_start, cpu_end - stage_times[i].cpu_start}});
    }
    runs.push_back(std::move(r));
  }
  std::printf("\n| Capture & Grade (scale %.3g), wall / process CPU ms |", scale);
  for (int run = 0; run < reps; ++run) std::printf(" specimen %d |", run + 1);
  std::printf("\n|---|");
  for (int run = 0; run < reps; ++run) std::printf("---|");
  std::printf("\n| **trigger to stored grade** |");
  for (const Run& r : runs) std::printf(" **%.0f** / %.0f |", r.wall, r.cpu);
  std::printf("\n");
  for (std::size_t i = 0; i < runs[0].stages.size(); ++i) {
    std::printf("| stage %s |", runs[0].stages[i].first.c_str());
    for (const Run& r : runs) {
      if (i < r.stages.size()) std::printf(" %.0f / %.0f |", r.stages[i].second.first, r.stages[i].second.second);
    }
    std::printf("\n");
  }
  std::printf("\n| the job's own timings (wall ms) |");
  for (int run = 0; run < reps; ++run) std::printf(" specimen %d |", run + 1);
  std::printf("\n|---|");
  for (int run = 0; run < reps; ++run) std::printf("---|");
  std::printf("\n");
  for (const auto& [k, v] : runs[0].timings.AsObject()) {
    if (k.find('.') != std::string::npos) continue;
    std::printf("| %s |", k.c_str());
    for (const Run& r : runs) {
      const Json* t = r.timings.Find(k);
      std::printf(" %.0f |", t ? t->AsDouble() : 0.0);
    }
    std::printf("\n");
  }
  return 0;
}
