#include "tests/app/cli_runner.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fabricqa::test {
namespace {

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::vector<std::string> CliRun::ErrorLines() const {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("error: ", 0) == 0) lines.push_back(line);
  }
  return lines;
}

CliRun RunCli(const std::vector<std::string>& args, const std::string& scratch_dir,
              const std::vector<std::string>& environment) {
  namespace fs = std::filesystem;
  fs::create_directories(scratch_dir);
  const fs::path out = fs::path(scratch_dir) / "cli_stdout.txt";
  const fs::path err = fs::path(scratch_dir) / "cli_stderr.txt";
  std::string command = "XDG_DATA_HOME=" + Quote(scratch_dir + "/data") + " XDG_CONFIG_HOME=" +
                        Quote(scratch_dir + "/config");
  for (const auto& e : environment) {
    const std::size_t eq = e.find('=');
    command += " " + e.substr(0, eq) + "=" + Quote(eq == std::string::npos ? "" : e.substr(eq + 1));
  }
  command += " " + Quote(FABRICQA_CLI_PATH);
  for (const auto& a : args) command += " " + Quote(a);
  command += " >" + Quote(out.string()) + " 2>" + Quote(err.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  run.out = Slurp(out);
  run.err = Slurp(err);
  return run;
}

}  // namespace fabricqa::test
