#pragma once
// The image-processing half of METHOD.md §4 (steps 1-5): from the height map to a wrinkle map
// of ridge and valley pixels on the analysis grid. Exposed for tests and the benchmark; the
// measurement entry point is MeasureWrinkles (wrinkle_measure.h).
#include <opencv2/core.hpp>

#include "core/surface/height_map.h"
#include "core/wrinkle/wrinkle_options.h"

namespace fabricqa {

struct AnalysisGrid {
  cv::Mat height_mm;     // CV_32FC1, tilt removed, holes filled (so filters see no NaN)
  cv::Mat valid;         // CV_8UC1, 255 where the height is measured
  double spacing_mm = 0;
  double scale_x = 1;    // height-map pixels per analysis pixel, along columns / rows
  double scale_y = 1;
  // Removed plane, in height-map pixel coordinates: h = a + b * col + c * row.
  cv::Vec3d plane{0, 0, 0};

  // Analysis pixel centre -> height-map pixel coordinates.
  cv::Point2d ToMapPx(double x, double y) const {
    return {(x + 0.5) * scale_x - 0.5, (y + 0.5) * scale_y - 0.5};
  }
};

// Area-averages (NaN-aware) to options.analysis_spacing_mm, removes the least-squares plane when
// options.remove_tilt, fills holes by normalized convolution. Throws Error(kMeasurement) if the
// map has no valid sample.
AnalysisGrid MakeAnalysisGrid(const HeightMap& map, const WrinkleOptions& options);

// METHOD.md §4.2: `iterations` passes of the 3 x 3 weighted mean with weights
// w = exp(-G^2 / (2 k^2)), G = largest absolute difference to the 8 neighbours. Invalid pixels
// (valid == 0) carry no weight.
cv::Mat AnisotropicDiffusion(const cv::Mat& height_mm, const cv::Mat& valid, double k_mm, int iterations);

enum : unsigned char { kWrinkleMapNone = 0, kWrinkleMapRidge = 1, kWrinkleMapValley = 2 };

struct WrinkleMap {
  // CV_8UC1 kWrinkleMapNone / Ridge / Valley after hysteresis and pruning; lines are drawn three
  // pixels wide (gap bridging), tracing thins them to their centre line.
  cv::Mat type;
  cv::Mat smoothed_mm;    // the diffused analysis-grid heights
  cv::Mat across_rad;     // CV_32FC1, direction across the wrinkle (smoothed gradient orientation)
  double mean_gradient = 0;
  double noise_mm = 0;    // median local RMS noise
};

// Steps 2-5 on an analysis grid.
WrinkleMap DetectWrinkleMap(const AnalysisGrid& grid, const WrinkleOptions& options);

}  // namespace fabricqa
