// fabricqa-bench-plate: the accuracy ladder of METHOD.md Table 3.2 on the simulated rig. A flat
// printed plate (no yarn relief), tilted, at the reference geometry, is rendered, rectified with
// the rig's exact calibration and matched by each method of the ladder (integer, parabola fit,
// Gaussian fit, the proposed two-phase method) and by OpenCV StereoSGBM with its own sub-pixel
// estimate, all through the same triangulation. Measure as the thesis: a bivariate linear fit
// z = a x + b y + c of the reconstructed plate (world frame, z = height above the table), its
// R^2, RMS and largest residual. Beside it, what the fit cannot see: the height error against the
// plate itself (a tilted or offset reconstruction fits a plane perfectly) and the valid share.
// Prints a markdown table (docs/benchmarks.md "Accuracy ladder on the simulated rig").
//
// Usage: fabricqa-bench-plate [SCALE [TILT_DEG]]   (defaults 1 = 3888 x 2592, 5 degrees)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/process_memory.h"
#include "core/common/stopwatch.h"
#include "core/pipeline/reconstruct.h"
#include "core/sim/renderer.h"
#include "core/sim/simulation.h"
#include "core/sim/surface_score.h"
#include "bench/pipeline/sgbm_peer.h"

using namespace fabricqa;
using bench::CpuMs;
using bench::SgbmDisparity;

