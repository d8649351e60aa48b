#pragma once
// The pictures a report and the results panel show: the range map (heights in false colour) and
// the wrinkle and pill maps drawn over it, all on the height map's grid.
#include <opencv2/core.hpp>

#include "core/calib/stereo_calibration.h"
#include "core/pilling/pilling_result.h"
#include "core/surface/height_map.h"
#include "core/wrinkle/wrinkle_result.h"

namespace fabricqa {

// Viridis-coloured heights between the 1st and 99th percentile; unknown cells dark grey.
cv::Mat RangeMapImage(const HeightMap& map);
// Ridges red, valleys blue, on a grey version of the range map.
cv::Mat WrinkleMapImage(const HeightMap& map, const WrinkleResult& wrinkles);
// Pill outlines yellow, fuzz cyan.
cv::Mat PillMapImage(const HeightMap& map, const PillingResult& pilling);
// The left photo resampled onto the height map's grid (each sample's surface point projected
// through the left camera; unknown samples at the base plane): the 3D viewer's texture.
// left: the image as captured (any integer down-scale of the calibration's size).
cv::Mat SurfacePhotoImage(const cv::Mat& left, const HeightMap& map, const StereoCalibration& calibration);

}  // namespace fabricqa
