#include "tests/core/camera/scripted_gphoto_api.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace fabricqa::testing {
namespace {

class ScriptedSession : public GphotoSession {
 public:
  ScriptedSession(std::string s, int g) : serial(std::move(s)), generation(g) {}
  const std::string serial;
  const int generation;
};

GphotoWidget Choice(std::string name, std::string label, std::string value,
                    std::vector<std::string> choices) {
  GphotoWidget w;
  w.name = std::move(name);
  w.label = std::move(label);
  w.type = GphotoWidget::Type::kRadio;
  w.value = std::move(value);
  w.choices = std::move(choices);
  return w;
}

}  // namespace

std::vector<GphotoWidget> CanonWidgets() {
  return {Choice("aperture", "Aperture", "8", {"5.6", "8", "11", "16"}),
          Choice("shutterspeed", "Shutter Speed", "1/60", {"1/30", "1/60", "1/125"}),
          Choice("iso", "ISO Speed", "100", {"100", "200", "400"}),
          Choice("whitebalance", "WhiteBalance", "Auto", {"Auto", "Daylight", "Tungsten"}),
          Choice("imageformat", "Image Format", "Large Fine JPEG", {"Large Fine JPEG", "RAW"}),
          Choice("capturetarget", "Capture Target", "Internal RAM", {"Internal RAM", "Memory card"}),
          Choice("focusmode", "Focus Mode", "One Shot", {"One Shot", "Manual"})};
}

std::vector<GphotoWidget> NikonWidgets() {
  return {Choice("f-number", "F-Number", "f/8", {"f/5.6", "f/8", "f/11"}),
          Choice("shutterspeed2", "Shutter Speed 2", "1/60", {"1/30", "1/60", "1/125"}),
          Choice("iso", "ISO Speed", "200", {"100", "200", "400"}),
          Choice("whitebalance", "White Balance", "Automatic", {"Automatic", "Daylight"}),
          Choice("imagequality", "Image Quality", "JPEG Fine", {"JPEG Fine", "NEF (Raw)"}),
          Choice("capturetarget", "Capture Target", "Memory card", {"Internal RAM", "Memory card"}),
          Choice("focusmode2", "Focus Mode 2", "AF-S", {"AF-S", "MF"})};
}

void ScriptedGphotoApi::AddCamera(ScriptedCamera camera) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string serial = camera.serial;
  cameras_[serial].spec = std::move(camera);
}

void ScriptedGphotoApi::Unplug(const std::string& serial) {
  std::lock_guard<std::mutex> lock(mutex_);
  State& s = cameras_.at(serial);
  s.plugged = false;
  ++s.generation;
}

void ScriptedGphotoApi::Plug(const std::string& serial, const std::string& port) {
  std::lock_guard<std::mutex> lock(mutex_);
  State& s = cameras_.at(serial);
  s.plugged = true;
  if (!port.empty()) s.spec.port = port;
}

void ScriptedGphotoApi::Script(const std::string& serial, GphotoOp op, std::vector<int> results) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& queue = cameras_.at(serial).scripted[op];
  queue.insert(queue.end(), results.begin(), results.end());
}

void ScriptedGphotoApi::FailAlways(const std::string& serial, GphotoOp op, int result) {
  std::lock_guard<std::mutex> lock(mutex_);
  cameras_.at(serial).always[op] = result;
}

void ScriptedGphotoApi::SetHook(Hook hook) {
  std::lock_guard<std::mutex> lock(mutex_);
  hook_ = std::move(hook);
}

int ScriptedGphotoApi::Calls(const std::string& serial, GphotoOp op) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const State& s = cameras_.at(serial);
  const auto it = s.calls.find(op);
  return it == s.calls.end() ? 0 : it->second;
}

int ScriptedGphotoApi::AutodetectCalls() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return autodetect_calls_;
}

std::set<std::thread::id> ScriptedGphotoApi::ThreadsUsing(const std::string& serial) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cameras_.at(serial).threads;
}

std::vector<std::string> ScriptedGphotoApi::FilesOnCamera(const std::string& serial) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  for (const auto& [name, bytes] : cameras_.at(serial).files) names.push_back(name);
  return names;
}

std::string ScriptedGphotoApi::WidgetValue(const std::string& serial, const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& w : cameras_.at(serial).spec.widgets) {
    if (w.name == name) return w.value;
  }
  return {};
}

