#pragma once
// What the simulated rig looks at: a surface the renderer can intersect rays with and ask for
// its reflectance. Two kinds: a specimen (or flat plate) on the table, rendered as a height
// field, and calibration targets held above the table, intersected analytically.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include <opencv2/core.hpp>

#include "core/sim/height_field.h"
#include "core/sim/specimen.h"

namespace fabricqa::sim {

// World frame of virtual_rig.h: (x, y, w), w = -h into the table.
struct SurfaceHit {
  double distance = 0;  // along the unit ray
  cv::Vec3d point;      // world
  cv::Vec3d normal;     // unit, towards the cameras (n_w < 0 for an upward face)
  int surface = 0;      // 0 the table, 1 the specimen or a target
  int part = 0;         // targets: which plane
};

class Scene {
 public:
  virtual ~Scene() = default;
  virtual std::string name() const = 0;
  // First surface along o + s d (|d| = 1). False if the ray hits nothing.
  virtual bool Intersect(const cv::Vec3d& o, const cv::Vec3d& d, SurfaceHit& hit) const = 0;
  // RGB reflectance at a hit point; footprint_mm: the area one sample stands for.
  virtual cv::Vec3f Albedo(const SurfaceHit& hit, double footprint_mm) const = 0;
  // True: the renderer intersects every supersample exactly (cheap analytic surfaces).
  // False: supersamples are taken on the tangent plane of the pixel-centre hit.
  virtual bool exact_supersamples() const { return false; }
  // Mean reflectance of `count` sample points around a hit (the supersamples of one pixel, on
  // the hit's tangent plane), each standing for footprint_mm.
  virtual cv::Vec3f AlbedoMean(const SurfaceHit& hit, const cv::Vec3d* points, int count, double footprint_mm) const {
    cv::Vec3f sum(0, 0, 0);
    SurfaceHit sample = hit;
    for (int k = 0; k < count; ++k) {
      sample.point = points[k];
      sum += Albedo(sample, footprint_mm);
    }
    return sum * (1.0f / static_cast<float>(count));
  }
  // The renderer calls this once per frame, before any Albedo(), with the footprint of one
  // reflectance sample and of one pixel at the table centre: a scene may precompute its
  // reflectance for them. Thread-safe; later frames reuse what an earlier one prepared.
  virtual void PrepareAlbedo(double /*sample_footprint_mm*/, double /*pixel_footprint_mm*/) const {}
};

// A specimen on the table. The specimen's height function is sampled on a grid of grid_mm
// (plus a border of table) and rendered as a bicubic height field.
class SpecimenScene : public Scene {
 public:
  SpecimenScene(std::shared_ptr<const Specimen> specimen, double grid_mm);
  std::string name() const override { return "specimen"; }
  bool Intersect(const cv::Vec3d& o, const cv::Vec3d& d, SurfaceHit& hit) const override;
  cv::Vec3f Albedo(const SurfaceHit& hit, double footprint_mm) const override;
  cv::Vec3f AlbedoMean(const SurfaceHit& hit, const cv::Vec3d* points, int count, double footprint_mm) const override;
  // Rasterizes Specimen::Albedo (prefiltered for sample_footprint_mm) at 0.7 x the pixel
  // footprint over the height grid's extent, once per scene, for full-resolution rigs: the
  // renderer then samples it bilinearly instead of evaluating the procedural texture per
  // supersample. Samples whose footprint differs from the raster's by more than 1.5 x (steep
  // facets, other supersampling) and coarse rigs stay procedural.
  void PrepareAlbedo(double sample_footprint_mm, double pixel_footprint_mm) const override;

  const Specimen& specimen() const { return *specimen_; }
  const HeightField& field() const { return field_; }
  // Difference between the rendered (interpolated) surface and the height function, measured
  // at random points over the specimen when the scene was built.
  double interpolation_rms_mm() const { return interpolation_rms_mm_; }
  double interpolation_max_mm() const { return interpolation_max_mm_; }
  double build_ms() const { return build_ms_; }

 private:
  struct AlbedoRaster {
    cv::Mat texels;  // CV_32FC3, R G B reflectance, texel (c, r) at origin + (c, r) * spacing
    cv::Point2d origin;
    double inv_spacing = 1, footprint = 0;
  };
  static bool RasterFits(const AlbedoRaster& raster, double footprint_mm);
  static bool RasterAlbedo(const AlbedoRaster& raster, double x, double y, cv::Vec3f& out);

  std::shared_ptr<const Specimen> specimen_;
  HeightField field_;
  // Built at most once (then never replaced), so Albedo() reads it without a lock.
  mutable std::mutex raster_mutex_;
  mutable std::unique_ptr<AlbedoRaster> raster_storage_;
  mutable std::atomic<const AlbedoRaster*> raster_{nullptr};
  mutable bool raster_tried_ = false;
  double interpolation_rms_mm_ = 0, interpolation_max_mm_ = 0, build_ms_ = 0;
};

}  // namespace fabricqa::sim
