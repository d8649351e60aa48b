#include "core/pipeline/reconstruct.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <limits>
#include <memory>

#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/pfm.h"
#include "core/common/stopwatch.h"
#include "core/pipeline/pair_orientation.h"
#include "core/stereo/matcher.h"
#include "core/surface/ply_writer.h"
#include "core/surface/triangulation.h"

namespace fabricqa {

void ReconstructOptions::Check() const {
  match.Check();
  plane.Check();
  height.Check();
  CheckOption(min_depth_mm > 10 && min_depth_mm < max_depth_mm, "min_depth_mm", "above 10 and below max_depth_mm");
  CheckOption(max_depth_mm < 100000, "max_depth_mm", "below 100 m");
  CheckOption(max_relief_mm >= 0 && max_relief_mm < (max_depth_mm + min_depth_mm) / 2, "max_relief_mm",
              ">= 0 (0 = off) and below the working distance");
  CheckOption(rectify_alpha >= -1 && rectify_alpha <= 1, "rectify_alpha", "-1 (automatic) or in [0, 1]");
  CheckOption(mesh_step >= 1 && mesh_step <= 64, "mesh_step", "in [1, 64]");
}

void ReconstructOptions::Describe(OptionSet& set) {
  match.Describe(set);
  plane.Describe(set);
  height.Describe(set);
  set.Add("min_depth_mm", &min_depth_mm, "nearest surface searched, from the left camera (mm)", 10, 100000);
  set.Add("max_depth_mm", &max_depth_mm, "farthest surface searched, from the left camera (mm)", 10, 100000);
  set.Add("max_relief_mm", &max_relief_mm, "the specimen stays within this of one plane (mm, 0 = off)", 0, 1000);
  set.Add("rectify_cover", &rectify_cover,
          "rectified views hold every pixel of both images (wider than the images); off = rectify_alpha framing");
  set.Add("rectify_alpha", &rectify_alpha, "with rectify-cover off: rectification free scaling (0 = valid pixels only)",
          -1, 1);
  set.Add("mesh_step", &mesh_step, "surface.ply keeps every n-th height-map cell", 1, 64);
  set.Add("check_orientation", &check_orientation, "refuse a pair whose left and right images are swapped");
}

std::pair<int, int> DisparityRangeForDepths(const cv::Matx44d& Q, double min_depth_mm, double max_depth_mm) {
  // Q maps (x, y, d, 1) to (X, Y, Z, W) with Z = Q(2,3) and W = Q(3,2) d + Q(3,3): Z/W = depth.
  const auto disparity = [&](double depth) { return (Q(2, 3) / depth - Q(3, 3)) / Q(3, 2); };
  const double a = disparity(min_depth_mm), b = disparity(max_depth_mm);
  return {static_cast<int>(std::floor(std::min(a, b))), static_cast<int>(std::ceil(std::max(a, b)))};
}

namespace {

std::string Percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
  return text;
}

cv::Mat ToEightBit(const cv::Mat& image, const std::string& which) {
  if (image.empty()) ThrowBadInput("the " + which + " image is empty");
  if (image.depth() == CV_8U) return image;
  if (image.depth() == CV_16U) {
    cv::Mat out;
    image.convertTo(out, CV_8U, 1.0 / 257);
    return out;
  }
  ThrowBadInput("the " + which + " image must be 8- or 16-bit");
}

// Disparity span of max_relief_mm at the middle of the depth range.
double ReliefPx(const cv::Matx44d& Q, const ReconstructOptions& o) {
  const double mid = 0.5 * (o.min_depth_mm + o.max_depth_mm);
  const auto disparity = [&](double depth) { return (Q(2, 3) / depth - Q(3, 3)) / Q(3, 2); };
  return std::abs(disparity(mid - o.max_relief_mm) - disparity(mid));
}

RectifiedGeometry GeometryOf(const Rectification& r, const StereoCalibration& c) {
  RectifiedGeometry g;
  g.original_size = r.image_size;
  g.rectified_size = r.rectified_size;
  g.K1 = c.K1;
  g.D1 = cv::Mat(c.D1).clone();
  g.R1 = r.R1;
  g.P1 = r.P1;
  g.Q = r.Q;
  return g;
}

// Covering views extend past both images (filled by replicating their borders): a disparity is a
// measurement only where the left pixel and its match lie inside the original images. The valid
// fraction is then of the rectified left pixels that show the left image.
void KeepInsideBothImages(Reconstruction& rec) {
  const cv::Mat& left_inside = rec.rectification.left_inside;
  const cv::Mat& right_inside = rec.rectification.right_inside;
  const int w = rec.disparity.cols;
  long long shown = 0, valid = 0;
  for (int y = 0; y < rec.disparity.rows; ++y) {
    float* d = rec.disparity.ptr<float>(y);
    float* c = rec.confidence.empty() ? nullptr : rec.confidence.ptr<float>(y);
    const uchar* li = left_inside.ptr<uchar>(y);
    const uchar* ri = right_inside.ptr<uchar>(y);
    for (int x = 0; x < w; ++x) {
      shown += li[x] != 0;
      if (!std::isfinite(d[x])) continue;
      const long xr = std::lround(x - d[x]);
      if (li[x] && xr >= 0 && xr < w && ri[xr]) {
        ++valid;
        continue;
      }
      d[x] = std::numeric_limits<float>::infinity();
      if (c) c[x] = 0;
    }
  }
  rec.valid_fraction = shown ? static_cast<double>(valid) / static_cast<double>(shown) : 0;
}

}  // namespace

