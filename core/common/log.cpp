#include "core/common/log.h"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>

namespace fabricqa {
namespace {

struct LogState {
  std::mutex mutex;
  LogLevel stderr_level = LogLevel::kInfo;
  std::ofstream file;
  std::string file_path;
  std::size_t file_max_bytes = 0;
  int keep_files = 0;
  std::map<LogSinkId, std::function<void(const LogRecord&)>> sinks;
  LogSinkId next_sink = 1;
};

LogState& State() {
  static LogState* state = new LogState;  // never destroyed: logging may happen at exit
  return *state;
}

void RotateLocked(LogState& s) {
  s.file.close();
  namespace fs = std::filesystem;
  std::error_code ec;
  for (int i = s.keep_files - 1; i >= 1; --i) {
    fs::rename(s.file_path + "." + std::to_string(i), s.file_path + "." + std::to_string(i + 1), ec);
  }
  fs::rename(s.file_path, s.file_path + ".1", ec);
  s.file.open(s.file_path, std::ios::app);
}

}  // namespace

const char* LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarning: return "warning";
    case LogLevel::kError: return "error";
  }
  return "?";
}

std::string FormatLogRecord(const LogRecord& record) {
  const std::time_t t = std::chrono::system_clock::to_time_t(record.time);
  std::tm tm{};
  localtime_r(&t, &tm);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      record.time.time_since_epoch()).count() % 1000;
  std::ostringstream out;
  out << std::put_time(&tm, "%Y-%m-%d %H:%M:%S") << '.' << std::setw(3) << std::setfill('0') << ms
      << ' ' << LogLevelName(record.level) << ": " << record.message;
  return out.str();
}

void SetStderrLogLevel(LogLevel level) {
  std::lock_guard lock(State().mutex);
  State().stderr_level = level;
}

void EnableFileLog(const std::string& path, std::size_t max_bytes, int keep_files) {
  LogState& s = State();
  std::lock_guard lock(s.mutex);
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  s.file.close();
  s.file.open(path, std::ios::app);
  s.file_path = path;
  s.file_max_bytes = max_bytes;
  s.keep_files = keep_files;
}

void DisableFileLog() {
  std::lock_guard lock(State().mutex);
  State().file.close();
}

LogSinkId AddLogSink(std::function<void(const LogRecord&)> sink) {
  std::lock_guard lock(State().mutex);
  const LogSinkId id = State().next_sink++;
  State().sinks[id] = std::move(sink);
  return id;
}

void RemoveLogSink(LogSinkId id) {
  std::lock_guard lock(State().mutex);
  State().sinks.erase(id);
}

void Log(LogLevel level, const std::string& message) {
  LogRecord record{std::chrono::system_clock::now(), level, message};
  LogState& s = State();
  std::lock_guard lock(s.mutex);
  const std::string line = FormatLogRecord(record);
  if (level >= s.stderr_level) std::fprintf(stderr, "%s\n", line.c_str());
  if (s.file.is_open()) {
    s.file << line << '\n';
    s.file.flush();
    if (s.file_max_bytes > 0 && static_cast<std::size_t>(s.file.tellp()) > s.file_max_bytes) {
      RotateLocked(s);
    }
  }
  for (auto& [id, sink] : s.sinks) sink(record);
}

}  // namespace fabricqa
