#pragma once
// A fabricqa-cli subcommand. Each command lives in its own cmd_<name>.cpp and registers itself
// with FABRICQA_CLI_COMMAND; main.cpp dispatches, prints help, and turns exceptions into the
// `error:` line and exit codes of CONTRACTS.md.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/common/json.h"
#include "core/common/option_set.h"

namespace fabricqa::cli {

// The parsed command line of one subcommand: --name value pairs and bare --flags.
class CliArgs {
 public:
  CliArgs(std::string command, std::vector<std::string> args);

  const std::string& command() const { return command_; }
  // Declared inputs, used for --help and for rejecting unknown flags.
  std::string Required(const std::string& flag);  // throws Error(kUsage) if missing
  std::string Optional(const std::string& flag, const std::string& fallback);
  bool Flag(const std::string& flag);  // a bare --flag (no value)
  bool Has(const std::string& flag) const;
  // Binds every option of `set` (from an options struct's Describe) to its --flag.
  void Bind(OptionSet& set);
  // Throws Error(kUsage) for any flag no one asked for.
  void RejectUnknown() const;

 private:
  std::string command_;
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> bare_;
  std::map<std::string, bool> used_;
};

struct CliCommand {
  std::string name;
  std::string summary;   // one line for the command list
  std::string usage;     // the full --help text (options, outputs)
  std::function<int(CliArgs&)> run;
};

std::vector<CliCommand>& CommandRegistry();

struct CommandRegistrar {
  explicit CommandRegistrar(CliCommand command) { CommandRegistry().push_back(std::move(command)); }
};

// Prints the one-object JSON summary on stdout.
void PrintSummary(const Json& summary);

}  // namespace fabricqa::cli

#define FABRICQA_CLI_CONCAT2(a, b) a##b
#define FABRICQA_CLI_CONCAT(a, b) FABRICQA_CLI_CONCAT2(a, b)
#define FABRICQA_CLI_COMMAND(...)                                                              \
  static ::fabricqa::cli::CommandRegistrar FABRICQA_CLI_CONCAT(fabricqa_cli_registrar_,        \
                                                              __LINE__)(::fabricqa::cli::CliCommand{__VA_ARGS__})
