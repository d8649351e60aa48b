#pragma once
// Enumerates tethered cameras through libgphoto2 and creates GphotoCamera devices that share one
// GphotoApi (so the driver list is loaded once) and one set of port claims.
#include <memory>
#include <string>
#include <vector>

#include "core/camera/camera_device.h"
#include "core/camera/gphoto_api.h"
#include "core/camera/gphoto_camera.h"

namespace fabricqa {

// A detected camera after a brief open to read its serial number.
struct ProbedCamera {
  CameraIdentity identity;
  bool can_preview = false;
  std::string error;  // why it could not be opened (claimed by gvfs, ...); empty if it could
};

class GphotoBackend : public CameraBackend {
 public:
  explicit GphotoBackend(std::shared_ptr<GphotoApi> api, GphotoCameraOptions options = {});
  // The real libgphoto2.
  GphotoBackend();

  std::string Name() const override { return "gphoto2"; }
  // Model and port of every camera libgphoto2 detects (no serials: that needs opening them).
  // Throws Error(kDevice) if detection itself fails.
  std::vector<DetectedDevice> Enumerate() override;
  std::shared_ptr<CameraDevice> Create(const DetectedDevice& device) override;
  std::shared_ptr<GphotoCamera> CreateCamera(const GphotoDetectedCamera& where,
                                             const std::string& expected_serial = {});
  // Enumerate, then open and close each camera to learn its serial. Cameras that cannot be opened
  // are listed with the reason.
  std::vector<ProbedCamera> Probe();
  // Enumerate and return `count` unopened devices, or throw Error(kDevice) saying what was found
  // and what to check.
  std::vector<std::shared_ptr<CameraDevice>> RequireCameras(std::size_t count);

  static std::string NoCameraMessage();

 private:
  std::shared_ptr<GphotoApi> api_;
  GphotoCameraOptions options_;
  std::shared_ptr<GphotoPortClaims> claims_ = std::make_shared<GphotoPortClaims>();
};

}  // namespace fabricqa
