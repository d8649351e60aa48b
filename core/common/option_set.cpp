#include "core/common/option_set.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/common/error.h"

namespace fabricqa {
namespace {

std::string Normalize(std::string name) {
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

std::string FormatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void RequireNewName(const std::vector<OptionInfo>& options, const std::string& name) {
  for (const auto& o : options) {
    // Two structs describing the same flag would silently share one command-line value.
    if (o.name == name) throw Error(ErrorKind::kInternal, "option '" + name + "' is described twice");
  }
}

}  // namespace

std::optional<long> ParseWholeNumber(const std::string& text) {
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || text.empty()) return std::nullopt;
  return v;
}

std::string OptionValueText(const OptionInfo& info) {
  switch (info.kind) {
    case OptionInfo::Kind::kDouble: return FormatNumber(*std::get<double*>(info.target));
    case OptionInfo::Kind::kInt: return std::to_string(*std::get<int*>(info.target));
    case OptionInfo::Kind::kBool: return *std::get<bool*>(info.target) ? "true" : "false";
    case OptionInfo::Kind::kString: return *std::get<std::string*>(info.target);
  }
  return {};
}

void OptionSet::Add(const std::string& name, double* value, const std::string& help, double min,
                    double max) {
  RequireNewName(options_, name);
  OptionInfo info{name, help, OptionInfo::Kind::kDouble, value, min, max, {}, {}};
  info.default_text = OptionValueText(info);
  options_.push_back(std::move(info));
}

void OptionSet::Add(const std::string& name, int* value, const std::string& help, int min, int max) {
  RequireNewName(options_, name);
  OptionInfo info{name, help, OptionInfo::Kind::kInt, value, double(min), double(max), {}, {}};
  info.default_text = OptionValueText(info);
  options_.push_back(std::move(info));
}

void OptionSet::Add(const std::string& name, bool* value, const std::string& help) {
  RequireNewName(options_, name);
  OptionInfo info{name, help, OptionInfo::Kind::kBool, value, 0, 1, {}, {}};
  info.default_text = OptionValueText(info);
  options_.push_back(std::move(info));
}

void OptionSet::Add(const std::string& name, std::string* value, const std::string& help,
                    std::vector<std::string> choices) {
  RequireNewName(options_, name);
  OptionInfo info{name, help, OptionInfo::Kind::kString, value, 0, 0, std::move(choices), {}};
  info.default_text = OptionValueText(info);
  options_.push_back(std::move(info));
}

const OptionInfo* OptionSet::Find(const std::string& name) const {
  const std::string key = Normalize(name);
  for (const auto& o : options_) {
    if (o.name == key) return &o;
  }
  return nullptr;
}

void OptionSet::Set(const std::string& name, const std::string& text) {
  const OptionInfo* info = Find(name);
  if (!info) ThrowUsage("unknown option '" + FlagName(name) + "'");
  const std::string flag = FlagName(info->name);
  switch (info->kind) {
    case OptionInfo::Kind::kDouble: {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || text.empty() || !std::isfinite(v)) {
        ThrowUsage("option '" + flag + "' expects a number, got '" + text + "'");
      }
      if (v < info->min || v > info->max) {
        ThrowUsage("option '" + flag + "' must be in [" + FormatNumber(info->min) + ", " +
                   FormatNumber(info->max) + "], got " + text);
      }
      *std::get<double*>(info->target) = v;
      break;
    }
    case OptionInfo::Kind::kInt: {
      const std::optional<long> v = ParseWholeNumber(text);
      if (!v) ThrowUsage("option '" + flag + "' expects a whole number, got '" + text + "'");
      if (*v < info->min || *v > info->max) {
        ThrowUsage("option '" + flag + "' must be in [" + FormatNumber(info->min) + ", " +
                   FormatNumber(info->max) + "], got " + text);
      }
      *std::get<int*>(info->target) = static_cast<int>(*v);
      break;
    }
    case OptionInfo::Kind::kBool: {
      if (text == "true" || text == "1" || text == "yes" || text == "on") {
        *std::get<bool*>(info->target) = true;
      } else if (text == "false" || text == "0" || text == "no" || text == "off") {
        *std::get<bool*>(info->target) = false;
      } else {
        ThrowUsage("option '" + flag + "' expects true or false, got '" + text + "'");
      }
      break;
    }
    case OptionInfo::Kind::kString: {
      if (!info->choices.empty() &&
          std::find(info->choices.begin(), info->choices.end(), text) == info->choices.end()) {
        std::string list;
        for (const auto& c : info->choices) list += (list.empty() ? "" : ", ") + c;
        ThrowUsage("option '" + flag + "' must be one of " + list + ", got '" + text + "'");
      }
      *std::get<std::string*>(info->target) = text;
      break;
    }
  }
}

std::string OptionSet::Get(const std::string& name) const {
  const OptionInfo* info = Find(name);
  if (!info) ThrowUsage("unknown option '" + FlagName(name) + "'");
  return OptionValueText(*info);
}

std::string OptionSet::FlagName(const std::string& name) {
  std::string flag = "--" + name;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

std::string OptionSet::HelpText() const {
  std::ostringstream out;
  for (const auto& o : options_) {
    std::string flag = FlagName(o.name);
    if (o.kind != OptionInfo::Kind::kBool) flag += " V";
    out << "  " << flag;
    if (flag.size() < 28) out << std::string(28 - flag.size(), ' ');
    out << ' ' << o.help;
    if (o.kind == OptionInfo::Kind::kString && !o.choices.empty()) {
      out << " (";
      for (std::size_t i = 0; i < o.choices.size(); ++i) out << (i ? "|" : "") << o.choices[i];
      out << ")";
    } else if (o.kind == OptionInfo::Kind::kDouble || o.kind == OptionInfo::Kind::kInt) {
      out << " [" << FormatNumber(o.min) << ".." << FormatNumber(o.max) << "]";
    }
    out << " (default " << o.default_text << ")\n";
  }
  return out.str();
}

}  // namespace fabricqa
