#pragma once
// What the wrinkle measurement finds: wrinkles as objects (polylines with type, length,
// orientation, amplitude, sharpness), the specimen's features of METHOD.md §4 and their
// distributions (thesis Fig. 5.2). Serialised for result.json (CONTRACTS.md "wrinkle"), for
// wrinkles.json and as overlay data for the 3D viewer.
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/json.h"

namespace fabricqa {

enum class WrinkleType { kRidge, kValley };
const char* WrinkleTypeName(WrinkleType type);  // "ridge" / "valley"

struct Wrinkle {
  int id = 0;
  WrinkleType type = WrinkleType::kRidge;
  std::vector<cv::Point2d> points_px;  // (col, row) in the height map's pixel grid
  std::vector<cv::Point2d> points_mm;  // (u, v) plane coordinates, mm
  std::vector<double> heights_mm;      // measured height at each point (for 3D overlays), NaN unknown
  std::vector<double> point_amplitude_mm;  // profile amplitude at each point, NaN if not measured
  std::vector<double> point_sharpness;     // profile eta at each point, NaN if not measured
  double length_mm = 0;
  double orientation_deg = 0;          // principal direction, 0..180 deg from +u towards +v
  double mean_amplitude_mm = 0;        // over the wrinkle's measured profiles
  double mean_sharpness = 0;           // eta, 0..1 (low = sharp crease)
  int profile_count = 0;               // profiles that lay inside the specimen
};

struct WrinkleHistogram {
  double min = 0, max = 1;   // range of the bins; values outside go to the first / last bin
  std::vector<int> counts;
  double bin_width() const { return counts.empty() ? 0.0 : (max - min) / static_cast<double>(counts.size()); }
  void Add(double value);
  Json ToJson() const;
};

struct WrinkleResult {
  // Specimen features (METHOD.md §4.7). amplitude and sharpness are means over every measured
  // wrinkle pixel (as Fig. 5.2's histograms); NaN sharpness when there is no wrinkle.
  double amplitude_mm = 0;
  double sharpness = 0;
  double density_mm_per_cm2 = 0;
  double specimen_area_cm2 = 0;  // valid surface area of the height map
  double total_length_mm = 0;
  int ridge_count = 0, valley_count = 0;
  std::vector<Wrinkle> wrinkles;
  WrinkleHistogram amplitude_histogram;  // 0..3 mm in 0.1 mm bins, over every wrinkle pixel
  WrinkleHistogram sharpness_histogram;  // 0..1 in 0.05 bins
  // Diagnostics: the grid actually used and the noise the prominence test compared against.
  double analysis_spacing_mm = 0;
  double noise_mm = 0;          // median local RMS height noise on the analysis grid
  double mean_gradient = 0;     // mean Sobel magnitude |Gx| + |Gy| (mm per mm)
  cv::Mat wrinkle_map;          // CV_8UC1 on the analysis grid: 0 none, 1 ridge, 2 valley
  std::vector<std::pair<std::string, double>> timings_ms;
};

// The CONTRACTS.md "wrinkle" object without the grade (the grader adds it): amplitude_mm,
// sharpness, density_mm_per_cm2, plus counts, specimen area, histograms.
Json WrinkleFeaturesJson(const WrinkleResult& result);
// Everything, including each wrinkle's polyline: the wrinkles.json of `fabricqa-cli wrinkle`.
Json WrinkleResultJson(const WrinkleResult& result);
// For the 3D viewer: per wrinkle its type and points as [col, row, height_mm] in the height
// map's pixel grid (and [u, v] in mm).
Json WrinkleOverlayJson(const WrinkleResult& result);

}  // namespace fabricqa
