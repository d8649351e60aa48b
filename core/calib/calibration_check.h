#pragma once
// Which calibration a capture may use, decided before the shutters are released: the active
// record of the calibration store when it belongs to the connected cameras, the simulated rig's
// exact calibration when nothing was stored for it, and otherwise a refusal the operator can act
// on. Warnings (an old calibration, other camera serials) let the capture go on but must be shown.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/stereo_calibration.h"
#include "core/common/option_set.h"

namespace fabricqa {

struct CalibrationCheckOptions {
  // A rig drifts (knocks, refocusing, temperature); labs re-calibrate on a schedule.
  double max_calibration_age_days = 90;
  bool refuse_expired_calibration = false;  // the lab's rule: an expired calibration refuses the capture

  void Check() const;
  void Describe(OptionSet& set);
};

// The connected rig as the check sees it.
struct RigIdentityForCalibration {
  std::string left_serial, right_serial;
  bool simulated = false;
  cv::Size image_size;  // full-resolution capture size; empty when unknown before a capture
};

enum class CalibrationSource { kNone, kActive, kSimulatedExact, kExplicit };

struct CalibrationCheck {
  CalibrationSource source = CalibrationSource::kNone;
  std::string note;                   // what is used when it is not the store's record
  std::vector<std::string> warnings;  // the capture goes on, the operator is told
  std::string refusal;                // non-empty: no capture
  double age_days = -1;               // of the chosen stored calibration; < 0 when unknown

  bool refused() const { return !refusal.empty(); }
  // The refusal, or the warnings joined, or empty (the note is not a problem).
  std::string Message() const;
};

// The decision itself (no files). `active` is the store's active record (nullopt when none, or
// when `active_error` says why it could not be read); `explicit_calibration` is true when the
// user named the file (CLI --calib): then serial and age problems are warnings only.
CalibrationCheck CheckCaptureCalibration(const std::optional<StereoCalibration>& active, const std::string& active_error,
                                         const RigIdentityForCalibration& rig, std::chrono::system_clock::time_point now,
                                         const CalibrationCheckOptions& options, bool explicit_calibration = false);

// The check plus the calibration to use.
struct CaptureCalibration {
  CalibrationCheck check;
  StereoCalibration calibration;  // valid unless check.refused()
  std::string path;               // the stored record's file; empty for the simulated rig's exact one
};

// Reads the active record of `calibrations_dir` and decides; for a simulated rig
// `simulated_exact` is its exact calibration (the fallback, id set to `simulated_id` when empty).
CaptureCalibration ChooseCaptureCalibration(const std::string& calibrations_dir, const RigIdentityForCalibration& rig,
                                            const std::optional<StereoCalibration>& simulated_exact,
                                            std::chrono::system_clock::time_point now,
                                            const CalibrationCheckOptions& options);

// "2026-12-13T00:15:54.123Z" (or without fraction / zone) -> time; nullopt when unparsable.
std::optional<std::chrono::system_clock::time_point> ParseIso8601Utc(const std::string& text);

}  // namespace fabricqa
