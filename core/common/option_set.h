#pragma once
// Options are plain structs with defaults and a Check(). Each struct also lists its fields once,
// in a Describe(OptionSet&) function; that one list is what the CLI turns into --flags, what the
// GUI turns into settings keys and dialog widgets, and what --help prints. No field is named in
// two places.
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace fabricqa {

struct OptionInfo {
  enum class Kind { kDouble, kInt, kBool, kString };
  std::string name;  // flag and settings key, e.g. "window_px" -> --window-px
  std::string help;
  Kind kind = Kind::kDouble;
  std::variant<double*, int*, bool*, std::string*> target;
  double min = 0, max = 0;            // numeric range (inclusive)
  std::vector<std::string> choices;   // for strings: allowed values (empty = free text)
  std::string default_text;           // value at the time Describe() ran
};

class OptionSet {
 public:
  explicit OptionSet(std::string group = {}) : group_(std::move(group)) {}

  void Add(const std::string& name, double* value, const std::string& help, double min, double max);
  void Add(const std::string& name, int* value, const std::string& help, int min, int max);
  void Add(const std::string& name, bool* value, const std::string& help);
  void Add(const std::string& name, std::string* value, const std::string& help,
           std::vector<std::string> choices = {});

  const std::string& group() const { return group_; }
  const std::vector<OptionInfo>& options() const { return options_; }
  const OptionInfo* Find(const std::string& name) const;

  // Parses text into the option named `name` (accepting "window-px" or "window_px"), checking its
  // type, range and choices. Throws Error(kUsage) naming the option.
  void Set(const std::string& name, const std::string& text);
  std::string Get(const std::string& name) const;

  // --flag spelling of a field name.
  static std::string FlagName(const std::string& name);
  // One line per option for --help.
  std::string HelpText() const;

 private:
  std::string group_;
  std::vector<OptionInfo> options_;
};

std::string OptionValueText(const OptionInfo& info);

// The whole number `text` spells out to its end ("12", "-3"), or nullopt ("", "1.5", "7x", too
// large for a long). Integer options and command-line numbers share it so they accept the same.
std::optional<long> ParseWholeNumber(const std::string& text);

}  // namespace fabricqa
