#pragma once
// One logging facility for the engine, the CLI and the GUI: stderr, a rotating file in the user's
// data directory, and any number of extra sinks (the GUI's log view subscribes here, so it shows
// exactly what the file gets).
#include <chrono>
#include <functional>
#include <sstream>
#include <string>

namespace fabricqa {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3 };

struct LogRecord {
  std::chrono::system_clock::time_point time;
  LogLevel level;
  std::string message;
};

const char* LogLevelName(LogLevel level);
std::string FormatLogRecord(const LogRecord& record);

void SetStderrLogLevel(LogLevel level);
// Opens `path` for appending; when it grows past max_bytes it is renamed to path.1 (older
// copies shift up to keep_files) and a new file is started.
void EnableFileLog(const std::string& path, std::size_t max_bytes = 4u << 20, int keep_files = 3);
void DisableFileLog();

using LogSinkId = int;
LogSinkId AddLogSink(std::function<void(const LogRecord&)> sink);
void RemoveLogSink(LogSinkId id);

void Log(LogLevel level, const std::string& message);

// LOG_INFO << "matched " << n << " pixels";
class LogLine {
 public:
  explicit LogLine(LogLevel level) : level_(level) {}
  ~LogLine() { Log(level_, stream_.str()); }
  template <typename T>
  LogLine& operator<<(const T& value) {
    stream_ << value;
    return *this;
  }

 private:
  LogLevel level_;
  std::ostringstream stream_;
};

}  // namespace fabricqa

#define FQA_LOG_DEBUG ::fabricqa::LogLine(::fabricqa::LogLevel::kDebug)
#define FQA_LOG_INFO ::fabricqa::LogLine(::fabricqa::LogLevel::kInfo)
#define FQA_LOG_WARNING ::fabricqa::LogLine(::fabricqa::LogLevel::kWarning)
#define FQA_LOG_ERROR ::fabricqa::LogLine(::fabricqa::LogLevel::kError)
