#include "ui/capture/rig_choice.h"

#include "core/camera/folder_backend.h"
#include "core/common/error.h"

namespace fabricqa::ui {

std::string RigChoice::DeviceName() const {
  switch (kind) {
    case RigKind::kSimulated: return "simulated";
    case RigKind::kTethered: return "gphoto2";
    case RigKind::kFolder: return "folder:" + folder;
  }
  return "simulated";
}

std::optional<RigChoice> RigChoice::FromDeviceName(const std::string& name) {
  if (name == "simulated") return RigChoice{RigKind::kSimulated, {}};
  if (name == "gphoto2") return RigChoice{RigKind::kTethered, {}};
  if (name.rfind("folder:", 0) == 0 && name.size() > 7) return RigChoice{RigKind::kFolder, name.substr(7)};
  return std::nullopt;
}

namespace {

RigOpening OpenTethered(const std::shared_ptr<GphotoApi>& gphoto, const std::string& assignment_path) {
  RigOpening out;
  GphotoBackend backend = gphoto ? GphotoBackend(gphoto) : GphotoBackend();
  try {
    out.cameras = backend.Probe();
  } catch (const Error& e) {
    out.error = e.what();
    return out;
  }
  std::vector<const ProbedCamera*> usable;
  const ProbedCamera* unusable = nullptr;
  for (const ProbedCamera& camera : out.cameras) {
    if (camera.error.empty()) usable.push_back(&camera);
    else if (!unusable) unusable = &camera;
  }
  if (usable.size() < 2) {
    if (unusable) {
      out.outcome = RigOpening::Outcome::kCameraUnusable;
      out.error = unusable->error;
    } else {
      out.outcome = usable.empty() ? RigOpening::Outcome::kNoCamera : RigOpening::Outcome::kOneCamera;
    }
    return out;
  }
  // Reopened by the serials the probe read, so a camera that changes port meanwhile is refused
  // rather than silently taking the other's side.
  try {
    auto a = backend.CreateCamera({usable[0]->identity.model, usable[0]->identity.port}, usable[0]->identity.serial);
    auto b = backend.CreateCamera({usable[1]->identity.model, usable[1]->identity.port}, usable[1]->identity.serial);
    out.rig = std::make_shared<StereoRig>(a, b, assignment_path);
  } catch (const Error& e) {
    out.error = e.what();
    return out;
  }
  out.outcome = RigOpening::Outcome::kOpened;
  return out;
}

RigOpening OpenFolder(const std::string& folder, const std::string& assignment_path) {
  RigOpening out;
  try {
    FolderBackend backend(folder);
    auto [left, right] = backend.CreateRig();
    out.rig = std::make_shared<StereoRig>(left, right, assignment_path);
    out.outcome = RigOpening::Outcome::kOpened;
  } catch (const Error& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace

RigOpening OpenChosenRig(const RigChoice& choice, const std::shared_ptr<GphotoApi>& gphoto,
                         const std::string& assignment_path) {
  switch (choice.kind) {
    case RigKind::kTethered: return OpenTethered(gphoto, assignment_path);
    case RigKind::kFolder: return OpenFolder(choice.folder, assignment_path);
    case RigKind::kSimulated: break;
  }
  throw Error(ErrorKind::kInternal, "OpenChosenRig is not for the simulated rig");
}

}  // namespace fabricqa::ui
