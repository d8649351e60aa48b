#include "core/camera/gphoto_errors.h"

#include "core/camera/gphoto_api.h"

namespace fabricqa {

GphotoFailure ClassifyGphotoResult(int result) {
  using namespace gp_result;
  if (result >= kOk) return GphotoFailure::kNone;
  switch (result) {
    case kIoUsbClaim: return GphotoFailure::kClaimed;
    case kCameraBusy: return GphotoFailure::kBusy;
    // Read/write failures are what libusb reports when the cable is pulled mid-transfer; treating
    // them as "gone" costs one re-detect if the camera is in fact still there.
    case kIoUsbFind:
    case kIo:
    case kIoRead:
    case kIoWrite: return GphotoFailure::kGone;
    case kNotSupported: return GphotoFailure::kUnsupported;
    default: return GphotoFailure::kOther;
  }
}

std::string GvfsClaimHint() {
  return "another program holds the camera's USB connection, usually the desktop's automounter "
         "(gvfs-gphoto2-volume-monitor). Free it with `gio mount -s gphoto2` (or unmount the "
         "camera in the file manager); if it keeps coming back, run `killall "
         "gvfs-gphoto2-volume-monitor`, then try again";
}

std::string DescribeGphotoFailure(int result, const std::string& result_text,
                                  const std::string& action, const std::string& camera) {
  const std::string code = "libgphoto2 error " + std::to_string(result) + " (" + result_text + ")";
  const std::string head = action + " failed on " + camera + ": ";
  switch (ClassifyGphotoResult(result)) {
    case GphotoFailure::kClaimed:
      return head + GvfsClaimHint() + " [" + code + "]";
    case GphotoFailure::kBusy:
      return head + "the camera stayed busy (is it writing to its card, or is its menu open?); " +
             "wait a moment and try again [" + code + "]";
    case GphotoFailure::kGone:
      return head + "the camera was disconnected or switched off; check the cable and the " +
             "power, FabricQA reopens it by serial number as soon as it is back [" + code + "]";
    case GphotoFailure::kUnsupported:
      return head + "the camera's libgphoto2 driver does not support this operation (a " +
             "file-browsing driver, or a camera without remote control) [" + code + "]";
    case GphotoFailure::kNone:
    case GphotoFailure::kOther:
      break;
  }
  return head + code;
}

}  // namespace fabricqa
