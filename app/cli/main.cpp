// fabricqa-cli: every engine job, headless. Exit codes and the `error:` line follow CONTRACTS.md.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include <opencv2/core/utility.hpp>

#include "app/cli/cli_command.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/process_memory.h"
#include "core/common/version.h"

namespace {

using fabricqa::cli::CommandRegistry;

void PrintCommandList() {
  auto commands = CommandRegistry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::cout << "usage: fabricqa-cli <command> [options]\n"
               "       fabricqa-cli <command> --help\n"
               "       fabricqa-cli --version\n\ncommands:\n";
  for (const auto& c : commands) {
    std::cout << "  " << c.name << std::string(c.name.size() < 14 ? 14 - c.name.size() : 1, ' ') << c.summary << "\n";
  }
  std::cout << "\nThe result summary is JSON on stdout; progress and logs go to stderr.\n"
               "Exit codes: 0 success, 2 bad usage, 3 bad input, 4 measurement impossible, 5 device error.\n";
}

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  fabricqa::RetainFreedMemory();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    PrintCommandList();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "fabricqa-cli " << fabricqa::kVersion << " (" << fabricqa::kGitRevision << ")\n";
    return 0;
  }
  const std::string name = args[0];
  const auto& commands = CommandRegistry();
  auto it = std::find_if(commands.begin(), commands.end(), [&](const auto& c) { return c.name == name; });
  if (it == commands.end()) {
    return Fail(2, "unknown command '" + name + "'; run 'fabricqa-cli --help' for the list");
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (std::find(rest.begin(), rest.end(), "--help") != rest.end()) {
    std::cout << "usage: fabricqa-cli " << it->name << " " << it->usage << "\n";
    return 0;
  }
  if (std::find(rest.begin(), rest.end(), "--verbose") != rest.end()) {
    fabricqa::SetStderrLogLevel(fabricqa::LogLevel::kDebug);
    rest.erase(std::find(rest.begin(), rest.end(), "--verbose"));
  }
  try {
    fabricqa::cli::CliArgs parsed(name, rest);
    return it->run(parsed);
  } catch (const fabricqa::Error& e) {
    return Fail(e.exit_code(), e.what());
  } catch (const cv::Exception& e) {
    return Fail(1, std::string("internal OpenCV error: ") + e.what() + " (please report this)");
  } catch (const std::bad_alloc&) {
    return Fail(1, "out of memory; try a smaller image scale or close other programs");
  } catch (const std::exception& e) {
    return Fail(1, std::string("internal error: ") + e.what() + " (please report this)");
  }
}
