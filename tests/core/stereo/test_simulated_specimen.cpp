// End-to-end surface accuracy of the matcher on specimens of the simulated rig (exact truth), at
// quarter scale so the test stays quick. Tolerances sit between today's results and the failures
// they guard against: a coarse false-match cluster (the plain weave before the flat set-up prior:
// 22 mm RMS), holes over the specimen, a sub-pixel bias, and strips of the specimen that the
// rectified views crop (issue 5's >= 98 % valid: stereoRectify's alpha-0 framing at the image
// size lost 6 % of the specimen the right camera sees, valid 0.940).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <opencv2/core.hpp>

#include "core/pipeline/reconstruct.h"
#include "core/sim/renderer.h"
#include "core/sim/simulation.h"
#include "core/sim/surface_score.h"

namespace fabricqa {
namespace {

// Scored as bench/pipeline does: heights against the specimen's height function where both
// cameras see it, away from its rim.
sim::SurfaceScore Reconstruct(const std::string& texture, double wrinkle_severity, double pilling_grade) {
  sim::SimulationSpec spec;
  spec.scene = "wrinkle";
  spec.rig.scale = 0.25;
  spec.specimen.texture = texture;
  spec.specimen.wrinkle_severity = wrinkle_severity;
  spec.specimen.pilling_grade = pilling_grade;
  spec.seed = 5;
  spec = spec.Seeded();
  const sim::VirtualRig rig(spec.rig);
  const auto scene = sim::BuildSpecimenScene(spec, rig);
  const sim::Renderer renderer(rig, spec.render);
  const sim::RenderedPair pair = renderer.RenderPair(*scene, 17);
  const Reconstruction rec = fabricqa::Reconstruct(pair.left.image, pair.right.image, rig.Calibration(), {});
  return sim::ScoreSurfaceAgainstTruth(rec.xyz_left, pair.left.xyz, scene->specimen(), rig);
}

// Measured 2026-12-13: valid 0.997, RMS 0.21 mm, median 0.087 mm (alpha-0 framing: valid 0.940,
// RMS 0.24 mm; before the flat set-up prior: valid 0.926, RMS 0.26 mm).
TEST(SimulatedSpecimen, PilledKnitAtQuarterScale) {
  const sim::SurfaceScore s = Reconstruct("knit", 0.0, 2);
  EXPECT_GT(s.valid, 0.98);
  EXPECT_LT(s.rms_mm, 0.35);
  EXPECT_LT(s.median_abs_mm, 0.11);
}

// Measured 2026-12-13: valid 1.000, RMS 0.211 mm, median 0.072 mm (alpha-0 framing: valid 0.940,
// RMS 0.188 mm; before the flat set-up prior: RMS 0.41 mm).
TEST(SimulatedSpecimen, WrinkledPilledPrintAtQuarterScale) {
  const sim::SurfaceScore s = Reconstruct("print", 0.4, 3);
  EXPECT_GT(s.valid, 0.98);
  EXPECT_LT(s.rms_mm, 0.28);
  EXPECT_LT(s.median_abs_mm, 0.09);
}

}  // namespace
}  // namespace fabricqa
