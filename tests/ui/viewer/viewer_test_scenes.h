#pragma once
// Synthetic surfaces with known heights for the viewer tests and the benchmark.
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/surface/height_map.h"
#include "ui/viewer/overlays.h"

namespace fabricqa::ui::testing {

constexpr double kPi = 3.14159265358979323846;

// h(u, v) = amplitude * sin(2 pi u / wavelength): ridges at u = wavelength/4 + k wavelength.
inline HeightMap SineSurface(int cols, int rows, double spacing_mm, double amplitude_mm,
                             double wavelength_mm) {
  HeightMap map;
  map.spacing_mm = spacing_mm;
  map.origin_mm = {0.0, 0.0};
  map.height_mm.create(rows, cols, CV_32FC1);
  for (int r = 0; r < rows; ++r) {
    float* row = map.height_mm.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      row[c] = static_cast<float>(amplitude_mm * std::sin(2 * kPi * c * spacing_mm / wavelength_mm));
    }
  }
  return map;
}

// A fabric-like specimen: two crossing waves, a few Gaussian pills, an unknown corner.
inline HeightMap FabricSurface(int cols, int rows, double spacing_mm) {
  HeightMap map;
  map.spacing_mm = spacing_mm;
  map.origin_mm = {-0.5 * cols * spacing_mm, -0.5 * rows * spacing_mm};
  map.height_mm.create(rows, cols, CV_32FC1);
  const double pills[][3] = {{0.30, 0.35, 0.8}, {0.62, 0.58, 1.0}, {0.75, 0.25, 0.6}};
  for (int r = 0; r < rows; ++r) {
    float* row = map.height_mm.ptr<float>(r);
    for (int c = 0; c < cols; ++c) {
      const double x = static_cast<double>(c) / cols, y = static_cast<double>(r) / rows;
      double h = 0.8 * std::sin(2 * kPi * 3.0 * x + 0.6 * std::sin(2 * kPi * y)) +
                 0.3 * std::cos(2 * kPi * 2.0 * y);
      for (const auto& p : pills) {
        const double d2 = (x - p[0]) * (x - p[0]) + (y - p[1]) * (y - p[1]);
        h += p[2] * std::exp(-d2 / (2 * 0.02 * 0.02));
      }
      row[c] = static_cast<float>(h);
    }
  }
  // An unknown corner, as stereo leaves where one camera cannot see.
  cv::rectangle(map.height_mm, cv::Rect(0, 0, cols / 8, rows / 6),
                cv::Scalar(std::numeric_limits<float>::quiet_NaN()), cv::FILLED);
  return map;
}

inline SurfaceOverlays FabricOverlays(const HeightMap& map) {
  SurfaceOverlays overlays;
  const int cols = map.cols(), rows = map.rows();
  // Ridges / valleys of the first wave: 3x + 0.6 sin(2 pi y) = 1/4 (+k) and 3/4 (+k).
  for (int k = 0; k < 3; ++k) {
    for (double phase : {0.25, 0.75}) {
      WrinkleLine line;
      line.type = phase == 0.25 ? WrinkleLineType::kRidge : WrinkleLineType::kValley;
      for (int r = rows / 5; r < rows; r += 4) {
        const double y = static_cast<double>(r) / rows;
        const double x = (phase + k - 0.6 * std::sin(2 * kPi * y) / (2 * kPi)) / 3.0;
        if (x > 0.02 && x < 0.98) line.points_px.emplace_back(static_cast<float>(x * cols), static_cast<float>(r));
      }
      overlays.wrinkle_lines.push_back(line);
    }
  }
  const double pills[][3] = {{0.30, 0.35, 0.8}, {0.62, 0.58, 1.0}, {0.75, 0.25, 0.6}};
  int id = 1;
  for (const auto& p : pills) {
    PillOverlay pill;
    pill.id = id++;
    pill.centre_px = {static_cast<float>(p[0] * cols), static_cast<float>(p[1] * rows)};
    pill.height_mm = p[2];
    for (int a = 0; a < 24; ++a) {
      const double t = 2 * kPi * a / 24;
      pill.outline_px.emplace_back(static_cast<float>(pill.centre_px.x + 0.04 * cols * std::cos(t)),
                                   static_cast<float>(pill.centre_px.y + 0.04 * cols * std::sin(t)));
    }
    overlays.pills.push_back(pill);
  }
  overlays.boundary_px = {{0.05f * cols, 0.05f * rows}, {0.95f * cols, 0.05f * rows},
                          {0.95f * cols, 0.95f * rows}, {0.05f * cols, 0.95f * rows}};
  overlays.reference_plane = ReferencePlane{0.9, false};
  overlays.leveling.step_px = static_cast<float>(cols) / 10.0f;
  overlays.leveling.height_mm = cv::Mat(static_cast<int>(rows / overlays.leveling.step_px) + 1, 11, CV_32FC1,
                                        cv::Scalar(-0.2f));
  return overlays;
}

}  // namespace fabricqa::ui::testing
