// The TM124 grade model: fitting, its statistics, the model file, triplicates.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json.h"
#include "core/wrinkle/smoothness_model.h"

namespace fabricqa {
namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "fabricqa_test_smoothness";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(SmoothnessModel, FitOnTable51ReproducesTheThesisCorrelations) {
  const auto table = ThesisTable51Specimens();
  ASSERT_EQ(table.size(), 10u);
  for (const std::vector<std::string>& features :
       std::vector<std::vector<std::string>>{{"amplitude_mm"}, {"density_mm_per_cm2"}, {"sharpness"},
                                             {"amplitude_mm", "density_mm_per_cm2"},
                                             {"amplitude_mm", "density_mm_per_cm2", "sharpness"}}) {
    const SmoothnessModel m = FitSmoothnessModel(table, features, "t", "METHOD.md Table 5.1");
    std::string names;
    for (const auto& f : features) names += f + " ";
    std::printf("%-45s R2 %.3f rmse %.3f LOO rmse %.3f max %.3f intercept %.3f\n", names.c_str(), m.fit.r2,
                m.fit.rmse, m.fit.loo_rmse, m.fit.loo_max_abs_error, m.intercept);
    EXPECT_GE(m.fit.loo_rmse, m.fit.rmse - 1e-9);  // out-of-sample error is never smaller
  }
  const SmoothnessModel m = FitSmoothnessModel(table, {"density_mm_per_cm2"}, "t", "t");
  // The thesis reports R^2 = 0.86 (amplitude), 0.68 (sharpness), 0.93 (density) without saying
  // how; linear least squares on the table's rounded values gives 0.90 / 0.74 / 0.90. Within
  // 0.06 of each, and the same order (sharpness clearly the weakest): the table is transcribed
  // right.
  ASSERT_EQ(m.fit.r2_per_feature.size(), 3u);
  for (const auto& [name, r2] : m.fit.r2_per_feature) {
    const double thesis = name == "amplitude_mm" ? 0.86 : name == "sharpness" ? 0.68 : 0.93;
    EXPECT_NEAR(r2, thesis, 0.06) << name;
    if (name == "sharpness") {
      EXPECT_LT(r2, 0.8);
    }
  }
  EXPECT_NEAR(m.fit.r2, 0.895, 0.005);
  EXPECT_LT(m.coefficients[0], 0);  // more wrinkles, lower grade
}

TEST(SmoothnessModel, NearestReplicaGrade) {
  EXPECT_EQ(NearestReplicaGrade(1.0), 1);
  EXPECT_EQ(NearestReplicaGrade(1.49), 1);
  EXPECT_EQ(NearestReplicaGrade(1.51), 2);
  EXPECT_EQ(NearestReplicaGrade(3.2), 3);
  EXPECT_EQ(NearestReplicaGrade(3.3), 3.5);
  EXPECT_EQ(NearestReplicaGrade(3.74), 3.5);
  EXPECT_EQ(NearestReplicaGrade(3.76), 4);
  EXPECT_EQ(NearestReplicaGrade(4.49), 4);
  EXPECT_EQ(NearestReplicaGrade(4.51), 5);
  EXPECT_EQ(NearestReplicaGrade(5.0), 5);
}

TEST(SmoothnessModel, NoWrinkleIsGradeFiveAndMoreWrinklingGradesLower) {
  const SmoothnessModel m =
      FitSmoothnessModel(ThesisTable51Specimens(), {"amplitude_mm", "density_mm_per_cm2"}, "t", "t");
  SmoothnessFeatures none;
  none.wrinkle_count = 0;
  none.sharpness = std::nan("");
  EXPECT_EQ(GradeSmoothness(m, none).grade, 5);
  EXPECT_EQ(GradeSmoothness(m, none).score, 5);
  double previous = 6;
  for (double level = 0.05; level <= 1.5; level += 0.1) {
    SmoothnessFeatures f;
    f.wrinkle_count = 5;
    f.amplitude_mm = level;
    f.density_mm_per_cm2 = 0.3 * level;
    const double score = m.Score(f);
    EXPECT_LE(score, previous);
    EXPECT_GE(score, 1.0);
    EXPECT_LE(score, 5.0);
    previous = score;
  }
  EXPECT_EQ(previous, 1.0);  // clamped at the bottom of the scale
}

TEST(SmoothnessModel, JsonRoundTripAndCorruptFilesAreRejected) {
  SmoothnessModel m = FitSmoothnessModel(ThesisTable51Specimens(), {"amplitude_mm"}, "roundtrip", "t");
  m.reproduce = "fabricqa-cli wrinkle-model --fit ...";
  const std::string path = TempPath("model.json");
  WriteSmoothnessModel(path, m);
  const SmoothnessModel back = ReadSmoothnessModel(path);
  EXPECT_EQ(back.name, "roundtrip");
  EXPECT_EQ(back.features, m.features);
  EXPECT_NEAR(back.intercept, m.intercept, 1e-9 * std::abs(m.intercept));
  EXPECT_NEAR(back.coefficients[0], m.coefficients[0], 1e-9 * std::abs(m.coefficients[0]));
  EXPECT_NEAR(back.fit.loo_rmse, m.fit.loo_rmse, 1e-9);
  EXPECT_EQ(back.training_set.size(), 10u);
  EXPECT_EQ(back.reproduce, m.reproduce);

  auto expect_bad = [&](const std::string& text, const std::string& needle) {
    const std::string p = TempPath("bad.json");
    WriteFileAtomically(p, text);
    try {
      ReadSmoothnessModel(p);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  };
  Json j = SmoothnessModelToJson(m);
  expect_bad("{ not json", "bad.json");
  Json other_version = j;
  other_version["format_version"] = 2;
  expect_bad(other_version.Dump(), "format_version 2");
  Json other_format = j;
  other_format["format"] = "fabricqa pilling model";
  expect_bad(other_format.Dump(), "format");
  Json mismatch = j;
  mismatch["coefficients"] = std::vector<double>{1.0, 2.0};
  expect_bad(mismatch.Dump(), "coefficients");
  Json unknown = j;
  unknown["features"] = std::vector<std::string>{"colour"};
  expect_bad(unknown.Dump(), "colour");
}

TEST(SmoothnessModel, RetrainingFromCsvAveragesTheObservers) {
  const std::string csv = TempPath("specimens.csv");
  std::ofstream out(csv);
  out << "# lab specimens, three observers each\n"
         "id,amplitude_mm,sharpness,density_mm_per_cm2,rating_1,rating_2,rating_3\n";
  // rating = 5 - 3 * amplitude exactly, spread over the three observers.
  for (int i = 0; i < 8; ++i) {
    const double a = 0.15 * i + 0.1;
    const double r = 5 - 3 * a;
    out << "s" << i << "," << a << ",0.5," << 0.2 * a << "," << r - 0.25 << "," << r << "," << r + 0.25 << "\n";
  }
  out.close();
  const auto specimens = ReadSmoothnessSpecimensCsv(csv);
  ASSERT_EQ(specimens.size(), 8u);
  EXPECT_EQ(specimens[3].ratings.size(), 3u);
  EXPECT_NEAR(specimens[3].MeanRating(), 5 - 3 * 0.55, 1e-9);
  const SmoothnessModel m = FitSmoothnessModel(specimens, {"amplitude_mm"}, "lab", csv);
  EXPECT_NEAR(m.intercept, 5, 1e-6);
  EXPECT_NEAR(m.coefficients[0], -3, 1e-6);
  EXPECT_NEAR(m.fit.r2, 1, 1e-9);
  EXPECT_LT(m.fit.loo_rmse, 1e-6);

  std::ofstream bad(TempPath("bad.csv"));
  bad << "id,amplitude_mm,sharpness,density_mm_per_cm2,rating_1\nx,abc,0.5,0.1,3\n";
  bad.close();
  EXPECT_THROW(ReadSmoothnessSpecimensCsv(TempPath("bad.csv")), Error);
  std::ofstream noheader(TempPath("noheader.csv"));
  noheader << "id,amplitude_mm\nx,1\n";
  noheader.close();
  EXPECT_THROW(ReadSmoothnessSpecimensCsv(TempPath("noheader.csv")), Error);
  // Too few specimens for a leave-one-out check.
  std::vector<SmoothnessSpecimen> two(specimens.begin(), specimens.begin() + 2);
  EXPECT_THROW(FitSmoothnessModel(two, {"amplitude_mm"}, "x", "x"), Error);
  // A rating off the scale.
  auto off = specimens;
  off[0].ratings = {6};
  EXPECT_THROW(FitSmoothnessModel(off, {"amplitude_mm"}, "x", "x"), Error);
}

TEST(SmoothnessModel, TriplicateAveragesTheThreeGradesToATenth) {
  SmoothnessModel m;
  m.name = "linear in amplitude";
  m.features = {"amplitude_mm"};
  m.intercept = 5;
  m.coefficients = {-3};
  auto specimen = [](double a) {
    SmoothnessFeatures f;
    f.amplitude_mm = a;
    f.wrinkle_count = 3;
    return f;
  };
  // Scores 3.8, 3.2, 2.9 -> replica grades 4, 3, 3 -> mean 3.333 -> reported 3.3.
  const TriplicateSmoothness t = GradeTriplicate(m, {specimen(0.4), specimen(0.6), specimen(0.7)});
  ASSERT_EQ(t.specimens.size(), 3u);
  EXPECT_NEAR(t.specimens[0].score, 3.8, 1e-9);
  EXPECT_EQ(t.specimens[0].grade, 4);
  EXPECT_EQ(t.specimens[1].grade, 3);
  EXPECT_EQ(t.specimens[2].grade, 3);
  EXPECT_NEAR(t.mean_grade, 10.0 / 3.0, 1e-9);
  EXPECT_NEAR(t.reported_grade, 3.3, 1e-9);
  EXPECT_NEAR(t.mean_score, (3.8 + 3.2 + 2.9) / 3, 1e-9);
  EXPECT_THROW(GradeTriplicate(m, {specimen(0.4)}), Error);
}

}  // namespace
}  // namespace fabricqa
