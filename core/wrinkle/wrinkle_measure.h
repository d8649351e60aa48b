#pragma once
// METHOD.md §4: height map -> wrinkle map -> wrinkles and the specimen's wrinkle features.
#include <functional>
#include <string>

#include "core/jobs/job.h"
#include "core/surface/height_map.h"
#include "core/wrinkle/wrinkle_options.h"
#include "core/wrinkle/wrinkle_result.h"

namespace fabricqa {

using WrinkleProgress = std::function<void(double fraction, const std::string& stage)>;

// Throws Error(kBadInput) for an empty / non-float map, Error(kMeasurement) when no height is
// known or the specimen is narrower than the profile length, JobCancelled when cancelled.
WrinkleResult MeasureWrinkles(const HeightMap& map, const WrinkleOptions& options = {},
                              const WrinkleProgress& progress = {},
                              const CancellationToken* cancel = nullptr);

}  // namespace fabricqa
