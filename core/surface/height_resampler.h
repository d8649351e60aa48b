#pragma once
// Resamples a cloud of surface points onto a regular grid in the base plane: the height map the
// wrinkle and pilling measurements work on.
#include <opencv2/core.hpp>

#include "core/common/option_set.h"
#include "core/surface/base_plane.h"
#include "core/surface/height_map.h"

namespace fabricqa {

struct HeightMapOptions {
  double spacing_mm = 0;         // 0 = chosen from the image scale (DefaultSpacingMm)
  double trim_percent = 0.2;     // extent: drop this share of points at each side (stray points)
  int fill_holes_px = 3;         // holes up to this size (grid cells) are filled from neighbours

  void Check() const;
  void Describe(OptionSet& set);
};

// ~1.4 x the size of one image pixel on the specimen, rounded to 0.05 mm (0.1 mm at the
// reference rig's full resolution).
double DefaultSpacingMm(double focal_px, double working_distance_mm);

// The right-handed plane frame (see HeightMap): u along the left camera's x, w into the table.
cv::Matx33d PlaneFrameRotation(const Plane& plane);

// points: CV_32FC3 in the left camera frame (NaN unknown). Bilinear splatting of every point's
// height onto the grid, normalised by the splat weights; cells nobody reached stay NaN except
// small holes, filled by normalized convolution.
HeightMap ResampleHeightMap(const cv::Mat& points, const Plane& plane, double spacing_mm,
                            const HeightMapOptions& options);

}  // namespace fabricqa
