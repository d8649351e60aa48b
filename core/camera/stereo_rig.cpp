#include "core/camera/stereo_rig.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <thread>

#include "core/camera/trigger_gate.h"
#include "core/common/atomic_file.h"
#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/common/log.h"

namespace fabricqa {
namespace fs = std::filesystem;
namespace {

std::string Extension(const std::string& original_name) {
  std::string ext = fs::path(original_name).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext.empty() ? ".bin" : ext;
}

struct SideOutcome {
  bool ok = false;
  CapturedImage image;
  std::string error;
};

// One side's capture on its own thread; the party is abandoned if the camera fails before it
// reaches the gate, so the other side still fires.
void CaptureSide(CameraDevice& camera, TriggerGate& gate, SideOutcome* out) {
  TriggerGateParty party(gate);
  try {
    out->image = camera.Capture(&party);
    out->ok = true;
  } catch (const std::exception& e) {
    out->error = e.what();
  }
  party.Abandon();
}

Json SideJson(const SideCapture& side) {
  Json j = Json::MakeObject();
  j["file"] = side.saved ? Json(fs::path(side.path).filename().string()) : Json(nullptr);
  j["camera"] = CameraIdentityJson(side.camera);
  j["original_name"] = side.original_name;
  j["bytes"] = side.bytes;
  j["exif_time"] = side.exif_time.empty() ? Json(nullptr) : Json(side.exif_time);
  j["trigger_time"] = side.trigger_time.empty() ? Json(nullptr) : Json(side.trigger_time);
  j["trigger_offset_ms"] = side.saved ? Json(side.trigger_offset_ms) : Json(nullptr);
  Json settings = Json::MakeObject();
  for (const auto& [name, value] : side.settings) settings[name] = value;
  j["settings"] = settings;
  j["error"] = side.error.empty() ? Json(nullptr) : Json(side.error);
  return j;
}

void CheckWritable(const std::string& dir, const StereoRig::FileWriter& writer) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec)) {
    ThrowBadInput("cannot create the session folder '" + dir + "': " +
                  (ec ? ec.message() : std::string("a file of that name is in the way")) +
                  "; choose another folder. Nothing was captured");
  }
  const std::string probe = (fs::path(dir) / ".fabricqa-write-check").string();
  try {
    writer(probe, "ok");
  } catch (const Error& e) {
    ThrowBadInput("the session folder '" + dir + "' cannot be written (" + e.what() +
                  "); free space or choose another folder. Nothing was captured");
  }
  fs::remove(probe, ec);
}

}  // namespace

std::string NextPairName(const std::string& session_dir) {
  int highest = 0;
  std::error_code ec;
  for (fs::directory_iterator it(session_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind("pair_", 0) != 0) continue;
    int number = 0;
    std::size_t i = 5;
    while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) {
      number = number * 10 + (name[i] - '0');
      ++i;
    }
    if (i > 5) highest = std::max(highest, number);
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "pair_%04d", highest + 1);
  return buffer;
}

StereoRig::StereoRig(std::shared_ptr<CameraDevice> a, std::shared_ptr<CameraDevice> b,
                     std::string assignment_path)
    : assignment_path_(assignment_path.empty() ? DefaultRigAssignmentPath() : std::move(assignment_path)),
      writer_([](const std::string& path, std::string_view bytes) { WriteFileAtomically(path, bytes); }) {
  if (!a || !b) throw Error(ErrorKind::kInternal, "a stereo rig needs two devices");
  for (auto* device : {a.get(), b.get()}) {
    if (device->State() == ConnectionState::kClosed) device->Open();
  }
  const CameraIdentity ia = a->Identity(), ib = b->Identity();
  if (ia.Key() == ib.Key()) {
    ThrowDevice("both cameras identify as '" + ia.Key() + "' (" + ia.Describe() + " and " +
                ib.Describe() + "); left and right cannot be told apart");
  }
  const std::vector<RigAssignment> rigs = ReadRigAssignments(assignment_path_);
  const bool a_left = AssignLeft(rigs, ia.Key(), ib.Key());
  left_ = a_left ? a : b;
  right_ = a_left ? b : a;
  const RigAssignment* stored = FindRigAssignment(rigs, ia.Key(), ib.Key());
  if (!stored || stored->left_key != left_->Identity().Key() ||
      stored->right_key != right_->Identity().Key()) {
    FQA_LOG_INFO << "stereo rig: left = " << left_->Identity().Describe()
                 << ", right = " << right_->Identity().Describe() << " (swap if wrong)";
    Store();
  }
}

void StereoRig::Store() const {
  const CameraIdentity l = left_->Identity(), r = right_->Identity();
  std::vector<RigAssignment> rigs = ReadRigAssignments(assignment_path_);
  RememberRigAssignment(&rigs, {l.Key(), r.Key(), l.model, r.model});
  WriteRigAssignments(assignment_path_, rigs);
}

void StereoRig::Swap() {
  std::swap(left_, right_);
  Store();
}

