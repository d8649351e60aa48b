// The Cotton Incorporated fuzzing scale end to end on the simulator's fuzz levels: the specimen
// generator's tufts, the measurement's fuzz features and the shipped model
// resources/models/fuzzing_cotton_v1.json (docs/pilling.md §8).
#include <gtest/gtest.h>

#include <string>

#include "core/grade/grade_model.h"
#include "core/pilling/measure_pilling.h"
#include "core/sim/specimen.h"

namespace fabricqa {
namespace {

const std::string kFuzzingModel = std::string(FABRICQA_SOURCE_DIR) + "/resources/models/fuzzing_cotton_v1.json";

PillingFeatures MeasureLevel(int level, const std::string& texture, uint64_t seed) {
  sim::SpecimenSpec spec;
  spec.texture = texture;
  spec.fuzz_level = level;
  spec.pilling_grade = level == 1 ? 2.0 : level == 2 ? 3.5 : 5.0;  // as fabricqa-bench-pilling --scale fuzz
  spec.size_mm = {80, 60};
  spec.drape_mm = 2;
  spec.seed = seed;
  const sim::Specimen specimen = sim::GenerateSpecimen(spec);
  return MeasurePilling(sim::SampleHeightMap(specimen, 0.1), PillingOptions{}).features;
}

TEST(SimulatedFuzz, LevelSetsTuftsAndLeavesPillsAlone) {
  sim::SpecimenSpec spec;
  spec.size_mm = {80, 60};
  spec.pilling_grade = 3;
  const sim::Specimen none = sim::GenerateSpecimen(spec);
  spec.fuzz_level = 6;
  const sim::Specimen control = sim::GenerateSpecimen(spec);
  spec.fuzz_level = 3;
  const sim::Specimen f3 = sim::GenerateSpecimen(spec);
  spec.fuzz_level = 1;
  const sim::Specimen f1 = sim::GenerateSpecimen(spec);
  EXPECT_TRUE(control.fuzz().empty());
  EXPECT_FALSE(none.fuzz().empty());  // level 0: the pilling grade's wide patches, as before
  EXPECT_GT(f1.fuzz().size(), f3.fuzz().size());
  ASSERT_EQ(f1.pills().size(), none.pills().size());
  for (std::size_t i = 0; i < f1.pills().size(); ++i) EXPECT_EQ(f1.pills()[i].center_mm, none.pills()[i].center_mm);
  for (const auto& t : f1.fuzz()) {
    EXPECT_LE(t.radius_mm, 1.2);
    EXPECT_LT(t.height_mm, 0.25);  // below the pill threshold on its own
  }
  spec.fuzz_level = 7;
  EXPECT_THROW(spec.Check(), Error);
}

// A pill standing on one of the simulator's wide fuzz patches is lifted by it (the height terms
// add up): its truth top (TruthPill::top_above_base_mm) includes the fuzz under it, and that is
// what the measurement reads from the fabric level. The bump amplitude alone (height_mm) is
// lower by the fuzz, up to ~0.1 mm: fabricqa-bench-pilling compared against it until session 3.
TEST(SimulatedFuzz, PillOnAFuzzPatchIsMeasuredToItsTop) {
  sim::SpecimenSpec spec;
  spec.texture = "plain_weave";
  spec.pilling_grade = 1;
  spec.size_mm = {150, 100};
  spec.drape_mm = 2;
  spec.seed = 4;  // several of its pills stand on a fuzz patch clear of the edge margin
  const sim::Specimen specimen = sim::GenerateSpecimen(spec);
  const HeightMap map = sim::SampleHeightMap(specimen, 0.1);
  const PillingResult r = MeasurePilling(map, PillingOptions{});
  const double margin = PillingOptions{}.edge_margin_mm;
  int on_fuzz = 0;
  double max_err = 0, max_lift = 0;
  for (const sim::TruthPill& p : specimen.pills()) {
    const double fuzz = specimen.FuzzHeight(p.center_mm.x, p.center_mm.y);
    EXPECT_GE(p.top_above_base_mm, p.height_mm + fuzz - 1e-9);
    EXPECT_LE(p.top_above_base_mm, p.height_mm + fuzz + 0.01);
    if (fuzz == 0) {
      EXPECT_EQ(p.top_above_base_mm, p.height_mm);
    }
    if (fuzz < 0.03) continue;
    if (std::abs(p.center_mm.x) > 0.5 * spec.size_mm.width - margin - 2 * p.radius_mm ||
        std::abs(p.center_mm.y) > 0.5 * spec.size_mm.height - margin - 2 * p.radius_mm) {
      continue;
    }
    // By the peak: a cluster that takes in the fuzz around the pill has its centroid elsewhere,
    // and one that takes in a neighbouring pill on the same patch has its peak on the higher one.
    const FibreCluster* best = nullptr;
    for (const FibreCluster& c : r.clusters) {
      if (cv::norm(map.PlanePoint(c.peak_px.x, c.peak_px.y) - p.center_mm) < 0.5 * p.radius_mm) best = &c;
    }
    if (!best) continue;
    ++on_fuzz;
    max_err = std::max(max_err, std::abs(best->height_mm - p.top_above_base_mm));
    max_lift = std::max(max_lift, p.top_above_base_mm - p.height_mm);
  }
  ASSERT_GE(on_fuzz, 3);
  EXPECT_LT(max_err, 0.05) << on_fuzz << " pills on fuzz";
  // Against the bump amplitude the same measurement would be off by more than the tolerance.
  EXPECT_GT(max_lift, 0.05) << "max error " << max_err;
}

TEST(FuzzingModel, ShippedModelGradesSimulatedLevels) {
  const GradeModel model = GradeModel::Load(kFuzzingModel);
  ASSERT_EQ(model.scale(), GradeScale::kCottonFuzzing);
  ASSERT_EQ(model.classes().size(), 6u);
  EXPECT_EQ(model.feature_names(), DefaultFuzzingModelFeatures());
  double previous_coverage = -1;
  for (int level : {6, 5, 3, 1}) {
    const PillingFeatures f = MeasureLevel(level, "plain_weave", 900 + level);
    EXPECT_GT(f.fuzz_coverage_percent, previous_coverage) << "F" << level;
    previous_coverage = f.fuzz_coverage_percent;
    const GradePrediction p = model.Predict(PillingFeatureVector(f, model.feature_names()));
    // Adjacent levels overlap (the benchmark's errors are F3 <-> F4); the ends are clear-cut.
    if (level == 6 || level == 1) EXPECT_EQ(p.grade, level) << p.label;
    else EXPECT_NEAR(p.grade, level, 1.0) << p.label;
  }
}

}  // namespace
}  // namespace fabricqa
