#pragma once
// METHOD.md §5.1-5.4: height map -> leveled surface -> reference plane -> fibre clusters ->
// features.
#include <functional>
#include <string>

#include "core/jobs/job.h"
#include "core/pilling/pilling_options.h"
#include "core/pilling/pilling_result.h"
#include "core/surface/height_map.h"

namespace fabricqa {

using PillingProgress = std::function<void(double fraction, const std::string& stage)>;

// Throws Error(kBadInput) for an empty or non-float map, Error(kMeasurement) when the valid area
// is too small to level (all invalid, smaller than min_extent_mm), JobCancelled when cancelled.
// A surface without texture relief is measured with the minimum reference offset and a warning.
PillingResult MeasurePilling(const HeightMap& map, const PillingOptions& options = {},
                             const PillingProgress& progress = {},
                             const CancellationToken* cancel = nullptr);

}  // namespace fabricqa
