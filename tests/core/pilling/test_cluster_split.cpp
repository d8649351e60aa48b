// Clusters split at saddles and pills cut down to their domes (core/pilling/cluster_split.h),
// through MeasurePilling on synthetic surfaces whose content is known.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "core/common/error.h"
#include "core/pilling/measure_pilling.h"
#include "tests/core/pilling/synthetic_surface.h"

namespace fabricqa {
namespace {

using testing::SyntheticPill;
using testing::SyntheticSurface;

double Bump(double height, double radius, cv::Point2d d) {
  const double u = (d.x * d.x + d.y * d.y) / (radius * radius);
  return u < 1 ? height * (1 - u) * (1 - u) : 0.0;
}

// A wide, low fuzz patch added to the map (heights summed, as the simulator does).
struct Patch {
  cv::Point2d center_mm;
  double height_mm = 0.1, radius_mm = 8.0;
  double At(cv::Point2d p) const { return Bump(height_mm, radius_mm, p - center_mm); }
  void AddTo(HeightMap& map) const {
    for (int r = 0; r < map.rows(); ++r)
      for (int c = 0; c < map.cols(); ++c)
        map.height_mm.at<float>(r, c) += static_cast<float>(At(map.PlanePoint(c, r)));
  }
};

// The simulator's kind of surface: yarn relief continuing over everything, a little noise.
SyntheticSurface AdditiveSurface() {
  SyntheticSurface s;
  s.cols = 900;
  s.rows = 700;
  s.relief_mm = 0.05;
  s.relief_period_mm = 1.2;
  s.noise_mm = 0.002;
  s.relief_over_pills = true;
  s.seed = 23;
  return s;
}

std::vector<const FibreCluster*> PillsNear(const PillingResult& r, cv::Point2d mm, double within_mm) {
  std::vector<const FibreCluster*> found;
  for (const auto& c : r.clusters)
    if (c.kind == ClusterKind::kPill && cv::norm(c.center_mm - mm) < within_mm) found.push_back(&c);
  return found;
}

PillingOptions Unsplit() {
  PillingOptions o;
  o.split_prominence_mm = 5;  // no peak stands that far above a saddle
  o.pill_on_patch_base = false;
  return o;
}

// Two pills 4.4 mm apart whose feet do not touch, joined above the plane by the patch they both
// stand on: two pills, each with its own height (its top above the fabric, the patch included).
TEST(ClusterSplit, TwoPillsJoinedByAPatchAreTwoPills) {
  SyntheticSurface s = AdditiveSurface();
  const cv::Point2d centre(45.3, 35.1);
  s.pills = {{centre + cv::Point2d(-2.2, 0.3), 0.9, 1.5}, {centre + cv::Point2d(2.2, -0.3), 0.6, 1.4}};
  const Patch patch{centre, 0.1, 8.0};
  HeightMap map = s.Build();
  patch.AddTo(map);

  const PillingResult unsplit = MeasurePilling(map, Unsplit());
  EXPECT_EQ(PillsNear(unsplit, centre, 6.0).size(), 1u);  // the merge the split undoes

  const PillingResult r = MeasurePilling(map, PillingOptions{});
  EXPECT_EQ(PillsNear(r, centre, 6.0).size(), 2u);
  for (const SyntheticPill& p : s.pills) {
    const auto near = PillsNear(r, p.center_mm, 0.5 * p.radius_mm);
    ASSERT_EQ(near.size(), 1u) << "pill at " << p.center_mm;
    const double truth = p.height_mm + patch.At(p.center_mm);
    std::cout << "pill " << p.height_mm << " on the patch: height " << near[0]->height_mm << " (truth " << truth
              << "), area " << near[0]->area_mm2 << " (dome " << p.AreaAbove(s.relief_mm) << ")\n";
    EXPECT_NEAR(near[0]->height_mm, truth, 0.03);
    EXPECT_NEAR(near[0]->area_mm2, p.AreaAbove(s.relief_mm), 0.1 * p.AreaAbove(s.relief_mm));
  }
}

// A pill on the flank of a patch (the patch rises under it by 0.03 mm from one side to the
// other): its area is its dome's above the yarn crests, not the patch's part above the plane;
// that part is fuzz, and the clusters' total area stays what it was.
TEST(ClusterSplit, PillOnAPatchHasItsDomesArea) {
  SyntheticSurface s = AdditiveSurface();
  const cv::Point2d at(40.2, 33.7);
  s.pills = {{at, 0.7, 1.5}};
  const Patch patch{at + cv::Point2d(2.5, 1.0), 0.1, 7.0};
  HeightMap map = s.Build();
  patch.AddTo(map);
  const double dome_area = s.pills[0].AreaAbove(s.relief_mm);

  const PillingResult whole = MeasurePilling(map, Unsplit());
  const auto before = PillsNear(whole, at, 5.0);  // its centroid lies towards the patch
  ASSERT_EQ(before.size(), 1u);
  EXPECT_GT(before[0]->area_mm2, 3 * dome_area);  // the patch counted in

  const PillingResult r = MeasurePilling(map, PillingOptions{});
  const auto pill = PillsNear(r, at, 0.5);
  ASSERT_EQ(pill.size(), 1u);
  std::cout << "pill on a patch: area " << pill[0]->area_mm2 << " (dome " << dome_area << ", whole cluster "
            << before[0]->area_mm2 << "), fuzz clusters " << r.features.fuzz_count << "\n";
  EXPECT_NEAR(pill[0]->area_mm2, dome_area, 0.1 * dome_area);
  EXPECT_NEAR(pill[0]->height_mm, 0.7 + patch.At(at), 0.03);
  EXPECT_EQ(r.features.pill_count, 1);
  EXPECT_GE(r.features.fuzz_count, 1);
  EXPECT_NEAR(r.features.Sa_mm2, whole.features.Sa_mm2, 0.03 * whole.features.Sa_mm2);
}

// Wide pills (flat tops) under the simulator's coarsest relief (knit) and noise, with the relief
// hidden under them (a fibre ball) and continuing over them. On the de-textured surface a hidden
// relief leaves its negative on a pill's top, bumps that stand above split_prominence_mm there;
// the split must show on the leveled surface too, where they are not. Every pill stays one
// cluster, and no fuzz is cut off it.
TEST(ClusterSplit, SinglePillsAreNotSplitByYarnRelief) {
  for (const bool over : {false, true}) {
    SyntheticSurface s;
    s.cols = 900;
    s.rows = 700;
    s.relief_mm = 0.12;  // the simulator's knit
    s.relief_period_mm = 1.6;
    s.noise_mm = 0.005;
    s.relief_over_pills = over;
    s.seed = 31;
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> height(0.4, 1.0), radius(2.5, 3.5), jitter(-1.0, 1.0);
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i)
        s.pills.push_back({{10 + 15.0 * i + jitter(rng), 10 + 16.0 * j + jitter(rng)}, height(rng), radius(rng)});
    const HeightMap map = s.Build();
    const PillingResult r = MeasurePilling(map, PillingOptions{});
    const PillingResult unsplit = MeasurePilling(map, Unsplit());
    EXPECT_EQ(r.features.pill_count, static_cast<int>(s.pills.size())) << (over ? "relief over" : "relief hidden");
    // Where a fibre ball hides the relief, the de-textured surface's negative relief leaves
    // pieces of a flank below the plane (fuzz clusters of their own); none is added.
    EXPECT_EQ(r.features.fuzz_count, unsplit.features.fuzz_count) << (over ? "relief over" : "relief hidden");
    for (const SyntheticPill& p : s.pills) {
      EXPECT_EQ(PillsNear(r, p.center_mm, p.radius_mm).size(), 1u) << "pill at " << p.center_mm << " h " << p.height_mm << " R " << p.radius_mm;
    }
  }
}

TEST(ClusterSplit, CheckRefusesANonPositiveProminence) {
  PillingOptions o;
  o.split_prominence_mm = 0;
  EXPECT_THROW(o.Check(), Error);
}

}  // namespace
}  // namespace fabricqa
