#pragma once
// SHA-256 (FIPS 180-4), so every captured image can be recorded with its digest and checked
// later: a lab must be able to show that the graded images are the captured ones.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace fabricqa {

class Sha256 {
 public:
  Sha256();
  void Update(const void* data, std::size_t size);
  void Update(std::string_view bytes) { Update(bytes.data(), bytes.size()); }
  std::array<std::uint8_t, 32> Finish();
  std::string FinishHex();

 private:
  void Block(const std::uint8_t* block);
  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

std::string Sha256Hex(std::string_view bytes);
std::string Sha256OfFile(const std::string& path);  // throws Error(kBadInput) naming the file

}  // namespace fabricqa
