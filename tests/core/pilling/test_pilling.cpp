#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <set>

#include "core/common/error.h"
#include "core/pilling/measure_pilling.h"
#include "core/pilling/surface_statistics.h"
#include "core/pilling/yarn_texture.h"
#include "tests/core/pilling/synthetic_surface.h"

namespace fabricqa {
namespace {

using testing::SyntheticPill;
using testing::SyntheticSurface;

// Pills on a jittered grid, far enough apart and from the edges not to touch.
std::vector<SyntheticPill> GridPills(const SyntheticSurface& s, int nx, int ny, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> height(0.3, 0.9), radius(0.9, 1.8), jitter(-1.0, 1.0);
  std::vector<SyntheticPill> pills;
  const double w = s.cols * s.spacing_mm, h = s.rows * s.spacing_mm;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      SyntheticPill p;
      p.center_mm = {8 + (w - 16) * (i + 0.5) / nx + jitter(rng), 8 + (h - 16) * (j + 0.5) / ny + jitter(rng)};
      p.height_mm = height(rng);
      p.radius_mm = radius(rng);
      pills.push_back(p);
    }
  }
  return pills;
}

const FibreCluster* Nearest(const PillingResult& r, cv::Point2d mm, double max_mm) {
  const FibreCluster* best = nullptr;
  double best_d = max_mm;
  for (const auto& c : r.clusters) {
    const double d = cv::norm(c.center_mm - mm);
    if (d < best_d) {
      best_d = d;
      best = &c;
    }
  }
  return best;
}

