#pragma once
// Runs the built fabricqa-cli as another program would: a child process with its own
// stdout / stderr, in a scratch data folder so the user's models and database are untouched.
#include <string>
#include <vector>

namespace fabricqa::test {

struct CliRun {
  int exit_code = -1;
  std::string out;  // stdout: the JSON summary
  std::string err;  // stderr: logs and the error line
  // The stderr lines that start with "error: ".
  std::vector<std::string> ErrorLines() const;
};

// `args` are passed through a shell, each single-quoted. XDG_DATA_HOME / XDG_CONFIG_HOME point
// into `scratch_dir`; `environment` adds NAME=value settings for the child.
CliRun RunCli(const std::vector<std::string>& args, const std::string& scratch_dir,
              const std::vector<std::string>& environment = {});

}  // namespace fabricqa::test
