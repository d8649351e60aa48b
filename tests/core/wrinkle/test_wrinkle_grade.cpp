// The shipped default grade model on measured synthetic specimens, and its reproducibility.
#include <gtest/gtest.h>

#include <string>

#include "core/wrinkle/smoothness_model.h"
#include "core/wrinkle/synthetic_wrinkles.h"
#include "core/wrinkle/wrinkle_measure.h"

namespace fabricqa {
namespace {

const std::string kModels = std::string(FABRICQA_SOURCE_DIR) + "/resources/models/";

TEST(DefaultSmoothnessModel, IsReproducedByItsCommandFromItsTrainingTable) {
  const SmoothnessModel shipped = ReadSmoothnessModel(kModels + "smoothness_tm124_v1.json");
  EXPECT_EQ(shipped.format_version, kSmoothnessModelFormatVersion);
  EXPECT_EQ(shipped.training_set.size(), 10u);
  EXPECT_NE(shipped.reproduce.find("wrinkle-model --fit"), std::string::npos);
  const SmoothnessModel refit = FitSmoothnessModel(ReadSmoothnessSpecimensCsv(kModels + "thesis_table_5_1.csv"),
                                                   shipped.features, shipped.name, shipped.training_source);
  EXPECT_NEAR(refit.intercept, shipped.intercept, 1e-6);
  ASSERT_EQ(refit.coefficients.size(), shipped.coefficients.size());
  for (std::size_t i = 0; i < refit.coefficients.size(); ++i) {
    EXPECT_NEAR(refit.coefficients[i], shipped.coefficients[i], 1e-6);
  }
  EXPECT_NEAR(refit.fit.loo_rmse, shipped.fit.loo_rmse, 1e-6);
  EXPECT_LT(shipped.fit.loo_rmse, 0.6);  // grade units
}

TEST(DefaultSmoothnessModel, FlatNoisySpecimenIsFiveAndHigherWrinklesGradeLower) {
  const SmoothnessModel model = ReadSmoothnessModel(kModels + "smoothness_tm124_v1.json");
  SyntheticSurfaceSpec flat;
  flat.noise_mm = 0.05;
  flat.texture_amplitude_mm = 0.08;
  const WrinkleResult none = MeasureWrinkles(MakeSyntheticSurface(flat).map);
  const SmoothnessGrade g0 = GradeSmoothness(model, SmoothnessFeaturesOf(none));
  EXPECT_EQ(g0.grade, 5);
  EXPECT_EQ(g0.score, 5);

  double previous_score = 5.0, previous_grade = 5.0;
  for (double amplitude : {0.3, 0.6, 0.9, 1.2}) {
    SyntheticSurfaceSpec spec;
    spec.noise_mm = 0.02;
    for (int i = 0; i < 4; ++i) {
      SyntheticWrinkle w;
      w.a_mm = {10, 12.0 + 20 * i};
      w.b_mm = {110, 18.0 + 20 * i};
      w.amplitude_mm = amplitude;
      w.half_width_mm = 3 + 1.5 * amplitude;
      w.type = i % 2 ? WrinkleType::kValley : WrinkleType::kRidge;
      spec.wrinkles.push_back(w);
    }
    const WrinkleResult r = MeasureWrinkles(MakeSyntheticSurface(spec).map);
    const SmoothnessGrade g = GradeSmoothness(model, SmoothnessFeaturesOf(r));
    // (0.3 mm wrinkles score ~4.6 -> replica 5: Table 5.1's #09 and #10 at 0.31 / 0.34 mm were
    // rated 4 and 4.5.)
    std::printf("amplitude %.1f: measured %.3f mm, score %.2f, grade %.1f\n", amplitude, r.amplitude_mm, g.score, g.grade);
    EXPECT_LT(g.score, previous_score) << amplitude;
    EXPECT_LE(g.grade, previous_grade) << amplitude;
    EXPECT_NEAR(r.amplitude_mm, amplitude, 0.1 * amplitude);
    previous_score = g.score;
    previous_grade = g.grade;
  }
}

}  // namespace
}  // namespace fabricqa
