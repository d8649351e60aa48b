#include "core/camera/gphoto_backend.h"

#include "core/camera/gphoto_errors.h"
#include "core/camera/lib_gphoto_api.h"
#include "core/common/error.h"

namespace fabricqa {

GphotoBackend::GphotoBackend(std::shared_ptr<GphotoApi> api, GphotoCameraOptions options)
    : api_(std::move(api)), options_(options) {
  options_.Check();
}

GphotoBackend::GphotoBackend() : GphotoBackend(SharedLibGphotoApi()) {}

std::string GphotoBackend::NoCameraMessage() {
  return "no camera detected by libgphoto2: check that each camera is switched on, connected by "
         "USB (not only charging), set to PTP / 'PC connection' mode and not asleep; if the "
         "desktop opened it as a drive, " + GvfsClaimHint();
}

std::vector<DetectedDevice> GphotoBackend::Enumerate() {
  std::vector<GphotoDetectedCamera> found;
  const int r = api_->Autodetect(&found);
  if (r < gp_result::kOk) {
    ThrowDevice(DescribeGphotoFailure(r, api_->ResultText(r), "camera detection", "libgphoto2"));
  }
  std::vector<DetectedDevice> devices;
  for (const auto& camera : found) {
    DetectedDevice device;
    device.identity.backend = Name();
    device.identity.model = camera.model;
    device.identity.port = camera.port;
    devices.push_back(device);
  }
  return devices;
}

std::shared_ptr<GphotoCamera> GphotoBackend::CreateCamera(const GphotoDetectedCamera& where,
                                                          const std::string& expected_serial) {
  return std::make_shared<GphotoCamera>(api_, where, options_, claims_, expected_serial);
}

std::shared_ptr<CameraDevice> GphotoBackend::Create(const DetectedDevice& device) {
  if (device.identity.backend != Name()) {
    throw Error(ErrorKind::kInternal, "the gphoto2 backend cannot create a '" +
                                          device.identity.backend + "' device");
  }
  return CreateCamera({device.identity.model, device.identity.port}, device.identity.serial);
}

std::vector<ProbedCamera> GphotoBackend::Probe() {
  std::vector<ProbedCamera> probed;
  for (const auto& device : Enumerate()) {
    ProbedCamera entry;
    entry.identity = device.identity;
    try {
      auto camera = CreateCamera({device.identity.model, device.identity.port});
      camera->Open();
      entry.identity = camera->Identity();
      entry.can_preview = camera->SupportsLiveView();
      camera->Close();
    } catch (const Error& e) {
      entry.error = e.what();
    }
    probed.push_back(entry);
  }
  return probed;
}

std::vector<std::shared_ptr<CameraDevice>> GphotoBackend::RequireCameras(std::size_t count) {
  const auto devices = Enumerate();
  if (devices.empty()) ThrowDevice(NoCameraMessage());
  if (devices.size() < count) {
    std::string list;
    for (const auto& d : devices) list += (list.empty() ? "" : "; ") + d.identity.Describe();
    ThrowDevice("the stereo rig needs " + std::to_string(count) + " cameras but libgphoto2 found " +
                std::to_string(devices.size()) + " (" + list + "); connect and switch on the other");
  }
  std::vector<std::shared_ptr<CameraDevice>> cameras;
  for (std::size_t i = 0; i < count; ++i) cameras.push_back(Create(devices[i]));
  return cameras;
}

}  // namespace fabricqa
