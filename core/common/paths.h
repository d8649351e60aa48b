#pragma once
// Where user data lives (XDG base directories) and where the program's own resources are.
#include <string>

namespace fabricqa {

std::string UserDataDir();     // $XDG_DATA_HOME/fabricqa  (logs, results database, sessions)
std::string UserConfigDir();   // $XDG_CONFIG_HOME/fabricqa
std::string UserCacheDir();    // $XDG_CACHE_HOME/fabricqa
std::string DefaultLogPath();  // UserDataDir()/logs/fabricqa.log
std::string SessionsDir();     // UserDataDir()/sessions

// The resources folder: FABRICQA_RESOURCES if set, else next to the build tree's bin/, else the
// installed share/fabricqa. Throws Error(kInternal) listing where it looked.
std::string ResourcesDir();
std::string ExecutableDir();

}  // namespace fabricqa
