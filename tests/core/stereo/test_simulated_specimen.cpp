// End-to-end surface accuracy of the matcher on specimens of the simulated rig (exact truth), at
// quarter scale so the test stays quick. Tolerances sit between today's results and the failures
// they guard against: a coarse false-match cluster (the plain weave before the flat set-up prior:
// 22 mm RMS), holes over the specimen, a sub-pixel bias.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/core.hpp>

#include "core/pipeline/reconstruct.h"
#include "core/sim/renderer.h"
#include "core/sim/simulation.h"

namespace fabricqa {
namespace {

struct Score {
  double rms_mm = NAN, median_abs_mm = NAN, valid = 0;
};

// Heights of the reconstructed points against the specimen's height function, over the pixels
// where the truth says both cameras see the specimen, away from its rim (as bench/pipeline).
Score ScoreSurface(const cv::Mat& xyz, const cv::Mat& truth_xyz, const sim::Specimen& specimen,
                   const sim::VirtualRig& rig) {
  const cv::Matx33d Rt = rig.world_to_left_R().t();
  const cv::Vec3d t = rig.world_to_left_t();
  const double rim = specimen.edge_zone_mm() + 3.0;
  const cv::Size2d size = specimen.spec().size_mm;
  std::vector<double> errors;
  long considered = 0;
  for (int r = 0; r < xyz.rows; ++r) {
    for (int c = 0; c < xyz.cols; ++c) {
      const cv::Vec3f tp = truth_xyz.at<cv::Vec3f>(r, c);
      if (!std::isfinite(tp[2])) continue;
      const cv::Vec3d tw = Rt * (cv::Vec3d(tp) - t);
      if (std::abs(tw[0]) > size.width / 2 - rim || std::abs(tw[1]) > size.height / 2 - rim) continue;
      const cv::Point2d pr = rig.right().Project(tw);
      if (pr.x < 8 || pr.y < 8 || pr.x > rig.image_size().width - 9 || pr.y > rig.image_size().height - 9) continue;
      ++considered;
      const cv::Vec3f p = xyz.at<cv::Vec3f>(r, c);
      if (!std::isfinite(p[2])) continue;
      const cv::Vec3d w = Rt * (cv::Vec3d(p) - t);
      errors.push_back(-w[2] - specimen.Height(w[0], w[1]));
    }
  }
  Score s;
  if (considered == 0 || errors.empty()) return s;
  s.valid = static_cast<double>(errors.size()) / considered;
  double sq = 0;
  for (double& e : errors) {
    sq += e * e;
    e = std::abs(e);
  }
  s.rms_mm = std::sqrt(sq / errors.size());
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  s.median_abs_mm = errors[errors.size() / 2];
  return s;
}

Score Reconstruct(const std::string& texture, double wrinkle_severity, double pilling_grade) {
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
  return ScoreSurface(rec.xyz_left, pair.left.xyz, scene->specimen(), rig);
}

// Measured 2026-12-13: valid 0.94, RMS 0.24 mm, median 0.083 mm (before the flat set-up prior:
// valid 0.926, RMS 0.26 mm).
TEST(SimulatedSpecimen, PilledKnitAtQuarterScale) {
  const Score s = Reconstruct("knit", 0.0, 2);
  EXPECT_GT(s.valid, 0.90);
  EXPECT_LT(s.rms_mm, 0.35);
  EXPECT_LT(s.median_abs_mm, 0.11);
}

// Measured 2026-12-13: valid 0.940, RMS 0.188 mm, median 0.071 mm (before the flat set-up
// prior: RMS 0.41 mm).
TEST(SimulatedSpecimen, WrinkledPilledPrintAtQuarterScale) {
  const Score s = Reconstruct("print", 0.4, 3);
  EXPECT_GT(s.valid, 0.90);
  EXPECT_LT(s.rms_mm, 0.28);
  EXPECT_LT(s.median_abs_mm, 0.09);
}

}  // namespace
}  // namespace fabricqa
