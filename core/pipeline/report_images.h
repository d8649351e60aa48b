#pragma once
// The pictures a report and the results panel show: the range map (heights in false colour) and
// the wrinkle and pill maps drawn over it, all on the height map's grid.
#include <opencv2/core.hpp>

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

}  // namespace fabricqa
