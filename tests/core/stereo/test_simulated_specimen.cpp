// End-to-end surface accuracy of the matcher on specimens of the simulated rig (exact truth), at
// quarter scale so the test stays quick. Tolerances sit between today's results and the failures
// they guard against: a coarse false-match cluster (the plain weave before the flat set-up prior:
// 22 mm RMS), holes over the specimen, a sub-pixel bias, and strips of the specimen that the
// rectified views crop (issue 5's >= 98 % valid: stereoRectify's alpha-0 framing at the image
// size lost 6 % of the specimen the right camera sees, valid 0.940).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "core/pipeline/reconstruct.h"
#include "core/sim/renderer.h"
#include "core/sim/simulation.h"
#include "core/sim/surface_score.h"
#include "core/stereo/matcher.h"

namespace fabricqa {
namespace {

sim::SimulationSpec SpecimenSpec(const std::string& texture, double wrinkle_severity, double pilling_grade,
                                 double scale, std::uint64_t seed) {
  sim::SimulationSpec spec;
  spec.scene = "wrinkle";
  spec.rig.scale = scale;
  spec.specimen.texture = texture;
  spec.specimen.wrinkle_severity = wrinkle_severity;
  spec.specimen.pilling_grade = pilling_grade;
  spec.seed = seed;
  return spec.Seeded();
}

// A specimen of the simulated rig, rendered, with its truth.
struct RenderedSpecimen {
  sim::SimulationSpec spec;
  sim::VirtualRig rig;
  std::shared_ptr<sim::SpecimenScene> scene;
  sim::RenderedPair pair;

  explicit RenderedSpecimen(const sim::SimulationSpec& s)
      : spec(s), rig(s.rig), scene(sim::BuildSpecimenScene(s, rig)),
        pair(sim::Renderer(rig, s.render).RenderPair(*scene, 17)) {}

  // Scored as bench/pipeline does: heights against the specimen's height function where both
  // cameras see it, away from its rim.
  sim::SurfaceScore Score(const cv::Mat& xyz_left) const {
    return sim::ScoreSurfaceAgainstTruth(xyz_left, pair.left.xyz, scene->specimen(), rig);
  }
};

sim::SurfaceScore Reconstruct(const std::string& texture, double wrinkle_severity, double pilling_grade) {
  const RenderedSpecimen s(SpecimenSpec(texture, wrinkle_severity, pilling_grade, 0.25, 5));
  return s.Score(fabricqa::Reconstruct(s.pair.left.image, s.pair.right.image, s.rig.Calibration(), {}).xyz_left);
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

// The smooth denim at half scale, seed 9 (exact calibration: no vertical disparity). Its twill's
// oblique stripes let the vertical search settle on an offset that is not there, which moves the
// horizontal estimate along the stripes: the vertical field is kept only where it makes the views
// correlate better (MatchOptions::vertical_check, core/stereo/vertical.h).
TEST(SimulatedSpecimen, TheDenimsTwillDoesNotFakeAVerticalDisparity) {
  const RenderedSpecimen denim(SpecimenSpec("denim", 0.0, 5, 0.5, 9));
  const sim::RenderedPair& pair = denim.pair;
  const sim::VirtualRig& rig = denim.rig;
  auto run = [&](bool check, double& mean_vertical_px) {
    ReconstructOptions options;
    options.match.vertical_check = check;
    Reconstruction rec;
    cv::Mat right_rect;
    ReconstructRectify(pair.left.image, pair.right.image, rig.Calibration(), options, rec, right_rect);
    const stereo::MatchResult m =
        stereo::Match(rec.left_rectified, right_rect, rec.min_disparity, rec.max_disparity, options.match);
    mean_vertical_px = cv::mean(m.vertical_disparity)[0];
    ReconstructMatch(right_rect, options, rec, {}, nullptr);
    ReconstructSurface(rig.Calibration(), options, rec);
    return denim.Score(rec.xyz_left);
  };
  double v_unchecked = 0, v_checked = 0;
  const sim::SurfaceScore unchecked = run(false, v_unchecked), checked = run(true, v_checked);
  std::printf("denim, half scale: vertical field %.3f -> %.3f px, height RMS %.4f -> %.4f mm\n",
              v_unchecked, v_checked, unchecked.rms_mm, checked.rms_mm);
  // Measured: -0.221 -> 0.000 px, RMS 0.0934 -> 0.0700 mm.
  EXPECT_GT(std::abs(v_unchecked), 0.1);
  EXPECT_LT(std::abs(v_checked), 0.03);
  EXPECT_LT(checked.rms_mm, 0.85 * unchecked.rms_mm);
  EXPECT_GT(checked.valid, 0.98);
}

}  // namespace
}  // namespace fabricqa
