#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/common/error.h"
#include "core/common/json.h"
#include "core/grade/cross_validation.h"
#include "core/grade/feature_table.h"
#include "core/grade/grade_model.h"
#include "core/grade/grade_scale.h"
#include "core/grade/grading_resolution.h"
#include "core/grade/projection.h"

namespace fabricqa {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fqa_grade_" + name)).string();
}

// Specimens whose six features drift monotonically with the grade, with per-specimen noise
// `noise` (in units of the spacing between adjacent grades) and an unrelated nuisance feature.
FeatureTable SyntheticTable(GradeScale scale, int per_grade, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  FeatureTable t;
  t.feature_names = {"Rq_mm", "Sk", "tp", "Np_per_cm2", "Sa_percent", "Ha_mm"};
  const auto& grades = GetScale(scale).grades;
  for (std::size_t g = 0; g < grades.size(); ++g) {
    const double s = static_cast<double>(g);  // severity step
    for (int k = 0; k < per_grade; ++k) {
      std::vector<double> v = {0.05 + 0.01 * (s + noise * n01(rng)), 0.5 + 0.4 * (s + noise * n01(rng)),
                               0.01 + 0.01 * (s + noise * n01(rng)), 0.3 * (s + noise * n01(rng)),
                               0.5 * s * s + 0.3 * noise * n01(rng), 3.0 * n01(rng)};
      t.values.push_back(v);
      t.grade_labels.push_back(FormatGrade(scale, grades[g]));
      t.specimen_ids.push_back("s" + std::to_string(g) + "_" + std::to_string(k));
      t.textures.push_back(k % 3 == 0 ? "knit" : k % 3 == 1 ? "twill" : "plain_weave");
    }
  }
  return t;
}

TEST(GradeScale, ParsesAndFormatsBothScales) {
  EXPECT_DOUBLE_EQ(ParseGrade(GradeScale::kAstmPilling, "4.5"), 4.5);
  EXPECT_DOUBLE_EQ(ParseGrade(GradeScale::kAstmPilling, "3-4"), 3.5);
  EXPECT_DOUBLE_EQ(ParseGrade(GradeScale::kCottonFuzzing, "F3"), 3.0);
  EXPECT_DOUBLE_EQ(ParseGrade(GradeScale::kCottonFuzzing, "5"), 5.0);
  EXPECT_EQ(FormatGrade(GradeScale::kCottonFuzzing, 2), "F2");
  EXPECT_EQ(FormatGrade(GradeScale::kAstmPilling, 3.5), "3.5");
  EXPECT_THROW(ParseGrade(GradeScale::kAstmPilling, "4.25"), Error);
  EXPECT_THROW(ParseGrade(GradeScale::kAstmPilling, "6"), Error);
  EXPECT_THROW(ParseGrade(GradeScale::kCottonFuzzing, "F7"), Error);
  EXPECT_THROW(ParseGrade(GradeScale::kCottonFuzzing, "4.5"), Error);
  EXPECT_EQ(GetScale(GradeScale::kAstmPilling).grades.size(), 9u);
  EXPECT_EQ(GetScale(GradeScale::kCottonFuzzing).grades.size(), 6u);
  EXPECT_THROW(ParseGradeScale("aatcc"), Error);
}

TEST(GradeScale, TriplicateAverageRoundsToTheNearestHalfGrade) {
  const TriplicateGrade a = AverageTriplicate(GradeScale::kAstmPilling, {4, 4, 4.5});
  EXPECT_NEAR(a.mean, 4.1667, 1e-3);
  EXPECT_DOUBLE_EQ(a.reported, 4.0);
  EXPECT_DOUBLE_EQ(AverageTriplicate(GradeScale::kAstmPilling, {4, 4.5, 4.5}).reported, 4.5);
  EXPECT_DOUBLE_EQ(AverageTriplicate(GradeScale::kAstmPilling, {3, 4, 5}).reported, 4.0);
  EXPECT_DOUBLE_EQ(AverageTriplicate(GradeScale::kAstmPilling, {2, 2.5, 3.5}).reported, 2.5);
  EXPECT_DOUBLE_EQ(AverageTriplicate(GradeScale::kCottonFuzzing, {3, 4, 4}).reported, 4.0);
  EXPECT_DOUBLE_EQ(AverageTriplicate(GradeScale::kCottonFuzzing, {3, 3, 4}).reported, 3.0);
  EXPECT_DOUBLE_EQ(RoundToHalfGrade(3.25), 3.5);
  EXPECT_THROW(AverageTriplicate(GradeScale::kAstmPilling, {}), Error);
}

