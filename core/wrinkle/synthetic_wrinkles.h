#pragma once
// Height maps with wrinkles of known position, shape and amplitude, and their truth polylines:
// the wrinkle tests and the wrinkle benchmark measure against these. (The full simulated rig in
// core/sim renders images; this is the height map alone, so the measurement can be checked
// without stereo error in the way.)
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/surface/height_map.h"
#include "core/wrinkle/wrinkle_result.h"

namespace fabricqa {

enum class SyntheticWrinkleShape {
  kSmooth,  // raised cosine across: a soft wave
  kSharp,   // (1 - |d| / half_width)^2: a cusp, a pressed crease
};

// A straight wrinkle from a_mm to b_mm (plane coordinates of the map), tapered to zero over
// taper_mm at both ends. Valleys are ridges with negative height.
struct SyntheticWrinkle {
  cv::Point2d a_mm, b_mm;
  double amplitude_mm = 1.0;
  double half_width_mm = 4.0;
  SyntheticWrinkleShape shape = SyntheticWrinkleShape::kSmooth;
  WrinkleType type = WrinkleType::kRidge;
  double taper_mm = 3.0;
};

// Parallel sinusoidal waves h = A/2 cos(2 pi d / period) over the whole map (A peak to trough),
// d measured along direction_deg. Every crest is a ridge, every trough a valley.
struct SyntheticWaves {
  double amplitude_mm = 0;  // 0 = none
  double period_mm = 10;
  double direction_deg = 0;  // direction across the crests
  double phase_mm = 0;
};

struct SyntheticSurfaceSpec {
  double width_mm = 120, height_mm = 90, spacing_mm = 0.1;
  double noise_mm = 0.02;           // Gaussian height noise per sample
  double tilt_x = 0, tilt_y = 0;    // plane slope, mm per mm along u and v
  double texture_amplitude_mm = 0;  // yarn texture: a fine crossed sinusoid
  double texture_period_mm = 0.6;
  std::vector<SyntheticWrinkle> wrinkles;
  SyntheticWaves waves;
  std::vector<cv::Rect2d> holes_mm;  // NaN rectangles (plane coordinates)
  std::uint64_t seed = 1;
};

struct TruthWrinkle {
  WrinkleType type = WrinkleType::kRidge;
  std::vector<cv::Point2d> points_mm;
  double amplitude_mm = 0;  // peak to base (isolated wrinkle) or peak to trough (waves)
};

struct SyntheticSurface {
  HeightMap map;
  std::vector<TruthWrinkle> truth;
};

SyntheticSurface MakeSyntheticSurface(const SyntheticSurfaceSpec& spec);

// Precision: share of the detected length within tolerance_mm of a truth polyline; recall: share
// of the truth length within tolerance_mm of a detected one. Both sampled every step_mm.
struct PolylineMatch {
  double precision = 0, recall = 0;
  double detected_length_mm = 0, truth_length_mm = 0;
};
PolylineMatch MatchPolylines(const std::vector<std::vector<cv::Point2d>>& detected_mm,
                             const std::vector<std::vector<cv::Point2d>>& truth_mm, double tolerance_mm,
                             double step_mm = 0.25);
// Same, taking wrinkle types into account (a ridge matches only a ridge).
PolylineMatch MatchWrinkles(const std::vector<Wrinkle>& detected, const std::vector<TruthWrinkle>& truth,
                            double tolerance_mm);

// Wrinkles as objects, the way a grader counts them: a truth wrinkle is found when at least
// min_fraction of its length lies within tolerance_mm of detected wrinkles of its type; a
// detected wrinkle is true when at least min_fraction of its length lies within tolerance_mm of
// truth wrinkles of its type. precision = true detections / detections, recall = found truth /
// truth (1 when the set is empty).
struct ObjectMatch {
  int detected = 0, detected_true = 0, truth = 0, truth_found = 0;
  double precision = 1, recall = 1;
};
ObjectMatch MatchWrinkleObjects(const std::vector<Wrinkle>& detected, const std::vector<TruthWrinkle>& truth,
                                double tolerance_mm, double min_fraction = 0.5);

}  // namespace fabricqa
