#pragma once
// The capture time the camera wrote into the file: EXIF DateTimeOriginal (or IFD0 DateTime),
// from a JPEG's APP1 segment or from a TIFF-based raw file (CR2, NEF, ARW, DNG all start with a
// TIFF header).
#include <string>
#include <string_view>

namespace fabricqa {

// "2026-12-13T00:31:07" (the camera's local time, as EXIF stores it), or "" if the file has none.
std::string ReadExifCaptureTime(std::string_view file_bytes);

}  // namespace fabricqa
