#pragma once
// Versioned calibration records. Every saved calibration is kept as <dir>/<id>.yaml (calib.yaml
// format); <dir>/active names the one in use. Saving writes and re-reads the new record before
// the pointer moves, so a failure at any step leaves the previously active calibration active.
#include <optional>
#include <string>
#include <vector>

#include "core/calib/stereo_calibration.h"

namespace fabricqa {

std::string DefaultCalibrationsDir();  // UserDataDir()/calibrations

// Saves `calibration` (its meta.id must be set: the record's name) and makes it the active one.
// Returns the record's path. Throws Error(kBadInput) when the record cannot be written or read
// back, Error(kMeasurement) when it does not validate; the active record is unchanged then.
std::string SaveAndActivateCalibration(const std::string& dir, const StereoCalibration& calibration);

// The active record's id, or empty when none is set.
std::string ActiveCalibrationId(const std::string& dir);
// The active calibration; nullopt when none is set. Throws Error(kBadInput) when the pointer names
// a record that is missing or unreadable.
std::optional<StereoCalibration> ReadActiveCalibration(const std::string& dir);
// Ids of every stored record, oldest first (ids start with the creation time).
std::vector<std::string> ListCalibrationIds(const std::string& dir);

}  // namespace fabricqa
