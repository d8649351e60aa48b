#include "core/grade/model_registry.h"

#include <algorithm>
#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/clock.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/common/log.h"
#include "core/common/paths.h"

namespace fabricqa {
namespace fs = std::filesystem;

namespace {
constexpr const char* kRegistryFormat = "fabricqa model registry";
constexpr int kRegistryFormatVersion = 1;

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string Absolute(const std::string& path) {
  std::error_code ec;
  const fs::path a = fs::absolute(path, ec);
  return (ec ? fs::path(path) : a).lexically_normal().string();
}

bool SamePath(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  return Absolute(a) == Absolute(b);
}
}  // namespace

const std::vector<ModelScaleInfo>& KnownModelScales() {
  static const std::vector<ModelScaleInfo> scales = [] {
    std::vector<ModelScaleInfo> s;
    s.push_back({"tm124", "smoothness", "AATCC TM124 smoothness", "smoothness_tm124",
                 "models/smoothness_tm124.json"});
    s.push_back({"astm", "pilling", "ASTM D3512 / D4970 / ISO 12945 pilling", "pilling_astm", ""});
    s.push_back({"fuzz", "fuzzing", "Cotton Inc. fuzzing", "fuzzing_cotton", ""});
    return s;
  }();
  return scales;
}

const ModelScaleInfo& GetModelScaleInfo(const std::string& key) {
  std::string known;
  for (const auto& s : KnownModelScales()) {
    if (s.key == key) return s;
    known += (known.empty() ? "" : ", ") + s.key;
  }
  ThrowUsage("unknown grade model scale '" + key + "' (known: " + known + ")");
}

std::string DefaultUserModelsDir() { return (fs::path(UserDataDir()) / "models").string(); }
std::string DefaultShippedModelsDir() { return (fs::path(ResourcesDir()) / "models").string(); }

int ModelFileVersion(const ModelScaleInfo& scale, const std::string& file_name) {
  const std::string head = scale.file_prefix + "_v";
  const std::string tail = ".json";
  if (file_name.size() <= head.size() + tail.size() || file_name.compare(0, head.size(), head) != 0 ||
      file_name.compare(file_name.size() - tail.size(), tail.size(), tail) != 0) {
    return 0;
  }
  const std::string digits = file_name.substr(head.size(), file_name.size() - head.size() - tail.size());
  if (digits.empty() || digits.size() > 6 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return 0;
  return std::stoi(digits);
}

std::string ModelFileName(const ModelScaleInfo& scale, int version) {
  return scale.file_prefix + "_v" + std::to_string(version) + ".json";
}

ModelRegistry::ModelRegistry() : ModelRegistry(DefaultUserModelsDir(), DefaultShippedModelsDir()) {}

ModelRegistry::ModelRegistry(std::string user_models_dir, std::string shipped_models_dir)
    : user_dir_(std::move(user_models_dir)), shipped_dir_(std::move(shipped_models_dir)) {}

std::string ModelRegistry::registry_path() const { return (fs::path(user_dir_) / "registry.json").string(); }

std::string ModelRegistry::RegisteredPath(const std::string& scale) const {
  const fs::path file = registry_path();
  if (!Exists(file)) return {};
  const Json j = Json::ReadFile(file.string());
  const Json* format = j.Find("format");
  if (!format || !format->is_string() || format->AsString() != kRegistryFormat) {
    ThrowBadInput("'" + file.string() + "' is not a FabricQA model registry; move it away to use the shipped models");
  }
  const Json* active = j.Find("active");
  if (!active || !active->is_object()) return {};
  const Json* entry = active->Find(scale);
  if (!entry || !entry->is_object()) return {};
  const Json* path = entry->Find("path");
  return path && path->is_string() ? path->AsString() : std::string();
}

void ModelRegistry::WriteRegisteredPath(const std::string& scale, const std::string& path) {
  std::error_code ec;
  fs::create_directories(user_dir_, ec);
  if (ec) ThrowBadInput("cannot create the models folder '" + user_dir_ + "': " + ec.message());
  Json j = Json::MakeObject();
  if (Exists(registry_path())) j = Json::ReadFile(registry_path());
  j["format"] = kRegistryFormat;
  j["format_version"] = kRegistryFormatVersion;
  Json& entry = j["active"][scale];
  entry = Json::MakeObject();
  entry["path"] = path;
  entry["since_utc"] = UtcNowIso8601();
  // Which model graded when: the audit trail survives re-activations.
  Json record = Json::MakeObject();
  record["scale"] = scale;
  record["path"] = path;
  record["when_utc"] = UtcNowIso8601();
  if (!j["history"].is_array()) j["history"] = Json::MakeArray();
  j["history"].PushBack(record);
  WriteFileAtomically(registry_path(), j.Dump(2) + "\n");
}

std::vector<InstalledModel> ModelRegistry::Installed(const std::string& scale) const {
  const ModelScaleInfo& info = GetModelScaleInfo(scale);
  std::vector<InstalledModel> out;
  for (const auto& [dir, shipped] : {std::pair{shipped_dir_, true}, std::pair{user_dir_, false}}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const int version = ModelFileVersion(info, e.path().filename().string());
      if (version <= 0 || !e.is_regular_file()) continue;
      out.push_back({scale, Absolute(e.path().string()), version, shipped, false});
    }
  }
  std::string active;
  try {
    active = ActivePath(scale);
  } catch (const Error&) {
  }
  // A registered or legacy file outside the versioned naming is listed too.
  if (!active.empty() && std::none_of(out.begin(), out.end(), [&](const auto& m) { return SamePath(m.path, active); })) {
    out.push_back({scale, Absolute(active), 0, false, false});
  }
  for (auto& m : out) m.active = SamePath(m.path, active);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.version != b.version ? a.version < b.version : a.shipped > b.shipped;
  });
  return out;
}

