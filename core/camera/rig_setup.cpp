#include "core/camera/rig_setup.h"

#include "core/camera/folder_backend.h"
#include "core/camera/gphoto_backend.h"
#include "core/common/error.h"

namespace fabricqa {

std::pair<std::shared_ptr<CameraDevice>, std::shared_ptr<CameraDevice>> CreateRigDevices(
    const std::string& choice) {
  if (choice == "gphoto2") {
    GphotoBackend backend;
    auto cameras = backend.RequireCameras(2);
    for (auto& camera : cameras) camera->Open();
    return {cameras[0], cameras[1]};
  }
  if (choice.rfind("folder:", 0) == 0) {
    const std::string folder = choice.substr(7);
    if (folder.empty()) ThrowUsage("--device folder:PATH needs the folder's path");
    FolderBackend backend(folder);
    return backend.CreateRig();
  }
  if (choice == "simulated") {
    ThrowUsage("the simulated rig is not part of this build yet; use --device gphoto2 or "
               "--device folder:PATH");
  }
  ThrowUsage("unknown device '" + choice + "'; use gphoto2 or folder:PATH");
}

Json DetectedCamerasJson() {
  GphotoBackend backend;
  Json devices = Json::MakeArray();
  for (const auto& camera : backend.Probe()) {
    Json j = CameraIdentityJson(camera.identity);
    j["live_view"] = camera.can_preview;
    j["error"] = camera.error.empty() ? Json(nullptr) : Json(camera.error);
    devices.PushBack(j);
  }
  Json summary = Json::MakeObject();
  summary["backend"] = "gphoto2";
  summary["count"] = devices.size();
  summary["devices"] = devices;
  if (devices.size() == 0) summary["hint"] = GphotoBackend::NoCameraMessage();
  return summary;
}

namespace {

Json SideJson(const SideCapture& side) {
  Json j = Json::MakeObject();
  j["camera"] = CameraIdentityJson(side.camera);
  j["saved"] = side.saved;
  j["file"] = side.saved ? Json(side.path) : Json(nullptr);
  j["original_name"] = side.original_name;
  j["exif_time"] = side.exif_time;
  j["error"] = side.error.empty() ? Json(nullptr) : Json(side.error);
  return j;
}

}  // namespace

Json PairCaptureJson(const PairCaptureResult& result) {
  Json j = Json::MakeObject();
  j["pair"] = result.pair_name;
  j["complete"] = result.complete;
  j["skew_ms"] = result.complete ? Json(result.skew_ms) : Json(nullptr);
  j["sidecar"] = result.sidecar_path;
  j["left"] = SideJson(result.left);
  j["right"] = SideJson(result.right);
  j["message"] = result.message;
  return j;
}

}  // namespace fabricqa