double LevelingErrorRms(const PillingResult& r, const SyntheticSurface& s, const HeightMap& map) {
  // The leveled surface minus what is really there beyond the drape (relief and pills): what
  // the leveling failed to remove, up to a constant.
  double sum = 0, sum2 = 0;
  long long n = 0;
  for (int row = 0; row < map.rows(); ++row) {
    for (int col = 0; col < map.cols(); ++col) {
      const float v = r.leveled_mm.at<float>(row, col);
      if (!std::isfinite(v)) continue;
      const double x = col * s.spacing_mm, y = row * s.spacing_mm;
      const double e = v - std::max(s.Relief(x, y), s.PillHeight(x, y));
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

TEST(CubicBasis, IsAPartitionOfUnityAndNonNegative) {
  for (int spans : {1, 2, 7}) {
    for (double t = 0; t <= spans; t += 0.037) {
      const CubicBasis b = EvaluateCubicBasis(t, spans);
      double sum = 0;
      for (double v : b.value) {
        EXPECT_GE(v, -1e-12);
        sum += v;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << "t=" << t;
      EXPECT_GE(b.first, 0);
      EXPECT_LE(b.first + 3, spans + 2);
    }
  }
  // Clamped ends interpolate the end control points.
  EXPECT_NEAR(EvaluateCubicBasis(0.0, 5).value[0], 1.0, 1e-12);
  EXPECT_NEAR(EvaluateCubicBasis(5.0, 5).value[3], 1.0, 1e-12);
}

TEST(Leveling, FollowsDrapeAndIgnoresPills) {
  SyntheticSurface s;
  s.drape_mm = 5.0;
  s.tilt_mm_per_mm = 0.02;
  s.pills = GridPills(s, 8, 6, 3);
  const HeightMap map = s.Build();
  const LevelingSurface fit = FitLevelingSurface(map.height_mm, map.spacing_mm, LevelingOptions{});
  const cv::Mat surface = fit.Evaluate();
  double max_err = 0, sum = 0;
  for (int r = 0; r < map.rows(); r += 3) {
    for (int c = 0; c < map.cols(); c += 3) {
      const double e = surface.at<float>(r, c) - s.Drape(c * s.spacing_mm, r * s.spacing_mm);
      sum += e;
      max_err = std::max(max_err, std::abs(e));
    }
  }
  EXPECT_LT(max_err, 0.03);
  // Evaluate() and At() are the same surface.
  EXPECT_NEAR(surface.at<float>(123, 456), fit.At(456, 123), 1e-4);
  EXPECT_GT(fit.downweighted_fraction, 0.0);  // the pills were recognised as outliers
}

TEST(Leveling, HolesStayWellPosed) {
  SyntheticSurface s;
  s.drape_mm = 3.0;
  HeightMap map = s.Build();
  // A hole wider than a control span.
  map.height_mm(cv::Rect(200, 150, 300, 300)).setTo(cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  const LevelingSurface fit = FitLevelingSurface(map.height_mm, map.spacing_mm, LevelingOptions{});
  const cv::Mat surface = fit.Evaluate();
  ASSERT_TRUE(cv::checkRange(surface));
  // Outside the hole the fit is unaffected.
  EXPECT_NEAR(surface.at<float>(50, 50), s.Drape(5.0, 5.0), 0.03);
  EXPECT_NEAR(surface.at<float>(550, 750), s.Drape(75.0, 55.0), 0.03);
}

TEST(Leveling, RationalFitIsAtLeastAsGood) {
  SyntheticSurface s;
  s.drape_mm = 5.0;
  const HeightMap map = s.Build();
  LevelingOptions plain, nurbs;
  nurbs.rational = true;
  const LevelingSurface a = FitLevelingSurface(map.height_mm, map.spacing_mm, plain);
  const LevelingSurface b = FitLevelingSurface(map.height_mm, map.spacing_mm, nurbs);
  double min_w, max_w;
  cv::minMaxLoc(b.weights, &min_w, &max_w);
  EXPECT_GE(min_w, 0.1);
  EXPECT_LE(max_w, 10.0);
  EXPECT_LT(b.fit_rms_mm, a.fit_rms_mm * 1.2 + 1e-3);
  const cv::Mat surface = b.Evaluate();
  EXPECT_NEAR(surface.at<float>(300, 400), s.Drape(40.0, 30.0), 0.05);
}

TEST(SurfaceStatistics, SinusoidHasKnownMoments) {
  cv::Mat z(200, 400, CV_32F);
  for (int r = 0; r < z.rows; ++r)
    for (int c = 0; c < z.cols; ++c) z.at<float>(r, c) = static_cast<float>(0.1 * std::sin(2 * CV_PI * c / 40.0));
  const ArealStatistics s = ComputeArealStatistics(z);
  EXPECT_NEAR(s.mean_mm, 0.0, 1e-6);
  EXPECT_NEAR(s.Sq_mm, 0.1 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(s.Ssk, 0.0, 1e-3);
  EXPECT_NEAR(s.Sku, 1.5, 1e-3);
  EXPECT_NEAR(s.Sp_mm, 0.1, 1e-6);
  EXPECT_NEAR(s.Sz_mm, 0.2, 1e-6);
  // sin > 0.05 on a third of the period.
  EXPECT_NEAR(MaterialRatio(z, s.mean_mm, 0.05), 1.0 / 3.0, 0.01);
  const HeightPercentiles p = ComputeHeightPercentiles(z, 0.5);
  EXPECT_NEAR(p.median_mm, 0.0, 0.01);
  EXPECT_NEAR(p.low_tail_mm, -0.1, 0.002);
}

TEST(MeasurePilling, FindsEveryPillWithHeightAndArea) {
  SyntheticSurface s;
  s.drape_mm = 4.0;
  s.noise_mm = 0.005;
  s.pills = GridPills(s, 7, 5, 11);
  const HeightMap map = s.Build();
  const PillingOptions options;
  const PillingResult r = MeasurePilling(map, options);
  EXPECT_EQ(r.features.pill_count, static_cast<int>(s.pills.size()));
  const double reference = s.relief_mm;  // the yarn's top
  for (const auto& p : s.pills) {
    const FibreCluster* c = Nearest(r, p.center_mm, p.radius_mm);
    ASSERT_NE(c, nullptr) << "pill at " << p.center_mm;
    EXPECT_EQ(c->kind, ClusterKind::kPill);
    EXPECT_NEAR(c->height_mm, p.height_mm, 0.03);
    EXPECT_NEAR(c->area_mm2, p.AreaAbove(reference), 0.12 * p.AreaAbove(reference));
    EXPECT_NEAR(c->center_mm.x, p.center_mm.x, 0.1);
    EXPECT_NEAR(c->height_above_reference_mm, c->height_mm - (r.overlay.reference_height_mm - r.overlay.fabric_level_mm), 1e-6);
    const cv::Vec3d expected = map.ToLeftCamera(c->center_px.x, c->center_px.y,
                                                map.height_mm.at<float>(cvRound(c->center_px.y), cvRound(c->center_px.x)));
    EXPECT_LT(cv::norm(c->center_left_mm - expected), 1e-9);
    EXPECT_GE(c->outline_px.size(), 4u);
  }
  // Reference plane just above the yarn relief.
  const double plane_above_fabric = r.overlay.reference_height_mm - r.overlay.fabric_level_mm;
  EXPECT_GT(plane_above_fabric, s.relief_mm * 0.9);
  EXPECT_LT(plane_above_fabric, s.relief_mm * 1.5);
  EXPECT_NEAR(r.texture_relief_mm, s.relief_mm, 0.015);
  // The six features are consistent with the clusters.
  EXPECT_EQ(r.features.Np, static_cast<int>(r.clusters.size()));
  double area = 0;
  for (const auto& c : r.clusters) area += c.area_mm2;
  EXPECT_NEAR(r.features.Sa_mm2, area, 1e-9);
  EXPECT_GT(r.features.Sk, 1.0);  // pills skew the height distribution upwards
  EXPECT_GT(r.features.tp, 0.0);
  EXPECT_LT(LevelingErrorRms(r, s, map), 0.02);
}

TEST(MeasurePilling, HeightsAreFreeOfTheYarnReliefEitherWay) {
  for (bool over : {false, true}) {
    SyntheticSurface s;
    s.relief_mm = 0.1;  // a coarse knit: reading heights off the raw surface would be off by up to 0.1
    s.relief_period_mm = 1.6;
    s.relief_over_pills = over;
    s.pills = GridPills(s, 6, 4, 21);
    const PillingResult r = MeasurePilling(s.Build(), PillingOptions{});
    EXPECT_GT(r.texture_peaks, 0);
    EXPECT_NEAR(r.texture_period_mm, 1.6 / std::sqrt(2.0), 0.1);  // cos x cos y: diagonal lattice
    double max_err = 0;
    for (const auto& p : s.pills) {
      const FibreCluster* c = Nearest(r, p.center_mm, p.radius_mm);
      ASSERT_NE(c, nullptr);
      max_err = std::max(max_err, std::abs(c->height_mm - p.height_mm));
    }
    EXPECT_LT(max_err, 0.05) << (over ? "relief over pills" : "pills hide the relief");
  }
}

// Pills about one yarn period across under a relief that continues over them (as the simulator
// builds them): the yarn-visibility fit must not call the relief hidden, else the height is read
// on the raw surface and is off by the relief at the top (twill-like 0.08 mm relief: up to
// -0.085 mm on fabricqa-bench-pilling before the quartic fit and its standard-error check).
TEST(MeasurePilling, SmallPillsUnderContinuingReliefKeepTheirHeight) {
  SyntheticSurface s;
  s.relief_mm = 0.08;
  s.relief_period_mm = 1.2;
  s.relief_over_pills = true;
  s.noise_mm = 0.002;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.45, 0.8), jitter(-1.0, 1.0), scale(0.85, 1.15);
  const int nx = 10, ny = 7;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      SyntheticPill p;
      p.radius_mm = radius(rng);
      p.height_mm = (0.25 + 0.6 * p.radius_mm) * scale(rng);  // the simulator's height for a diameter
      p.center_mm = {6 + 68.0 * (i + 0.5) / nx + jitter(rng), 6 + 48.0 * (j + 0.5) / ny + jitter(rng)};
      s.pills.push_back(p);
    }
  }
  const PillingResult r = MeasurePilling(s.Build(), PillingOptions{});
  ASSERT_GT(r.texture_peaks, 0);
  double max_err = 0;
  int hidden = 0;
  for (const auto& p : s.pills) {
    const FibreCluster* c = Nearest(r, p.center_mm, p.radius_mm);
    ASSERT_NE(c, nullptr) << "pill at " << p.center_mm;
    max_err = std::max(max_err, std::abs(c->height_mm - p.height_mm));
    hidden += c->yarn_relief_on_top ? 0 : 1;
  }
  EXPECT_LT(max_err, 0.05);
  EXPECT_EQ(hidden, 0);
}

// Small pills (0.5-0.8 mm across, 2.5-4 samples in radius) whose tops fall between the samples:
// the height is the top of the quadratic fitted around the highest sample, not the fit's value at
// that sample, which lies down the flank (up to 0.06 mm low for these pills at 0.1 mm sampling;
// fabricqa-bench-pilling: mean error -0.0034 -> -0.0009 mm, median |error| 0.0043 -> 0.0031 mm).
TEST(MeasurePilling, SmallPillHeightsAreTheirTopsNotTheNearestSample) {
  SyntheticSurface s;
  s.relief_mm = 0.03;
  s.relief_period_mm = 1.1;
  s.noise_mm = 0.001;
  s.seed = 5;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> radius(0.25, 0.4), offset(0.0, 1.0);
  const int nx = 10, ny = 7;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      SyntheticPill p;
      p.radius_mm = radius(rng);
      p.height_mm = (0.25 + 0.6 * p.radius_mm);
      // Cell centres at whole samples, then anywhere within one sample: most tops between samples.
      p.center_mm = {std::round(60.0 * (i + 1) / (nx + 1)) + 0.1 * offset(rng) + 8,
                     std::round(40.0 * (j + 1) / (ny + 1)) + 0.1 * offset(rng) + 8};
      s.pills.push_back(p);
    }
  }
  const PillingResult r = MeasurePilling(s.Build(), PillingOptions{});
  double sum = 0, max_err = 0;
  for (const auto& p : s.pills) {
    const FibreCluster* c = Nearest(r, p.center_mm, p.radius_mm);
    ASSERT_NE(c, nullptr) << "pill at " << p.center_mm;
    sum += c->height_mm - p.height_mm;
    max_err = std::max(max_err, std::abs(c->height_mm - p.height_mm));
  }
  const double mean_err = sum / static_cast<double>(s.pills.size());
  std::cout << "small pills: mean height error " << mean_err << " mm, max |error| " << max_err << " mm\n";
  // The value at the sample: mean -0.020 mm, max 0.058 mm here; the dome's top: -0.008 / 0.031 mm.
  EXPECT_LT(std::abs(mean_err), 0.012);
  EXPECT_LT(max_err, 0.045);
}

// A fine relief (crest below min_reference_offset_mm, like plain weave's 0.024 mm) under a heavy
// pill load: the floored plane stands min_reference_offset_mm above the fabric, not above the
// leveled mean, which the pills raise (fabricqa-bench-pilling: 0.030 mm above the fabric on a
// grade-4.5 plain weave, 0.053 mm on grade 1, every pill area shrinking with the pill load).
TEST(MeasurePilling, FlooredPlaneDoesNotRiseWithThePillLoad) {
  for (int pills_per_row : {2, 12}) {
    SyntheticSurface s;
    s.relief_mm = 0.02;
    s.relief_period_mm = 1.0;
    s.noise_mm = 0.002;
    s.pills = GridPills(s, pills_per_row, pills_per_row * 3 / 4, 31);
    const PillingResult r = MeasurePilling(s.Build(), PillingOptions{});
    const double plane_above_fabric = r.overlay.reference_height_mm - r.overlay.fabric_level_mm;
    EXPECT_NEAR(plane_above_fabric, PillingOptions{}.min_reference_offset_mm, 0.004)
        << pills_per_row << " pills a row, leveled mean " << r.overlay.leveled_mean_mm << " mm";
  }
}

// Near the analysed region's edge the notch filter averages the relief with the zero fill outside,
// so the estimate fades towards the edge (fabricqa-bench-pilling: small pills within ~9 mm of the
// edge off by up to 0.061 mm). The correction: the estimate rescaled by the gain fitted to the
// data near the edge (edge_gain_window_mm). A lattice whose period is not a whole number of DFT
// bins, with pills on it that the gain fit must leave out; deeper inside than edge_gain_zone_mm
// the estimate is untouched.
TEST(YarnTexture, EdgeGainRestoresTheReliefNearTheEdge) {
  SyntheticSurface s;
  s.relief_mm = 0.08;
  s.relief_period_mm = 1.23;
  s.noise_mm = 0.002;
  s.relief_over_pills = true;
  s.seed = 12;
  s.pills = GridPills(s, 6, 4, 41);
  const HeightMap map = s.Build();
  const int margin = 30;
  cv::Mat leveled(map.height_mm.size(), CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  const cv::Rect region(margin, margin, s.cols - 2 * margin, s.rows - 2 * margin);
  cv::Mat inner = map.height_mm(region) - cv::mean(map.height_mm(region))[0];
  inner.copyTo(leveled(region));
  YarnTextureOptions with_gain, without_gain;
  without_gain.edge_gain_window_mm = 0;
  const YarnTexture with = EstimateYarnTexture(leveled, s.spacing_mm, with_gain);
  const YarnTexture without = EstimateYarnTexture(leveled, s.spacing_mm, without_gain);
  ASSERT_GT(with.peaks, 0);
  double edge_sq_with = 0, edge_sq_without = 0, interior_change = 0;
  long long edge_n = 0;
  const int zone_px = static_cast<int>(with_gain.edge_gain_zone_mm / s.spacing_mm);
  for (int r = region.y; r < region.y + region.height; ++r) {
    for (int c = region.x; c < region.x + region.width; ++c) {
      const int d = std::min({r - region.y, c - region.x, region.y + region.height - 1 - r,
                              region.x + region.width - 1 - c});
      const double x = c * s.spacing_mm, y = r * s.spacing_mm;
      if (std::isfinite(s.PillHeight(x, y)) && s.PillHeight(x, y) > 0) continue;  // on a pill
      const double truth = s.Relief(x, y);
      const float a = with.relief_mm.at<float>(r, c), b = without.relief_mm.at<float>(r, c);
      if (d < 30) {  // 3 mm next to the edge
        edge_sq_with += (a - truth) * (a - truth);
        edge_sq_without += (b - truth) * (b - truth);
        ++edge_n;
      } else if (d > zone_px + 2) {
        interior_change = std::max(interior_change, static_cast<double>(std::abs(a - b)));
      }
    }
  }
  ASSERT_GT(edge_n, 0);
  const double rms_with = std::sqrt(edge_sq_with / edge_n), rms_without = std::sqrt(edge_sq_without / edge_n);
  std::cout << "RMS error within 3 mm of the edge with / without the gain: " << rms_with << " / " << rms_without
            << " mm (relief RMS " << s.relief_mm / 2 << " mm)\n";
  EXPECT_LT(rms_with, 0.4 * rms_without);  // 0.0045 vs 0.0159 mm when written
  EXPECT_GT(rms_without, 0.15 * s.relief_mm);  // the fall is real without it
  EXPECT_EQ(interior_change, 0.0);
}

// A pill on a wide, low fuzz patch (the simulator's pilled specimens have them: 6-20 mm across,
// up to 0.12 mm high, heights summed): its top stands pill + patch above the fabric. The patch's
// flanks lie below the leveling's robust cut-off, so a spline fine enough follows them and lowers
// the pill (15 mm spacing: -0.052 mm on fabricqa-bench-pilling's knit_g1.5_0); 20 mm does not.
TEST(MeasurePilling, PillOnAWideFuzzPatchKeepsThePatchUnderIt) {
  SyntheticSurface s;
  s.cols = 1200;
  s.rows = 900;
  s.relief_mm = 0.1;
  s.relief_period_mm = 1.6;
  s.noise_mm = 0.002;
  HeightMap map = s.Build();
  const cv::Point2d centre(62.3, 47.1);
  const double patch_radius = 10.0, patch_height = 0.1, pill_radius = 1.0, pill_height = 0.85;
  auto bump = [](double h, double radius, double d2) {
    const double u = d2 / (radius * radius);
    return u < 1 ? h * (1 - u) * (1 - u) : 0.0;
  };
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      const double dx = c * s.spacing_mm - centre.x, dy = r * s.spacing_mm - centre.y, d2 = dx * dx + dy * dy;
      map.height_mm.at<float>(r, c) += static_cast<float>(bump(patch_height, patch_radius, d2) + bump(pill_height, pill_radius, d2));
    }
  }
  auto error = [&](double spacing_mm) {
    PillingOptions options;
    if (spacing_mm > 0) options.leveling.control_spacing_mm = spacing_mm;
    const PillingResult r = MeasurePilling(map, options);
    const FibreCluster* c = Nearest(r, centre, pill_radius);
    EXPECT_NE(c, nullptr);
    return c ? c->height_mm - (pill_height + patch_height) : 1.0;
  };
  const double with_default = error(0), with_15 = error(15);
  std::cout << "pill on a fuzz patch: height error " << with_default << " mm (default spacing), " << with_15
            << " mm (15 mm)\n";
  // When written: -0.007 mm with the default 20 mm, -0.024 mm with 15 mm.
  EXPECT_LT(std::abs(with_default), 0.015);
}

