// Wrinkle measurement and TM124 grade against the procedural specimens of core/sim, whose
// wrinkles are known exactly (issue 6 acceptance):
//   - severity series over several textures: Spearman correlation of the grade with severity,
//   - detected wrinkles vs truth polylines (precision / recall, match within 2 mm, same type),
//   - amplitude error for wrinkles of >= 0.5 mm,
//   - the same specimen in white plain weave and in print: same grade,
//   - analysis time of a 2000 x 1400 height map.
// Height maps are the simulator's truth surface sampled on the grid (no stereo error), so the
// numbers are the measurement's own. Usage: bench_wrinkle [--quick | --timing] [--seed N] | --dump DIR
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/paths.h"
#include "core/common/stopwatch.h"
#include "core/sim/specimen.h"
#include "core/wrinkle/smoothness_model.h"
#include "core/wrinkle/synthetic_wrinkles.h"
#include "core/wrinkle/wrinkle_measure.h"

using namespace fabricqa;

namespace {

std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<int> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) rank[idx[k]] = 0.5 * (i + j) + 1;
    i = j + 1;
  }
  return rank;
}

double Spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const auto ra = Ranks(a), rb = Ranks(b);
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) { ma += ra[i] / n; mb += rb[i] / n; }
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

double DistanceToPolyline(cv::Point2d p, const std::vector<cv::Point2d>& line) {
  double best = 1e30;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const cv::Point2d a = line[i - 1], d = line[i] - a;
    const double l2 = d.dot(d);
    const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, cv::norm(p - (a + d * t)));
  }
  return best;
}

WrinkleType TypeOf(sim::WrinkleType t) { return t == sim::WrinkleType::kRidge ? WrinkleType::kRidge : WrinkleType::kValley; }

struct SpecimenRun {
  std::string texture;
  double severity = 0;
  WrinkleResult result;
  SmoothnessGrade grade;
  PolylineMatch match;          // against the whole truth polylines
  PolylineMatch match_visible;  // against the parts whose local amplitude is >= 0.1 mm
  ObjectMatch objects;          // wrinkles as objects (half their length within 2 mm), whole truth
  std::vector<double> amplitude_errors;  // relative, wrinkles of >= 0.5 mm
  int truth_count = 0;
  double ms = 0;
};

// The truth polyline cut to where the wrinkle's local height (amplitude x end taper) is at least
// `visible_mm`: a wrinkle fading out over the last quarter of its length is invisible at its tips.
std::vector<std::vector<cv::Point2d>> VisibleParts(const sim::Specimen& s, std::size_t index, double visible_mm) {
  const sim::TruthWrinkle& w = s.wrinkles()[index];
  std::vector<std::vector<cv::Point2d>> parts;
  std::vector<cv::Point2d> current;
  for (const cv::Point2d& p : w.polyline_mm) {
    const double h = std::abs(s.SingleWrinkleHeight(index, p.x, p.y));
    if (h >= visible_mm) {
      current.push_back(p);
    } else if (!current.empty()) {
      if (current.size() >= 2) parts.push_back(current);
      current.clear();
    }
  }
  if (current.size() >= 2) parts.push_back(current);
  return parts;
}

