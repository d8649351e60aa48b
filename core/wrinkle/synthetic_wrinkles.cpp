#include "core/wrinkle/synthetic_wrinkles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>

namespace fabricqa {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Profile(SyntheticWrinkleShape shape, double u) {
  const double a = std::abs(u);
  if (a >= 1) return 0;
  return shape == SyntheticWrinkleShape::kSmooth ? 0.5 * (1 + std::cos(kPi * a)) : (1 - a) * (1 - a);
}

double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

std::vector<cv::Point2d> Resample(const std::vector<cv::Point2d>& line, double step) {
  std::vector<cv::Point2d> out;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const cv::Point2d d = line[i] - line[i - 1];
    const double len = cv::norm(d);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k < n; ++k) out.push_back(line[i - 1] + d * (static_cast<double>(k) / n));
  }
  if (!line.empty()) out.push_back(line.back());
  return out;
}

double DistanceToPolyline(cv::Point2d p, const std::vector<cv::Point2d>& line) {
  double best = std::numeric_limits<double>::infinity();
  if (line.size() == 1) return cv::norm(p - line[0]);
  for (std::size_t i = 1; i < line.size(); ++i) {
    const cv::Point2d a = line[i - 1], d = line[i] - a;
    const double l2 = d.dot(d);
    const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, cv::norm(p - (a + d * t)));
  }
  return best;
}

// Share of `from`'s length lying within tol of any polyline in `to`.
double Covered(const std::vector<std::vector<cv::Point2d>>& from, const std::vector<std::vector<cv::Point2d>>& to,
               double tol, double step, double& length) {
  double covered = 0;
  length = 0;
  for (const auto& line : from) {
    const auto samples = Resample(line, step);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      // Each sample stands for the length around it.
      double w = 0;
      if (i > 0) w += 0.5 * cv::norm(samples[i] - samples[i - 1]);
      if (i + 1 < samples.size()) w += 0.5 * cv::norm(samples[i + 1] - samples[i]);
      length += w;
      for (const auto& other : to) {
        if (DistanceToPolyline(samples[i], other) <= tol) {
          covered += w;
          break;
        }
      }
    }
  }
  return covered;
}

}  // namespace

SyntheticSurface MakeSyntheticSurface(const SyntheticSurfaceSpec& spec) {
  SyntheticSurface out;
  const int cols = static_cast<int>(std::lround(spec.width_mm / spec.spacing_mm));
  const int rows = static_cast<int>(std::lround(spec.height_mm / spec.spacing_mm));
  HeightMap& map = out.map;
  map.spacing_mm = spec.spacing_mm;
  map.origin_mm = {0, 0};
  map.height_mm = cv::Mat(rows, cols, CV_32F);
  cv::Mat noise(rows, cols, CV_32F);
  cv::RNG rng(spec.seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, std::max(spec.noise_mm, 0.0));
  const double wave_dir = spec.waves.direction_deg * kPi / 180.0;
  const cv::Point2d wave_n(std::cos(wave_dir), std::sin(wave_dir));
  cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      float* hp = map.height_mm.ptr<float>(r);
      const float* np = noise.ptr<float>(r);
      for (int c = 0; c < cols; ++c) {
        const cv::Point2d p = map.PlanePoint(c, r);
        double h = spec.tilt_x * p.x + spec.tilt_y * p.y + np[c];
        if (spec.texture_amplitude_mm > 0) {
          const double k = 2 * kPi / spec.texture_period_mm;
          h += 0.25 * spec.texture_amplitude_mm * (std::cos(k * p.x) + std::cos(k * p.y));
        }
        if (spec.waves.amplitude_mm > 0) {
          h += 0.5 * spec.waves.amplitude_mm *
               std::cos(2 * kPi * (p.dot(wave_n) - spec.waves.phase_mm) / spec.waves.period_mm);
        }
        for (const SyntheticWrinkle& w : spec.wrinkles) {
          const cv::Point2d d = w.b_mm - w.a_mm;
          const double len = cv::norm(d);
          if (len <= 0) continue;
          const cv::Point2d t = d / len;
          const double s = (p - w.a_mm).dot(t);
          if (s < 0 || s > len) continue;
          const double across = (p - w.a_mm).dot(cv::Point2d(-t.y, t.x));
          const double taper = SmoothStep(s / w.taper_mm) * SmoothStep((len - s) / w.taper_mm);
          const double sign = w.type == WrinkleType::kRidge ? 1.0 : -1.0;
          h += sign * w.amplitude_mm * taper * Profile(w.shape, across / w.half_width_mm);
        }
        hp[c] = static_cast<float>(h);
      }
    }
  });
  for (const cv::Rect2d& hole : spec.holes_mm) {
    const cv::Rect px(static_cast<int>(hole.x / spec.spacing_mm), static_cast<int>(hole.y / spec.spacing_mm),
                      static_cast<int>(hole.width / spec.spacing_mm), static_cast<int>(hole.height / spec.spacing_mm));
    map.height_mm(px & cv::Rect(0, 0, cols, rows)).setTo(std::numeric_limits<float>::quiet_NaN());
  }

  for (const SyntheticWrinkle& w : spec.wrinkles) {
    out.truth.push_back({w.type, {w.a_mm, w.b_mm}, w.amplitude_mm});
  }
  if (spec.waves.amplitude_mm > 0) {
    // Crest and trough lines: d = phase + k * period / 2, clipped to the map rectangle.
    const cv::Point2d along(-wave_n.y, wave_n.x);
    const cv::Point2d corners[4] = {{0, 0}, {spec.width_mm, 0}, {0, spec.height_mm}, {spec.width_mm, spec.height_mm}};
    double dmin = 1e30, dmax = -1e30;
    for (const auto& c : corners) {
      dmin = std::min(dmin, c.dot(wave_n));
      dmax = std::max(dmax, c.dot(wave_n));
    }
    const double half = spec.waves.period_mm / 2;
    for (int k = static_cast<int>(std::floor((dmin - spec.waves.phase_mm) / half));
         spec.waves.phase_mm + k * half <= dmax; ++k) {
      const double d = spec.waves.phase_mm + k * half;
      // Sample the infinite line densely and keep the part inside the map.
      std::vector<cv::Point2d> pts;
      const double extent = spec.width_mm + spec.height_mm;
      for (double s = -extent; s <= extent; s += 0.5) {
        const cv::Point2d p = wave_n * d + along * s;
        if (p.x >= 0 && p.y >= 0 && p.x <= spec.width_mm && p.y <= spec.height_mm) pts.push_back(p);
      }
      if (pts.size() < 2) continue;
      const bool crest = (k % 2 + 2) % 2 == 0;
      out.truth.push_back({crest ? WrinkleType::kRidge : WrinkleType::kValley, {pts.front(), pts.back()},
                           spec.waves.amplitude_mm});
    }
  }
  return out;
}