TEST(MeasurePilling, PillFreeDrapedSpecimenHasNoPills) {
  SyntheticSurface s;
  s.cols = 1200;
  s.rows = 900;
  s.drape_mm = 5.0;
  s.noise_mm = 0.005;
  const HeightMap map = s.Build();
  const PillingResult r = MeasurePilling(map, PillingOptions{});
  EXPECT_EQ(r.features.pill_count, 0);
  EXPECT_LT(LevelingErrorRms(r, s, map), 0.02);
  EXPECT_NEAR(r.features.Rq_mm, s.relief_mm / 2.0, 0.01);  // product of two cosines: RMS a/2
}

TEST(MeasurePilling, SeparatesFuzzFromPills) {
  SyntheticSurface s;
  s.pills = {{{20, 20}, 0.6, 1.5}, {{50, 30}, 0.15, 0.4}, {{60, 45}, 0.12, 0.5}};
  const PillingResult r = MeasurePilling(s.Build(), PillingOptions{});
  EXPECT_EQ(r.features.pill_count, 1);
  EXPECT_EQ(r.features.fuzz_count, 2);
  const Json pills = ClustersJson(r, false);
  ASSERT_EQ(pills.size(), 1u);
  EXPECT_EQ(pills[0].At("kind").AsString(), "pill");
  EXPECT_EQ(ClustersJson(r, true).size(), 3u);
}

