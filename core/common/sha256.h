#pragma once
// SHA-256 (FIPS 180-4), so every captured image can be recorded with its digest and checked
// later: a lab must be able to show that the graded images are the captured ones.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace fabricqa {

// OpenSSL's implementation (SHA-NI / AVX2 where the CPU has them): a full-resolution pair is
// 60 MB, which the portable loop this replaced hashed at ~250 MB/s (0.22 s CPU per grade).
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void Update(const void* data, std::size_t size);
  void Update(std::string_view bytes) { Update(bytes.data(), bytes.size()); }
  std::array<std::uint8_t, 32> Finish();
  std::string FinishHex();

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

std::string Sha256Hex(std::string_view bytes);
std::string Sha256OfFile(const std::string& path);  // throws Error(kBadInput) naming the file

}  // namespace fabricqa