PolylineMatch MatchPolylines(const std::vector<std::vector<cv::Point2d>>& detected_mm,
                             const std::vector<std::vector<cv::Point2d>>& truth_mm, double tolerance_mm,
                             double step_mm) {
  PolylineMatch m;
  const double tp_det = Covered(detected_mm, truth_mm, tolerance_mm, step_mm, m.detected_length_mm);
  const double tp_truth = Covered(truth_mm, detected_mm, tolerance_mm, step_mm, m.truth_length_mm);
  m.precision = m.detected_length_mm > 0 ? tp_det / m.detected_length_mm : (m.truth_length_mm > 0 ? 0.0 : 1.0);
  m.recall = m.truth_length_mm > 0 ? tp_truth / m.truth_length_mm : 1.0;
  return m;
}

PolylineMatch MatchWrinkles(const std::vector<Wrinkle>& detected, const std::vector<TruthWrinkle>& truth,
                            double tolerance_mm) {
  PolylineMatch total;
  double tp_det = 0, tp_truth = 0;
  for (WrinkleType type : {WrinkleType::kRidge, WrinkleType::kValley}) {
    std::vector<std::vector<cv::Point2d>> d, t;
    for (const auto& w : detected) if (w.type == type) d.push_back(w.points_mm);
    for (const auto& w : truth) if (w.type == type) t.push_back(w.points_mm);
    const PolylineMatch m = MatchPolylines(d, t, tolerance_mm);
    tp_det += m.precision * m.detected_length_mm;
    tp_truth += m.recall * m.truth_length_mm;
    total.detected_length_mm += m.detected_length_mm;
    total.truth_length_mm += m.truth_length_mm;
  }
  total.precision = total.detected_length_mm > 0 ? tp_det / total.detected_length_mm
                                                 : (total.truth_length_mm > 0 ? 0.0 : 1.0);
  total.recall = total.truth_length_mm > 0 ? tp_truth / total.truth_length_mm : 1.0;
  return total;
}

ObjectMatch MatchWrinkleObjects(const std::vector<Wrinkle>& detected, const std::vector<TruthWrinkle>& truth,
                                double tolerance_mm, double min_fraction) {
  ObjectMatch m;
  auto lines_of = [](const auto& items, WrinkleType type, auto points) {
    std::vector<std::vector<cv::Point2d>> out;
    for (const auto& w : items) if (w.type == type) out.push_back(points(w));
    return out;
  };
  const auto det_points = [](const Wrinkle& w) { return w.points_mm; };
  const auto truth_points = [](const TruthWrinkle& w) { return w.points_mm; };
  for (WrinkleType type : {WrinkleType::kRidge, WrinkleType::kValley}) {
    const auto d = lines_of(detected, type, det_points);
    const auto t = lines_of(truth, type, truth_points);
    for (const auto& line : d) {
      double length = 0;
      const double covered = Covered({line}, t, tolerance_mm, 0.25, length);
      ++m.detected;
      m.detected_true += length > 0 && covered >= min_fraction * length ? 1 : 0;
    }
    for (const auto& line : t) {
      double length = 0;
      const double covered = Covered({line}, d, tolerance_mm, 0.25, length);
      ++m.truth;
      m.truth_found += length > 0 && covered >= min_fraction * length ? 1 : 0;
    }
  }
  m.precision = m.detected > 0 ? static_cast<double>(m.detected_true) / m.detected : 1.0;
  m.recall = m.truth > 0 ? static_cast<double>(m.truth_found) / m.truth : 1.0;
  return m;
}

}  // namespace fabricqa
