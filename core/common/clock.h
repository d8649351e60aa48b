#pragma once
#include <chrono>
#include <string>

namespace fabricqa {

// "2026-12-13T00:15:54.123Z": the one timestamp format of our files and database.
std::string ToIso8601Utc(std::chrono::system_clock::time_point time);
inline std::string UtcNowIso8601() { return ToIso8601Utc(std::chrono::system_clock::now()); }

}  // namespace fabricqa