PairCaptureResult StereoRig::CapturePair(const PairCaptureRequest& request) {
  if (request.session_dir.empty()) ThrowUsage("a pair capture needs a session folder");
  CheckWritable(request.session_dir, writer_);
  PairCaptureResult result;
  result.pair_name = request.pair_name.empty() ? NextPairName(request.session_dir) : request.pair_name;
  const fs::path dir(request.session_dir);
  result.sidecar_path = (dir / (result.pair_name + ".json")).string();
  std::error_code ec;
  if (fs::exists(result.sidecar_path, ec)) {
    ThrowUsage("pair '" + result.pair_name + "' already exists in '" + request.session_dir +
               "'; choose another name");
  }

  SideCapture* sides[2] = {&result.left, &result.right};
  CameraDevice* cameras[2] = {left_.get(), right_.get()};
  for (int i = 0; i < 2; ++i) {
    sides[i]->side = i == 0 ? "left" : "right";
    sides[i]->camera = cameras[i]->Identity();
    // Settings are read before the trigger: reading them can take long and must not add skew.
    try {
      for (const auto& s : cameras[i]->ListSettings()) sides[i]->settings[s.name] = s.value;
    } catch (const std::exception& e) {
      FQA_LOG_WARNING << sides[i]->camera.Describe() << ": settings not recorded: " << e.what();
    }
  }

  TriggerGate gate(2);
  SideOutcome outcome[2];
  {
    std::thread right_thread(CaptureSide, std::ref(*cameras[1]), std::ref(gate), &outcome[1]);
    CaptureSide(*cameras[0], gate, &outcome[0]);
    right_thread.join();
  }
  for (int i = 0; i < 2; ++i) {
    if (!outcome[i].ok) sides[i]->error = outcome[i].error;
    sides[i]->camera = cameras[i]->Identity();  // the port may have changed on a reconnect
  }
  if (!outcome[0].ok && !outcome[1].ok) {
    ThrowDevice("both cameras failed, nothing was saved. Left " + result.left.camera.Describe() +
                ": " + result.left.error + ". Right " + result.right.camera.Describe() + ": " +
                result.right.error);
  }
  result.complete = outcome[0].ok && outcome[1].ok;
  std::chrono::steady_clock::time_point first = std::chrono::steady_clock::time_point::max();
  for (const auto& o : outcome) {
    if (o.ok) first = std::min(first, o.image.trigger_time);
  }
  if (result.complete) {
    result.skew_ms = std::abs(std::chrono::duration<double, std::milli>(
                                  outcome[0].image.trigger_time - outcome[1].image.trigger_time)
                                  .count());
  }

  // Files first, sidecar last: a pair is only reported once all of it is on disk.
  std::vector<std::string> written;
  const auto undo = [&](const std::string& what, const std::string& why) {
    for (const auto& path : written) fs::remove(path, ec);
    ThrowBadInput("could not save " + what + " of pair '" + result.pair_name + "' in '" +
                  request.session_dir + "': " + why + ". Nothing of this pair was kept; free " +
                  "space or choose another folder and capture again");
  };
  // Both images at once: each write ends in an fsync that waits for the disk.
  std::string save_error[2];
  const auto save = [&](int i) {
    if (!outcome[i].ok) return;
    SideCapture& side = *sides[i];
    const CapturedImage& image = outcome[i].image;
    side.original_name = image.original_name;
    side.exif_time = image.exif_time;
    side.bytes = image.bytes.size();
    side.trigger_time = ToIso8601Utc(image.wall_time);
    side.trigger_offset_ms = std::chrono::duration<double, std::milli>(image.trigger_time - first).count();
    side.path = (dir / (result.pair_name + "_" + side.side + Extension(image.original_name))).string();
    try {
      writer_(side.path, image.bytes);
      side.saved = true;
    } catch (const std::exception& e) {
      save_error[i] = e.what();
      if (save_error[i].empty()) save_error[i] = "unknown error";
    }
  };
  {
    std::future<void> right_saved = std::async(std::launch::async, save, 1);
    save(0);
    right_saved.get();
  }
  for (const SideCapture* side : sides) {
    if (side->saved) written.push_back(side->path);
  }
  for (int i = 0; i < 2; ++i) {
    if (!save_error[i].empty()) undo("the " + sides[i]->side + " image", save_error[i]);
  }

  Json sidecar = Json::MakeObject();
  sidecar["format"] = "fabricqa-capture-pair";
  sidecar["version"] = 1;
  sidecar["pair"] = result.pair_name;
  sidecar["complete"] = result.complete;
  sidecar["calibration_id"] = request.calibration_id.empty() ? Json(nullptr) : Json(request.calibration_id);
  sidecar["skew_ms"] = result.complete ? Json(result.skew_ms) : Json(nullptr);
  sidecar["left"] = SideJson(result.left);
  sidecar["right"] = SideJson(result.right);
  try {
    writer_(result.sidecar_path, sidecar.Dump(2) + "\n");
  } catch (const std::exception& e) {
    undo("the sidecar", e.what());
  }

  if (result.complete) {
    result.message = "pair '" + result.pair_name + "' saved in '" + request.session_dir +
                     "' (trigger skew " + std::to_string(result.skew_ms) + " ms)";
  } else {
    const SideCapture& failed = result.left.saved ? result.right : result.left;
    const SideCapture& kept = result.left.saved ? result.left : result.right;
    result.message = "pair '" + result.pair_name + "' is incomplete: the " + failed.side +
                     " camera (" + failed.camera.Describe() + ") failed: " + failed.error +
                     ". The " + kept.side + " image was kept as '" + kept.path + "'";
    FQA_LOG_WARNING << result.message;
  }
  return result;
}

}  // namespace fabricqa