std::string ModelRegistry::ActivePath(const std::string& scale) const {
  const ModelScaleInfo& info = GetModelScaleInfo(scale);
  const std::string registered = RegisteredPath(scale);
  if (!registered.empty()) {
    if (Exists(registered)) return registered;
    FQA_LOG_WARNING << "the active " << info.title << " model '" << registered
                 << "' is gone; grading with the newest shipped one";
  } else if (!info.legacy_config_file.empty()) {
    const fs::path legacy = fs::path(UserConfigDir()) / info.legacy_config_file;
    if (Exists(legacy)) return legacy.string();
  }
  int best = 0;
  std::string best_path;
  std::error_code ec;
  if (fs::is_directory(shipped_dir_, ec)) {
    for (const auto& e : fs::directory_iterator(shipped_dir_, ec)) {
      const int v = ModelFileVersion(info, e.path().filename().string());
      if (v > best && e.is_regular_file()) {
        best = v;
        best_path = e.path().string();
      }
    }
  }
  if (best_path.empty()) {
    ThrowBadInput("no " + info.title + " grade model: neither '" + registry_path() + "' names one nor is there a " +
                  info.file_prefix + "_v<N>.json in '" + shipped_dir_ + "'");
  }
  return best_path;
}

int ModelRegistry::NextVersion(const std::string& scale) const {
  int highest = 0;
  for (const auto& m : Installed(scale)) highest = std::max(highest, m.version);
  return highest + 1;
}

InstalledModel ModelRegistry::Install(const std::string& scale, int version, const std::string& bytes,
                                      const std::function<void(const std::string&)>& validate) {
  const ModelScaleInfo& info = GetModelScaleInfo(scale);
  if (version <= 0) ThrowUsage("model versions start at 1, got " + std::to_string(version));
  for (const auto& m : Installed(scale)) {
    if (m.version == version) {
      ThrowBadInput(info.title + " model version " + std::to_string(version) + " exists already ('" + m.path +
                    "'); models are never overwritten, use version " + std::to_string(NextVersion(scale)));
    }
  }
  std::error_code ec;
  fs::create_directories(user_dir_, ec);
  if (ec) ThrowBadInput("cannot create the models folder '" + user_dir_ + "': " + ec.message());
  const std::string path = Absolute((fs::path(user_dir_) / ModelFileName(info, version)).string());
  WriteFileAtomically(path, bytes);
  try {
    if (validate) validate(path);
    WriteRegisteredPath(scale, path);
  } catch (...) {
    fs::remove(path, ec);
    throw;
  }
  return {scale, path, version, false, true};
}

std::string ModelRegistry::Activate(const std::string& scale, const std::string& path,
                                    const std::function<void(const std::string&)>& validate) {
  const ModelScaleInfo& info = GetModelScaleInfo(scale);
  if (!Exists(path)) ThrowBadInput("cannot activate " + info.title + " model '" + path + "': no such file");
  if (validate) validate(path);
  std::string previous;
  try {
    previous = ActivePath(scale);
  } catch (const Error&) {
  }
  WriteRegisteredPath(scale, Absolute(path));
  return previous;
}

InstalledModel ModelRegistry::Adopt(const std::string& scale, const std::string& path,
                                    const std::function<void(const std::string&)>& validate) {
  for (InstalledModel m : Installed(scale)) {
    if (m.version > 0 && SamePath(m.path, path)) {
      Activate(scale, m.path, validate);
      m.active = true;
      return m;
    }
  }
  if (!Exists(path)) ThrowBadInput("cannot activate '" + path + "': no such file");
  if (validate) validate(path);
  return Install(scale, NextVersion(scale), ReadFileBytes(path), validate);
}

}  // namespace fabricqa
