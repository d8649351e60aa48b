#include "core/calib/calibration_check.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "core/calib/calibration_store.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

std::string Pair(const std::string& left, const std::string& right) {
  auto name = [](const std::string& s) { return s.empty() ? std::string("(no serial)") : s; };
  return name(left) + " / " + name(right);
}

std::string SizeText(cv::Size size) { return std::to_string(size.width) + " x " + std::to_string(size.height); }

// The calibration still holds for an exact integer down-scale (ForImageSize applies it).
bool UsableAtSize(cv::Size calibrated, cv::Size camera) {
  if (camera.empty() || calibrated == camera) return true;
  if (camera.width <= 0 || camera.height <= 0 || calibrated.width % camera.width != 0) return false;
  const int factor = calibrated.width / camera.width;
  return factor > 1 && calibrated.height == camera.height * factor;
}

constexpr const char* kCalibrateHint = "run Tools > Calibrate the Rig (or fabricqa-cli calibrate)";

}  // namespace

void CalibrationCheckOptions::Check() const {
  CheckOption(std::isfinite(max_calibration_age_days) && max_calibration_age_days > 0 &&
                  max_calibration_age_days <= 3650,
              "max_calibration_age_days", "in (0, 3650] days");
}

void CalibrationCheckOptions::Describe(OptionSet& set) {
  set.Add("max_calibration_age_days", &max_calibration_age_days,
          "warn when the active calibration is older than this, days", 0.01, 3650);
  set.Add("refuse_expired_calibration", &refuse_expired_calibration,
          "refuse captures (instead of warning) when the calibration is older than max_calibration_age_days");
}

std::string CalibrationCheck::Message() const {
  if (refused()) return refusal;
  std::string out;
  for (const std::string& w : warnings) out += (out.empty() ? "" : "\n") + w;
  return out;
}

std::optional<std::chrono::system_clock::time_point> ParseIso8601Utc(const std::string& text) {
  std::tm tm{};
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                  &tm.tm_min, &tm.tm_sec, &consumed) != 6) {
    return std::nullopt;
  }
  if (tm.tm_mon < 1 || tm.tm_mon > 12 || tm.tm_mday < 1 || tm.tm_mday > 31 || tm.tm_hour > 23 || tm.tm_min > 59 ||
      tm.tm_sec > 60) {
    return std::nullopt;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  const std::time_t t = timegm(&tm);
  if (t == -1) return std::nullopt;
  return std::chrono::system_clock::from_time_t(t);
}

CalibrationCheck CheckCaptureCalibration(const std::optional<StereoCalibration>& active, const std::string& active_error,
                                         const RigIdentityForCalibration& rig, std::chrono::system_clock::time_point now,
                                         const CalibrationCheckOptions& options, bool explicit_calibration) {
  CalibrationCheck check;
  const std::string rig_pair = Pair(rig.left_serial, rig.right_serial);
  if (!active) {
    if (rig.simulated) {
      check.source = CalibrationSource::kSimulatedExact;
      check.note = "simulated rig: exact calibration (no calibration stored for it)";
      if (!active_error.empty()) {
        check.warnings.push_back("the active calibration cannot be read (" + active_error + "); " + kCalibrateHint);
      }
    } else {
      check.refusal = "No calibration for this rig (cameras " + rig_pair + ")" +
                      (active_error.empty() ? std::string() : ": " + active_error) + ". Before capturing, " +
                      kCalibrateHint + "; nothing was captured.";
    }
    return check;
  }

  const CalibrationMetadata& meta = active->meta;
  const std::string id = meta.id.empty() ? std::string("(no id)") : meta.id;
  const std::string calib_pair = Pair(meta.left_serial, meta.right_serial);
  const bool serials_match = meta.left_serial == rig.left_serial && meta.right_serial == rig.right_serial;
  const bool swapped = !serials_match && meta.left_serial == rig.right_serial && meta.right_serial == rig.left_serial;
  std::string serial_problem;
  if (!serials_match) {
    serial_problem = "calibration " + id + " was made with cameras " + calib_pair + " (left / right) but the rig has " +
                     rig_pair + (swapped ? ": left and right are swapped, assign the sides again or " : "; ") +
                     "re-calibrate if a camera was changed (" + kCalibrateHint + ")";
  }
  if (rig.simulated && !serials_match && !explicit_calibration) {
    // The simulated rig's geometry is known exactly; another rig's calibration would only be wrong.
    check.source = CalibrationSource::kSimulatedExact;
    check.note = "simulated rig: exact calibration (the active calibration " + id + " belongs to cameras " +
                 calib_pair + ")";
    return check;
  }
  check.source = explicit_calibration ? CalibrationSource::kExplicit : CalibrationSource::kActive;

  if (!UsableAtSize(active->image_size, rig.image_size)) {
    check.refusal = "calibration " + id + " is for " + SizeText(active->image_size) + " images but the cameras deliver " +
                    SizeText(rig.image_size) + ": set the cameras back to the calibrated image size, or " +
                    kCalibrateHint + " at this size; nothing was captured.";
    return check;
  }
  if (!serial_problem.empty()) check.warnings.push_back(serial_problem);

  const auto created = ParseIso8601Utc(meta.created_utc);
  if (!created) {
    check.warnings.push_back("calibration " + id + " records no creation date ('" + meta.created_utc +
                             "'), so its age is unknown");
  } else {
    check.age_days = std::chrono::duration<double>(now - *created).count() / 86400.0;
    if (check.age_days > options.max_calibration_age_days) {
      char text[256];
      std::snprintf(text, sizeof text, "calibration %s is %.0f days old (made %s; limit %g days): ", id.c_str(),
                    std::floor(check.age_days), meta.created_utc.substr(0, 10).c_str(),
                    options.max_calibration_age_days);
      const std::string message = std::string(text) + kCalibrateHint;
      if (options.refuse_expired_calibration && !explicit_calibration) {
        check.refusal = message + "; the lab's settings refuse captures with an expired calibration, nothing was captured.";
      } else {
        check.warnings.push_back(message);
      }
    }
  }
  return check;
}

CaptureCalibration ChooseCaptureCalibration(const std::string& calibrations_dir, const RigIdentityForCalibration& rig,
                                            const std::optional<StereoCalibration>& simulated_exact,
                                            std::chrono::system_clock::time_point now,
                                            const CalibrationCheckOptions& options) {
  options.Check();
  std::optional<StereoCalibration> active;
  std::string active_error;
  try {
    active = ReadActiveCalibration(calibrations_dir);
    if (active) active->Validate("the active calibration in " + calibrations_dir);
  } catch (const Error& e) {
    active.reset();
    active_error = e.what();
  }
  CaptureCalibration out;
  out.check = CheckCaptureCalibration(active, active_error, rig, now, options);
  if (out.check.refused()) return out;
  if (out.check.source == CalibrationSource::kSimulatedExact) {
    if (!simulated_exact) ThrowUsage("a simulated rig needs its exact calibration to fall back on");
    out.calibration = *simulated_exact;
    if (out.calibration.meta.source.empty()) out.calibration.meta.source = "simulated rig (exact)";
    return out;
  }
  out.calibration = *active;
  out.path = (std::filesystem::path(calibrations_dir) / (active->meta.id + ".yaml")).string();
  if (!rig.image_size.empty() && rig.image_size != active->image_size) {
    out.calibration = active->ForImageSize(rig.image_size);
  }
  return out;
}

}  // namespace fabricqa