TEST(GradingResolution, WarnsAboveTheLimitOnly) {
  // Full (0.10 mm) and half (0.20 mm) resolution grade without a warning; quarter (0.40 mm) warns.
  EXPECT_TRUE(GradingResolutionWarnings(0.10).empty());
  EXPECT_TRUE(GradingResolutionWarnings(0.20).empty());
  EXPECT_TRUE(GradingResolutionWarnings(kMaxGradingSpacingMm).empty());
  const auto warnings = GradingResolutionWarnings(0.40);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("0.40 mm"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("0.25 mm"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("not reliable"), std::string::npos) << warnings[0];
  EXPECT_EQ(GradingResolutionWarnings(0.26).size(), 1u);
  EXPECT_TRUE(GradingResolutionWarnings(std::nan("")).empty());  // no spacing known: nothing to say
}

TEST(FeatureTable, RoundTripsAndRejectsBadCells) {
  const FeatureTable t = SyntheticTable(GradeScale::kCottonFuzzing, 2, 0.1, 1);
  const std::string path = TempPath("table.csv");
  WriteFeatureTable(path, t);
  const FeatureTable back = ReadFeatureTable(path);
  ASSERT_EQ(back.size(), t.size());
  EXPECT_EQ(back.feature_names, t.feature_names);
  EXPECT_EQ(back.grade_labels[3], t.grade_labels[3]);
  EXPECT_EQ(back.textures[1], "twill");
  EXPECT_NEAR(back.values[5][2], t.values[5][2], 1e-8);
  const FeatureTable two = back.Select({"Ha_mm", "Rq_mm"});
  EXPECT_DOUBLE_EQ(two.values[0][1], back.values[0][0]);
  EXPECT_THROW(back.Select({"nope"}), Error);

  std::ofstream(TempPath("bad.csv")) << "specimen,grade,Rq_mm\na,4,0.1\nb,3,abc\n";
  try {
    ReadFeatureTable(TempPath("bad.csv"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::ofstream(TempPath("nograde.csv")) << "specimen,Rq_mm\na,0.1\n";
  EXPECT_THROW(ReadFeatureTable(TempPath("nograde.csv")), Error);
  EXPECT_THROW(ReadFeatureTable(TempPath("does_not_exist.csv")), Error);

  const std::string append = TempPath("append.csv");
  std::filesystem::remove(append);
  AppendFeatureRow(append, {"a", "b"}, "x1", "4", "knit", {1, 2});
  AppendFeatureRow(append, {"a", "b"}, "x2", "3.5", "knit", {3, 4});
  EXPECT_EQ(ReadFeatureTable(append).size(), 2u);
  EXPECT_THROW(AppendFeatureRow(append, {"a", "c"}, "x3", "3", "", {1, 2}), Error);
  // A measurement that writes more features than the file has (features added since the table
  // was begun) appends the file's columns only.
  AppendFeatureRow(append, {"c", "b", "a"}, "x4", "3", "twill", {9, 8, 7});
  const FeatureTable grown = ReadFeatureTable(append);
  ASSERT_EQ(grown.size(), 3u);
  EXPECT_EQ(grown.feature_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(grown.values[2], (std::vector<double>{7, 8}));
}

TEST(Projection, LdaFindsTheDiscriminantAndIgnoresTheNuisanceFeature) {
  const FeatureTable t = SyntheticTable(GradeScale::kCottonFuzzing, 8, 0.2, 2);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(t.size()), 6);
  std::vector<int> labels;
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (int k = 0; k < 6; ++k) x(static_cast<Eigen::Index>(i), k) = t.values[i][static_cast<std::size_t>(k)];
    labels.push_back(static_cast<int>(i / 8));
  }
  ProjectionOptions lda;
  const Projection p = FitProjection(x, labels, 6, lda);
  EXPECT_EQ(p.output_dims(), 3);
  // The first discriminant hardly uses the nuisance feature (index 5).
  const Eigen::VectorXd w = p.matrix.col(0).normalized();
  EXPECT_LT(std::abs(w[5]), 0.2);
  // Class means are ordered along the first discriminant.
  const Eigen::MatrixXd z = p.Apply(x);
  std::vector<double> means(6, 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) means[i / 8] += z(static_cast<Eigen::Index>(i), 0) / 8.0;
  const double sign = means[5] > means[0] ? 1.0 : -1.0;
  for (int c = 1; c < 6; ++c) EXPECT_GT(sign * (means[static_cast<std::size_t>(c)] - means[static_cast<std::size_t>(c) - 1]), 0.0);

  ProjectionOptions pca;
  pca.method = ProjectionMethod::kPca;
  EXPECT_EQ(FitProjection(x, labels, 6, pca).output_dims(), 3);
  ProjectionOptions kpca;
  kpca.method = ProjectionMethod::kKernelPca;
  const Projection k = FitProjection(x, labels, 6, kpca);
  EXPECT_EQ(k.output_dims(), 3);
  // Kernel PCA coordinates of the training set are centred and ordered by variance.
  const Eigen::MatrixXd zk = k.Apply(x);
  EXPECT_NEAR(zk.col(0).mean(), 0.0, 1e-6);
  EXPECT_GE(zk.col(0).squaredNorm(), zk.col(1).squaredNorm() - 1e-9);
  // Serialization keeps every projection exact.
  for (const Projection* q : {&p, &k}) {
    const Projection back = Projection::FromJson(Json::Parse(q->ToJson().Dump()));
    EXPECT_LT((back.Apply(x) - q->Apply(x)).cwiseAbs().maxCoeff(), 1e-6);  // JSON keeps ~12 digits
  }
}

TEST(GradeModel, TrainsPredictsAndRoundTripsThroughItsFile) {
  const FeatureTable t = SyntheticTable(GradeScale::kAstmPilling, 6, 0.15, 3);
  GradeTrainOptions options;
  const GradeModel model = GradeModel::Train(t, options);
  int correct = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const GradePrediction p = model.Predict(t.values[i]);
    correct += p.label == t.grade_labels[i] ? 1 : 0;
    ASSERT_EQ(p.probabilities.size(), 9u);
    double sum = 0;
    for (double v : p.probabilities) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-6);
  }
  EXPECT_GE(correct, static_cast<int>(t.size()) - 1);
  const std::string path = TempPath("model.json");
  model.Save(path);
  const GradeModel back = GradeModel::Load(path);
  EXPECT_EQ(back.feature_names(), model.feature_names());
  EXPECT_EQ(back.classes(), model.classes());
  for (std::size_t i = 0; i < t.size(); i += 5) {
    EXPECT_EQ(back.Predict(t.values[i]).class_index, model.Predict(t.values[i]).class_index);
  }
  const Json j = Json::ReadFile(path);
  EXPECT_EQ(j.At("format_version").AsInt(), kGradeModelFormatVersion);
  EXPECT_EQ(j.At("scale").AsString(), "astm");
  EXPECT_EQ(j.At("training").At("specimens").AsInt(), 54);
  EXPECT_GT(j.At("svm").At("C").AsDouble(), 0.0);
  EXPECT_THROW(model.Predict({1.0, 2.0}), Error);
}

TEST(GradeModel, BadTrainingSetsAreRejectedWithTheReason) {
  FeatureTable t = SyntheticTable(GradeScale::kAstmPilling, 3, 0.1, 4);
  // Drop every specimen of grade 2.5.
  std::vector<int> keep;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t.grade_labels[i] != "2.5") keep.push_back(static_cast<int>(i));
  }
  try {
    GradeModel::Train(t.Subset(keep), GradeTrainOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("no specimen of grade 2.5"), std::string::npos) << e.what();
  }
  // Whole grades only: the half grades are then the problem.
  GradeTrainOptions whole;
  whole.whole_grades_only = true;
  EXPECT_THROW(GradeModel::Train(t, whole), Error);
  // Fewer specimens than folds.
  const FeatureTable two = SyntheticTable(GradeScale::kCottonFuzzing, 2, 0.1, 5);
  GradeTrainOptions fuzz;
  fuzz.scale = GradeScale::kCottonFuzzing;
  try {
    EvaluateRepeatedCrossValidation(two, fuzz, CrossValidationOptions{});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than the 3 cross-validation folds"), std::string::npos) << e.what();
  }
}

