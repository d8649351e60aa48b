#include "core/camera/exif_time.h"

#include <cstdint>
#include <optional>

namespace fabricqa {
namespace {

constexpr std::uint16_t kTagDateTime = 0x0132;
constexpr std::uint16_t kTagExifIfd = 0x8769;
constexpr std::uint16_t kTagDateTimeOriginal = 0x9003;
constexpr std::uint16_t kTypeAscii = 2;
constexpr std::uint16_t kTypeLong = 4;

// Bounds-checked reads from a TIFF structure of either byte order.
class TiffReader {
 public:
  explicit TiffReader(std::string_view tiff) : data_(tiff) {
    if (data_.size() >= 8 && data_.substr(0, 2) == "II") little_ = true;
    else if (data_.size() >= 8 && data_.substr(0, 2) == "MM") little_ = false;
    else data_ = {};
  }
  bool valid() const { return !data_.empty() && U16(2).value_or(0) == 42; }

  std::optional<std::uint16_t> U16(std::size_t at) const {
    if (at + 2 > data_.size()) return std::nullopt;
    const auto b0 = static_cast<std::uint8_t>(data_[at]), b1 = static_cast<std::uint8_t>(data_[at + 1]);
    return little_ ? static_cast<std::uint16_t>(b0 | (b1 << 8)) : static_cast<std::uint16_t>((b0 << 8) | b1);
  }
  std::optional<std::uint32_t> U32(std::size_t at) const {
    const auto lo = U16(little_ ? at : at + 2), hi = U16(little_ ? at + 2 : at);
    if (!lo || !hi) return std::nullopt;
    return (static_cast<std::uint32_t>(*hi) << 16) | *lo;
  }

  // The value of `tag` in the IFD at `ifd`: for ASCII the string, for LONG its number as text.
  struct Entry {
    std::uint16_t type = 0;
    std::uint32_t count = 0;
    std::size_t value_at = 0;  // offset of the value (inline or pointed to)
  };
  std::optional<Entry> Find(std::size_t ifd, std::uint16_t tag) const {
    const auto n = U16(ifd);
    if (!n) return std::nullopt;
    for (std::uint16_t i = 0; i < *n; ++i) {
      const std::size_t e = ifd + 2 + 12u * i;
      const auto t = U16(e), type = U16(e + 2);
      const auto count = U32(e + 4);
      if (!t || !type || !count) return std::nullopt;
      if (*t != tag) continue;
      Entry entry{*type, *count, e + 8};
      const std::size_t size = (*type == kTypeAscii ? 1u : 4u) * *count;
      if (size > 4) {
        const auto offset = U32(e + 8);
        if (!offset) return std::nullopt;
        entry.value_at = *offset;
      }
      return entry;
    }
    return std::nullopt;
  }
  std::string Ascii(const Entry& entry) const {
    if (entry.type != kTypeAscii || entry.value_at + entry.count > data_.size()) return {};
    std::string text(data_.substr(entry.value_at, entry.count));
    while (!text.empty() && (text.back() == '\0' || text.back() == ' ')) text.pop_back();
    return text;
  }

 private:
  std::string_view data_;
  bool little_ = true;
};

// "YYYY:MM:DD HH:MM:SS" -> "YYYY-MM-DDTHH:MM:SS"; anything else -> "".
std::string ExifToIso(std::string text) {
  if (text.size() != 19 || text[4] != ':' || text[7] != ':' || text[10] != ' ') return {};
  for (std::size_t i : {0u, 1u, 2u, 3u, 5u, 6u, 8u, 9u, 11u, 12u, 14u, 15u, 17u, 18u}) {
    if (text[i] < '0' || text[i] > '9') return {};
  }
  if (text.compare(0, 4, "0000") == 0) return {};  // cameras write zeros when the clock is unset
  text[4] = '-';
  text[7] = '-';
  text[10] = 'T';
  return text;
}

std::string TimeFromTiff(std::string_view tiff) {
  const TiffReader reader(tiff);
  if (!reader.valid()) return {};
  const auto ifd0 = reader.U32(4);
  if (!ifd0) return {};
  if (const auto exif = reader.Find(*ifd0, kTagExifIfd); exif && exif->type == kTypeLong) {
    if (const auto exif_ifd = reader.U32(exif->value_at)) {
      if (const auto original = reader.Find(*exif_ifd, kTagDateTimeOriginal)) {
        std::string iso = ExifToIso(reader.Ascii(*original));
        if (!iso.empty()) return iso;
      }
    }
  }
  if (const auto modified = reader.Find(*ifd0, kTagDateTime)) return ExifToIso(reader.Ascii(*modified));
  return {};
}

}  // namespace

std::string ReadExifCaptureTime(std::string_view bytes) {
  if (bytes.size() >= 4 && (bytes.substr(0, 4) == std::string_view("II*\0", 4) ||
                            bytes.substr(0, 4) == std::string_view("MM\0*", 4))) {
    return TimeFromTiff(bytes);
  }
  if (bytes.size() < 4 || static_cast<std::uint8_t>(bytes[0]) != 0xFF ||
      static_cast<std::uint8_t>(bytes[1]) != 0xD8) {
    return {};
  }
  // Walk the JPEG markers up to the start of scan, looking for APP1 "Exif\0\0".
  std::size_t at = 2;
  while (at + 4 <= bytes.size()) {
    if (static_cast<std::uint8_t>(bytes[at]) != 0xFF) return {};
    const auto marker = static_cast<std::uint8_t>(bytes[at + 1]);
    if (marker == 0xDA || marker == 0xD9) return {};
    const std::size_t length = (static_cast<std::uint8_t>(bytes[at + 2]) << 8) |
                               static_cast<std::uint8_t>(bytes[at + 3]);
    if (length < 2 || at + 2 + length > bytes.size()) return {};
    const std::string_view segment = bytes.substr(at + 4, length - 2);
    if (marker == 0xE1 && segment.size() > 6 && segment.substr(0, 6) == std::string_view("Exif\0\0", 6)) {
      return TimeFromTiff(segment.substr(6));
    }
    at += 2 + length;
  }
  return {};
}

}  // namespace fabricqa
