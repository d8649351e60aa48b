#include "core/camera/camera_device.h"

namespace fabricqa {

std::string CameraIdentity::Describe() const {
  std::string text = model.empty() ? backend + " camera" : model;
  if (is_simulated) text += " (simulated)";
  std::string details;
  if (!serial.empty()) details = "serial " + serial;
  if (!port.empty()) details += (details.empty() ? "" : ", ") + ("port " + port);
  return details.empty() ? text : text + " [" + details + "]";
}

std::string CameraIdentity::Key() const {
  return serial.empty() ? backend + ":" + port : serial;
}

Json CameraIdentityJson(const CameraIdentity& id) {
  Json j = Json::MakeObject();
  j["backend"] = id.backend;
  j["model"] = id.model;
  j["serial"] = id.serial;
  j["port"] = id.port;
  j["simulated"] = id.is_simulated;
  return j;
}

const char* CameraEventKindName(CameraEventKind kind) {
  switch (kind) {
    case CameraEventKind::kDisconnected: return "disconnected";
    case CameraEventKind::kReconnected: return "reconnected";
    case CameraEventKind::kBusy: return "busy";
    case CameraEventKind::kLiveViewStopped: return "live_view_stopped";
  }
  return "unknown";
}

const char* ConnectionStateName(ConnectionState state) {
  switch (state) {
    case ConnectionState::kClosed: return "closed";
    case ConnectionState::kConnected: return "connected";
    case ConnectionState::kDisconnected: return "disconnected";
  }
  return "unknown";
}

}  // namespace fabricqa
