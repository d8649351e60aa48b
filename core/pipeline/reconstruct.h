#pragma once
// From a raw (unrectified) pair and its calibration to the metric surface: rectify, match,
// triangulate onto the original left grid, fit the base plane, resample the height map.
// Every stage is timed; the same function runs in the GUI's job queue and in fabricqa-cli.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/rectification.h"
#include "core/calib/stereo_calibration.h"
#include "core/common/json.h"
#include "core/common/option_set.h"
#include "core/jobs/job.h"
#include "core/pipeline/background_writes.h"
#include "core/stereo/match_options.h"
#include "core/surface/base_plane.h"
#include "core/surface/height_map.h"
#include "core/surface/height_resampler.h"

namespace fabricqa {

struct ReconstructOptions {
  // A specimen pair must match far more of the view than the matcher's own floor (made for any
  // rectified pair): the simulated specimens match 0.84-0.95 of it at every scale, a blank pair
  // ~0.011 (the texture of its rectification border), which passed as a surface.
  ReconstructOptions() { match.min_valid_fraction = 0.1; }

  stereo::MatchOptions match;
  PlaneFitOptions plane;
  HeightMapOptions height;
  // The depth range searched (mm from the left camera): it becomes the disparity range through
  // the rectified geometry. The reference rig works at ~350 mm.
  double min_depth_mm = 250;
  double max_depth_mm = 480;
  // The specimen lies on the table: its surface stays within this of one plane (wrinkles, pills,
  // drape and tilt included). Becomes MatchOptions::plane_relief_px at the middle of the depth
  // range. 0 = off.
  double max_relief_mm = 10;
  // Rectified views that keep every pixel of both images (RectifyCovering, core/calib): at the
  // image size stereoRectify's framing crops the specimen's edges on the converged rig.
  bool rectify_cover = true;
  double rectify_alpha = 0;  // with rectify_cover off: cv::stereoRectify alpha, 0 keeps only valid pixels
  int mesh_step = 2;         // surface.ply: every n-th height-map cell
  // A swapped pair (left and right images, or cameras, exchanged) is refused as bad input
  // instead of being reconstructed into a broken surface (CheckPairOrientation).
  bool check_orientation = true;

  void Check() const;
  void Describe(OptionSet& set);
};

using StageProgress = std::function<void(double fraction, const std::string& stage)>;

struct Reconstruction {
  Rectification rectification;
  cv::Mat left_rectified;   // 8-bit, as matched
  cv::Mat disparity;        // rectified left view, Middlebury convention, +inf invalid
  cv::Mat confidence;
  cv::Mat xyz_left;         // CV_32FC3 on the ORIGINAL left grid, left camera frame, NaN unknown
  Plane plane;
  HeightMap height;
  double valid_fraction = 0;    // of the rectified left view's pixels (that show the left image) with a disparity
  int min_disparity = 0, max_disparity = 0;
  std::vector<std::pair<std::string, double>> timings_ms;
};

// Computes (and caches, ComputeRectification) the rectification maps of `calibration` at its own
// image size as ReconstructRectify and ReconstructSurface will ask for them, so that a pair can
// be rectified at once when it arrives. Never throws: a calibration that cannot be rectified
// fails later, in ReconstructRectify, with its message.
void PrepareRectification(const StereoCalibration& calibration, const ReconstructOptions& options) noexcept;

// The three stages of Reconstruct, for callers that run them as separate job stages.
// Rectify: the pair onto the parallel-axis geometry (and the disparity range of the depth range).
void ReconstructRectify(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration,
                        const ReconstructOptions& options, Reconstruction& rec, cv::Mat& right_rectified);
void ReconstructMatch(const cv::Mat& right_rectified, const ReconstructOptions& options, Reconstruction& rec,
                      const StageProgress& progress, const CancellationToken* cancel);
void ReconstructSurface(const StereoCalibration& calibration, const ReconstructOptions& options, Reconstruction& rec);

// left / right: 8-bit grey or BGR images as captured, of the calibration's size (or an exact
// integer down-scale). Throws Error(kBadInput) for size mismatches, Error(kMeasurement) when the
// surface cannot be reconstructed (no texture, specimen out of view), JobCancelled.
Reconstruction Reconstruct(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration,
                           const ReconstructOptions& options, const StageProgress& progress = {},
                           const CancellationToken* cancel = nullptr);

// Reconstruct, and its files written into out_dir as WriteReconstruction does, each as soon as
// its map is ready (disparity.pfm while the surface is computed). Returns once all are written.
Reconstruction ReconstructIntoFolder(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration,
                                     const ReconstructOptions& options, const std::string& out_dir,
                                     const StageProgress& progress = {}, const CancellationToken* cancel = nullptr);

// The disparity range covering [min_depth_mm, max_depth_mm] in a rectified geometry.
std::pair<int, int> DisparityRangeForDepths(const cv::Matx44d& Q, double min_depth_mm, double max_depth_mm);

// xyz_left.pfm, disparity.pfm, height.pfm + height.json, surface.ply into dir (each atomic, on
// threads of their own: most of the time is the disk's). Returns when all are written; throws
// the first failure (Error(kBadInput) naming the file).
void WriteReconstruction(const std::string& dir, const Reconstruction& reconstruction, int mesh_step);
// The same files started on `writes` and not waited for, for callers that go on meanwhile:
// disparity.pfm as soon as the match is done, the others once the surface is. The files hold
// the maps as they are now (the maps are shared, not copied: do not change them afterwards).
// Error(kBadInput) at once when dir cannot be created.
void StartWritingDisparity(BackgroundWrites& writes, const std::string& dir, const Reconstruction& reconstruction);
void StartWritingSurface(BackgroundWrites& writes, const std::string& dir, const Reconstruction& reconstruction,
                         int mesh_step);
// The CONTRACTS.md summary: valid_fraction, plane {normal, offset}, timings_ms, image_size, ...
Json ReconstructionSummary(const Reconstruction& reconstruction);

}  // namespace fabricqa
