#include "core/grade/grading_resolution.h"

#include <cmath>
#include <cstdio>

namespace fabricqa {

std::vector<std::string> GradingResolutionWarnings(double spacing_mm) {
  if (!(spacing_mm > kMaxGradingSpacingMm)) return {};
  char text[400];
  std::snprintf(text, sizeof(text),
                "height map spacing %.2f mm per sample is coarser than the %.2f mm the grades need "
                "(the yarn structure, small pills and crease sharpness are not resolved): the grades are not "
                "reliable; capture and grade at full (or at least half) resolution",
                spacing_mm, kMaxGradingSpacingMm);
  return {text};
}

}  // namespace fabricqa