void PrepareRectification(const StereoCalibration& calibration, const ReconstructOptions& options) noexcept {
  try {
    if (calibration.image_size.empty()) return;
    const Rectification r =
        ComputeRectification(calibration, calibration.image_size, options.rectify_alpha, options.rectify_cover);
    r.OriginalLeftToRectifiedMap();
  } catch (const std::exception& e) {
    FQA_LOG_DEBUG << "rectification not prepared: " << e.what();
  }
}

void ReconstructRectify(const cv::Mat& left_in, const cv::Mat& right_in, const StereoCalibration& calibration_in,
                        const ReconstructOptions& options, Reconstruction& rec, cv::Mat& right_rectified) {
  options.Check();
  const cv::Mat left = ToEightBit(left_in, "left"), right = ToEightBit(right_in, "right");
  if (left.size() != right.size()) {
    ThrowBadInput("the left image is " + std::to_string(left.cols) + " x " + std::to_string(left.rows) +
                  " but the right image is " + std::to_string(right.cols) + " x " + std::to_string(right.rows) +
                  "; both must come from the calibrated rig at the same size");
  }
  const StereoCalibration calibration = calibration_in.ForImageSize(left.size());
  Stopwatch watch;
  rec.rectification = ComputeRectification(calibration, left.size(), options.rectify_alpha, options.rectify_cover);
  rec.rectification.RectifyPair(left, right, rec.left_rectified, right_rectified);
  const auto [dmin, dmax] = DisparityRangeForDepths(rec.rectification.Q, options.min_depth_mm, options.max_depth_mm);
  rec.min_disparity = dmin;
  rec.max_disparity = dmax;
  if (dmax <= 0) {
    ThrowBadInput("with this calibration every surface between " + std::to_string(int(options.min_depth_mm)) +
                  " and " + std::to_string(int(options.max_depth_mm)) +
                  " mm has a negative disparity: the left and right images (or cameras) are swapped");
  }
  rec.timings_ms.emplace_back("rectify", watch.ElapsedMs());
  if (options.check_orientation) {
    Stopwatch check_watch;
    const PairOrientation o =
        CheckPairOrientation(left, right, calibration, options.min_depth_mm, options.max_depth_mm);
    rec.timings_ms.emplace_back("orientation_check", check_watch.ElapsedMs());
    if (o.swapped) {
      ThrowBadInput("the left and right images look swapped: with them exchanged " + Percent(o.swapped_share) +
                    " of the view matches, as given only " + Percent(o.as_given_share) +
                    "; pass the left camera's image as the left one (or use the rig's swap action)");
    }
  }
}

void ReconstructMatch(const cv::Mat& right_rectified, const ReconstructOptions& options, Reconstruction& rec,
                      const StageProgress& progress, const CancellationToken* cancel) {
  Stopwatch watch;
  stereo::MatchOptions match_options = options.match;
  if (options.max_relief_mm > 0 && match_options.plane_relief_px <= 0) {
    match_options.plane_relief_px = ReliefPx(rec.rectification.Q, options);
  }
  const stereo::MatchResult match =
      stereo::Match(rec.left_rectified, right_rectified, rec.min_disparity, rec.max_disparity, match_options,
                    progress ? stereo::MatchProgress(progress) : stereo::MatchProgress(), cancel);
  rec.disparity = match.disparity;
  rec.confidence = match.confidence;
  rec.valid_fraction = match.valid_fraction;
  if (rec.rectification.cover) KeepInsideBothImages(rec);
  for (const auto& [stage, ms] : match.timings_ms) rec.timings_ms.emplace_back("match." + stage, ms);
  rec.timings_ms.emplace_back("match", watch.ElapsedMs());
}

void ReconstructSurface(const StereoCalibration& calibration_in, const ReconstructOptions& options,
                        Reconstruction& rec) {
  Stopwatch watch;
  const StereoCalibration calibration = calibration_in.ForImageSize(rec.rectification.image_size);
  const RectifiedGeometry geometry = GeometryOf(rec.rectification, calibration);
  // The points at the original left grid are for xyz_left.pfm only: made on a thread of their
  // own while the base plane is fitted and the height map resampled (both one thread).
  std::future<cv::Mat> xyz_left = std::async(std::launch::async, [&rec, &geometry] {
    return XyzAtOriginalLeftGrid(rec.disparity, geometry, rec.rectification.OriginalLeftToRectifiedMap());
  });
  const cv::Mat points_rectified = TriangulateRectified(rec.disparity, geometry);
  rec.plane = FitBasePlane(points_rectified, options.plane);
  // The plane's distance from the left camera sets the pixel footprint on the specimen.
  const double depth = std::abs(rec.plane.offset);
  const double spacing = options.height.spacing_mm > 0 ? options.height.spacing_mm
                                                       : DefaultSpacingMm(rec.rectification.focal_px(), depth);
  rec.height = ResampleHeightMap(points_rectified, rec.plane, spacing, options.height);
  rec.xyz_left = xyz_left.get();
  rec.timings_ms.emplace_back("surface", watch.ElapsedMs());
}