SpecimenRun RunSpecimen(const std::string& texture, double severity, uint64_t seed, double spacing_mm,
                        const SmoothnessModel& model, const WrinkleOptions& options = {},
                        cv::Size2d size_mm = {254, 170}) {
  sim::SpecimenSpec spec;
  spec.texture = texture;
  spec.wrinkle_severity = severity;
  spec.seed = seed;
  spec.size_mm = size_mm;
  const sim::Specimen specimen = sim::GenerateSpecimen(spec);
  const HeightMap map = sim::SampleHeightMap(specimen, spacing_mm);
  SpecimenRun run;
  run.texture = texture;
  run.severity = severity;
  Stopwatch sw;
  run.result = MeasureWrinkles(map, options);
  run.ms = sw.ElapsedMs();
  run.grade = GradeSmoothness(model, SmoothnessFeaturesOf(run.result));

  std::vector<TruthWrinkle> truth, visible;
  const auto& tw = specimen.wrinkles();
  run.truth_count = static_cast<int>(tw.size());
  for (std::size_t i = 0; i < tw.size(); ++i) {
    truth.push_back({TypeOf(tw[i].type), tw[i].polyline_mm, tw[i].amplitude_mm});
    for (auto& part : VisibleParts(specimen, i, 0.1)) visible.push_back({TypeOf(tw[i].type), part, tw[i].amplitude_mm});
  }
  run.match = MatchWrinkles(run.result.wrinkles, truth, 2.0);
  run.match_visible = MatchWrinkles(run.result.wrinkles, visible, 2.0);
  run.objects = MatchWrinkleObjects(run.result.wrinkles, truth, 2.0, 0.5);
  // Precision against the whole truth (a detection on a faint tip is still a true wrinkle).
  run.match_visible.precision = run.match.precision;

  // Amplitude: truth wrinkles of >= 0.5 mm, over their central half (full amplitude there), where
  // no other wrinkle comes within reach of the profile; median of the detected points' profile
  // amplitudes near that part.
  const double reach = 7.0;  // half the profile length
  for (std::size_t i = 0; i < tw.size(); ++i) {
    if (tw[i].amplitude_mm < 0.5) continue;
    const auto& line = tw[i].polyline_mm;
    const std::size_t n = line.size();
    std::vector<cv::Point2d> central(line.begin() + n / 4, line.begin() + 3 * n / 4 + 1);
    std::vector<cv::Point2d> clear;
    for (const cv::Point2d& p : central) {
      bool crowded = false;
      for (std::size_t k = 0; k < tw.size() && !crowded; ++k) {
        if (k == i) continue;
        crowded = DistanceToPolyline(p, tw[k].polyline_mm) < reach + 0.5 * tw[k].width_mm;
      }
      if (!crowded) clear.push_back(p);
    }
    if (clear.size() < 5) continue;
    std::vector<double> amps;
    for (const Wrinkle& w : run.result.wrinkles) {
      if (w.type != TypeOf(tw[i].type)) continue;
      for (std::size_t k = 0; k < w.points_mm.size(); ++k) {
        if (!std::isfinite(w.point_amplitude_mm[k])) continue;
        if (DistanceToPolyline(w.points_mm[k], clear) <= 1.0) amps.push_back(w.point_amplitude_mm[k]);
      }
    }
    if (amps.size() < 5) continue;
    std::nth_element(amps.begin(), amps.begin() + amps.size() / 2, amps.end());
    run.amplitude_errors.push_back(amps[amps.size() / 2] / tw[i].amplitude_mm - 1.0);
  }
  return run;
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace

// --dump DIR: the height map of one specimen (plain weave, severity 1) in grey with the truth
// polylines (ridges green, valleys blue; faint where the local height is < 0.1 mm) and the
// detected wrinkles (ridges red, valleys magenta), to see where wrinkles are missed.
void DumpSpecimen(const std::string& dir, uint64_t seed, double severity) {
  sim::SpecimenSpec spec;
  spec.wrinkle_severity = severity;
  spec.seed = seed;
  const sim::Specimen specimen = sim::GenerateSpecimen(spec);
  const HeightMap map = sim::SampleHeightMap(specimen, 0.125);
  const WrinkleResult result = MeasureWrinkles(map, WrinkleOptions{});
  cv::Mat grey;
  cv::Mat h = map.height_mm.clone();
  cv::patchNaNs(h, 0);
  cv::normalize(h, grey, 0, 255, cv::NORM_MINMAX, CV_8U);
  cv::Mat img;
  cv::cvtColor(grey, img, cv::COLOR_GRAY2BGR);
  auto to_px = [&](cv::Point2d mm) {
    // Plane (u, v) -> map pixel: invert PlanePoint, which is affine in (col, row).
    const cv::Point2d o = map.PlanePoint(0, 0), dx = map.PlanePoint(1, 0) - o, dy = map.PlanePoint(0, 1) - o;
    const double det = dx.x * dy.y - dx.y * dy.x;
    const cv::Point2d d = mm - o;
    return cv::Point(static_cast<int>(std::lround((d.x * dy.y - d.y * dy.x) / det)),
                     static_cast<int>(std::lround((dx.x * d.y - dx.y * d.x) / det)));
  };
  const auto& tw = specimen.wrinkles();
  for (std::size_t i = 0; i < tw.size(); ++i) {
    const bool ridge = tw[i].type == sim::WrinkleType::kRidge;
    for (std::size_t k = 1; k < tw[i].polyline_mm.size(); ++k) {
      const cv::Point2d a = tw[i].polyline_mm[k - 1], b = tw[i].polyline_mm[k];
      const bool visible = std::abs(specimen.SingleWrinkleHeight(i, a.x, a.y)) >= 0.1;
      const cv::Scalar colour = ridge ? cv::Scalar(0, visible ? 200 : 90, 0) : cv::Scalar(visible ? 255 : 110, 0, 0);
      cv::line(img, to_px(a), to_px(b), colour, 9);
    }
  }
  for (const Wrinkle& w : result.wrinkles) {
    const cv::Scalar colour = w.type == WrinkleType::kRidge ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 0, 255);
    for (std::size_t k = 1; k < w.points_px.size(); ++k) {
      cv::line(img, cv::Point(w.points_px[k - 1]), cv::Point(w.points_px[k]), colour, 3);
    }
  }
  const std::string path = dir + "/wrinkles_s" + std::to_string(static_cast<int>(severity * 10)) + ".png";
  cv::imwrite(path, img);
  std::printf("wrote %s (%zu truth, %zu detected)\n", path.c_str(), tw.size(), result.wrinkles.size());
}

