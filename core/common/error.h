#pragma once
// The one exception type the engine throws. Its kind maps onto the CLI exit codes of
// CONTRACTS.md, so a failure deep in an algorithm reaches the user with the right code and a
// message that says what and where.
#include <stdexcept>
#include <string>

namespace fabricqa {

enum class ErrorKind {
  kInternal = 1,     // a bug or an unexpected library failure
  kUsage = 2,        // bad command line or option value
  kBadInput = 3,     // missing, unreadable, corrupt or inconsistent files
  kMeasurement = 4,  // the measurement could not be made (no texture, specimen not found)
  kDevice = 5,       // camera or device error
  kCancelled = 6,    // the user cancelled the job
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }
  int exit_code() const { return static_cast<int>(kind_); }

 private:
  ErrorKind kind_;
};

[[noreturn]] inline void ThrowUsage(const std::string& m) { throw Error(ErrorKind::kUsage, m); }
[[noreturn]] inline void ThrowBadInput(const std::string& m) { throw Error(ErrorKind::kBadInput, m); }
[[noreturn]] inline void ThrowMeasurement(const std::string& m) {
  throw Error(ErrorKind::kMeasurement, m);
}
[[noreturn]] inline void ThrowDevice(const std::string& m) { throw Error(ErrorKind::kDevice, m); }

// For option structs' Check(): names the parameter and the accepted range.
inline void CheckOption(bool ok, const std::string& name, const std::string& requirement) {
  if (!ok) ThrowUsage("option '" + name + "' must be " + requirement);
}

}  // namespace fabricqa
