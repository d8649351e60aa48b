// `fabricqa-cli cameras` lists the tethered cameras; `fabricqa-cli capture` takes one
// synchronized pair into a session folder (files + JSON sidecar, see core/camera/stereo_rig.h).
#include "app/cli/cli_command.h"
#include "core/camera/rig_setup.h"
#include "core/camera/stereo_rig.h"
#include "core/common/error.h"

namespace fabricqa::cli {
namespace {

int RunCameras(CliArgs& args) {
  args.RejectUnknown();
  PrintSummary(DetectedCamerasJson());
  return 0;
}

int RunCapture(CliArgs& args) {
  const std::string out = args.Required("out");
  const std::string device = args.Optional("device", "gphoto2");
  PairCaptureRequest request;
  request.session_dir = out;
  request.pair_name = args.Optional("pair", "");
  request.calibration_id = args.Optional("calibration-id", "");
  const std::string rig_file = args.Optional("rig-file", "");
  const bool swap = args.Flag("swap");
  args.RejectUnknown();

  auto [a, b] = CreateRigDevices(device);
  StereoRig rig(a, b, rig_file);
  if (swap) rig.Swap();
  const PairCaptureResult result = rig.CapturePair(request);
  Json summary = PairCaptureJson(result);
  summary["rig_file"] = rig.assignment_path();
  PrintSummary(summary);
  // The kept image is on disk and listed above; the exit code still says a camera failed.
  if (!result.complete) ThrowDevice(result.message);
  return 0;
}

}  // namespace

FABRICQA_CLI_COMMAND("cameras", "list the tethered cameras libgphoto2 detects (with serials)",
                     "\n\nOpens each detected camera briefly to read its serial number and prints\n"
                     "{count, devices: [{model, serial, port, live_view, error}], hint}.\n"
                     "A camera another program holds is listed with the reason and how to free it.",
                     RunCameras);

FABRICQA_CLI_COMMAND(
    "capture", "capture one synchronized stereo pair into a session folder",
    "--out DIR [--device gphoto2|folder:PATH] [--pair NAME] [--calibration-id ID]\n"
    "        [--rig-file PATH] [--swap]\n\n"
    "  --device          gphoto2 (default): the two tethered cameras; folder:PATH replays the\n"
    "                    image pairs of PATH (left_*/right_*, *_left/*_right, L*/R*, *_L/*_R)\n"
    "  --pair            file name stem (default: the next free pair_NNNN)\n"
    "  --calibration-id  recorded in the sidecar\n"
    "  --rig-file        which serial is left/right (default: <config dir>/rig.json)\n"
    "  --swap            exchange left and right (and remember it) before capturing\n\n"
    "Writes DIR/<pair>_left.<ext>, DIR/<pair>_right.<ext> and DIR/<pair>.json (serials, models,\n"
    "settings, trigger times, skew_ms). If one camera fails the other image is kept, the pair is\n"
    "marked incomplete and the exit code is 5.",
    RunCapture);

}  // namespace fabricqa::cli
