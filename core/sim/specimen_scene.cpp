#include <cmath>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/sim/procedural_noise.h"
#include "core/sim/scene.h"

namespace fabricqa::sim {

SpecimenScene::SpecimenScene(std::shared_ptr<const Specimen> specimen, double grid_mm) : specimen_(std::move(specimen)) {
  CheckOption(grid_mm >= 0.01 && grid_mm <= 1, "height_grid_mm", "in [0.01, 1] mm");
  Stopwatch clock;
  const cv::Size2d size = specimen_->spec().size_mm;
  // Four samples of table around the specimen: the bicubic patches reach two samples out.
  const int border = 4;
  const cv::Size grid(static_cast<int>(std::ceil(size.width / grid_mm)) + 1 + 2 * border,
                      static_cast<int>(std::ceil(size.height / grid_mm)) + 1 + 2 * border);
  const cv::Point2d origin(-0.5 * (grid.width - 1) * grid_mm, -0.5 * (grid.height - 1) * grid_mm);
  field_ = HeightField(specimen_->RasterizeHeight(origin, grid_mm, grid), origin, grid_mm);

  // How far the interpolated surface strays from the exact function (between samples).
  SimRng rng(0x1A7E5ull);
  double sum2 = 0, worst = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Uniform(-0.5, 0.5) * (size.width - 2 * Specimen::kEdgeZoneMm);
    const double y = rng.Uniform(-0.5, 0.5) * (size.height - 2 * Specimen::kEdgeZoneMm);
    const double e = field_.Height(x, y) - specimen_->Height(x, y);
    sum2 += e * e;
    worst = std::max(worst, std::abs(e));
  }
  interpolation_rms_mm_ = std::sqrt(sum2 / n);
  interpolation_max_mm_ = worst;
  build_ms_ = clock.ElapsedMs();
}

bool SpecimenScene::Intersect(const cv::Vec3d& o, const cv::Vec3d& d, SurfaceHit& hit) const {
  const double s = field_.Intersect(o, d);
  if (s < 0) return false;
  hit.distance = s;
  hit.point = o + s * d;
  double hx = 0, hy = 0;
  field_.Height(hit.point[0], hit.point[1], &hx, &hy);
  // Surface w = -h(x, y); its upward normal is (-dh/dx, -dh/dy, -1), normalized.
  const cv::Vec3d n(-hx, -hy, -1.0);
  hit.normal = n / cv::norm(n);
  hit.surface = specimen_->Contains(hit.point[0], hit.point[1]) ? 1 : 0;
  hit.part = 0;
  return true;
}

cv::Vec3f SpecimenScene::Albedo(const SurfaceHit& hit, double footprint_mm) const {
  return specimen_->Albedo(hit.point[0], hit.point[1], footprint_mm);
}

}  // namespace fabricqa::sim
