#pragma once
// What a libgphoto2 result code means for the operator, and what the camera layer does about it.
#include <string>

namespace fabricqa {

enum class GphotoFailure {
  kNone,
  kClaimed,      // -53: another process (usually gvfs) holds the USB interface
  kBusy,         // -110: retry with backoff
  kGone,         // -52 / -7 / -34 / -35: unplugged or switched off; reopen by serial
  kUnsupported,  // -6: the driver cannot do this
  kOther,
};

GphotoFailure ClassifyGphotoResult(int result);

// How to free a camera that gvfs (the desktop's automounter) has claimed.
std::string GvfsClaimHint();

// "libgphoto2 error -53 (Could not claim the USB device)" plus what to do, for `action` on
// `camera` ("capture on Canon EOS 550D (serial 123, usb:001,004)").
std::string DescribeGphotoFailure(int result, const std::string& result_text,
                                  const std::string& action, const std::string& camera);

}  // namespace fabricqa