// Fuzz features: the low tufts' share of the area, their count per cm2 and their heights (the
// fuzzing scale's inputs), from the fuzz clusters only; the pill does not enter them.
TEST(MeasurePilling, FuzzFeaturesDescribeTheFuzzClustersOnly) {
  SyntheticSurface s;
  s.pills = {{{20, 20}, 0.6, 1.5}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 6; ++i) {
      if (i == 0 && j == 0) continue;  // the pill's cell
      s.pills.push_back({{10 + 11.0 * i + 2 * u(rng), 8 + 12.0 * j + 2 * u(rng)}, 0.10 + 0.08 * u(rng), 0.8});
    }
  }
  const PillingResult r = MeasurePilling(s.Build(), PillingOptions{});
  EXPECT_EQ(r.features.pill_count, 1);
  ASSERT_EQ(r.features.fuzz_count, 23);
  double area = 0, truth_area = 0, truth_height = 0, max_height = 0;
  for (const auto& c : r.clusters) {
    if (c.kind == ClusterKind::kFuzz) area += c.area_mm2;
  }
  for (std::size_t k = 1; k < s.pills.size(); ++k) {
    truth_area += s.pills[k].AreaAbove(r.overlay.reference_height_mm);
    truth_height += s.pills[k].height_mm / 23.0;
    max_height = std::max(max_height, s.pills[k].height_mm);
  }
  EXPECT_NEAR(r.features.fuzz_coverage_percent, 100.0 * area / (r.analysed_area_cm2 * 100.0), 1e-9);
  EXPECT_NEAR(area, truth_area, 0.25 * truth_area);
  EXPECT_NEAR(r.features.fuzz_mean_height_mm, truth_height, 0.02);
  EXPECT_GT(r.features.fuzz_p90_height_mm, r.features.fuzz_mean_height_mm);
  EXPECT_LE(r.features.fuzz_p90_height_mm, max_height + 0.02);
  EXPECT_NEAR(r.features.fuzz_mean_area_mm2, area / 23.0, 1e-9);
  const Json j = FuzzingFeaturesJson(r);
  EXPECT_NEAR(j.At("coverage_percent").AsDouble(), r.features.fuzz_coverage_percent, 1e-12);
  EXPECT_EQ(j.At("clusters").AsInt(), 23);
  for (const char* key : {"clusters_per_cm2", "mean_height_mm", "p90_height_mm", "mean_area_mm2"})
    EXPECT_TRUE(j.Contains(key)) << key;

  // Without fuzz every fuzz feature is zero, not NaN.
  SyntheticSurface clean;
  clean.pills = {{{20, 20}, 0.6, 1.5}};
  const PillingFeatures f = MeasurePilling(clean.Build(), PillingOptions{}).features;
  EXPECT_EQ(f.fuzz_count, 0);
  EXPECT_EQ(f.fuzz_coverage_percent, 0.0);
  EXPECT_EQ(f.fuzz_mean_height_mm, 0.0);
  EXPECT_EQ(f.fuzz_p90_height_mm, 0.0);
}