int ScriptedGphotoApi::Enter(GphotoSession& session, GphotoOp op, State** state,
                             std::unique_lock<std::mutex>* lock) {
  const auto& scripted_session = static_cast<ScriptedSession&>(session);
  int call = 0;
  Hook hook;
  {
    std::lock_guard<std::mutex> guard(mutex_);
    State& s = cameras_.at(scripted_session.serial);
    call = ++s.calls[op];
    s.threads.insert(std::this_thread::get_id());
    hook = hook_;
  }
  if (hook) hook(op, scripted_session.serial, call);
  *lock = std::unique_lock<std::mutex>(mutex_);
  State& s = cameras_.at(scripted_session.serial);
  *state = &s;
  if (!s.plugged || s.generation != scripted_session.generation) return gp_result::kIoUsbFind;
  if (auto& queue = s.scripted[op]; !queue.empty()) {
    const int r = queue.front();
    queue.erase(queue.begin());
    if (r != gp_result::kOk) return r;
  }
  if (const auto it = s.always.find(op); it != s.always.end() && it->second != gp_result::kOk) {
    return it->second;
  }
  return gp_result::kOk;
}

int ScriptedGphotoApi::Autodetect(std::vector<GphotoDetectedCamera>* cameras) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++autodetect_calls_;
  cameras->clear();
  for (const auto& [serial, s] : cameras_) {
    if (s.plugged) cameras->push_back({s.spec.model, s.spec.port});
  }
  return gp_result::kOk;
}

int ScriptedGphotoApi::OpenCamera(const std::string& model, const std::string& port,
                                  std::unique_ptr<GphotoSession>* session) {
  std::string serial;
  int call = 0;
  Hook hook;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [key, s] : cameras_) {
      if (s.plugged && s.spec.port == port) {
        if (s.spec.model != model) return gp_result::kModelNotFound;
        serial = key;
        call = ++s.calls[GphotoOp::kOpen];
        s.threads.insert(std::this_thread::get_id());
      }
    }
    if (serial.empty()) return gp_result::kIoUsbFind;
    hook = hook_;
  }
  if (hook) hook(GphotoOp::kOpen, serial, call);
  std::lock_guard<std::mutex> lock(mutex_);
  State& s = cameras_.at(serial);
  if (!s.plugged) return gp_result::kIoUsbFind;
  if (auto& queue = s.scripted[GphotoOp::kOpen]; !queue.empty()) {
    const int r = queue.front();
    queue.erase(queue.begin());
    if (r != gp_result::kOk) return r;
  }
  if (const auto it = s.always.find(GphotoOp::kOpen); it != s.always.end() && it->second != 0) {
    return it->second;
  }
  *session = std::make_unique<ScriptedSession>(serial, s.generation);
  return gp_result::kOk;
}

int ScriptedGphotoApi::GetAbilities(GphotoSession& session, GphotoAbilities* abilities) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kAbilities, &s, &lock); r != 0) return r;
  abilities->can_capture_image = s->spec.can_capture;
  abilities->can_capture_preview = s->spec.can_preview;
  abilities->can_configure = true;
  return gp_result::kOk;
}

int ScriptedGphotoApi::GetSummary(GphotoSession& session, std::string* text) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kSummary, &s, &lock); r != 0) return r;
  *text = "Manufacturer: Scripted\nModel: " + s->spec.model + "\n  Version: 1-0\n  Serial Number: " +
          s->spec.serial + "\n";
  return gp_result::kOk;
}

int ScriptedGphotoApi::CapturePreview(GphotoSession& session, GphotoFile* frame) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kPreview, &s, &lock); r != 0) return r;
  if (!s->spec.can_preview) return gp_result::kNotSupported;
  frame->bytes = s->spec.preview_bytes;
  frame->mime_type = "image/jpeg";
  return gp_result::kOk;
}

int ScriptedGphotoApi::Capture(GphotoSession& session, std::string* folder, std::string* name) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kCapture, &s, &lock); r != 0) return r;
  if (!s->spec.can_capture) return gp_result::kNotSupported;
  char file[32];
  std::snprintf(file, sizeof(file), "IMG_%04d", s->next_image++);
  *folder = "/store_00020001/DCIM/100CANON";
  *name = file + s->spec.capture_extension;
  s->files[*folder + "/" + *name] = s->spec.capture_bytes;
  return gp_result::kOk;
}

int ScriptedGphotoApi::FileGet(GphotoSession& session, const std::string& folder,
                               const std::string& name, GphotoFile* file) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kFileGet, &s, &lock); r != 0) return r;
  const auto it = s->files.find(folder + "/" + name);
  if (it == s->files.end()) return gp_result::kFileNotFound;
  file->bytes = it->second;
  file->mime_type = "image/jpeg";
  return gp_result::kOk;
}

