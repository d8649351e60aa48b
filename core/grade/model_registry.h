#pragma once
// Which grade model file is active for each grade scale. The shipped models live in
// resources/models; models the lab fits or trains are written as new versioned files
// (<prefix>_v<N>.json) into the user's data folder, never over an older one, so any earlier model
// can be made active again. The choice is one small JSON file next to them (registry.json); a
// scale without a (valid) entry uses the newest shipped file.
//
// The registry only knows files, not formats: callers validate a file (load it) before they
// activate it, or hand Install a validator, so a bad file never becomes the active one.
#include <functional>
#include <string>
#include <vector>

namespace fabricqa {

struct ModelScaleInfo {
  std::string key;          // "tm124", "astm", "fuzz": what --scale and the registry file use
  std::string kind;         // the results store's models.kind: "smoothness", "pilling", "fuzzing"
  std::string title;        // "AATCC TM124 smoothness"
  std::string file_prefix;  // versioned files are <file_prefix>_v<N>.json
  // A file an older FabricQA activated outside the registry (fabricqa-cli wrinkle-model
  // --activate wrote UserConfigDir()/models/smoothness_tm124.json), relative to UserConfigDir();
  // used when the registry has no entry and the file exists. Empty: none.
  std::string legacy_config_file;
};

// Every scale the registry knows, in display order.
const std::vector<ModelScaleInfo>& KnownModelScales();
// Throws Error(kUsage) listing the known keys.
const ModelScaleInfo& GetModelScaleInfo(const std::string& key);

struct InstalledModel {
  std::string scale;
  std::string path;
  int version = 0;       // N of <prefix>_v<N>.json; 0 for a file that does not follow the pattern
  bool shipped = false;  // in resources/models (read-only), else in the user's models folder
  bool active = false;
};

// UserDataDir()/models and ResourcesDir()/models.
std::string DefaultUserModelsDir();
std::string DefaultShippedModelsDir();

class ModelRegistry {
 public:
  ModelRegistry();  // the default folders
  ModelRegistry(std::string user_models_dir, std::string shipped_models_dir);

  const std::string& user_models_dir() const { return user_dir_; }
  const std::string& shipped_models_dir() const { return shipped_dir_; }
  std::string registry_path() const;  // user_models_dir()/registry.json

  // The file new grades use: the registered one if it still exists, else the legacy activated
  // file, else the newest shipped one. Throws Error(kBadInput) when the scale has no model at
  // all (naming the folders looked in), and for a registry file that is not valid JSON.
  std::string ActivePath(const std::string& scale) const;
  // Shipped and user files of the scale, lowest version first; the active one is marked.
  std::vector<InstalledModel> Installed(const std::string& scale) const;
  // One more than the highest version among shipped and user files (so v2 follows the shipped v1).
  int NextVersion(const std::string& scale) const;

  // Writes `bytes` atomically as a new versioned file in the user folder, calls `validate` on it
  // (which throws if the file is unusable; the file is then removed and nothing changes), and
  // makes it active. Returns the installed model.
  InstalledModel Install(const std::string& scale, int version, const std::string& bytes,
                         const std::function<void(const std::string& path)>& validate = {});
  // Makes an existing file (an earlier version, a shipped one) the active one. The file must
  // exist; `validate` as for Install. Returns the previously active path.
  std::string Activate(const std::string& scale, const std::string& path,
                       const std::function<void(const std::string& path)>& validate = {});
  // Activates a model file from anywhere: an installed one (shipped or user) directly, any other
  // file as a copy installed under the next version, so the active model cannot vanish with a
  // scratch file. Returns the now active model.
  InstalledModel Adopt(const std::string& scale, const std::string& path,
                       const std::function<void(const std::string& path)>& validate = {});

 private:
  std::string RegisteredPath(const std::string& scale) const;  // "" when none
  void WriteRegisteredPath(const std::string& scale, const std::string& path);

  std::string user_dir_;
  std::string shipped_dir_;
};

// <file_prefix>_v<N>.json -> N; 0 when the name does not follow the pattern.
int ModelFileVersion(const ModelScaleInfo& scale, const std::string& file_name);
std::string ModelFileName(const ModelScaleInfo& scale, int version);

}  // namespace fabricqa