TEST(MeasurePilling, JsonHasContractFields) {
  SyntheticSurface s;
  s.pills = {{{20, 20}, 0.6, 1.5}};
  const PillingResult r = MeasurePilling(s.Build(), PillingOptions{});
  const Json j = PillingFeaturesJson(r);
  for (const char* key : {"Rq_mm", "Sk", "tp", "Np", "Sa_mm2", "Ha_mm"}) EXPECT_TRUE(j.Contains(key)) << key;
  for (const char* key : {"Sq_mm", "Ssk", "Sku", "Sp_mm", "Sv_mm", "Sz_mm", "Smr"})
    EXPECT_TRUE(j.At("iso25178").Contains(key)) << key;
  const Json overlay = PillingOverlayJson(r);
  EXPECT_EQ(overlay.At("outlines").size(), r.clusters.size());
  EXPECT_GT(overlay.At("leveling_grid").At("rows").AsInt(), 10);
  const Json round_trip = Json::Parse(overlay.Dump());
  EXPECT_NEAR(round_trip.At("reference_height_mm").AsDouble(), r.overlay.reference_height_mm, 1e-9);
}

TEST(MeasurePilling, FlatSurfaceWithoutReliefWarnsAndStillFindsPills) {
  SyntheticSurface s;
  s.relief_mm = 0.0;
  s.pills = {{{30, 30}, 0.5, 1.5}};
  const PillingResult r = MeasurePilling(s.Build(), PillingOptions{});
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("no texture relief"), std::string::npos);
  EXPECT_EQ(r.features.pill_count, 1);
  EXPECT_NEAR(r.overlay.reference_offset_mm, PillingOptions{}.min_reference_offset_mm, 0.01);
}