TEST(GradeModel, CorruptOrOtherVersionFilesLeaveTheActiveModelActive) {
  const FeatureTable t = SyntheticTable(GradeScale::kCottonFuzzing, 4, 0.1, 6);
  GradeTrainOptions options;
  options.scale = GradeScale::kCottonFuzzing;
  const std::string good = TempPath("good.json");
  GradeModel::Train(t, options).Save(good);
  ActiveGradeModel active;
  active.Load(good);
  ASSERT_NE(active.current(), nullptr);
  const auto before = active.current();

  Json j = Json::ReadFile(good);
  j["format_version"] = 99;
  const std::string other = TempPath("v99.json");
  std::ofstream(other) << j.Dump();
  try {
    active.Load(other);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("format version 99"), std::string::npos) << e.what();
  }
  Json broken = Json::ReadFile(good);
  broken["svm"]["libsvm_model"] = "svm_type c_svc\nkernel_type rbf\nnr_class banana\nSV\n";
  const std::string corrupt = TempPath("corrupt.json");
  std::ofstream(corrupt) << broken.Dump();
  EXPECT_THROW(active.Load(corrupt), Error);
  std::ofstream(TempPath("truncated.json")) << Json::ReadFile(good).Dump().substr(0, 200);
  EXPECT_THROW(active.Load(TempPath("truncated.json")), Error);
  EXPECT_EQ(active.current(), before);
  EXPECT_EQ(active.current_path(), good);
}

