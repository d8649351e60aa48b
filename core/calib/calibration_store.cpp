#include "core/calib/calibration_store.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/paths.h"

namespace fabricqa {
namespace fs = std::filesystem;

namespace {

constexpr const char* kActiveFile = "active";

bool SafeId(const std::string& id) {
  return !id.empty() && id.size() < 200 && id.find('/') == std::string::npos && id.find("..") == std::string::npos;
}

}  // namespace

std::string DefaultCalibrationsDir() { return (fs::path(UserDataDir()) / "calibrations").string(); }

std::string SaveAndActivateCalibration(const std::string& dir, const StereoCalibration& calibration) {
  if (!SafeId(calibration.meta.id)) {
    throw Error(ErrorKind::kBadInput, "the calibration has no usable record id ('" + calibration.meta.id +
                                          "'); it was not saved and the active calibration is unchanged");
  }
  calibration.Validate("the new calibration");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw Error(ErrorKind::kBadInput, "cannot create the calibrations folder " + dir + ": " + ec.message() +
                                          "; the active calibration is unchanged");
  }
  const std::string path = (fs::path(dir) / (calibration.meta.id + ".yaml")).string();
  WriteCalibration(path, calibration);
  // Read back what is on disk: only a record that loads is ever made active.
  const StereoCalibration stored = ReadCalibration(path);
  stored.Validate(path);
  if (stored.image_size != calibration.image_size || cv::norm(stored.T - calibration.T) > 1e-6 * (1 + cv::norm(calibration.T))) {
    throw Error(ErrorKind::kBadInput, path + " does not read back as written; the active calibration is unchanged");
  }
  WriteFileAtomically((fs::path(dir) / kActiveFile).string(), calibration.meta.id + "\n");
  return path;
}

std::string ActiveCalibrationId(const std::string& dir) {
  std::ifstream in(fs::path(dir) / kActiveFile);
  std::string id;
  if (!in || !std::getline(in, id)) return {};
  while (!id.empty() && (id.back() == '\r' || id.back() == ' ')) id.pop_back();
  return SafeId(id) ? id : std::string();
}

std::optional<StereoCalibration> ReadActiveCalibration(const std::string& dir) {
  const std::string id = ActiveCalibrationId(dir);
  if (id.empty()) return std::nullopt;
  return ReadCalibration((fs::path(dir) / (id + ".yaml")).string());
}

std::vector<std::string> ListCalibrationIds(const std::string& dir) {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") ids.push_back(entry.path().stem().string());
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace fabricqa
