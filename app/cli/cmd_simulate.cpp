// `fabricqa-cli simulate`: a synthetic pair (or calibration views) from the simulated rig, with
// its exact calibration and ground truth (CONTRACTS.md; files in docs/simulator.md).
#include <cmath>
#include <string>

#include "app/cli/cli_command.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/sim/simulation.h"

namespace fabricqa::cli {
namespace {

uint64_t ParseSeed(const std::string& text) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    if (!text.empty() && text[0] != '-') v = std::stoull(text, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) ThrowUsage("option '--seed' must be a non-negative integer, got '" + text + "'");
  return v;
}

void RejectFor(CliArgs& args, const std::string& scene, std::initializer_list<const char*> flags, const std::string& why) {
  for (const char* f : flags) {
    if (args.Has(f)) ThrowUsage("option '--" + std::string(f) + "' does not apply to --scene " + scene + ": " + why);
  }
}

int RunSimulate(CliArgs& args) {
  sim::SimulationSpec spec;
  spec.scene = args.Required("scene");
  const auto& scenes = sim::SimSceneNames();
  if (std::find(scenes.begin(), scenes.end(), spec.scene) == scenes.end()) {
    ThrowUsage("option '--scene' must be one of plane, wrinkle, pilling, calib (got '" + spec.scene + "')");
  }
  const std::string out = args.Required("out");
  spec.seed = ParseSeed(args.Optional("seed", "1"));

  // Scene defaults, before the user's options.
  if (spec.scene == "plane") {
    spec.specimen.texture = "print";
    spec.specimen.yarn_relief = false;
    spec.specimen.tilt_deg = 5;
  } else if (spec.scene == "wrinkle") {
    spec.specimen.wrinkle_severity = 0.5;
  } else if (spec.scene == "pilling") {
    spec.specimen.pilling_grade = 3;
  }

  OptionSet rig_set("rig");
  spec.rig.Describe(rig_set);
  args.Bind(rig_set);
  OptionSet render_set("render");
  spec.render.Describe(render_set);
  args.Bind(render_set);
  OptionSet sim_set("simulation");
  sim_set.Add("height_grid_mm", &spec.height_grid_mm, "rendered height grid spacing (mm), 0 = automatic", 0, 1);
  sim_set.Add("truth_spacing_mm", &spec.truth_spacing_mm, "truth height map spacing (mm)", 0.02, 5);
  args.Bind(sim_set);

  if (spec.scene == "calib") {
    RejectFor(args, spec.scene, {"texture", "severity", "grade", "tilt", "drape-mm", "width-mm", "height-mm"},
              "calibration views show a target, not a specimen");
    const std::string target = args.Optional("target", "chessboard");
    const auto& names = sim::SimTargetNames();
    if (std::find(names.begin(), names.end(), target) == names.end()) {
      ThrowUsage("option '--target' must be one of chessboard, circles, acircles, twoplane-circles (got '" + target + "')");
    }
    spec.target = sim::SimTargetSpec::DefaultFor(target);
    spec.views = target == "twoplane-circles" ? 1 : 12;
    OptionSet target_set("target");
    spec.target.Describe(target_set);
    args.Bind(target_set);
    OptionSet views_set("views");
    views_set.Add("views", &spec.views, "number of calibration views", 1, 200);
    args.Bind(views_set);
  } else {
    RejectFor(args, spec.scene, {"views", "target", "cols", "rows", "spacing", "diameter", "fold-offset"},
              "these are for --scene calib");
    if (spec.scene == "plane") {
      RejectFor(args, spec.scene, {"severity", "grade"}, "the plate is flat (use --scene wrinkle or pilling)");
    }
    OptionSet specimen_set("specimen");
    spec.specimen.Describe(specimen_set);
    args.Bind(specimen_set);
    // CONTRACTS.md's short names for the specimen fields.
    if (args.Has("severity")) specimen_set.Set("wrinkle_severity", args.Required("severity"));
    if (args.Has("grade")) specimen_set.Set("pilling_grade", args.Required("grade"));
    if (args.Has("tilt")) specimen_set.Set("tilt_deg", args.Required("tilt"));
  }
  args.RejectUnknown();

  int last_decile = -1;
  const Json summary = sim::WriteSimulation(spec, out, [&](double fraction, const std::string& stage) {
    const int decile = static_cast<int>(fraction * 10);
    if (decile != last_decile) {
      last_decile = decile;
      FQA_LOG_INFO << "simulate: " << static_cast<int>(fraction * 100) << "% " << stage;
    }
  });
  PrintSummary(summary);
  return 0;
}

std::string Usage() {
  std::string text =
      "--scene plane|wrinkle|pilling|calib --out DIR [options]\n\n"
      "Renders a synthetic stereo pair with the simulated reference rig (METHOD.md §1) and writes\n"
      "DIR/left.png, DIR/right.png (calib: left_NN.png, right_NN.png), DIR/calib.yaml (the rig's exact\n"
      "calibration) and DIR/truth/ (height.pfm + height.json, xyz_left.pfm, depth_left.pfm, pills.json,\n"
      "wrinkles.json, target_poses.json, scene.json; see docs/simulator.md).\n\n"
      "  --scene S        plane (flat printed plate), wrinkle, pilling, calib\n"
      "  --texture NAME   plain_weave twill knit denim print solid_dark\n"
      "  --severity S     wrinkles, 0 smooth .. 1 very wrinkled (wrinkle: default 0.5)\n"
      "  --grade G        pilling, 5 none .. 1 very severe, half grades (pilling: default 3)\n"
      "  --tilt DEG       tilt of the specimen / plate about its top edge (plane: default 5)\n"
      "  --seed N         everything random follows from it (default 1)\n"
      "  --scale S        1 = 3888 x 2592, 0.5, 0.25, ... any 1/N with N dividing 3888 and 2592\n"
      "  --views N        calib: number of views (default 12; twoplane-circles: 1)\n"
      "  --target T       calib: chessboard circles acircles twoplane-circles (default chessboard)\n"
      "  --cols --rows --spacing --diameter --fold-offset   calib: target geometry (mm)\n\n";
  sim::SpecimenSpec specimen;
  OptionSet a("specimen");
  specimen.Describe(a);
  sim::RigSpec rig;
  OptionSet b("rig");
  rig.Describe(b);
  sim::RenderOptions render;
  OptionSet c("render");
  render.Describe(c);
  text += "specimen options:\n" + a.HelpText() + "\nrig options:\n" + b.HelpText() + "\nrender options:\n" + c.HelpText() +
          "\n  --height-grid-mm MM   rendered height grid (0 = automatic)\n"
          "  --truth-spacing-mm MM truth height map spacing (default 0.1)\n";
  return text;
}

}  // namespace

FABRICQA_CLI_COMMAND("simulate", "render a synthetic stereo pair (and its truth) with the simulated rig", Usage(),
                     RunSimulate);

}  // namespace fabricqa::cli
