#include <algorithm>
#include <cmath>

#include <opencv2/core/utility.hpp>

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
  double hx = 0, hy = 0;
  const double s = field_.Intersect(o, d, &hx, &hy);
  if (s < 0) return false;
  hit.distance = s;
  hit.point = o + s * d;
  // Surface w = -h(x, y); its upward normal is (-dh/dx, -dh/dy, -1), normalized.
  const cv::Vec3d n(-hx, -hy, -1.0);
  hit.normal = n / cv::norm(n);
  hit.surface = specimen_->Contains(hit.point[0], hit.point[1]) ? 1 : 0;
  hit.part = 0;
  return true;
}

void SpecimenScene::PrepareAlbedo(double sample_footprint_mm, double pixel_footprint_mm) const {
  std::lock_guard lock(raster_mutex_);
  if (raster_tried_) return;
  raster_tried_ = true;
  // Only for fine pixels (full resolution): there the footprint prefilter has already faded
  // the texture's detail below ~2 pixels, and texels of 0.7 pixel keep what is left (measured:
  // high-pass contrast -0.2 %). Coarser rigs (previews, quarter-scale tests) have detail near
  // their pixel size that a raster would blur (-8 % at quarter scale), and are cheap anyway.
  constexpr double kMaxPixelMm = 0.1;
  if (!(pixel_footprint_mm <= kMaxPixelMm) || !(sample_footprint_mm > 0)) return;
  auto raster = std::make_unique<AlbedoRaster>();
  // Finer texels would cost more to build than they save per frame.
  const double spacing = 0.7 * pixel_footprint_mm;
  const cv::Size grid = field_.heights().size();
  const cv::Size size(static_cast<int>(std::ceil((grid.width - 1) * field_.spacing() / spacing)) + 1,
                      static_cast<int>(std::ceil((grid.height - 1) * field_.spacing() / spacing)) + 1);
  raster->origin = field_.origin();
  raster->inv_spacing = 1.0 / spacing;
  raster->footprint = sample_footprint_mm;
  raster->texels.create(size, CV_32FC3);
  cv::parallel_for_(cv::Range(0, size.height), [&](const cv::Range& rows) {
    for (int r = rows.start; r < rows.end; ++r) {
      cv::Vec3f* out = raster->texels.ptr<cv::Vec3f>(r);
      const double y = raster->origin.y + r * spacing;
      for (int c = 0; c < size.width; ++c) out[c] = specimen_->Albedo(raster->origin.x + c * spacing, y, sample_footprint_mm);
    }
  });
  raster_storage_ = std::move(raster);
  raster_.store(raster_storage_.get(), std::memory_order_release);
}

bool SpecimenScene::RasterFits(const AlbedoRaster& raster, double footprint_mm) {
  // Much finer samples (another renderer's supersampling) would get a blurred texture, much
  // coarser ones an aliased one: both stay procedural.
  return footprint_mm <= 1.5 * raster.footprint && footprint_mm >= raster.footprint / 1.5;
}

bool SpecimenScene::RasterAlbedo(const AlbedoRaster& raster, double x, double y, cv::Vec3f& out) {
  const double gx = (x - raster.origin.x) * raster.inv_spacing, gy = (y - raster.origin.y) * raster.inv_spacing;
  if (!(gx >= 0 && gy >= 0)) return false;
  // Non-negative: truncation is floor.
  const int ix = static_cast<int>(gx), iy = static_cast<int>(gy);
  if (ix + 1 >= raster.texels.cols || iy + 1 >= raster.texels.rows) return false;
  const float tx = static_cast<float>(gx - ix), ty = static_cast<float>(gy - iy);
  const cv::Vec3f* top = raster.texels.ptr<cv::Vec3f>(iy) + ix;
  const cv::Vec3f* bottom = raster.texels.ptr<cv::Vec3f>(iy + 1) + ix;
  const cv::Vec3f upper = top[0] + (top[1] - top[0]) * tx, lower = bottom[0] + (bottom[1] - bottom[0]) * tx;
  out = upper + (lower - upper) * ty;
  return true;
}

cv::Vec3f SpecimenScene::Albedo(const SurfaceHit& hit, double footprint_mm) const {
  const AlbedoRaster* raster = raster_.load(std::memory_order_acquire);
  cv::Vec3f a;
  if (raster && RasterFits(*raster, footprint_mm) && RasterAlbedo(*raster, hit.point[0], hit.point[1], a)) return a;
  return specimen_->Albedo(hit.point[0], hit.point[1], footprint_mm);
}

cv::Vec3f SpecimenScene::AlbedoMean(const SurfaceHit& /*hit*/, const cv::Vec3d* points, int count,
                                    double footprint_mm) const {
  const AlbedoRaster* raster = raster_.load(std::memory_order_acquire);
  const bool use_raster = raster && RasterFits(*raster, footprint_mm);
  cv::Vec3f sum(0, 0, 0), a;
  for (int k = 0; k < count; ++k) {
    if (!use_raster || !RasterAlbedo(*raster, points[k][0], points[k][1], a))
      a = specimen_->Albedo(points[k][0], points[k][1], footprint_mm);
    sum += a;
  }
  return sum * (1.0f / static_cast<float>(count));
}

}  // namespace fabricqa::sim