int ScriptedGphotoApi::FileDelete(GphotoSession& session, const std::string& folder,
                                  const std::string& name) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kFileDelete, &s, &lock); r != 0) return r;
  return s->files.erase(folder + "/" + name) ? gp_result::kOk : gp_result::kFileNotFound;
}

int ScriptedGphotoApi::ListFiles(GphotoSession& session, const std::string& folder,
                                 std::vector<std::string>* names) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kListFiles, &s, &lock); r != 0) return r;
  names->clear();
  for (const auto& [path, bytes] : s->files) {
    if (path.rfind(folder + "/", 0) == 0) names->push_back(path.substr(folder.size() + 1));
  }
  return gp_result::kOk;
}

int ScriptedGphotoApi::GetConfig(GphotoSession& session, std::vector<GphotoWidget>* widgets) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kGetConfig, &s, &lock); r != 0) return r;
  *widgets = s->spec.widgets;
  return gp_result::kOk;
}

int ScriptedGphotoApi::GetSingleConfig(GphotoSession& session, const std::string& name,
                                       GphotoWidget* widget) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kGetSingleConfig, &s, &lock); r != 0) return r;
  if (name == "serialnumber" && s->spec.serial_in_widget) {
    *widget = GphotoWidget{};
    widget->name = name;
    widget->value = s->spec.serial;
    widget->read_only = true;
    return gp_result::kOk;
  }
  for (const auto& w : s->spec.widgets) {
    if (w.name == name) {
      *widget = w;
      return gp_result::kOk;
    }
  }
  return -2;  // GP_ERROR_BAD_PARAMETERS, what libgphoto2 answers for an unknown widget name
}

int ScriptedGphotoApi::SetSingleConfig(GphotoSession& session, const std::string& name,
                                       const std::string& value) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  if (const int r = Enter(session, GphotoOp::kSetSingleConfig, &s, &lock); r != 0) return r;
  for (auto& w : s->spec.widgets) {
    if (w.name != name) continue;
    if (!w.choices.empty() &&
        std::find(w.choices.begin(), w.choices.end(), value) == w.choices.end()) {
      return -2;
    }
    w.value = value;
    return gp_result::kOk;
  }
  return -2;
}

int ScriptedGphotoApi::ExitCamera(GphotoSession& session) {
  State* s = nullptr;
  std::unique_lock<std::mutex> lock;
  return Enter(session, GphotoOp::kExit, &s, &lock);
}

std::string ScriptedGphotoApi::ResultText(int result) {
  switch (result) {
    case gp_result::kIoUsbClaim: return "Could not claim the USB device";
    case gp_result::kIoUsbFind: return "Could not find the requested device on the USB port";
    case gp_result::kIo: return "I/O problem";
    case gp_result::kCameraBusy: return "I/O in progress";
    case gp_result::kNotSupported: return "Unsupported operation";
    default: return "scripted error " + std::to_string(result);
  }
}

}  // namespace fabricqa::testing

// OpenCV's image codecs initialise GDAL, whose internal mutexes ThreadSanitizer reports as a
// lock-order inversion on the tests' main thread. That is GDAL's business, not the camera
// layer's; everything of ours stays checked. (Defined once here, for the whole test binary.)
extern "C" const char* __tsan_default_suppressions();
extern "C" const char* __tsan_default_suppressions() { return "deadlock:libgdal.so\n"; }

// libgphoto2's usb1 port driver leaks libusb's device list whenever a machine has no USB device
// at all (this build machine): each detection allocates an empty list it never frees. Not ours;
// our own leaks stay reported. libusb is pinned in memory so that those frames keep their names
// after libgphoto2 unloads its port driver.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libusb_get_device_list\nleak:usb1.so\n";
}
namespace {
bool PinLeakingLibraries() {
  dlopen("libusb-1.0.so.0", RTLD_NOW | RTLD_NODELETE);
  std::error_code ec;
  const char* iolibs = std::getenv("IOLIBS");
  const std::filesystem::path root = iolibs ? std::filesystem::path(iolibs).parent_path()
                                            : std::filesystem::path("/usr/lib/x86_64-linux-gnu/libgphoto2_port");
  for (std::filesystem::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename() == "usb1.so") dlopen(it->path().c_str(), RTLD_NOW | RTLD_NODELETE);
  }
  return true;
}
[[maybe_unused]] const bool kPinned = PinLeakingLibraries();
}  // namespace
