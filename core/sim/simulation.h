#pragma once
// One simulated capture, end to end: build the scene (specimen, plate or calibration target),
// render it with the virtual rig and write the images, the exact calibration and the truth
// (docs/simulator.md lists every file). `fabricqa-cli simulate` is a thin wrapper around
// WriteSimulation; the camera layer's simulated device uses BuildSpecimenScene and Renderer.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/common/json.h"
#include "core/sim/renderer.h"
#include "core/sim/scene.h"
#include "core/sim/specimen.h"
#include "core/sim/target_scene.h"
#include "core/sim/virtual_rig.h"

namespace fabricqa::sim {

const std::vector<std::string>& SimSceneNames();  // plane wrinkle pilling calib

struct SimulationSpec {
  std::string scene = "wrinkle";
  SpecimenSpec specimen;       // plane: a flat printed plate (no relief, wrinkles or pills)
  SimTargetSpec target;        // calib
  int views = 12;              // calib
  RigSpec rig;
  RenderOptions render;
  double height_grid_mm = 0;   // rendered height grid; 0 = 0.7 x pixel footprint in [0.04, 0.1]
  double truth_spacing_mm = 0.1;  // truth height map spacing
  uint64_t seed = 1;           // drives specimen, rig, poses and noise

  // The spec with the seed copied into its parts (specimen, rig).
  SimulationSpec Seeded() const;
  void Check() const;  // throws Error(kUsage) naming the option
};

// The rendered height grid spacing WriteSimulation uses for a rig.
double AutoHeightGridMm(const VirtualRig& rig);
std::shared_ptr<SpecimenScene> BuildSpecimenScene(const SimulationSpec& spec, const VirtualRig& rig);

// Renders and writes everything into out_dir (created if missing; every file atomic). Returns
// the JSON summary (files written, image size, counts, timings). Throws Error(kUsage) for bad
// options and Error(kBadInput) when out_dir cannot be written.
Json WriteSimulation(const SimulationSpec& spec, const std::string& out_dir, const RenderProgress& progress = {});

// Truth as JSON, shared by the writer and the tests.
Json PillsJson(const Specimen& specimen, const VirtualRig& rig);
Json WrinklesJson(const Specimen& specimen, const VirtualRig& rig);
Json TargetPosesJson(const SimTargetSpec& target, const std::vector<TargetPose>& poses, const VirtualRig& rig);

}  // namespace fabricqa::sim
