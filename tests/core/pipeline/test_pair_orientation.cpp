// Swapped left / right images are told from the pair itself (CheckPairOrientation), on renders of
// the simulated rig: the real pair, the same pair swapped, and an untextured pair.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "core/pipeline/pair_orientation.h"
#include "core/pipeline/reconstruct.h"
#include "core/sim/renderer.h"
#include "core/sim/simulation.h"

namespace fabricqa {
namespace {

struct RenderedSpecimen {
  cv::Mat left, right;
  StereoCalibration calibration;
};

RenderedSpecimen Render(const std::string& texture) {
  sim::SimulationSpec spec;
  spec.scene = "pilling";
  spec.rig.scale = 0.25;
  spec.specimen.texture = texture;
  spec.specimen.pilling_grade = 3;
  spec.seed = 11;
  spec = spec.Seeded();
  const sim::VirtualRig rig(spec.rig);
  const auto scene = sim::BuildSpecimenScene(spec, rig);
  const sim::RenderedPair pair = sim::Renderer(rig, spec.render).RenderPair(*scene, 3);
  return {pair.left.image, pair.right.image, rig.Calibration()};
}

PairOrientation Check(const RenderedSpecimen& s, bool swap) {
  return CheckPairOrientation(swap ? s.right : s.left, swap ? s.left : s.right, s.calibration, 250, 480);
}

TEST(PairOrientation, TellsTheRealPairFromTheSwappedOne) {
  for (const char* texture : {"knit", "plain_weave", "print"}) {
    const RenderedSpecimen s = Render(texture);
    const PairOrientation as_taken = Check(s, false);
    const PairOrientation swapped = Check(s, true);
    EXPECT_FALSE(as_taken.swapped) << texture << ": as given " << as_taken.as_given_share << ", swapped "
                                   << as_taken.swapped_share;
    EXPECT_GT(as_taken.as_given_share, 0.05) << texture;
    EXPECT_TRUE(swapped.swapped) << texture << ": as given " << swapped.as_given_share << ", swapped "
                                 << swapped.swapped_share;
  }
}

TEST(PairOrientation, AnUntexturedPairIsNotCalledSwapped) {
  sim::RigSpec rig_spec;
  rig_spec.scale = 0.25;
  const sim::VirtualRig rig(rig_spec);
  const cv::Mat grey(rig.Calibration().image_size, CV_8UC3, cv::Scalar::all(128));
  const PairOrientation o = CheckPairOrientation(grey, grey, rig.Calibration(), 250, 480);
  EXPECT_FALSE(o.swapped);
  EXPECT_LT(o.as_given_share, 0.01);
  EXPECT_LT(o.swapped_share, 0.01);
}

}  // namespace
}  // namespace fabricqa
