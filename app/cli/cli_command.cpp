#include "app/cli/cli_command.h"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/common/error.h"
#include "core/surface/height_map.h"

namespace fabricqa::cli {
namespace {

// "--min-disparity -5": a negative number is a value, "--out" is the next flag.
bool LooksLikeFlag(const std::string& arg) {
  return arg.size() > 2 && arg.rfind("--", 0) == 0 &&
         !std::isdigit(static_cast<unsigned char>(arg[2])) && arg[2] != '.';
}

}  // namespace

std::vector<CliCommand>& CommandRegistry() {
  static std::vector<CliCommand> commands;
  return commands;
}

CliArgs::CliArgs(std::string command, std::vector<std::string> args) : command_(std::move(command)) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!LooksLikeFlag(a)) {
      ThrowUsage("unexpected argument '" + a + "' for '" + command_ + "' (options are --name value; see --help)");
    }
    std::string name = a.substr(2);
    std::string value;
    bool has_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    } else if (i + 1 < args.size() && !LooksLikeFlag(args[i + 1])) {
      value = args[++i];
      has_value = true;
    }
    if (values_.count(name) || bare_.count(name)) ThrowUsage("option '--" + name + "' given twice");
    if (has_value) values_[name] = value;
    else bare_[name] = true;
  }
}

bool CliArgs::Has(const std::string& flag) const { return values_.count(flag) || bare_.count(flag); }

std::string CliArgs::Required(const std::string& flag) {
  used_[flag] = true;
  auto it = values_.find(flag);
  if (it == values_.end()) {
    if (bare_.count(flag)) ThrowUsage("option '--" + flag + "' needs a value");
    ThrowUsage("'" + command_ + "' needs --" + flag + " (see fabricqa-cli " + command_ + " --help)");
  }
  return it->second;
}

std::string CliArgs::Optional(const std::string& flag, const std::string& fallback) {
  used_[flag] = true;
  auto it = values_.find(flag);
  if (it != values_.end()) return it->second;
  if (bare_.count(flag)) ThrowUsage("option '--" + flag + "' needs a value");
  return fallback;
}

bool CliArgs::Flag(const std::string& flag) {
  used_[flag] = true;
  if (values_.count(flag)) ThrowUsage("option '--" + flag + "' takes no value");
  return bare_.count(flag) > 0;
}

void CliArgs::Bind(OptionSet& set) {
  for (const auto& o : set.options()) {
    std::string flag = OptionSet::FlagName(o.name).substr(2);
    used_[flag] = true;
    if (auto it = values_.find(flag); it != values_.end()) {
      set.Set(o.name, it->second);
    } else if (bare_.count(flag)) {
      if (o.kind != OptionInfo::Kind::kBool) ThrowUsage("option '--" + flag + "' needs a value");
      set.Set(o.name, "true");
    }
  }
}

void CliArgs::RejectUnknown() const {
  for (const auto& [name, v] : values_) {
    if (!used_.count(name)) ThrowUsage("unknown option '--" + name + "' for '" + command_ + "' (see --help)");
  }
  for (const auto& [name, v] : bare_) {
    if (!used_.count(name)) ThrowUsage("unknown option '--" + name + "' for '" + command_ + "' (see --help)");
  }
}

void PrintSummary(const Json& summary) {
  std::cout << summary.Dump(2) << std::endl;
}

std::vector<std::string> SplitCommaList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::filesystem::path CreateOutputFolder(const std::string& out) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) ThrowBadInput("cannot create the output folder '" + out + "': " + ec.message());
  return std::filesystem::path(out);
}

Json HeightMapInputJson(const std::string& height_path, const std::string& json_path, const HeightMap& map) {
  Json input = Json::MakeObject();
  input["height"] = height_path;
  input["height_json"] = json_path;
  input["size"] = std::vector<int>{map.cols(), map.rows()};
  input["spacing_mm"] = map.spacing_mm;
  return input;
}

Json TimingsJson(const std::vector<std::pair<std::string, double>>& timings_ms) {
  Json timings = Json::MakeObject();
  for (const auto& [stage, ms] : timings_ms) timings[stage] = ms;
  return timings;
}

}  // namespace fabricqa::cli
