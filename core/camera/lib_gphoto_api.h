#pragma once
// GphotoApi over the real libgphoto2. The driver list (CameraAbilitiesList, which loads every
// camlib) is loaded once, on first use. The port list (GPPortInfoList) is loaded with it and
// reloaded by each Autodetect only, because a camera plugged in again gets a new USB address that
// a stale list does not have. Every use of either list is serialised here: libgphoto2 does not
// make them thread-safe. Each session owns its own Camera* and GPContext*.
#include <memory>
#include <mutex>

#include "core/camera/gphoto_api.h"

namespace fabricqa {

class LibGphotoApi : public GphotoApi {
 public:
  LibGphotoApi();
  ~LibGphotoApi() override;
  LibGphotoApi(const LibGphotoApi&) = delete;
  LibGphotoApi& operator=(const LibGphotoApi&) = delete;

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
  struct Lists;
  int LoadListsLocked();

  std::mutex lists_mutex_;
  std::unique_ptr<Lists> lists_;
};

// The process-wide instance, so the lists are loaded once however many backends exist.
std::shared_ptr<GphotoApi> SharedLibGphotoApi();

}  // namespace fabricqa
