#include "core/camera/lib_gphoto_api.h"

#include <gphoto2/gphoto2.h>

#include <cstring>

namespace fabricqa {
namespace {

class LibSession : public GphotoSession {
 public:
  LibSession() : context(gp_context_new()) {}
  ~LibSession() override {
    // gp_camera_free, not unref: after a failed gp_camera_init libgphoto2 still counts the
    // camera as in use, and unref would then never free it. This session owns the only reference.
    if (camera) gp_camera_free(camera);
    if (context) gp_context_unref(context);
  }
  Camera* camera = nullptr;
  GPContext* context = nullptr;
};

LibSession& Lib(GphotoSession& session) { return static_cast<LibSession&>(session); }

// Owns a CameraFile and frees it on every path.
struct FileHolder {
  CameraFile* file = nullptr;
  FileHolder() { gp_file_new(&file); }
  ~FileHolder() {
    if (file) gp_file_unref(file);
  }
};

int FileContents(CameraFile* file, GphotoFile* out) {
  const char* data = nullptr;
  unsigned long size = 0;
  int r = gp_file_get_data_and_size(file, &data, &size);
  if (r < GP_OK) return r;
  out->bytes.assign(data ? data : "", data ? size : 0);
  const char* mime = nullptr;
  if (gp_file_get_mime_type(file, &mime) >= GP_OK && mime) out->mime_type = mime;
  time_t mtime = 0;
  if (gp_file_get_mtime(file, &mtime) >= GP_OK) out->mtime = static_cast<std::int64_t>(mtime);
  return GP_OK;
}

GphotoWidget::Type WidgetType(CameraWidgetType type) {
  switch (type) {
    case GP_WIDGET_TEXT: return GphotoWidget::Type::kText;
    case GP_WIDGET_RANGE: return GphotoWidget::Type::kRange;
    case GP_WIDGET_TOGGLE: return GphotoWidget::Type::kToggle;
    case GP_WIDGET_RADIO: return GphotoWidget::Type::kRadio;
    case GP_WIDGET_MENU: return GphotoWidget::Type::kMenu;
    case GP_WIDGET_DATE: return GphotoWidget::Type::kDate;
    case GP_WIDGET_BUTTON: return GphotoWidget::Type::kButton;
    default: return GphotoWidget::Type::kOther;
  }
}

void DescribeWidget(CameraWidget* widget, GphotoWidget* out) {
  const char* text = nullptr;
  if (gp_widget_get_name(widget, &text) >= GP_OK && text) out->name = text;
  if (gp_widget_get_label(widget, &text) >= GP_OK && text) out->label = text;
  int readonly = 0;
  gp_widget_get_readonly(widget, &readonly);
  out->read_only = readonly != 0;
  CameraWidgetType type;
  gp_widget_get_type(widget, &type);
  out->type = WidgetType(type);
  switch (type) {
    case GP_WIDGET_TEXT: {
      char* value = nullptr;
      if (gp_widget_get_value(widget, &value) >= GP_OK && value) out->value = value;
      break;
    }
    case GP_WIDGET_RADIO:
    case GP_WIDGET_MENU: {
      char* value = nullptr;
      if (gp_widget_get_value(widget, &value) >= GP_OK && value) out->value = value;
      const int n = gp_widget_count_choices(widget);
      for (int i = 0; i < n; ++i) {
        const char* choice = nullptr;
        if (gp_widget_get_choice(widget, i, &choice) >= GP_OK && choice) out->choices.push_back(choice);
      }
      break;
    }
    case GP_WIDGET_RANGE: {
      float value = 0;
      gp_widget_get_value(widget, &value);
      gp_widget_get_range(widget, &out->min, &out->max, &out->step);
      out->value = std::to_string(value);
      break;
    }
    case GP_WIDGET_TOGGLE: {
      int value = 0;
      gp_widget_get_value(widget, &value);
      out->value = value ? "1" : "0";
      break;
    }
    case GP_WIDGET_DATE: {
      int value = 0;
      gp_widget_get_value(widget, &value);
      out->value = std::to_string(value);
      break;
    }
    default:
      break;
  }
}

void CollectLeaves(CameraWidget* widget, std::vector<GphotoWidget>* out) {
  const int n = gp_widget_count_children(widget);
  if (n <= 0) {
    CameraWidgetType type;
    gp_widget_get_type(widget, &type);
    if (type == GP_WIDGET_WINDOW || type == GP_WIDGET_SECTION) return;
    GphotoWidget leaf;
    DescribeWidget(widget, &leaf);
    out->push_back(std::move(leaf));
    return;
  }
  for (int i = 0; i < n; ++i) {
    CameraWidget* child = nullptr;
    if (gp_widget_get_child(widget, i, &child) >= GP_OK && child) CollectLeaves(child, out);
  }
}

}  // namespace

struct LibGphotoApi::Lists {
  CameraAbilitiesList* abilities = nullptr;
  GPPortInfoList* ports = nullptr;
  GPContext* context = nullptr;
  ~Lists() {
    if (abilities) gp_abilities_list_free(abilities);
    if (ports) gp_port_info_list_free(ports);
    if (context) gp_context_unref(context);
  }
};

LibGphotoApi::LibGphotoApi() = default;
LibGphotoApi::~LibGphotoApi() = default;

int LibGphotoApi::LoadListsLocked() {
  if (lists_) return GP_OK;
  auto lists = std::make_unique<Lists>();
  lists->context = gp_context_new();
  int r = gp_abilities_list_new(&lists->abilities);
  if (r >= GP_OK) r = gp_abilities_list_load(lists->abilities, lists->context);
  if (r >= GP_OK) r = gp_port_info_list_new(&lists->ports);
  if (r >= GP_OK) r = gp_port_info_list_load(lists->ports);
  if (r < GP_OK) return r;
  lists_ = std::move(lists);
  return GP_OK;
}

int LibGphotoApi::Autodetect(std::vector<GphotoDetectedCamera>* cameras) {
  cameras->clear();
  std::lock_guard<std::mutex> lock(lists_mutex_);
  int r = LoadListsLocked();
  if (r < GP_OK) return r;
  // The port list is reloaded for detection: USB devices come and go, and a stale list would
  // miss a camera that was plugged in after start-up.
  GPPortInfoList* fresh = nullptr;
  r = gp_port_info_list_new(&fresh);
  if (r >= GP_OK) r = gp_port_info_list_load(fresh);
  if (r < GP_OK) {
    if (fresh) gp_port_info_list_free(fresh);
    return r;
  }
  gp_port_info_list_free(lists_->ports);
  lists_->ports = fresh;
  CameraList* list = nullptr;
  r = gp_list_new(&list);
  if (r < GP_OK) return r;
  r = gp_abilities_list_detect(lists_->abilities, lists_->ports, list, lists_->context);
  if (r >= GP_OK) {
    const int n = gp_list_count(list);
    for (int i = 0; i < n; ++i) {
      const char* model = nullptr;
      const char* port = nullptr;
      gp_list_get_name(list, i, &model);
      gp_list_get_value(list, i, &port);
      if (model && port) cameras->push_back({model, port});
    }
  }
  gp_list_free(list);
  return r < GP_OK ? r : GP_OK;
}

int LibGphotoApi::OpenCamera(const std::string& model, const std::string& port,
                             std::unique_ptr<GphotoSession>* session) {
  auto s = std::make_unique<LibSession>();
  int r = gp_camera_new(&s->camera);
  if (r < GP_OK) return r;
  {
    std::lock_guard<std::mutex> lock(lists_mutex_);
    r = LoadListsLocked();
    if (r < GP_OK) return r;
    const int model_index = gp_abilities_list_lookup_model(lists_->abilities, model.c_str());
    if (model_index < GP_OK) return model_index;
    CameraAbilities abilities;
    r = gp_abilities_list_get_abilities(lists_->abilities, model_index, &abilities);
    if (r < GP_OK) return r;
    r = gp_camera_set_abilities(s->camera, abilities);
    if (r < GP_OK) return r;
    const int port_index = gp_port_info_list_lookup_path(lists_->ports, port.c_str());
    if (port_index < GP_OK) return port_index;
    GPPortInfo info;
    r = gp_port_info_list_get_info(lists_->ports, port_index, &info);
    if (r < GP_OK) return r;
    // set_port_info copies what it needs, so the list may change after this.
    r = gp_camera_set_port_info(s->camera, info);
    if (r < GP_OK) return r;
  }
  r = gp_camera_init(s->camera, s->context);
  if (r < GP_OK) return r;
  *session = std::move(s);
  return GP_OK;
}

int LibGphotoApi::GetAbilities(GphotoSession& session, GphotoAbilities* abilities) {
  CameraAbilities a;
  const int r = gp_camera_get_abilities(Lib(session).camera, &a);
  if (r < GP_OK) return r;
  abilities->can_capture_image = (a.operations & GP_OPERATION_CAPTURE_IMAGE) != 0;
  abilities->can_capture_preview = (a.operations & GP_OPERATION_CAPTURE_PREVIEW) != 0;
  abilities->can_configure = (a.operations & GP_OPERATION_CONFIG) != 0;
  return GP_OK;
}

int LibGphotoApi::GetSummary(GphotoSession& session, std::string* text) {
  CameraText summary;
  const int r = gp_camera_get_summary(Lib(session).camera, &summary, Lib(session).context);
  if (r < GP_OK) return r;
  *text = std::string(summary.text, strnlen(summary.text, sizeof(summary.text)));
  return GP_OK;
}

int LibGphotoApi::CapturePreview(GphotoSession& session, GphotoFile* frame) {
  FileHolder holder;
  if (!holder.file) return GP_ERROR_NO_MEMORY;
  const int r = gp_camera_capture_preview(Lib(session).camera, holder.file, Lib(session).context);
  if (r < GP_OK) return r;
  return FileContents(holder.file, frame);
}

int LibGphotoApi::Capture(GphotoSession& session, std::string* folder, std::string* name) {
  CameraFilePath path;
  std::memset(&path, 0, sizeof(path));
  const int r = gp_camera_capture(Lib(session).camera, GP_CAPTURE_IMAGE, &path, Lib(session).context);
  if (r < GP_OK) return r;
  *folder = std::string(path.folder, strnlen(path.folder, sizeof(path.folder)));
  *name = std::string(path.name, strnlen(path.name, sizeof(path.name)));
  return GP_OK;
}

int LibGphotoApi::FileGet(GphotoSession& session, const std::string& folder,
                          const std::string& name, GphotoFile* file) {
  FileHolder holder;
  if (!holder.file) return GP_ERROR_NO_MEMORY;
  int r = gp_camera_file_get(Lib(session).camera, folder.c_str(), name.c_str(), GP_FILE_TYPE_NORMAL,
                             holder.file, Lib(session).context);
  if (r < GP_OK) return r;
  r = FileContents(holder.file, file);
  if (r < GP_OK) return r;
  CameraFileInfo info;
  if (gp_camera_file_get_info(Lib(session).camera, folder.c_str(), name.c_str(), &info,
                              Lib(session).context) >= GP_OK &&
      (info.file.fields & GP_FILE_INFO_MTIME)) {
    file->mtime = static_cast<std::int64_t>(info.file.mtime);
  }
  return GP_OK;
}

int LibGphotoApi::FileDelete(GphotoSession& session, const std::string& folder,
                             const std::string& name) {
  return gp_camera_file_delete(Lib(session).camera, folder.c_str(), name.c_str(),
                               Lib(session).context);
}

int LibGphotoApi::ListFiles(GphotoSession& session, const std::string& folder,
                            std::vector<std::string>* names) {
  names->clear();
  CameraList* list = nullptr;
  int r = gp_list_new(&list);
  if (r < GP_OK) return r;
  r = gp_camera_folder_list_files(Lib(session).camera, folder.c_str(), list, Lib(session).context);
  if (r >= GP_OK) {
    const int n = gp_list_count(list);
    for (int i = 0; i < n; ++i) {
      const char* entry = nullptr;
      if (gp_list_get_name(list, i, &entry) >= GP_OK && entry) names->push_back(entry);
    }
  }
  gp_list_free(list);
  return r < GP_OK ? r : GP_OK;
}

int LibGphotoApi::GetConfig(GphotoSession& session, std::vector<GphotoWidget>* widgets) {
  widgets->clear();
  CameraWidget* root = nullptr;
  const int r = gp_camera_get_config(Lib(session).camera, &root, Lib(session).context);
  if (r < GP_OK) return r;
  CollectLeaves(root, widgets);
  gp_widget_free(root);
  return GP_OK;
}

int LibGphotoApi::GetSingleConfig(GphotoSession& session, const std::string& name,
                                  GphotoWidget* widget) {
  CameraWidget* w = nullptr;
  const int r = gp_camera_get_single_config(Lib(session).camera, name.c_str(), &w,
                                            Lib(session).context);
  if (r < GP_OK) return r;
  *widget = GphotoWidget{};
  DescribeWidget(w, widget);
  gp_widget_free(w);
  return GP_OK;
}

int LibGphotoApi::SetSingleConfig(GphotoSession& session, const std::string& name,
                                  const std::string& value) {
  CameraWidget* w = nullptr;
  int r = gp_camera_get_single_config(Lib(session).camera, name.c_str(), &w, Lib(session).context);
  if (r < GP_OK) return r;
  CameraWidgetType type;
  gp_widget_get_type(w, &type);
  switch (type) {
    case GP_WIDGET_TEXT:
    case GP_WIDGET_RADIO:
    case GP_WIDGET_MENU:
      r = gp_widget_set_value(w, value.c_str());
      break;
    case GP_WIDGET_RANGE: {
      const float v = std::strtof(value.c_str(), nullptr);
      r = gp_widget_set_value(w, &v);
      break;
    }
    case GP_WIDGET_TOGGLE:
    case GP_WIDGET_DATE: {
      const int v = static_cast<int>(std::strtol(value.c_str(), nullptr, 10));
      r = gp_widget_set_value(w, &v);
      break;
    }
    default:
      r = GP_ERROR_NOT_SUPPORTED;
  }
  if (r >= GP_OK) r = gp_camera_set_single_config(Lib(session).camera, name.c_str(), w, Lib(session).context);
  gp_widget_free(w);
  return r < GP_OK ? r : GP_OK;
}

int LibGphotoApi::ExitCamera(GphotoSession& session) {
  return gp_camera_exit(Lib(session).camera, Lib(session).context);
}

std::string LibGphotoApi::ResultText(int result) {
  const char* text = gp_result_as_string(result);
  return text ? text : "unknown error";
}

std::shared_ptr<GphotoApi> SharedLibGphotoApi() {
  static const std::shared_ptr<GphotoApi> api = std::make_shared<LibGphotoApi>();
  return api;
}

}  // namespace fabricqa
