// fabricqa-bench-pilling: the acceptance benchmark of issue 7 on simulated specimens with exact
// truth (core/sim). Prints markdown tables for docs/benchmarks.md:
//   1. repeated 3-fold CV of the grade classifier (Table 5.2 layout), LDA vs PCA vs kernel PCA;
//   2. pill detection against the truth pills (count, height, area);
//   3. a pill-free specimen with 5 mm drape: clusters and the leveling residual;
//   4. wall time of the analysis of a 2000 x 1400 height map on 2 threads.
// --features-out CSV writes the feature table the default model is trained from.
// --scale fuzz runs the Cotton Incorporated fuzzing series instead (F1..F6 x 3 textures): fuzz
// features, repeated CV of the fuzzing model, fuzz coverage vs truth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/grade/cross_validation.h"
#include "core/grade/feature_table.h"
#include "core/grade/grade_model.h"
#include "core/pilling/measure_pilling.h"
#include "core/sim/specimen.h"

namespace {

using namespace fabricqa;

struct Args {
  int per_texture = 3;          // specimens per grade and texture
  double spacing_mm = 0.1;
  std::string features_out;
  std::string scale = "astm";
  bool quick = false;
  bool timing = false;  // only the 2000 x 1400 timing
  int outliers = 0;     // print the N matched pills with the largest height errors (stderr)
  std::string pills_csv;  // every matched pill, truth beside measurement (for diagnosis)
  double leveling_spacing_mm = 0;  // > 0: LevelingOptions::control_spacing_mm for every analysis
};

// The measurement options of every analysis: the defaults, with what the flags change.
PillingOptions g_options;

Args ParseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) ThrowUsage("option " + s + " needs a value");
      return argv[++i];
    };
    if (s == "--per-texture") a.per_texture = std::atoi(next().c_str());
    else if (s == "--spacing-mm") a.spacing_mm = std::atof(next().c_str());
    else if (s == "--features-out") a.features_out = next();
    else if (s == "--quick") a.quick = true;
    else if (s == "--scale") a.scale = next();
    else if (s == "--timing") a.timing = true;
    else if (s == "--outliers") a.outliers = std::atoi(next().c_str());
    else if (s == "--pills-csv") a.pills_csv = next();
    else if (s == "--leveling-spacing-mm") a.leveling_spacing_mm = std::atof(next().c_str());
    else if (s == "--help") {
      std::cout << "fabricqa-bench-pilling [--per-texture N (3)] [--spacing-mm S (0.1)] [--features-out CSV] [--quick]\n"
                   "       [--scale astm|fuzz] [--timing] [--outliers N] [--pills-csv CSV] [--leveling-spacing-mm S]\n"
                   "Simulated specimens of every ASTM grade (5..1, half grades) over plain_weave, twill and knit;\n"
                   "prints the acceptance tables of issue 7 as markdown. --scale fuzz: the fuzzing series\n"
                   "(Cotton Incorporated F1..F6, core/sim fuzz_level) and its model's cross-validation.\n";
      std::exit(0);
    } else {
      ThrowUsage("unknown option " + s + " (see --help)");
    }
  }
  return a;
}

// One matched truth pill, kept for the outlier listing.
struct MatchedPill {
  std::string specimen;
  double truth_height = 0, measured_height = 0, truth_area = 0, measured_area = 0, radius = 0;
  double fuzz_under = 0;         // truth fuzz term at the pill centre
  bool yarn_on_top = false;      // the measurement's yarn-visibility decision
  cv::Point2d center_px;
  double truth_amplitude = 0;    // bump amplitude alone (TruthPill::height_mm)
  double edge_distance_mm = 0;   // pill centre to the analysed region's edge
  double reference_above_fabric = 0;  // the specimen's reference plane above its fabric level
  double relief_amplitude = 0;        // the texture's relief crest (the truth areas' level)
};

struct DetectionStats {
  long long truth_pills = 0, detected_pills = 0, matched = 0;
  std::vector<double> height_errors, area_errors;  // absolute mm / relative
  std::vector<double> amplitude_errors;            // against the bump amplitude, fuzz left out
  std::vector<double> amplitude_area_errors;       // against the area above the relief amplitude
  double worst_count_error = 0;                    // per specimen, relative
  std::vector<MatchedPill> pills;
};

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::clamp(p / 100.0, 0.0, 1.0) * (v.size() - 1))];
}

