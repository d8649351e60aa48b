#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/log.h"

namespace fabricqa {

TEST(Log, SinksAndRotatingFileSeeTheSameLines) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "fqa_log_test";
  fs::remove_all(dir);
  const std::string path = (dir / "test.log").string();
  EnableFileLog(path, 200, 2);
  std::vector<std::string> seen;
  const LogSinkId id = AddLogSink([&](const LogRecord& r) { seen.push_back(r.message); });
  SetStderrLogLevel(LogLevel::kError);
  for (int i = 0; i < 20; ++i) FQA_LOG_INFO << "line " << i;
  RemoveLogSink(id);
  FQA_LOG_INFO << "not seen by the sink";
  DisableFileLog();
  ASSERT_EQ(seen.size(), 20u);
  EXPECT_EQ(seen[7], "line 7");
  EXPECT_TRUE(fs::exists(path + ".1"));
  EXPECT_TRUE(fs::exists(path + ".2"));
  EXPECT_FALSE(fs::exists(path + ".3"));
  EXPECT_NE(ReadFileBytes(path).find("not seen by the sink"), std::string::npos);
  SetStderrLogLevel(LogLevel::kInfo);
}

}  // namespace fabricqa