int main(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--dump") == 0) {
      for (double severity : {0.4, 1.0}) DumpSpecimen(argv[i + 1], 11, severity);
      return 0;
    }
  }
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  // (--seed N after the mode flag picks another set of specimens)
  const bool timing_only = argc > 1 && std::strcmp(argv[1], "--timing") == 0;
  uint64_t seed = 11;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--seed") == 0) seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  cv::setNumThreads(2);
  const SmoothnessModel model = ReadSmoothnessModel(DefaultSmoothnessModelPath());
  std::printf("model %s: features", model.name.c_str());
  for (const auto& f : model.features) std::printf(" %s", f.c_str());
  std::printf(", LOO RMSE %.2f grade\n\n", model.fit.loo_rmse);

  const std::vector<std::string> textures =
      quick ? std::vector<std::string>{"plain_weave", "print"}
            : std::vector<std::string>{"plain_weave", "twill", "knit", "denim", "print"};
  std::vector<double> severities;
  for (int i = 0; i <= (quick ? 5 : 10); ++i) severities.push_back(i / (quick ? 5.0 : 10.0));
  const double spacing = 0.125;  // 254 x 170 mm -> 2032 x 1360 samples

  if (!timing_only) {
  std::printf("## severity series (%zu textures x %zu severities, seed %llu, spacing %.3f mm)\n\n", textures.size(),
              severities.size(), static_cast<unsigned long long>(seed), spacing);
  std::printf("| texture | severity | truth wrinkles | found | density mm/cm2 | amplitude mm | sharpness | score | grade | "
              "precision | recall | recall (visible) | object precision | object recall | ms |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> sev_all, score_all, grade_all, amp_errors;
  std::map<double, std::map<std::string, double>> grade_by;
  double det_len = 0, det_tp = 0, truth_len = 0, truth_tp = 0, vis_len = 0, vis_tp = 0;
  long long obj_det = 0, obj_det_true = 0, obj_truth = 0, obj_found = 0;
  for (const auto& texture : textures) {
    for (double sev : severities) {
      const SpecimenRun r = RunSpecimen(texture, sev, seed, spacing, model);
      std::printf("| %s | %.1f | %d | %zu | %.2f | %.3f | %.3f | %.2f | %.1f | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f |\n",
                  texture.c_str(), sev, r.truth_count, r.result.wrinkles.size(), r.result.density_mm_per_cm2,
                  r.result.amplitude_mm, r.result.sharpness, r.grade.score, r.grade.grade, r.match.precision,
                  r.match.recall, r.match_visible.recall, r.objects.precision, r.objects.recall, r.ms);
      obj_det += r.objects.detected;
      obj_det_true += r.objects.detected_true;
      obj_truth += r.objects.truth;
      obj_found += r.objects.truth_found;
      std::fflush(stdout);
      sev_all.push_back(sev);
      score_all.push_back(r.grade.score);
      grade_all.push_back(r.grade.grade);
      grade_by[sev][texture] = r.grade.grade;
      amp_errors.insert(amp_errors.end(), r.amplitude_errors.begin(), r.amplitude_errors.end());
      det_len += r.match.detected_length_mm;
      det_tp += r.match.precision * r.match.detected_length_mm;
      truth_len += r.match.truth_length_mm;
      truth_tp += r.match.recall * r.match.truth_length_mm;
      vis_len += r.match_visible.truth_length_mm;
      vis_tp += r.match_visible.recall * r.match_visible.truth_length_mm;
    }
  }
  std::vector<double> neg_sev(sev_all.size());
  for (std::size_t i = 0; i < sev_all.size(); ++i) neg_sev[i] = -sev_all[i];
  std::printf("\nSpearman(score, -severity) = %.3f; Spearman(replica grade, -severity) = %.3f (n = %zu)\n",
              Spearman(score_all, neg_sev), Spearman(grade_all, neg_sev), sev_all.size());
  std::printf("length-weighted precision %.3f, recall %.3f (whole truth polylines), recall %.3f (parts with local "
              "amplitude >= 0.1 mm); match within 2 mm, same type\n",
              det_len > 0 ? det_tp / det_len : 0.0, truth_len > 0 ? truth_tp / truth_len : 0.0,
              vis_len > 0 ? vis_tp / vis_len : 0.0);
  std::printf("objects (a wrinkle matches when >= 50 %% of its length is within 2 mm of the other set, same type; "
              "whole truth polylines): precision %.3f (%lld of %lld detected), recall %.3f (%lld of %lld truth)\n",
              obj_det > 0 ? double(obj_det_true) / obj_det : 1.0, obj_det_true, obj_det,
              obj_truth > 0 ? double(obj_found) / obj_truth : 1.0, obj_found, obj_truth);
  std::vector<double> abs_err;
  int within = 0;
  for (double e : amp_errors) {
    abs_err.push_back(std::abs(e));
    within += std::abs(e) <= 0.10 ? 1 : 0;
  }
  std::printf("amplitude of wrinkles >= 0.5 mm (central half, uncrowded; n = %zu): median |error| %.1f %%, "
              "90th percentile %.1f %%, within 10 %%: %.0f %%, median signed error %+.1f %%\n",
              amp_errors.size(), 100 * Percentile(abs_err, 0.5), 100 * Percentile(abs_err, 0.9),
              amp_errors.empty() ? 0.0 : 100.0 * within / amp_errors.size(), 100 * Percentile(amp_errors, 0.5));
  int same = 0, pairs = 0;
  for (const auto& [sev, by] : grade_by) {
    if (by.count("plain_weave") && by.count("print")) {
      ++pairs;
      same += by.at("plain_weave") == by.at("print") ? 1 : 0;
    }
  }
  std::printf("plain_weave vs print, same specimen (seed, severity): same replica grade in %d of %d\n\n", same, pairs);

  // The peer: METHOD.md §4 as the thesis words it, i.e. our pipeline without the prominence
  // test, the fabric-level test and the gradient floor (every low-gradient local extremum is a ridge or
  // valley).
  WrinkleOptions literal;
  literal.min_prominence_mm = 0;
  literal.noise_factor = 0;
  literal.mean_gradient_floor = 0;
  literal.min_level_fraction = 0;
  std::printf("## peer: thesis-literal detection (no prominence or fabric-level test, no gradient floor), plain_weave\n\n");
  std::printf("| severity | variant | found | density mm/cm2 | amplitude mm | precision | recall (visible) | score |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (double sev : {0.0, 0.3, 0.6, 1.0}) {
    for (int variant = 0; variant < 2; ++variant) {
      const SpecimenRun r = RunSpecimen("plain_weave", sev, seed, spacing, model, variant ? literal : WrinkleOptions{});
      std::printf("| %.1f | %s | %zu | %.2f | %.3f | %.3f | %.3f | %.2f |\n", sev, variant ? "thesis-literal" : "ours",
                  r.result.wrinkles.size(), r.result.density_mm_per_cm2, r.result.amplitude_mm, r.match.precision,
                  r.match_visible.recall, r.grade.score);
      std::fflush(stdout);
    }
  }
  std::printf("\n");
  }

  // Analysis time: 2000 x 1400 samples (254 x 177.8 mm at 0.127 mm), the most wrinkled specimen.
  {
    sim::SpecimenSpec spec;
    spec.texture = "plain_weave";
    spec.wrinkle_severity = 1.0;
    spec.seed = 5;
    spec.size_mm = {2000 * 0.127, 1400 * 0.127};
    const HeightMap map = sim::SampleHeightMap(sim::GenerateSpecimen(spec), 0.127);
    std::vector<double> times, cpu;
    WrinkleResult last;
    for (int i = 0; i < (quick ? 3 : 7); ++i) {
      Stopwatch sw;
      const std::clock_t c0 = std::clock();
      last = MeasureWrinkles(map);
      cpu.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
      times.push_back(sw.ElapsedMs());
    }
    std::printf("## analysis time, %d x %d height map, severity 1 (%zu wrinkles found), %d threads\n\n",
                map.cols(), map.rows(), last.wrinkles.size(), cv::getNumThreads());
    std::printf("wall: median %.0f ms, min %.0f ms over %zu runs; CPU time (all threads): median %.0f ms; "
                "stages of the last run (wall):", Percentile(times, 0.5), Percentile(times, 0.0), times.size(),
                Percentile(cpu, 0.5));
    for (const auto& [name, ms] : last.timings_ms) std::printf(" %s %.0f", name.c_str(), ms);
    double load[3] = {0, 0, 0};
    std::ifstream la("/proc/loadavg");
    la >> load[0] >> load[1] >> load[2];
    std::printf("\n(load average at the end: %.1f %.1f %.1f)\n", load[0], load[1], load[2]);
  }
  return 0;
}
