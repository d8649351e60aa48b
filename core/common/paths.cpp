#include "core/common/paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "core/common/error.h"
#include "core/common/version.h"

namespace fabricqa {
namespace fs = std::filesystem;
namespace {

std::string XdgDir(const char* variable, const char* fallback_below_home) {
  const char* value = std::getenv(variable);
  if (value && *value) return (fs::path(value) / "fabricqa").string();
  const char* home = std::getenv("HOME");
  const fs::path base = home && *home ? fs::path(home) : fs::temp_directory_path();
  return (base / fallback_below_home / "fabricqa").string();
}

}  // namespace

std::string UserDataDir() { return XdgDir("XDG_DATA_HOME", ".local/share"); }
std::string UserConfigDir() { return XdgDir("XDG_CONFIG_HOME", ".config"); }
std::string UserCacheDir() { return XdgDir("XDG_CACHE_HOME", ".cache"); }
std::string DefaultLogPath() { return (fs::path(UserDataDir()) / "logs" / "fabricqa.log").string(); }
std::string SessionsDir() { return (fs::path(UserDataDir()) / "sessions").string(); }

std::string ExecutableDir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path().string() : self.parent_path().string();
}

std::string ResourcesDir() {
  if (const char* env = std::getenv("FABRICQA_RESOURCES"); env && *env) return env;
  const fs::path exe = ExecutableDir();
  const fs::path candidates[] = {
      exe.parent_path() / "resources",                    // BUILD/bin -> BUILD/resources
      exe.parent_path() / "share" / "fabricqa",           // /usr/bin -> /usr/share/fabricqa
      fs::path(kInstallDataDir),                          // the configured install prefix
      fs::path(kSourceResourcesDir),                      // running from a build of this tree
  };
  std::string looked;
  for (const auto& c : candidates) {
    if (fs::exists(c / "resources.json")) return c.string();
    looked += " " + c.string();
  }
  throw Error(ErrorKind::kInternal,
              "cannot find FabricQA's resources (looked in" + looked +
                  "); set FABRICQA_RESOURCES to the resources folder");
}

}  // namespace fabricqa
