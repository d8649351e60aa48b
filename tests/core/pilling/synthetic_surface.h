#pragma once
// Height maps with known content for the pilling tests: a yarn relief (product of cosines), a
// smooth drape, and pills that sit on the fabric (the surface is the higher of relief and pill).
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "core/surface/height_map.h"

namespace fabricqa::testing {

struct SyntheticPill {
  cv::Point2d center_mm;  // plane coordinates
  double height_mm = 0.5;
  double radius_mm = 1.5;
  // Area where the bump H (1 - (r/R)^2)^2 is above `level_mm`.
  double AreaAbove(double level_mm) const {
    if (level_mm >= height_mm) return 0;
    return CV_PI * radius_mm * radius_mm * (1.0 - std::sqrt(std::max(level_mm, 0.0) / height_mm));
  }
};

struct SyntheticSurface {
  int cols = 800, rows = 600;
  double spacing_mm = 0.1;
  double relief_mm = 0.05, relief_period_mm = 1.2;
  double tilt_mm_per_mm = 0.0;
  double drape_mm = 0.0;            // peak-to-peak of a broad fold
  double drape_wavelength_mm = 120;
  double noise_mm = 0.0;
  std::vector<SyntheticPill> pills;
  // false: a pill hides the yarn under it (surface = max(relief, pill)); true: the yarn relief
  // continues over the pill (surface = relief + pill), as the simulator models fibre clusters.
  bool relief_over_pills = false;
  unsigned seed = 1;

  double Relief(double x, double y) const {
    const double k = 2 * CV_PI / relief_period_mm;
    return relief_mm * std::cos(k * x) * std::cos(k * y);
  }
  double Drape(double x, double y) const {
    const double k = 2 * CV_PI / drape_wavelength_mm;
    return tilt_mm_per_mm * x + 0.5 * drape_mm * std::sin(k * x + 0.3) * std::cos(0.7 * k * y + 0.2);
  }
  // The highest pill bump at (x, y), or -infinity outside every pill.
  double PillHeight(double x, double y) const {
    double h = -std::numeric_limits<double>::infinity();
    for (const auto& p : pills) {
      const double r2 = ((x - p.center_mm.x) * (x - p.center_mm.x) + (y - p.center_mm.y) * (y - p.center_mm.y)) /
                        (p.radius_mm * p.radius_mm);
      if (r2 < 1) h = std::max(h, p.height_mm * (1 - r2) * (1 - r2));
    }
    return h;
  }

  HeightMap Build() const {
    HeightMap map;
    map.spacing_mm = spacing_mm;
    map.origin_mm = {0, 0};
    map.plane_to_left_t = {-40, -30, 400};
    map.height_mm.create(rows, cols, CV_32F);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noise_mm > 0 ? noise_mm : 1.0);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const double x = c * spacing_mm, y = r * spacing_mm;
        const double pill = PillHeight(x, y);
        double h = Drape(x, y) + (relief_over_pills ? Relief(x, y) + std::max(pill, 0.0) : std::max(Relief(x, y), pill));
        if (noise_mm > 0) h += noise(rng);
        map.height_mm.at<float>(r, c) = static_cast<float>(h);
      }
    }
    return map;
  }
};

}  // namespace fabricqa::testing