void CompareWithTruth(const std::string& id, const sim::Specimen& specimen, const HeightMap& map,
                      const PillingResult& r, DetectionStats& stats) {
  // Truth pills >= 0.3 mm that lie inside the analysed region (the edge margin excludes the rim).
  const double margin = PillingOptions{}.edge_margin_mm;
  const double half_w = 0.5 * (map.cols() - 1) * map.spacing_mm, half_h = 0.5 * (map.rows() - 1) * map.spacing_mm;
  int truth = 0, detected = 0;
  std::vector<bool> used(r.clusters.size(), false);
  for (const auto& p : specimen.pills()) {
    if (p.height_mm < 0.3) continue;
    if (std::abs(p.center_mm.x) > half_w - margin - p.radius_mm || std::abs(p.center_mm.y) > half_h - margin - p.radius_mm) continue;
    ++truth;
    int best = -1;
    double best_d = std::max(0.5, p.radius_mm);
    for (std::size_t k = 0; k < r.clusters.size(); ++k) {
      const double d = cv::norm(r.clusters[k].center_mm - p.center_mm);
      if (!used[k] && d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) continue;
    used[static_cast<std::size_t>(best)] = true;
    ++stats.matched;
    const FibreCluster& c = r.clusters[static_cast<std::size_t>(best)];
    // The truth is the pill's top above the base surface with any fuzz it stands on
    // (TruthPill::top_above_base_mm), the quantity FibreCluster::height_mm measures from the
    // fabric level; the bump amplitude alone (height_mm) leaves a fuzz patch under the pill out.
    stats.height_errors.push_back(c.height_mm - p.top_above_base_mm);
    stats.amplitude_errors.push_back(c.height_mm - p.height_mm);
    // The truth area is the footprint above the yarn's highest crest (TruthPill::area_above_crest_mm2),
    // where the reference plane is meant to stand; area_mm2 (above the relief amplitude, which
    // lies above the crests of every texture) is kept as the previous truth.
    stats.area_errors.push_back(p.area_above_crest_mm2 > 0 ? (c.area_mm2 - p.area_above_crest_mm2) / p.area_above_crest_mm2 : 0.0);
    stats.amplitude_area_errors.push_back(p.area_mm2 > 0 ? (c.area_mm2 - p.area_mm2) / p.area_mm2 : 0.0);
    stats.pills.push_back({id, p.top_above_base_mm, c.height_mm, p.area_above_crest_mm2, c.area_mm2, p.radius_mm,
                           specimen.FuzzHeight(p.center_mm.x, p.center_mm.y), c.yarn_relief_on_top, c.center_px,
                           p.height_mm,
                           std::min(half_w - margin - std::abs(p.center_mm.x), half_h - margin - std::abs(p.center_mm.y)),
                           r.overlay.reference_height_mm - r.overlay.fabric_level_mm, specimen.relief_crest_mm()});
  }
  for (const auto& c : r.clusters) detected += c.kind == ClusterKind::kPill && c.height_mm >= 0.3 ? 1 : 0;
  stats.truth_pills += truth;
  stats.detected_pills += detected;
  if (truth > 0) stats.worst_count_error = std::max(stats.worst_count_error, std::abs(detected - truth) / double(truth));
  else if (detected > 0) stats.worst_count_error = std::max(stats.worst_count_error, 1.0);
}

// RMS over the analysed region of leveled - yarn relief (truth), about its mean: the part of
// the drape, tilt and folds the leveling failed to remove.
double LevelingResidualRms(const sim::Specimen& specimen, const HeightMap& map, const PillingResult& r) {
  double sum = 0, sum2 = 0;
  long long n = 0;
  for (int row = 0; row < map.rows(); ++row) {
    const float* lev = r.leveled_mm.ptr<float>(row);
    for (int col = 0; col < map.cols(); ++col) {
      if (!std::isfinite(lev[col])) continue;
      const cv::Point2d p = map.PlanePoint(col, row);
      const double e = lev[col] - specimen.ReliefHeight(p.x, p.y) - specimen.PillHeight(p.x, p.y) -
                       specimen.FuzzHeight(p.x, p.y);
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / static_cast<double>(n);
  return std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean));
}

// The truth yarn relief's crest_percentile over the analysed region (every 4th sample): where the
// reference plane should stand to submerge the yarn.
double TruthReliefCrest(const sim::Specimen& specimen, const HeightMap& map, double percentile) {
  const int margin = static_cast<int>(std::lround(PillingOptions{}.edge_margin_mm / map.spacing_mm));
  std::vector<double> v;
  for (int row = margin; row < map.rows() - margin; row += 4) {
    for (int col = margin; col < map.cols() - margin; col += 4) {
      const cv::Point2d p = map.PlanePoint(col, row);
      v.push_back(specimen.ReliefHeight(p.x, p.y));
    }
  }
  return Percentile(v, percentile);
}

void PrintCv(const CrossValidationReport& r) {
  std::printf("%s", r.TableText().c_str());
  std::printf("within one grade %.1f %%, mean |error| %.3f grades\n", 100 * r.within_one_grade, r.mean_abs_error_grades);
  if (!r.misclassified.empty()) {
    std::printf("misclassified:");
    for (const auto& m : r.misclassified) std::printf(" %s;", m.c_str());
    std::printf("\n");
  }
  std::printf("\n");
}

// The pilling grade a fuzzing level's specimens carry: F1 is "fuzz with severe pilling", F2 fuzz
// with some pills, F3..F6 fuzz only (the simulator's reading of the scale, docs/pilling.md §8).
double PillingGradeOfFuzzLevel(int level) { return level == 1 ? 2.0 : level == 2 ? 3.5 : 5.0; }

// Truth fuzz coverage: share of the analysed region where the truth fuzz term stands higher than
// the texture's relief amplitude (what can poke through a reference plane at the yarn crests).
double TruthFuzzCoverage(const sim::Specimen& specimen, const HeightMap& map) {
  const int margin = static_cast<int>(std::lround(PillingOptions{}.edge_margin_mm / map.spacing_mm));
  long long n = 0, covered = 0;
  for (int row = margin; row < map.rows() - margin; row += 2) {
    for (int col = margin; col < map.cols() - margin; col += 2) {
      const cv::Point2d p = map.PlanePoint(col, row);
      ++n;
      covered += specimen.FuzzHeight(p.x, p.y) > specimen.relief_amplitude_mm() ? 1 : 0;
    }
  }
  return n > 0 ? 100.0 * covered / n : 0.0;
}

// Wall time and process CPU time (all threads) of MeasurePilling on a 2000 x 1400 map: on the
// shared machine the wall time is inflated by the other jobs, the CPU time much less.
void PrintTiming() {
  std::printf("### Analysis time, 2000 x 1400 height map, 2 threads\n\n");
  sim::SpecimenSpec spec;
  spec.texture = "knit";
  spec.pilling_grade = 1;
  spec.drape_mm = 5;
  spec.size_mm = {200, 140};
  const sim::Specimen specimen = sim::GenerateSpecimen(spec);
  const HeightMap map = sim::SampleHeightMap(specimen, 0.1);
  std::vector<double> runs, cpu;
  PillingResult r;
  for (int i = 0; i < 7; ++i) {
    const std::clock_t c0 = std::clock();
    Stopwatch sw;
    r = MeasurePilling(map, g_options);
    runs.push_back(sw.ElapsedMs());
    cpu.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  std::printf("| map | wall median (ms) | wall min (ms) | CPU median (ms) | CPU min..max (ms) | stages (wall ms, last run) | target |\n"
              "|---|---:|---:|---:|---:|---|---:|\n");
  std::string stages;
  for (const auto& [name, ms] : r.timings_ms) stages += name + " " + std::to_string(static_cast<int>(std::lround(ms))) + ", ";
  if (!stages.empty()) stages.resize(stages.size() - 2);
  std::printf("| %d x %d, grade 1 knit, %d clusters | %.0f | %.0f | %.0f | %.0f..%.0f | %s | < 500 |\n", map.cols(),
              map.rows(), static_cast<int>(r.clusters.size()), Percentile(runs, 50), Percentile(runs, 0),
              Percentile(cpu, 50), Percentile(cpu, 0), Percentile(cpu, 100), stages.c_str());
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) std::printf("(load average at the end: %.1f %.1f %.1f)\n", load[0], load[1], load[2]);
}

int RunFuzzing(const Args& args) {
  const std::vector<std::string> textures = {"plain_weave", "twill", "knit"};
  const auto& levels = GetScale(GradeScale::kCottonFuzzing).grades;
  FeatureTable table;
  table.feature_names = PillingFeatureNames();
  table.source = "simulated fuzzing specimens (fabricqa-bench-pilling --scale fuzz)";
  std::vector<double> times_ms;
  struct LevelStats { double truth = 0, measured = 0, fuzz_per_cm2 = 0, height = 0; int n = 0; };
  std::vector<LevelStats> per_level(levels.size());
  Stopwatch total;
  for (std::size_t t = 0; t < textures.size(); ++t) {
    for (std::size_t g = 0; g < levels.size(); ++g) {
      for (int k = 0; k < args.per_texture; ++k) {
        sim::SpecimenSpec spec;
        spec.texture = textures[t];
        spec.fuzz_level = static_cast<int>(std::lround(levels[g]));
        spec.pilling_grade = PillingGradeOfFuzzLevel(spec.fuzz_level);
        spec.seed = 17000 + 1000 * t + 20 * g + static_cast<std::uint64_t>(k);
        spec.drape_mm = 1.0 + 4.0 * ((spec.seed * 2654435761u) % 1000) / 1000.0;
        spec.tilt_deg = 2.0 * ((spec.seed * 40503u) % 1000) / 1000.0;
        if (args.quick) spec.size_mm = {120, 90};
        const sim::Specimen specimen = sim::GenerateSpecimen(spec);
        const HeightMap map = sim::SampleHeightMap(specimen, args.spacing_mm);
        Stopwatch sw;
        const PillingResult r = MeasurePilling(map, g_options);
        times_ms.push_back(sw.ElapsedMs());
        const std::string label = FormatGrade(GradeScale::kCottonFuzzing, levels[g]);
        const std::string id = textures[t] + "_" + label + "_" + std::to_string(k);
        table.specimen_ids.push_back(id);
        table.grade_labels.push_back(label);
        table.textures.push_back(textures[t]);
        table.values.push_back(PillingFeatureVector(r.features, table.feature_names));
        LevelStats& ls = per_level[g];
        ls.truth += TruthFuzzCoverage(specimen, map);
        ls.measured += r.features.fuzz_coverage_percent;
        ls.fuzz_per_cm2 += r.features.fuzz_per_cm2;
        ls.height += r.features.fuzz_mean_height_mm;
        ++ls.n;
        std::fprintf(stderr, "%-20s tufts %5zu pills %3d fuzz %5d cover %.2f %% (truth %.2f) h %.3f p90 %.3f  %.0f ms\n",
                     id.c_str(), specimen.fuzz().size(), r.features.pill_count, r.features.fuzz_count,
                     r.features.fuzz_coverage_percent, TruthFuzzCoverage(specimen, map), r.features.fuzz_mean_height_mm,
                     r.features.fuzz_p90_height_mm, times_ms.back());
      }
    }
  }
  if (!args.features_out.empty()) WriteFeatureTable(args.features_out, table);

  std::printf("## Fuzzing (Cotton Incorporated F1..F6)\n\n");
  std::printf("%d specimens: 6 levels x 3 textures x %d, core/sim fuzz_level at %.2f mm, drape 1-5 mm, tilt 0-2 deg; "
              "%.0f s in total.\n\n",
              static_cast<int>(table.size()), args.per_texture, args.spacing_mm, total.ElapsedMs() / 1000);
  std::printf("| level | truth fuzz coverage %% | measured fuzz coverage %% | fuzz clusters per cm2 | fuzz mean height mm |\n"
              "|---|---:|---:|---:|---:|\n");
  for (std::size_t g = 0; g < levels.size(); ++g) {
    const LevelStats& ls = per_level[g];
    const double n = std::max(1, ls.n);
    std::printf("| %s | %.2f | %.2f | %.3f | %.3f |\n", FormatGrade(GradeScale::kCottonFuzzing, levels[g]).c_str(),
                ls.truth / n, ls.measured / n, ls.fuzz_per_cm2 / n, ls.height / n);
  }
  std::printf("\n### Fuzzing classifier: 3-fold CV repeated 10 times\n\n");
  const FeatureTable model_table = table.Select(DefaultFuzzingModelFeatures());
  for (ProjectionMethod m : {ProjectionMethod::kLda, ProjectionMethod::kPca, ProjectionMethod::kKernelPca}) {
    GradeTrainOptions train;
    train.scale = GradeScale::kCottonFuzzing;
    train.projection.method = m;
    std::printf("%s:\n", ProjectionMethodName(m));
    PrintCv(EvaluateRepeatedCrossValidation(model_table, train, CrossValidationOptions{}));
  }
  std::printf("Measurement time per specimen: median %.0f ms.\n", Percentile(times_ms, 50));
  return 0;
}

int Run(int argc, char** argv) {
  const Args args = ParseArgs(argc, argv);
  if (args.leveling_spacing_mm > 0) g_options.leveling.control_spacing_mm = args.leveling_spacing_mm;
  cv::setNumThreads(2);
  if (args.timing) {
    PrintTiming();
    return 0;
  }
  if (args.scale == "fuzz") return RunFuzzing(args);
  if (args.scale != "astm") ThrowUsage("--scale must be astm or fuzz, got '" + args.scale + "'");
  const std::vector<std::string> textures = {"plain_weave", "twill", "knit"};
  const auto& grades = GetScale(GradeScale::kAstmPilling).grades;
  FeatureTable table;
  table.feature_names = PillingFeatureNames();
  table.source = "simulated specimens (fabricqa-bench-pilling)";
  DetectionStats detection;
  std::vector<double> times_ms;
  Stopwatch total;
  for (std::size_t t = 0; t < textures.size(); ++t) {
    for (std::size_t g = 0; g < grades.size(); ++g) {
      for (int k = 0; k < args.per_texture; ++k) {
        sim::SpecimenSpec spec;
        spec.texture = textures[t];
        spec.pilling_grade = grades[g];
        spec.seed = 7000 + 1000 * t + 20 * g + static_cast<std::uint64_t>(k);
        // Real specimens are never flat: some drape and tilt on every one.
        spec.drape_mm = 1.0 + 4.0 * ((spec.seed * 2654435761u) % 1000) / 1000.0;
        spec.tilt_deg = 2.0 * ((spec.seed * 40503u) % 1000) / 1000.0;
        if (args.quick) spec.size_mm = {120, 90};
        const sim::Specimen specimen = sim::GenerateSpecimen(spec);
        const HeightMap map = sim::SampleHeightMap(specimen, args.spacing_mm);
        Stopwatch sw;
        const PillingResult r = MeasurePilling(map, g_options);
        times_ms.push_back(sw.ElapsedMs());
        const std::string id = textures[t] + "_g" + FormatGrade(GradeScale::kAstmPilling, grades[g]) + "_" + std::to_string(k);
        CompareWithTruth(id, specimen, map, r, detection);
        table.specimen_ids.push_back(id);
        table.grade_labels.push_back(FormatGrade(GradeScale::kAstmPilling, grades[g]));
        table.textures.push_back(textures[t]);
        table.values.push_back(PillingFeatureVector(r.features, table.feature_names));
        std::fprintf(stderr, "%-22s pills %3d (truth %3zu) fuzz %3d Rq %.4f Np/cm2 %.3f Sa%% %.3f Ha %.3f  %.0f ms"
                     "  plane-fabric %.4f crest %.4f (truth %.4f) %s\n",
                     id.c_str(), r.features.pill_count, specimen.pills().size(), r.features.fuzz_count,
                     r.features.Rq_mm, r.features.Np_per_cm2, r.features.Sa_percent, r.features.Ha_mm, times_ms.back(),
                     r.overlay.reference_height_mm - r.overlay.fabric_level_mm, r.texture_relief_mm,
                     TruthReliefCrest(specimen, map, 99.9), r.reference_source.c_str());
      }
    }
  }
  if (!args.features_out.empty()) WriteFeatureTable(args.features_out, table);
  if (!args.pills_csv.empty()) {
    std::FILE* f = std::fopen(args.pills_csv.c_str(), "w");
    if (!f) ThrowBadInput("--pills-csv: cannot write " + args.pills_csv);
    std::fprintf(f, "specimen,truth_top_mm,truth_amplitude_mm,measured_height_mm,radius_mm,truth_area_mm2,measured_area_mm2,"
                    "fuzz_under_mm,yarn_on_top,col_px,row_px,edge_distance_mm,reference_above_fabric_mm,relief_crest_mm\n");
    for (const MatchedPill& m : detection.pills) {
      std::fprintf(f, "%s,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.5f,%d,%.1f,%.1f,%.2f,%.5f,%.4f\n", m.specimen.c_str(), m.truth_height,
                   m.truth_amplitude, m.measured_height, m.radius, m.truth_area, m.measured_area, m.fuzz_under,
                   m.yarn_on_top ? 1 : 0, m.center_px.x, m.center_px.y, m.edge_distance_mm, m.reference_above_fabric,
                   m.relief_amplitude);
    }
    std::fclose(f);
  }
  if (args.outliers > 0) {
    std::vector<MatchedPill> worst = detection.pills;
    std::sort(worst.begin(), worst.end(), [](const MatchedPill& a, const MatchedPill& b) {
      return std::abs(a.measured_height - a.truth_height) > std::abs(b.measured_height - b.truth_height);
    });
    if (static_cast<int>(worst.size()) > args.outliers) worst.resize(static_cast<std::size_t>(args.outliers));
    std::fprintf(stderr, "%-22s %6s %6s %7s %6s %6s %6s %6s %s\n", "specimen", "h_true", "h_meas", "error", "R", "A_true",
                 "A_meas", "fuzz", "yarn_on_top px");
    for (const MatchedPill& m : worst) {
      std::fprintf(stderr, "%-22s %6.3f %6.3f %+7.3f %6.2f %6.2f %6.2f %6.3f %d %.0f %.0f\n", m.specimen.c_str(),
                   m.truth_height, m.measured_height, m.measured_height - m.truth_height, m.radius, m.truth_area,
                   m.measured_area, m.fuzz_under, m.yarn_on_top ? 1 : 0, m.center_px.x, m.center_px.y);
    }
  }

  std::printf("## Pilling\n\n");
  std::printf("`fabricqa-bench-pilling` (%d specimens: %zu ASTM grades 5..1 in half grades x 3 textures "
              "(plain_weave, twill, knit) x %d, simulated by core/sim at %.2f mm, drape 1-5 mm, tilt 0-2 deg; "
              "%.0f s in total).\n\n",
              static_cast<int>(table.size()), grades.size(), args.per_texture, args.spacing_mm, total.ElapsedMs() / 1000);

  std::printf("### Grade classifier: 3-fold CV repeated 10 times (Table 5.2 layout)\n\n");
  const FeatureTable model_table = table.Select(DefaultPillingModelFeatures());
  for (ProjectionMethod m : {ProjectionMethod::kLda, ProjectionMethod::kPca, ProjectionMethod::kKernelPca}) {
    GradeTrainOptions train;
    train.projection.method = m;
    const CrossValidationReport r = EvaluateRepeatedCrossValidation(model_table, train, CrossValidationOptions{});
    PrintCv(r);
  }

  std::printf("### Pill detection vs truth (pills >= 0.3 mm inside the analysed region)\n\n");
  std::vector<double> abs_height;
  for (double e : detection.height_errors) abs_height.push_back(std::abs(e));
  std::vector<double> abs_area;
  for (double e : detection.area_errors) abs_area.push_back(std::abs(e));
  const double count_error = detection.truth_pills > 0
                                 ? (detection.detected_pills - detection.truth_pills) / double(detection.truth_pills)
                                 : 0.0;
  std::printf("| quantity | value | target |\n|---|---:|---:|\n");
  std::printf("| truth pills / detected pills (all specimens) | %lld / %lld | |\n", detection.truth_pills, detection.detected_pills);
  std::printf("| count error, all specimens | %+.2f %% | within 5 %% |\n", 100 * count_error);
  std::printf("| worst count error of one specimen with pills | %.1f %% | |\n", 100 * detection.worst_count_error);
  std::printf("| truth pills matched to a cluster | %.2f %% | |\n", 100.0 * detection.matched / std::max(1LL, detection.truth_pills));
  std::printf("| height error mean / median abs / P95 abs / max abs (mm) | %+.4f / %.4f / %.4f / %.4f | within 0.05 |\n",
              [&] { double s = 0; for (double e : detection.height_errors) s += e; return s / std::max<std::size_t>(1, detection.height_errors.size()); }(),
              Percentile(abs_height, 50), Percentile(abs_height, 95), Percentile(abs_height, 100));
  const auto share_within = [](const std::vector<double>& v, double limit) {
    std::size_t n = 0;
    for (double e : v) n += std::abs(e) <= limit ? 1 : 0;
    return v.empty() ? 0.0 : 100.0 * n / v.size();
  };
  std::vector<double> abs_amplitude;
  for (double e : detection.amplitude_errors) abs_amplitude.push_back(std::abs(e));
  std::printf("| height error vs the bump amplitude alone (fuzz under the pill left out): P95 abs / max abs / within 0.05 mm "
              "| %.4f / %.4f / %.2f %% | (previous truth) |\n",
              Percentile(abs_amplitude, 95), Percentile(abs_amplitude, 100), share_within(abs_amplitude, 0.05));
  std::printf("| pills with height within 0.05 mm / area within 10 %% | %.2f %% / %.2f %% | all |\n",
              share_within(abs_height, 0.05), share_within(abs_area, 0.10));
  std::printf("| area error mean / median abs / P95 abs (relative) | %+.2f %% / %.2f %% / %.2f %% | within 10 %% |\n",
              100 * [&] { double s = 0; for (double e : detection.area_errors) s += e; return s / std::max<std::size_t>(1, detection.area_errors.size()); }(),
              100 * Percentile(abs_area, 50), 100 * Percentile(abs_area, 95));
  std::vector<double> abs_amplitude_area;
  for (double e : detection.amplitude_area_errors) abs_amplitude_area.push_back(std::abs(e));
  std::printf("| area error vs the footprint above the relief amplitude (previous truth): mean / P95 abs / within 10 %% "
              "| %+.2f %% / %.2f %% / %.2f %% | (previous truth) |\n",
              100 * [&] { double s = 0; for (double e : detection.amplitude_area_errors) s += e; return s / std::max<std::size_t>(1, detection.amplitude_area_errors.size()); }(),
              100 * Percentile(abs_amplitude_area, 95), share_within(abs_amplitude_area, 0.10));
  std::printf("\n");

  std::printf("### Pill-free specimen with 5 mm drape\n\n");
  std::printf("| texture | clusters (pills / fuzz) | leveling residual RMS (mm) | target |\n|---|---:|---:|---:|\n");
  for (const auto& texture : textures) {
    sim::SpecimenSpec spec;
    spec.texture = texture;
    spec.pilling_grade = 5;
    spec.drape_mm = 5.0;
    spec.tilt_deg = 1.5;
    spec.seed = 99;
    const sim::Specimen specimen = sim::GenerateSpecimen(spec);
    const HeightMap map = sim::SampleHeightMap(specimen, args.spacing_mm);
    const PillingResult r = MeasurePilling(map, g_options);
    std::printf("| %s | %d / %d | %.4f | no pills, < 0.02 |\n", texture.c_str(), r.features.pill_count,
                r.features.fuzz_count, LevelingResidualRms(specimen, map, r));
  }
  std::printf("\n");

  PrintTiming();
  std::printf("\nMeasurement time per benchmark specimen: median %.0f ms (%s).\n", Percentile(times_ms, 50),
              args.quick ? "120 x 90 mm" : "254 x 170 mm");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const fabricqa::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.exit_code();
  }
}
