#pragma once
// A fabricqa-cli subcommand. Each command lives in its own cmd_<name>.cpp and registers itself
// with FABRICQA_CLI_COMMAND; main.cpp dispatches, prints help, and turns exceptions into the
// `error:` line and exit codes of CONTRACTS.md.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/common/json.h"
#include "core/common/option_set.h"

namespace fabricqa {
struct HeightMap;
}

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

// "a,b,,c" -> {"a", "b", "c"}: the comma lists of flags such as --features.
std::vector<std::string> SplitCommaList(const std::string& text);

// Creates --out DIR (and its parents) for a command that writes several files into it; throws
// Error(kBadInput) naming the folder if that fails.
std::filesystem::path CreateOutputFolder(const std::string& out);

// The "input" object of a measurement's JSON file: which height map it read and its grid.
Json HeightMapInputJson(const std::string& height_path, const std::string& json_path, const HeightMap& map);

// The "timings_ms" object of a summary: one entry per stage, in the order the stages ran.
Json TimingsJson(const std::vector<std::pair<std::string, double>>& timings_ms);

}  // namespace fabricqa::cli

#define FABRICQA_CLI_CONCAT2(a, b) a##b
#define FABRICQA_CLI_CONCAT(a, b) FABRICQA_CLI_CONCAT2(a, b)
#define FABRICQA_CLI_COMMAND(...)                                                              \
  static ::fabricqa::cli::CommandRegistrar FABRICQA_CLI_CONCAT(fabricqa_cli_registrar_,        \
                                                              __LINE__)(::fabricqa::cli::CliCommand{__VA_ARGS__})
