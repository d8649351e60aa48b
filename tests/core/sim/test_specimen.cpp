#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"
#include "core/sim/specimen.h"

namespace fabricqa::sim {
namespace {

SpecimenSpec Spec(double severity, double grade, const std::string& texture = "plain_weave", uint64_t seed = 7) {
  SpecimenSpec s;
  s.texture = texture;
  s.wrinkle_severity = severity;
  s.pilling_grade = grade;
  s.seed = seed;
  return s;
}

TEST(Specimen, SameSeedSameSpecimenOtherSeedOther) {
  const Specimen a = GenerateSpecimen(Spec(0.6, 2.5));
  const Specimen b = GenerateSpecimen(Spec(0.6, 2.5));
  const Specimen c = GenerateSpecimen(Spec(0.6, 2.5, "plain_weave", 8));
  ASSERT_EQ(a.pills().size(), b.pills().size());
  ASSERT_EQ(a.wrinkles().size(), b.wrinkles().size());
  for (double x = -100; x <= 100; x += 7.3) {
    for (double y = -70; y <= 70; y += 5.1) {
      EXPECT_EQ(a.Height(x, y), b.Height(x, y));
      EXPECT_EQ(a.Albedo(x, y), b.Albedo(x, y));
    }
  }
  double differ = 0;
  for (double x = -100; x <= 100; x += 7.3) differ += std::abs(a.Height(x, 3) - c.Height(x, 3));
  EXPECT_GT(differ, 0.1);
}

TEST(Specimen, SeverityAndGradeDriveWrinklesAndPills) {
  const Specimen smooth = GenerateSpecimen(Spec(0, 5));
  EXPECT_TRUE(smooth.wrinkles().empty());
  EXPECT_TRUE(smooth.pills().empty());
  EXPECT_TRUE(smooth.fuzz().empty());
  std::size_t last_pills = 0;
  double last_amplitude = 0;
  for (double grade : {4.0, 3.0, 2.0, 1.0}) {
    const Specimen s = GenerateSpecimen(Spec(0, grade));
    EXPECT_GT(s.pills().size(), last_pills) << "grade " << grade;
    last_pills = s.pills().size();
    for (const TruthPill& p : s.pills()) {
      EXPECT_GE(p.height_mm, 0.3);
      EXPECT_LE(p.height_mm, 1.5);
      EXPECT_GE(2 * p.radius_mm, 0.5);
      EXPECT_LE(2 * p.radius_mm, 4.0);
      EXPECT_GT(p.area_mm2, 0);
    }
  }
  EXPECT_GT(last_pills, 150u);
  for (double severity : {0.25, 0.5, 0.75, 1.0}) {
    const Specimen s = GenerateSpecimen(Spec(severity, 5));
    double mean = 0;
    for (const TruthWrinkle& w : s.wrinkles()) mean += w.amplitude_mm / s.wrinkles().size();
    EXPECT_GT(mean, last_amplitude) << "severity " << severity;
    last_amplitude = mean;
  }
  EXPECT_GT(last_amplitude, 0.9);
  EXPECT_LT(last_amplitude, 1.6);
}

TEST(Specimen, PillTruthMatchesTheSurface) {
  const Specimen s = GenerateSpecimen(Spec(0, 2));
  ASSERT_FALSE(s.pills().empty());
  const double a = s.relief_amplitude_mm();
  for (std::size_t i = 0; i < s.pills().size(); i += 17) {
    const TruthPill& p = s.pills()[i];
    const double x = p.center_mm.x, y = p.center_mm.y;
    // Height minus the base, relief and fuzz under it is exactly the pill.
    const double pill = s.Height(x, y) - s.BaseHeight(x, y) - s.ReliefHeight(x, y) - s.FuzzHeight(x, y);
    EXPECT_NEAR(pill, p.height_mm, 1e-9);
    // Footprint above the reference level, counted on a fine grid.
    const double step = p.radius_mm / 100;
    int inside = 0;
    for (double dy = -p.radius_mm; dy <= p.radius_mm; dy += step)
      for (double dx = -p.radius_mm; dx <= p.radius_mm; dx += step)
        inside += s.PillHeight(x + dx, y + dy) > a ? 1 : 0;
    EXPECT_NEAR(inside * step * step, p.area_mm2, 0.03 * p.area_mm2);
  }
}

// The crest is the relief's highest point (below the amplitude for every texture: the amplitude
// bounds the relief, plain weave peaks at 0.4 of it), and the crest area is the footprint above it.
TEST(Specimen, PillAreaAboveTheCrestIsTheFootprintAboveTheHighestYarn) {
  for (const char* texture : {"plain_weave", "twill", "knit"}) {
    SpecimenSpec spec = Spec(0, 2);
    spec.texture = texture;
    const Specimen s = GenerateSpecimen(spec);
    double highest = -1;
    for (double y = -20; y <= 20; y += 0.01)
      for (double x = -3; x <= 3; x += 0.01) highest = std::max(highest, s.ReliefHeight(x, y));
    EXPECT_NEAR(s.relief_crest_mm(), highest, 0.002 * s.relief_amplitude_mm()) << texture;
    EXPECT_LT(s.relief_crest_mm(), 0.9 * s.relief_amplitude_mm()) << texture;
    ASSERT_FALSE(s.pills().empty());
    for (std::size_t i = 0; i < s.pills().size(); i += 23) {
      const TruthPill& p = s.pills()[i];
      const double step = p.radius_mm / 100;
      int inside = 0;
      for (double dy = -p.radius_mm; dy <= p.radius_mm; dy += step)
        for (double dx = -p.radius_mm; dx <= p.radius_mm; dx += step)
          inside += s.PillHeight(p.center_mm.x + dx, p.center_mm.y + dy) > s.relief_crest_mm() ? 1 : 0;
      EXPECT_NEAR(inside * step * step, p.area_above_crest_mm2, 0.03 * p.area_above_crest_mm2) << texture;
      EXPECT_GT(p.area_above_crest_mm2, p.area_mm2);
    }
  }
}

TEST(Specimen, WrinkleTruthLiesOnTheCrest) {
  const Specimen s = GenerateSpecimen(Spec(0.8, 5));
  ASSERT_GT(s.wrinkles().size(), 10u);
  for (std::size_t i = 0; i < s.wrinkles().size(); ++i) {
    const TruthWrinkle& w = s.wrinkles()[i];
    const std::size_t m = w.polyline_mm.size() / 2;
    const cv::Point2d mid = w.polyline_mm[m];
    const double sign = w.type == WrinkleType::kRidge ? 1 : -1;
    // At mid-length the crest carries the full amplitude...
    EXPECT_NEAR(s.SingleWrinkleHeight(i, mid.x, mid.y), sign * w.amplitude_mm, 1e-9);
    // ...falls off across the wrinkle and is zero beyond half its width.
    const cv::Point2d dir = w.polyline_mm[m + 1] - w.polyline_mm[m - 1];
    const cv::Point2d normal = cv::Point2d(-dir.y, dir.x) * (1.0 / cv::norm(dir));
    const double beside = s.SingleWrinkleHeight(i, mid.x + normal.x * 0.25 * w.width_mm, mid.y + normal.y * 0.25 * w.width_mm);
    EXPECT_GT(sign * beside, 0);
    EXPECT_LT(sign * beside, w.amplitude_mm);
    EXPECT_EQ(s.SingleWrinkleHeight(i, mid.x + normal.x * 0.51 * w.width_mm, mid.y + normal.y * 0.51 * w.width_mm), 0.0);
    // Its ends fade out.
    EXPECT_NEAR(s.SingleWrinkleHeight(i, w.polyline_mm.front().x, w.polyline_mm.front().y), 0.0, 1e-6);
  }
}

TEST(Specimen, HeightMapTruthIsTheHeightFunction) {
  SpecimenSpec spec = Spec(0.5, 3, "knit");
  spec.tilt_deg = 4;
  spec.drape_mm = 3;
  const Specimen s = GenerateSpecimen(spec);
  const HeightMap map = SampleHeightMap(s, 0.25);
  ASSERT_FALSE(map.empty());
  EXPECT_EQ(map.cols(), 1016);
  double worst = 0;
  for (int r = 0; r < map.rows(); r += 3) {
    for (int c = 0; c < map.cols(); c += 5) {
      const cv::Point2d p = map.PlanePoint(c, r);
      worst = std::max(worst, std::abs(map.height_mm.at<float>(r, c) - s.Height(p.x, p.y)));
    }
  }
  EXPECT_LT(worst, 1e-5);
  // Everything rests on or above the table.
  double min_h = 1e9;
  cv::minMaxLoc(map.height_mm, &min_h);
  EXPECT_GE(min_h, 0.0);
  // The table frame maps straight onto the identity plane pose.
  const cv::Vec3d x = map.ToLeftCamera(0, 0, 1.0);
  EXPECT_NEAR(x[2], -1.0, 1e-12);
}

TEST(Specimen, TexturesAreTexturedAtFibreScale) {
  for (const std::string& name : TextureNames()) {
    const Specimen s = GenerateSpecimen(Spec(0, 5, name));
    // Albedo contrast over 0.05 mm steps: the matcher's window at full resolution.
    double sum = 0, sum2 = 0;
    int n = 0;
    for (double x = 10; x < 11; x += 0.05)
      for (double y = 10; y < 11; y += 0.05) {
        const cv::Vec3f a = s.Albedo(x, y, 0.07);
        const double g = (a[0] + a[1] + a[2]) / 3;
        sum += g, sum2 += g * g, ++n;
      }
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    EXPECT_GT(sd / mean, 0.03) << name;
    if (name == "solid_dark") {
      EXPECT_LT(mean, 0.08);
    }
  }
}

TEST(Specimen, BadSpecsAreRejectedByName) {
  auto expect_usage = [](SpecimenSpec s, const std::string& word) {
    try {
      GenerateSpecimen(s);
      FAIL() << "accepted a bad " << word;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kUsage);
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  SpecimenSpec s;
  s.texture = "velvet";
  expect_usage(s, "texture");
  s = {};
  s.wrinkle_severity = 1.5;
  expect_usage(s, "wrinkle_severity");
  s = {};
  s.pilling_grade = 3.3;
  expect_usage(s, "pilling_grade");
  s = {};
  s.pilling_grade = 0;
  expect_usage(s, "pilling_grade");
  s = {};
  s.size_mm.width = 5;
  expect_usage(s, "width_mm");
}

}  // namespace
}  // namespace fabricqa::sim