namespace {

// Reconstruct's stages; with `writes`, each file is started as soon as its map is final.
Reconstruction RunReconstruction(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration,
                                 const ReconstructOptions& options, const StageProgress& progress,
                                 const CancellationToken* cancel, BackgroundWrites* writes, const std::string& out_dir) {
  const auto report = [&](double f, const std::string& stage) {
    if (cancel && cancel->cancelled()) throw JobCancelled();
    if (progress) progress(f, stage);
  };
  Reconstruction rec;
  cv::Mat right_rectified;
  report(0.0, "rectify");
  ReconstructRectify(left, right, calibration, options, rec, right_rectified);
  report(0.05, "match");
  ReconstructMatch(right_rectified, options, rec,
                   [&](double f, const std::string& stage) { report(0.05 + 0.75 * f, "match: " + stage); }, cancel);
  right_rectified.release();
  if (writes) StartWritingDisparity(*writes, out_dir, rec);
  report(0.8, "surface");
  ReconstructSurface(calibration, options, rec);
  if (writes) StartWritingSurface(*writes, out_dir, rec, options.mesh_step);
  report(1.0, "surface");
  return rec;
}

}  // namespace

Reconstruction Reconstruct(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration,
                           const ReconstructOptions& options, const StageProgress& progress,
                           const CancellationToken* cancel) {
  return RunReconstruction(left, right, calibration, options, progress, cancel, nullptr, {});
}

Reconstruction ReconstructIntoFolder(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration,
                                     const ReconstructOptions& options, const std::string& out_dir,
                                     const StageProgress& progress, const CancellationToken* cancel) {
  BackgroundWrites writes;
  Reconstruction rec = RunReconstruction(left, right, calibration, options, progress, cancel, &writes, out_dir);
  Stopwatch watch;
  writes.Wait();
  rec.timings_ms.emplace_back("files_wait", watch.ElapsedMs());
  return rec;
}

namespace {

void CreateOutputFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) ThrowBadInput("cannot create output folder '" + dir + "': " + ec.message());
}

}  // namespace

void StartWritingDisparity(BackgroundWrites& writes, const std::string& dir, const Reconstruction& rec) {
  CreateOutputFolder(dir);
  writes.Start([path = (std::filesystem::path(dir) / "disparity.pfm").string(), disparity = rec.disparity] {
    WritePfm(path, disparity);
  });
}

void StartWritingSurface(BackgroundWrites& writes, const std::string& dir, const Reconstruction& rec,
                         int mesh_step) {
  namespace fs = std::filesystem;
  CreateOutputFolder(dir);
  writes.Start([path = (fs::path(dir) / "xyz_left.pfm").string(), xyz = rec.xyz_left] { WritePfm(path, xyz); });
  const auto height = std::make_shared<const HeightMap>(rec.height);
  writes.Start([pfm = (fs::path(dir) / "height.pfm").string(), json = (fs::path(dir) / "height.json").string(),
                height] { WriteHeightMap(pfm, json, *height); });
  writes.Start([path = (fs::path(dir) / "surface.ply").string(), height, mesh_step] {
    WriteHeightMapPly(path, *height, mesh_step);
  });
}

void WriteReconstruction(const std::string& dir, const Reconstruction& rec, int mesh_step) {
  BackgroundWrites writes;
  StartWritingDisparity(writes, dir, rec);
  StartWritingSurface(writes, dir, rec, mesh_step);
  writes.Wait();
}

Json ReconstructionSummary(const Reconstruction& rec) {
  Json j = Json::MakeObject();
  j["valid_fraction"] = rec.valid_fraction;
  j["height_valid_fraction"] = rec.height.valid_fraction();
  j["plane"]["normal"] = std::vector<double>{rec.plane.normal[0], rec.plane.normal[1], rec.plane.normal[2]};
  j["plane"]["offset"] = rec.plane.offset;
  j["plane"]["rms_mm"] = rec.plane.rms_mm;
  j["plane"]["inlier_fraction"] = rec.plane.inlier_fraction;
  j["image_size"] = std::vector<int>{rec.xyz_left.cols, rec.xyz_left.rows};
  j["disparity_range"] = std::vector<int>{rec.min_disparity, rec.max_disparity};
  j["height_map"]["size"] = std::vector<int>{rec.height.cols(), rec.height.rows()};
  j["height_map"]["spacing_mm"] = rec.height.spacing_mm;
  Json& timings = j["timings_ms"];
  timings = Json::MakeObject();
  for (const auto& [stage, ms] : rec.timings_ms) timings[stage] = ms;
  return j;
}

}  // namespace fabricqa