TEST(MeasurePilling, BadInputGivesClearErrors) {
  HeightMap empty;
  EXPECT_THROW(MeasurePilling(empty), Error);
  HeightMap nan_map;
  nan_map.height_mm = cv::Mat(300, 300, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  try {
    MeasurePilling(nan_map);
    FAIL() << "all-invalid map accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
    EXPECT_NE(std::string(e.what()).find("no valid samples"), std::string::npos);
  }
  HeightMap tiny;
  tiny.height_mm = cv::Mat(40, 40, CV_32F, cv::Scalar(0.0f));
  PillingOptions no_margin;
  no_margin.edge_margin_mm = 0;
  try {
    MeasurePilling(tiny, no_margin);
    FAIL() << "tiny map accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kMeasurement);
    EXPECT_NE(std::string(e.what()).find("min_extent_mm"), std::string::npos);
  }
}

TEST(MeasurePilling, CancellationStopsTheMeasurement) {
  SyntheticSurface s;
  CancellationToken token;
  token.Cancel();
  EXPECT_THROW(MeasurePilling(s.Build(), PillingOptions{}, {}, &token), JobCancelled);
}

TEST(PillingOptions, CheckNamesTheOptionAndDescribeListsEachFieldOnce) {
  PillingOptions o;
  OptionSet set;
  o.Describe(set);
  std::set<std::string> names;
  for (const auto& info : set.options()) EXPECT_TRUE(names.insert(info.name).second) << info.name;
  EXPECT_GE(names.size(), 20u);
  set.Set("control_spacing_mm", "25");
  EXPECT_DOUBLE_EQ(o.leveling.control_spacing_mm, 25.0);
  o.reference_mode = "sideways";
  try {
    o.Check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("reference_mode"), std::string::npos);
  }
}

TEST(PillingFeatures, NamesResolve) {
  PillingFeatures f;
  f.Rq_mm = 0.07;
  f.Np = 12;
  EXPECT_DOUBLE_EQ(PillingFeatureValue(f, "Rq_mm"), 0.07);
  EXPECT_DOUBLE_EQ(PillingFeatureValue(f, "Np"), 12.0);
  EXPECT_THROW(PillingFeatureValue(f, "nonsense"), Error);
  for (const auto& n : PillingFeatureNames()) EXPECT_NO_THROW(PillingFeatureValue(f, n));
}

}  // namespace
}  // namespace fabricqa
