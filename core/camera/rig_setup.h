#pragma once
// From a device choice on the command line or in the GUI to the two devices of a rig, and the
// JSON views of detection and capture results that the CLI prints and the GUI logs.
#include <memory>
#include <string>
#include <utility>

#include "core/camera/camera_device.h"
#include "core/camera/stereo_rig.h"
#include "core/common/json.h"

namespace fabricqa {

// "gphoto2": the first two cameras libgphoto2 detects; "folder:PATH": a folder replay.
// Throws Error(kUsage) for an unknown choice, Error(kDevice / kBadInput) with what was found.
std::pair<std::shared_ptr<CameraDevice>, std::shared_ptr<CameraDevice>> CreateRigDevices(
    const std::string& device_choice);

// Every tethered camera libgphoto2 detects, opened briefly for its serial:
// {"backend": "gphoto2", "count": N, "devices": [{model, port, serial, live_view, error}], "hint"}.
Json DetectedCamerasJson();

Json PairCaptureJson(const PairCaptureResult& result);

}  // namespace fabricqa
