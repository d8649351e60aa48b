#pragma once
// A GphotoApi that replays scripted cameras: tests plug and unplug them, script the result codes
// of the next calls (busy twice, then fine) or of every call (claimed by gvfs), and hook any call
// to act at an exact point (pull the cable on the third preview frame). Thread-safe: two camera
// workers call it at once. No hardware, no timing: everything happens on call counts.
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/camera/gphoto_api.h"

namespace fabricqa::testing {

enum class GphotoOp {
  kOpen, kAbilities, kSummary, kPreview, kCapture, kFileGet, kFileDelete, kListFiles, kGetConfig,
  kGetSingleConfig, kSetSingleConfig, kExit,
};

struct ScriptedCamera {
  std::string model = "Canon EOS 550D";
  std::string port = "usb:001,004";
  std::string serial = "1000";
  bool serial_in_widget = true;  // false: only the summary names it
  bool can_preview = true;
  bool can_capture = true;
  std::vector<GphotoWidget> widgets;  // the configuration leaves
  std::string preview_bytes;          // what each CapturePreview returns (a JPEG)
  std::string capture_bytes;          // the file each Capture produces
  std::string capture_extension = ".JPG";
};

// Canon-style widgets (aperture, shutterspeed, iso, whitebalance, imageformat, capturetarget,
// focusmode) or Nikon-style ones (f-number, shutterspeed2, iso, whitebalance, imagequality,
// capturetarget, focusmode2).
std::vector<GphotoWidget> CanonWidgets();
std::vector<GphotoWidget> NikonWidgets();

class ScriptedGphotoApi : public GphotoApi {
 public:
  using Hook = std::function<void(GphotoOp op, const std::string& serial, int call_number)>;

  void AddCamera(ScriptedCamera camera);
  // Pulls the cable: the camera leaves Autodetect and every call on its sessions answers -52.
  void Unplug(const std::string& serial);
  // Plugs it back in, on `port` if given. Sessions opened before the unplug stay dead.
  void Plug(const std::string& serial, const std::string& port = {});
  // The next calls of `op` on that camera answer these codes in order, then normally again.
  void Script(const std::string& serial, GphotoOp op, std::vector<int> results);
  // Every call of `op` on that camera answers `result` (0 clears).
  void FailAlways(const std::string& serial, GphotoOp op, int result);
  // Runs before each call is answered (1-based per camera and op), without the fake's lock.
  void SetHook(Hook hook);

  int Calls(const std::string& serial, GphotoOp op) const;
  int AutodetectCalls() const;
  std::set<std::thread::id> ThreadsUsing(const std::string& serial) const;
  std::vector<std::string> FilesOnCamera(const std::string& serial) const;
  std::string WidgetValue(const std::string& serial, const std::string& name) const;

  int Autodetect(std::vector<GphotoDetectedCamera>* cameras) override;
  int OpenCamera(const std::string& model, const std::string& port,
                 std::unique_ptr<GphotoSession>* session) override;
  int GetAbilities(GphotoSession& session, GphotoAbilities* abilities) override;
  int GetSummary(GphotoSession& session, std::string* text) override;
  int CapturePreview(GphotoSession& session, GphotoFile* frame) override;
  int Capture(GphotoSession& session, std::string* folder, std::string* name) override;
  int FileGet(GphotoSession& session, const std::string& folder, const std::string& name,
              GphotoFile* file) override;
  int FileDelete(GphotoSession& session, const std::string& folder,
                 const std::string& name) override;
  int ListFiles(GphotoSession& session, const std::string& folder,
                std::vector<std::string>* names) override;
  int GetConfig(GphotoSession& session, std::vector<GphotoWidget>* widgets) override;
  int GetSingleConfig(GphotoSession& session, const std::string& name,
                      GphotoWidget* widget) override;
  int SetSingleConfig(GphotoSession& session, const std::string& name,
                      const std::string& value) override;
  int ExitCamera(GphotoSession& session) override;
  std::string ResultText(int result) override;

 private:
  struct State {
    ScriptedCamera spec;
    bool plugged = true;
    int generation = 0;  // bumped by each unplug: older sessions are dead
    std::map<GphotoOp, std::vector<int>> scripted;
    std::map<GphotoOp, int> always;
    std::map<GphotoOp, int> calls;
    std::map<std::string, std::string> files;  // "folder/name" -> bytes
    int next_image = 1;
    std::set<std::thread::id> threads;
  };
  // Counts the call, runs the hook, then returns the scripted / failing / dead-session result
  // (0 = answer normally). `state` is set under the lock the caller then holds.
  int Enter(GphotoSession& session, GphotoOp op, State** state, std::unique_lock<std::mutex>* lock);

  mutable std::mutex mutex_;
  std::map<std::string, State> cameras_;  // by serial
  Hook hook_;
  int autodetect_calls_ = 0;
};

}  // namespace fabricqa::testing
