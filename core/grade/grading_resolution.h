#pragma once
// Whether a height map is fine enough for the grades to mean anything. The features the grades
// are learnt from need the fabric's own structure resolved: the pilling reference plane is set
// above the yarn relief (plain weave ~0.5-1 mm period: at least four samples a period, or the
// relief aliases into fibre clusters), pills from 0.3 mm high and ~1 mm across must cover several
// samples, and a crease's sharpness is read from a 20-sample transverse profile a few mm long.
// The method is made for 0.1 mm (METHOD.md §1: full resolution, ~0.07 mm per pixel, the default
// spacing 1.4 pixel footprints). Half scale gives 0.2 mm (five samples a 1 mm yarn period);
// quarter scale gives 0.4 mm (2.5 samples: the plain weave is not resolved and its grades are
// nonsense). 0.25 mm keeps four samples on a 1 mm period and two across a 0.5 mm pill.
#include <string>
#include <vector>

namespace fabricqa {

// Height-map spacings coarser than this are graded with a warning.
inline constexpr double kMaxGradingSpacingMm = 0.25;

// The warnings a grade made on a height map of `spacing_mm` carries (empty: none). Each names the
// spacing, the limit and what to do.
std::vector<std::string> GradingResolutionWarnings(double spacing_mm);

}  // namespace fabricqa
