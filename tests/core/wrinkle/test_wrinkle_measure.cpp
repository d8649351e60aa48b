// Wrinkle measurement against synthetic height maps whose wrinkles are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/error.h"
#include "core/wrinkle/synthetic_wrinkles.h"
#include "core/wrinkle/wrinkle_measure.h"

namespace fabricqa {
namespace {

SyntheticWrinkle Ridge(cv::Point2d a, cv::Point2d b, double amplitude, double half_width,
                       SyntheticWrinkleShape shape = SyntheticWrinkleShape::kSmooth,
                       WrinkleType type = WrinkleType::kRidge) {
  SyntheticWrinkle w;
  w.a_mm = a;
  w.b_mm = b;
  w.amplitude_mm = amplitude;
  w.half_width_mm = half_width;
  w.shape = shape;
  w.type = type;
  return w;
}

void PrintSummary(const char* name, const WrinkleResult& r, const PolylineMatch& m) {
  std::printf("%s: %zu wrinkles (%d ridges, %d valleys), length %.1f mm, A %.3f mm, eta %.3f, "
              "density %.3f mm/cm2, noise %.4f, P %.3f R %.3f\n",
              name, r.wrinkles.size(), r.ridge_count, r.valley_count, r.total_length_mm, r.amplitude_mm,
              r.sharpness, r.density_mm_per_cm2, r.noise_mm, m.precision, m.recall);
}

TEST(MeasureWrinkles, IsolatedRidgesAndValleysAreFoundWithTheirAmplitude) {
  SyntheticSurfaceSpec spec;
  spec.noise_mm = 0.02;
  spec.wrinkles = {Ridge({10, 15}, {110, 20}, 1.0, 4.0),
                   Ridge({15, 45}, {100, 75}, 0.6, 3.0, SyntheticWrinkleShape::kSmooth, WrinkleType::kValley),
                   Ridge({20, 85}, {70, 88}, 0.5, 3.5)};
  const SyntheticSurface s = MakeSyntheticSurface(spec);
  const WrinkleResult r = MeasureWrinkles(s.map);
  const PolylineMatch m = MatchWrinkles(r.wrinkles, s.truth, 2.0);
  PrintSummary("isolated", r, m);
  EXPECT_GE(m.precision, 0.9);
  EXPECT_GE(m.recall, 0.9);
  EXPECT_GE(r.ridge_count, 2);
  EXPECT_GE(r.valley_count, 1);
  // Each wrinkle's amplitude (crossing wrinkles excepted) within 10 %.
  for (const auto& w : r.wrinkles) {
    if (w.length_mm < 10 || w.profile_count == 0) continue;
    double best = 1e9, truth_amp = 0;
    for (const auto& t : s.truth) {
      if (t.type != w.type) continue;
      const cv::Point2d mid = w.points_mm[w.points_mm.size() / 2];
      const cv::Point2d a = t.points_mm[0], d = t.points_mm[1] - a;
      const double u = std::clamp((mid - a).dot(d) / d.dot(d), 0.0, 1.0);
      const double dist = cv::norm(mid - (a + d * u));
      if (dist < best) {
        best = dist;
        truth_amp = t.amplitude_mm;
      }
    }
    ASSERT_LT(best, 2.0);
    EXPECT_NEAR(w.mean_amplitude_mm, truth_amp, 0.1 * truth_amp) << "wrinkle " << w.id << " length " << w.length_mm;
  }
}

// Two close parallel ridges: the trough between them is lower than both sides, but it lies at
// the fabric level, not below it, so it is no valley (it was, before the fabric-level test).
TEST(MeasureWrinkles, TroughBetweenTwoCloseRidgesIsNoValley) {
  SyntheticSurfaceSpec spec;
  spec.noise_mm = 0.02;
  spec.wrinkles = {Ridge({15, 41}, {105, 41}, 0.8, 4.0), Ridge({15, 49}, {105, 49}, 0.8, 4.0)};
  const SyntheticSurface s = MakeSyntheticSurface(spec);
  const WrinkleResult r = MeasureWrinkles(s.map);
  const ObjectMatch m = MatchWrinkleObjects(r.wrinkles, s.truth, 2.0);
  EXPECT_EQ(r.valley_count, 0);
  EXPECT_EQ(m.truth_found, 2);
  EXPECT_EQ(m.precision, 1.0);

  WrinkleOptions without;
  without.min_level_fraction = 0;
  const WrinkleResult ghost = MeasureWrinkles(s.map, without);
  EXPECT_GE(ghost.valley_count, 1);  // what the test removes
}

// Where a weak ridge crosses a strong one, the direction across the strong ridge runs along the
// weak one near the crossing; testing crests across that direction alone cut the weak ridge in
// two there (and tracing split both at the junction). Each ridge must come out as ONE polyline
// that runs through the crossing and covers it from well before to well after.
TEST(MeasureWrinkles, CrossingRidgesOfDifferentAmplitudeAreEachOneContinuousPolyline) {
  SyntheticSurfaceSpec spec;
  spec.spacing_mm = 0.25;
  spec.noise_mm = 0.02;
  const cv::Point2d crossing(60, 45);
  // Strong ridge along u; weak ridge at 60 deg to it, both through `crossing`.
  const cv::Point2d weak_dir(std::cos(60.0 * 3.14159265358979 / 180.0), std::sin(60.0 * 3.14159265358979 / 180.0));
  spec.wrinkles = {Ridge({10, 45}, {110, 45}, 1.2, 4.0), Ridge(crossing - 40.0 * weak_dir, crossing + 40.0 * weak_dir, 0.4, 3.0)};
  const SyntheticSurface s = MakeSyntheticSurface(spec);
  const WrinkleResult r = MeasureWrinkles(s.map);
  PrintSummary("crossing", r, MatchWrinkles(r.wrinkles, s.truth, 2.0));
  for (std::size_t t = 0; t < s.truth.size(); ++t) {
    const cv::Point2d a = s.truth[t].points_mm[0], d = s.truth[t].points_mm[1] - a;
    const double len = cv::norm(d);
    const cv::Point2d along = d / len;
    const double at_crossing = (crossing - a).dot(along);
    // The longest stretch of the truth (position along it) that a single detected ridge covers
    // without leaving the truth line by more than 2 mm.
    double best_from = 0, best_to = -1;
    for (const Wrinkle& w : r.wrinkles) {
      if (w.type != WrinkleType::kRidge) continue;
      double from = 1e9, to = -1e9;
      int near = 0;
      for (const cv::Point2d& p : w.points_mm) {
        const double u = (p - a).dot(along);
        const double off = std::abs((p - a).cross(along));
        if (off > 2.0 || u < 0 || u > len) continue;
        ++near;
        from = std::min(from, u);
        to = std::max(to, u);
      }
      if (near > 0 && to - from > best_to - best_from) {
        best_from = from;
        best_to = to;
      }
    }
    SCOPED_TRACE("truth ridge " + std::to_string(t));
    EXPECT_LT(best_from, at_crossing - 15.0);
    EXPECT_GT(best_to, at_crossing + 15.0);
  }
  // The weak ridge's polyline does not turn into the strong one at the crossing, nor the reverse:
  // every ridge polyline stays within 2 mm of one truth line over (nearly) its whole length.
  for (const Wrinkle& w : r.wrinkles) {
    if (w.type != WrinkleType::kRidge || w.length_mm < 10) continue;
    int best_on = 0;
    for (const TruthWrinkle& t : s.truth) {
      const cv::Point2d a = t.points_mm[0], along = (t.points_mm[1] - a) / cv::norm(t.points_mm[1] - a);
      int on = 0;
      for (const cv::Point2d& p : w.points_mm) on += std::abs((p - a).cross(along)) <= 2.0 ? 1 : 0;
      best_on = std::max(best_on, on);
    }
    EXPECT_GE(best_on, 0.9 * static_cast<double>(w.points_mm.size())) << "wrinkle " << w.id << " length " << w.length_mm;
  }
}

TEST(WrinkleObjectMatch, CountsWrinklesHalfCoveredAsMatched) {
  Wrinkle half, off;
  half.type = off.type = WrinkleType::kRidge;
  half.points_mm = {{0, 1}, {60, 1}};    // covers 60 % of the truth, within 1 mm
  off.points_mm = {{0, 10}, {50, 10}};   // 9 mm away
  const std::vector<TruthWrinkle> truth = {{WrinkleType::kRidge, {{0, 0}, {100, 0}}, 1.0},
                                           {WrinkleType::kValley, {{0, 30}, {100, 30}}, 1.0}};
  const ObjectMatch m = MatchWrinkleObjects({half, off}, truth, 2.0);
  EXPECT_EQ(m.detected, 2);
  EXPECT_EQ(m.detected_true, 1);
  EXPECT_EQ(m.truth, 2);
  EXPECT_EQ(m.truth_found, 1);  // the valley has no valley detection (types must agree)
  EXPECT_DOUBLE_EQ(m.precision, 0.5);
  EXPECT_DOUBLE_EQ(m.recall, 0.5);
  EXPECT_EQ(MatchWrinkleObjects({}, {}, 2.0).recall, 1.0);
}

TEST(MeasureWrinkles, SinusoidalWavesGiveRidgesAndValleysAtCrestsAndTroughs) {
  for (double direction : {0.0, 30.0, 90.0, 135.0}) {
    SyntheticSurfaceSpec spec;
    spec.waves.amplitude_mm = 0.8;
    spec.waves.period_mm = 10;
    spec.waves.direction_deg = direction;
    spec.waves.phase_mm = 1.3;
    const SyntheticSurface s = MakeSyntheticSurface(spec);
    const WrinkleResult r = MeasureWrinkles(s.map);
    const PolylineMatch m = MatchWrinkles(r.wrinkles, s.truth, 2.0);
    PrintSummary("waves", r, m);
    EXPECT_GE(m.precision, 0.9) << direction;
    EXPECT_GE(m.recall, 0.9) << direction;
    EXPECT_NEAR(r.amplitude_mm, 0.8, 0.08) << direction;
    // Orientation of the long wrinkles: along the crests, i.e. direction + 90 deg.
    const double expected = std::fmod(direction + 90.0, 180.0);
    for (const auto& w : r.wrinkles) {
      if (w.length_mm < 40) continue;
      double diff = std::abs(w.orientation_deg - expected);
      diff = std::min(diff, 180.0 - diff);
      EXPECT_LT(diff, 3.0) << "direction " << direction << " wrinkle " << w.id;
    }
  }
}

TEST(MeasureWrinkles, SharpCreaseHasLowerSharpnessThanSmoothWave) {
  auto measure = [](SyntheticWrinkleShape shape) {
    SyntheticSurfaceSpec spec;
    spec.wrinkles = {Ridge({10, 45}, {110, 45}, 1.0, 4.0, shape)};
    const SyntheticSurface s = MakeSyntheticSurface(spec);
    return MeasureWrinkles(s.map);
  };
  const WrinkleResult sharp = measure(SyntheticWrinkleShape::kSharp);
  const WrinkleResult smooth = measure(SyntheticWrinkleShape::kSmooth);
  std::printf("eta sharp %.3f smooth %.3f; A sharp %.3f smooth %.3f\n", sharp.sharpness, smooth.sharpness,
              sharp.amplitude_mm, smooth.amplitude_mm);
  ASSERT_FALSE(sharp.wrinkles.empty());
  ASSERT_FALSE(smooth.wrinkles.empty());
  EXPECT_LT(sharp.sharpness + 0.05, smooth.sharpness);
  EXPECT_NEAR(sharp.amplitude_mm, 1.0, 0.1);
  EXPECT_NEAR(smooth.amplitude_mm, 1.0, 0.1);
}

TEST(MeasureWrinkles, FlatNoisyTexturedTiltedMapHasNoWrinkles) {
  for (double noise : {0.0, 0.02, 0.05}) {
    SyntheticSurfaceSpec spec;
    spec.noise_mm = noise;
    spec.texture_amplitude_mm = 0.08;
    spec.tilt_x = 0.03;
    spec.tilt_y = -0.02;
    spec.seed = 7;
    const SyntheticSurface s = MakeSyntheticSurface(spec);
    const WrinkleResult r = MeasureWrinkles(s.map);
    std::printf("flat noise %.2f: %zu wrinkles, noise %.4f\n", noise, r.wrinkles.size(), r.noise_mm);
    EXPECT_TRUE(r.wrinkles.empty()) << "noise " << noise;
    EXPECT_EQ(r.total_length_mm, 0.0);
    EXPECT_EQ(r.density_mm_per_cm2, 0.0);
    EXPECT_EQ(r.amplitude_mm, 0.0);
    EXPECT_TRUE(std::isnan(r.sharpness));
    EXPECT_NEAR(r.specimen_area_cm2, 120.0 * 90.0 / 100.0, 0.5);
  }
}

TEST(MeasureWrinkles, TiltAndHolesDoNotChangeTheWrinkles) {
  SyntheticSurfaceSpec spec;
  spec.wrinkles = {Ridge({10, 30}, {110, 30}, 0.8, 4.0), Ridge({10, 65}, {110, 60}, 0.8, 4.0)};
  const WrinkleResult flat = MeasureWrinkles(MakeSyntheticSurface(spec).map);
  spec.tilt_x = 0.05;
  spec.tilt_y = 0.03;
  spec.holes_mm = {cv::Rect2d(40, 40, 8, 8), cv::Rect2d(80, 5, 5, 80)};
  const SyntheticSurface s = MakeSyntheticSurface(spec);
  const WrinkleResult tilted = MeasureWrinkles(s.map);
  const PolylineMatch m = MatchWrinkles(tilted.wrinkles, s.truth, 2.0);
  PrintSummary("tilted+holes", tilted, m);
  EXPECT_GE(m.precision, 0.9);
  EXPECT_GE(m.recall, 0.85);  // the 5 mm wide hole cuts both wrinkles
  EXPECT_NEAR(tilted.amplitude_mm, flat.amplitude_mm, 0.05);
  EXPECT_NEAR(tilted.amplitude_mm, 0.8, 0.08);
  EXPECT_LT(tilted.specimen_area_cm2, flat.specimen_area_cm2);
}

TEST(MeasureWrinkles, MoreAndHigherWrinklesRaiseTheFeatures) {
  auto measure = [](int count, double amplitude) {
    SyntheticSurfaceSpec spec;
    for (int i = 0; i < count; ++i) {
      const double y = 10 + 70.0 * i / std::max(1, count - 1);
      spec.wrinkles.push_back(Ridge({10, y}, {110, y + 5}, amplitude, 3.0));
    }
    return MeasureWrinkles(MakeSyntheticSurface(spec).map);
  };
  const WrinkleResult few = measure(2, 0.5), many = measure(5, 0.5), higher = measure(5, 1.2);
  EXPECT_GT(many.density_mm_per_cm2, 2.0 * few.density_mm_per_cm2);
  EXPECT_GT(higher.amplitude_mm, 2.0 * many.amplitude_mm);
}

TEST(MeasureWrinkles, ResultDoesNotDependOnGridSpacing) {
  SyntheticSurfaceSpec spec;
  spec.wrinkles = {Ridge({10, 30}, {110, 50}, 0.8, 4.0), Ridge({30, 85}, {90, 10}, 0.6, 3.0)};
  spec.spacing_mm = 0.1;
  const WrinkleResult fine = MeasureWrinkles(MakeSyntheticSurface(spec).map);
  spec.spacing_mm = 0.25;
  const WrinkleResult coarse = MeasureWrinkles(MakeSyntheticSurface(spec).map);
  EXPECT_NEAR(coarse.total_length_mm, fine.total_length_mm, 0.1 * fine.total_length_mm);
  EXPECT_NEAR(coarse.amplitude_mm, fine.amplitude_mm, 0.05);
  EXPECT_NEAR(coarse.specimen_area_cm2, fine.specimen_area_cm2, 0.5);
}

TEST(MeasureWrinkles, BadInputGivesClearErrors) {
  HeightMap empty;
  try {
    MeasureWrinkles(empty);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadInput);
  }
  HeightMap nan_map;
  nan_map.height_mm = cv::Mat(400, 400, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  try {
    MeasureWrinkles(nan_map);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
    EXPECT_NE(std::string(e.what()).find("no valid"), std::string::npos) << e.what();
  }
  HeightMap small;
  small.height_mm = cv::Mat(50, 50, CV_32F, cv::Scalar(0));  // 5 x 5 mm
  try {
    MeasureWrinkles(small);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
    EXPECT_NE(std::string(e.what()).find("profile length"), std::string::npos) << e.what();
  }
  WrinkleOptions bad;
  bad.hysteresis_high_fraction = 0.1;  // below the low fraction
  HeightMap flat;
  flat.height_mm = cv::Mat(300, 300, CV_32F, cv::Scalar(0));
  EXPECT_THROW(MeasureWrinkles(flat, bad), Error);
}

TEST(MeasureWrinkles, PerfectlyFlatSpecimenHasNoWrinklesAndNoDivisionByZero) {
  HeightMap flat;
  flat.height_mm = cv::Mat(800, 600, CV_32F, cv::Scalar(2.5));
  const WrinkleResult r = MeasureWrinkles(flat);
  EXPECT_TRUE(r.wrinkles.empty());
  EXPECT_EQ(r.density_mm_per_cm2, 0.0);
  EXPECT_EQ(r.amplitude_mm, 0.0);
  EXPECT_NEAR(r.specimen_area_cm2, 48.0, 1e-6);
  EXPECT_EQ(r.mean_gradient, 0.0);
}

TEST(MeasureWrinkles, ReportsProgressAndHonoursCancellation) {
  SyntheticSurfaceSpec spec;
  spec.wrinkles = {Ridge({10, 45}, {110, 45}, 1.0, 4.0)};
  const SyntheticSurface s = MakeSyntheticSurface(spec);
  double last = -1;
  int calls = 0;
  MeasureWrinkles(s.map, {}, [&](double f, const std::string&) {
    EXPECT_GE(f, last);
    last = f;
    ++calls;
  });
  EXPECT_GE(calls, 4);
  EXPECT_DOUBLE_EQ(last, 1.0);
  CancellationToken token;
  token.Cancel();
  try {
    MeasureWrinkles(s.map, {}, {}, &token);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kCancelled);
  }
}

}  // namespace
}  // namespace fabricqa
