#pragma once
// The libgphoto2 calls FabricQA makes, one virtual method each (or one small group that only
// makes sense together), returning libgphoto2's own result codes. Everything above this line --
// threads, retries, reconnection, messages -- is tested against a scripted fake that replays
// results and injects errors; LibGphotoApi (lib_gphoto_api.h) is the real thing.
//
// Threading contract (libgphoto2's): a GphotoSession is used by one thread at a time (the camera's
// worker); Autodetect and OpenCamera use the driver and port lists, which implementations load
// once and guard themselves, so they may be called from any thread.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fabricqa {

// libgphoto2 result codes the camera layer reacts to (gphoto2-port-result.h, gphoto2-result.h).
namespace gp_result {
inline constexpr int kOk = 0;
inline constexpr int kError = -1;
inline constexpr int kNotSupported = -6;
inline constexpr int kIo = -7;
inline constexpr int kTimeout = -10;
inline constexpr int kIoRead = -34;
inline constexpr int kIoWrite = -35;
inline constexpr int kIoUsbFind = -52;
inline constexpr int kIoUsbClaim = -53;
inline constexpr int kIoLock = -60;
inline constexpr int kModelNotFound = -105;
inline constexpr int kFileNotFound = -108;
inline constexpr int kCameraBusy = -110;
inline constexpr int kNoSpace = -115;
}  // namespace gp_result

struct GphotoDetectedCamera {
  std::string model;
  std::string port;
};

// A camera's driver-level capabilities (CameraAbilities.operations).
struct GphotoAbilities {
  bool can_capture_image = false;
  bool can_capture_preview = false;
  bool can_configure = false;
};

// One configuration widget (a leaf of gp_camera_get_config's tree).
struct GphotoWidget {
  enum class Type { kText, kRange, kToggle, kRadio, kMenu, kDate, kButton, kOther };
  std::string name;
  std::string label;
  Type type = Type::kText;
  std::string value;  // as text: choice text, number, "0"/"1"
  std::vector<std::string> choices;
  float min = 0, max = 0, step = 0;
  bool read_only = false;
};

struct GphotoFile {
  std::string bytes;
  std::string mime_type;
  std::int64_t mtime = 0;  // seconds since the epoch as the camera reports it; 0 if unknown
};

// An open camera: the Camera* and its GPContext* in the real implementation.
class GphotoSession {
 public:
  virtual ~GphotoSession() = default;
};

class GphotoApi {
 public:
  virtual ~GphotoApi() = default;

  // gp_abilities_list_detect over the once-loaded driver and port lists.
  virtual int Autodetect(std::vector<GphotoDetectedCamera>* cameras) = 0;
  // gp_camera_new + set abilities (by model) + set port info (by path) + gp_camera_init.
  virtual int OpenCamera(const std::string& model, const std::string& port,
                         std::unique_ptr<GphotoSession>* session) = 0;
  // gp_camera_get_abilities.
  virtual int GetAbilities(GphotoSession& session, GphotoAbilities* abilities) = 0;
  // gp_camera_get_summary.
  virtual int GetSummary(GphotoSession& session, std::string* text) = 0;
  // gp_camera_capture_preview: one live-view frame (usually JPEG).
  virtual int CapturePreview(GphotoSession& session, GphotoFile* frame) = 0;
  // gp_camera_capture(GP_CAPTURE_IMAGE): where the camera stored the image.
  virtual int Capture(GphotoSession& session, std::string* folder, std::string* name) = 0;
  // gp_camera_file_get(GP_FILE_TYPE_NORMAL) (+ gp_camera_file_get_info for the time).
  virtual int FileGet(GphotoSession& session, const std::string& folder, const std::string& name,
                      GphotoFile* file) = 0;
  // gp_camera_file_delete.
  virtual int FileDelete(GphotoSession& session, const std::string& folder,
                         const std::string& name) = 0;
  // gp_camera_folder_list_files.
  virtual int ListFiles(GphotoSession& session, const std::string& folder,
                        std::vector<std::string>* names) = 0;
  // gp_camera_get_config, flattened to its leaves.
  virtual int GetConfig(GphotoSession& session, std::vector<GphotoWidget>* widgets) = 0;
  // gp_camera_get_single_config.
  virtual int GetSingleConfig(GphotoSession& session, const std::string& name,
                              GphotoWidget* widget) = 0;
  // gp_camera_get_single_config + gp_widget_set_value + gp_camera_set_single_config.
  virtual int SetSingleConfig(GphotoSession& session, const std::string& name,
                              const std::string& value) = 0;
  // gp_camera_exit; the session is released (gp_camera_unref) when its pointer is destroyed.
  virtual int ExitCamera(GphotoSession& session) = 0;
  // gp_result_as_string.
  virtual std::string ResultText(int result) = 0;
};

}  // namespace fabricqa