TEST(CrossValidation, CountsFollowTable52) {
  const FeatureTable t = SyntheticTable(GradeScale::kCottonFuzzing, 6, 0.15, 7);
  GradeTrainOptions options;
  options.scale = GradeScale::kCottonFuzzing;
  CrossValidationOptions cv;
  const CrossValidationReport r = EvaluateRepeatedCrossValidation(t, options, cv);
  EXPECT_EQ(r.predictions, 36 * 10);
  for (const auto& k : r.per_class) {
    EXPECT_EQ(k.tp + k.fn, 6 * 10);   // each specimen is tested once per repetition
    EXPECT_EQ(k.tp + k.fp + k.fn + k.tn, 36 * 10);
  }
  EXPECT_GE(r.accuracy, 0.95);
  EXPECT_GE(r.within_half_grade, r.accuracy);
  EXPECT_EQ(r.repeat_accuracy.size(), 10u);
  EXPECT_NE(r.TableText().find("| F3 |"), std::string::npos);
  // Same seed, same report.
  const CrossValidationReport again = EvaluateRepeatedCrossValidation(t, options, cv);
  EXPECT_EQ(again.confusion, r.confusion);
}

TEST(CrossValidation, OverlappingGradesAreNotAllCorrect) {
  const FeatureTable t = SyntheticTable(GradeScale::kCottonFuzzing, 6, 1.5, 8);
  GradeTrainOptions options;
  options.scale = GradeScale::kCottonFuzzing;
  CrossValidationOptions cv;
  cv.repeats = 2;
  const CrossValidationReport r = EvaluateRepeatedCrossValidation(t, options, cv);
  EXPECT_LT(r.accuracy, 0.9);
  EXPECT_FALSE(r.misclassified.empty());
}

TEST(CrossValidation, PcaAndKernelPcaAreSelectable) {
  const FeatureTable t = SyntheticTable(GradeScale::kCottonFuzzing, 6, 0.15, 9);
  for (ProjectionMethod m : {ProjectionMethod::kPca, ProjectionMethod::kKernelPca}) {
    GradeTrainOptions options;
    options.scale = GradeScale::kCottonFuzzing;
    options.projection.method = m;
    CrossValidationOptions cv;
    cv.repeats = 2;
    const CrossValidationReport r = EvaluateRepeatedCrossValidation(t, options, cv);
    EXPECT_EQ(r.projection, ProjectionMethodName(m));
    EXPECT_GT(r.accuracy, 0.6) << ProjectionMethodName(m);
  }
}

}  // namespace
}  // namespace fabricqa
