#pragma once
// The whole rig calibration: targets detected in every left/right view, each camera calibrated
// (mono_calibration.h), then cv::stereoCalibrate with the intrinsics fixed and optionally a joint
// refinement, rectification, and a quality report (stereo RMS, baseline, rectified vertical
// error, coverage, swapped-camera detection) that says whether the calibration can be trusted.
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "core/calib/mono_calibration.h"
#include "core/calib/stereo_calibration.h"
#include "core/calib/targets.h"
#include "core/common/json.h"
#include "core/common/option_set.h"

namespace fabricqa {

class CancellationToken;

struct CalibrationOptions {
  DetectionOptions detection;
  MonoCalibrationOptions mono;
  bool refine_jointly = true;       // after FIX_INTRINSIC: all parameters together (USE_INTRINSIC_GUESS)
  double rectify_alpha = 0;         // stereoRectify alpha stored in calib.yaml
  int coverage_cols = 8, coverage_rows = 6;
  bool allow_swapped = false;       // accept a rig whose "left" camera is on the right
  std::string left_serial, right_serial;

  void Check() const;
  void Describe(OptionSet& set);    // every field, the nested detection / mono options included
};

struct StereoQualityReport {
  double rms_left_px = -1, rms_right_px = -1, rms_stereo_px = -1;
  double rms_stereo_fixed_intrinsics_px = -1;  // before the joint refinement
  double baseline_mm = 0;
  double vertical_error_rms_px = -1, vertical_error_max_px = -1;  // matched points after rectification
  // Rectified (x_left - cx1) - (x_right - cx2) of the target points = f*b/Z: > 0 for a proper rig.
  // The matcher's raw disparity x_left - x_right is this minus (P2(0,2) - P1(0,2)).
  double median_disparity_px = 0;
  bool cameras_swapped = false;
  std::string swap_message;
  int coverage_cols = 0, coverage_rows = 0;
  std::vector<int> coverage_left, coverage_right;  // target points per cell, row-major
  double coverage_fraction_left = 0, coverage_fraction_right = 0;
  std::vector<std::string> pair_names;             // pairs used by the stereo step (left file names)
  std::vector<int> pair_indices;                   // their input indices
  std::vector<double> per_pair_rms_left_px, per_pair_rms_right_px;

  Json ToJson() const;
};

struct StereoCalibrationResult {
  StereoCalibration calibration;    // with rectification and metadata, ready for WriteCalibration
  MonoCalibration left, right;
  StereoQualityReport report;
  // Per camera: every view that was not used and why (not found, blurred, outlier, no partner).
  Json RejectedViewsJson() const;
  Json SummaryJson() const;         // the CLI's JSON summary (CONTRACTS.md keys first)
};

using CalibrationProgress = std::function<void(double fraction, const std::string& stage)>;

// From detections (left[i] pairs with right[i]). Throws Error(kMeasurement) when too few views
// are usable or the rig is swapped (unless allowed), naming the views and reasons.
StereoCalibrationResult CalibrateStereo(const std::vector<TargetDetection>& left,
                                        const std::vector<TargetDetection>& right,
                                        const std::vector<std::string>& left_names,
                                        const std::vector<std::string>& right_names, const TargetSpec& spec,
                                        const CalibrationOptions& options, const CalibrationProgress& progress = {});

// From image files: reads (corrupt files: Error(kBadInput)), checks counts and sizes
// (Error(kBadInput)), detects in parallel, then CalibrateStereo.
StereoCalibrationResult CalibrateStereoFromFiles(const std::vector<std::string>& left_paths,
                                                 const std::vector<std::string>& right_paths, const TargetSpec& spec,
                                                 const CalibrationOptions& options,
                                                 const CalibrationProgress& progress = {},
                                                 const CancellationToken* cancel = nullptr);

// What the app should warn about before measuring with `active`: older than max_age, or taken
// with other cameras. Empty when all is well.
std::vector<std::string> CalibrationWarnings(const StereoCalibration& active, std::chrono::system_clock::time_point now,
                                             std::chrono::hours max_age, const std::string& left_serial,
                                             const std::string& right_serial);

}  // namespace fabricqa