namespace {

struct PlaneFit {
  long points = 0;
  double r2 = NAN, rms_mm = NAN, max_mm = NAN;
  // What the RMS hides when a few false matches dominate it: the typical residual and the share
  // of gross ones.
  double median_abs_mm = NAN, over_1mm = NAN;
};

// Least-squares z = a x + b y + c through the points (world frame, mm); centred sums so that
// millions of points at x, y ~ 100 mm lose no precision.
PlaneFit FitPlane(const std::vector<cv::Vec3d>& points) {
  PlaneFit fit;
  fit.points = static_cast<long>(points.size());
  if (points.size() < 3) return fit;
  cv::Vec3d mean(0, 0, 0);
  for (const cv::Vec3d& p : points) mean += p;
  mean *= 1.0 / static_cast<double>(points.size());
  double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0, szz = 0;
  for (const cv::Vec3d& p : points) {
    const double x = p[0] - mean[0], y = p[1] - mean[1], z = p[2] - mean[2];
    sxx += x * x, sxy += x * y, syy += y * y, sxz += x * z, syz += y * z, szz += z * z;
  }
  const cv::Matx22d normal(sxx, sxy, sxy, syy);
  const cv::Vec2d ab = normal.solve(cv::Vec2d(sxz, syz), cv::DECOMP_CHOLESKY);
  double ss_res = 0, max_abs = 0;
  long gross = 0;
  std::vector<float> abs_residuals;
  abs_residuals.reserve(points.size());
  for (const cv::Vec3d& p : points) {
    const double r = (p[2] - mean[2]) - ab[0] * (p[0] - mean[0]) - ab[1] * (p[1] - mean[1]);
    ss_res += r * r;
    max_abs = std::max(max_abs, std::abs(r));
    gross += std::abs(r) > 1.0;
    abs_residuals.push_back(static_cast<float>(std::abs(r)));
  }
  auto middle = abs_residuals.begin() + static_cast<std::ptrdiff_t>(abs_residuals.size() / 2);
  std::nth_element(abs_residuals.begin(), middle, abs_residuals.end());
  fit.median_abs_mm = *middle;
  fit.over_1mm = static_cast<double>(gross) / static_cast<double>(points.size());
  fit.rms_mm = std::sqrt(ss_res / static_cast<double>(points.size()));
  fit.max_mm = max_abs;
  fit.r2 = szz > 0 ? 1.0 - ss_res / szz : NAN;
  return fit;
}

// The reconstructed points of the pixels the truth scores (both cameras see the plate, 3 mm
// inside its edge zone: ScoreSurfaceAgainstTruth's set), in the world frame.
std::vector<cv::Vec3d> ScoredWorldPoints(const cv::Mat& xyz_left, const cv::Mat& error_map, const sim::VirtualRig& rig) {
  const cv::Matx33d Rt = rig.world_to_left_R().t();
  const cv::Vec3d t = rig.world_to_left_t();
  std::vector<cv::Vec3d> points;
  for (int r = 0; r < error_map.rows; ++r) {
    const float* e = error_map.ptr<float>(r);
    const cv::Vec3f* x = xyz_left.ptr<cv::Vec3f>(r);
    for (int c = 0; c < error_map.cols; ++c) {
      if (!std::isfinite(e[c])) continue;  // NaN: not scored, +inf: a hole
      const cv::Vec3d w = Rt * (cv::Vec3d(x[c]) - t);
      // The table's height axis points away from the cameras in the world frame: heights up.
      points.emplace_back(w[0], w[1], -w[2]);
    }
  }
  return points;
}

void PrintRow(const char* method, const PlaneFit& fit, const sim::SurfaceScore& score, double cpu_ms) {
  std::printf("| %s | %.6f | %.4f | %.4f | %.4f | %.3f | %.4f | %.3f | %ld | %.0f |\n", method, fit.r2, fit.rms_mm,
              fit.max_mm, fit.median_abs_mm, 100 * fit.over_1mm, score.rms_mm, score.valid, fit.points, cpu_ms);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  RetainFreedMemory();
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  const double tilt_deg = argc > 2 ? std::atof(argv[2]) : 5.0;
  if (!(scale > 0 && scale <= 1) || !(std::abs(tilt_deg) <= 30)) {
    std::fprintf(stderr, "usage: fabricqa-bench-plate [SCALE in (0, 1] [TILT_DEG in [-30, 30]]]\n");
    return 2;
  }
  sim::SimulationSpec spec;
  spec.scene = "plane";
  spec.specimen.texture = "print";
  spec.specimen.yarn_relief = false;
  spec.specimen.tilt_deg = tilt_deg;
  spec.rig.scale = scale;
  spec.seed = 11;
  spec = spec.Seeded();
  const sim::VirtualRig rig(spec.rig);
  const auto scene = sim::BuildSpecimenScene(spec, rig);
  const sim::Renderer renderer(rig, spec.render);
  const sim::RenderedPair pair = renderer.RenderPair(*scene, 23);
  const StereoCalibration calibration = rig.Calibration();

  // The searched depths: the plate's own range and 5 mm either side, for every method alike
  // (the "a disparity range covering the same specimen"); the ladder's baselines search
  // it in full at full resolution.
  double near_mm = std::numeric_limits<double>::max(), far_mm = 0;
  for (int r = 0; r < pair.left.xyz.rows; ++r) {
    for (int c = 0; c < pair.left.xyz.cols; ++c) {
      const float z = pair.left.xyz.at<cv::Vec3f>(r, c)[2];
      if (!std::isfinite(z)) continue;
      near_mm = std::min(near_mm, double(z));
      far_mm = std::max(far_mm, double(z));
    }
  }
  ReconstructOptions base;
  base.min_depth_mm = near_mm - 5;
  base.max_depth_mm = far_mm + 5;

  std::printf("## Accuracy ladder on the simulated rig (flat printed plate tilted %.3g deg, %d x %d)\n\n", tilt_deg,
              rig.image_size().width, rig.image_size().height);
  std::printf("Depths %.1f..%.1f mm searched.\n\n", base.min_depth_mm, base.max_depth_mm);
  std::printf("| method | R^2 | E_rms mm (plane fit) | E_max mm | median abs residual mm | residuals > 1 mm %% | "
              "height RMS vs truth mm | valid | points | match CPU ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");

  Reconstruction rectified;
  cv::Mat right_rectified;
  ReconstructRectify(pair.left.image, pair.right.image, calibration, base, rectified, right_rectified);
  std::fprintf(stderr, "rectified %d x %d, disparities %d..%d\n", rectified.left_rectified.cols,
               rectified.left_rectified.rows, rectified.min_disparity, rectified.max_disparity);

  for (const char* method : {"integer", "parabola", "gaussian", "proposed"}) {
    ReconstructOptions options = base;
    options.match.method = method;
    Reconstruction rec = rectified;
    const double cpu0 = CpuMs();
    ReconstructMatch(right_rectified, options, rec, {}, nullptr);
    const double cpu = CpuMs() - cpu0;
    ReconstructSurface(calibration, options, rec);
    cv::Mat error_map;
    const sim::SurfaceScore score = ScoreSurfaceAgainstTruth(rec.xyz_left, pair.left.xyz, scene->specimen(), rig, &error_map);
    PrintRow(method, FitPlane(ScoredWorldPoints(rec.xyz_left, error_map, rig)), score, cpu);
  }

  Reconstruction peer = rectified;
  double sgbm_ms = 0, sgbm_cpu = 0;
  peer.disparity = SgbmDisparity(rectified.left_rectified, right_rectified, rectified.min_disparity,
                                 rectified.max_disparity, &sgbm_ms, &sgbm_cpu);
  ReconstructSurface(calibration, base, peer);
  cv::Mat error_map;
  const sim::SurfaceScore score = ScoreSurfaceAgainstTruth(peer.xyz_left, pair.left.xyz, scene->specimen(), rig, &error_map);
  PrintRow("OpenCV SGBM 3-way (its own sub-pixel)", FitPlane(ScoredWorldPoints(peer.xyz_left, error_map, rig)), score,
           sgbm_cpu);
  return 0;
}
