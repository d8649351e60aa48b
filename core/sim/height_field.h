#pragma once
// The rendered surface: a height grid with Catmull-Rom bicubic interpolation (C1, exact at the
// samples), and the first intersection of a ray with it. Rays step over 8 x 8-sample tiles
// whose height bounds they clear, march inside the others with steps bounded by the tile's
// slope, and refine the bracketed crossing by safeguarded Newton steps (the gradient comes with
// each height evaluation) until the vertical gap is below 1e-6 mm.
#include <vector>

#include <opencv2/core.hpp>

namespace fabricqa::sim {

class HeightField {
 public:
  HeightField() = default;
  // heights: CV_32FC1, sample (col, row) at origin + (col, row) * spacing; outside the grid the
  // surface is the table plane h = 0 (keep a border of zeros around the data).
  HeightField(cv::Mat heights, cv::Point2d origin_mm, double spacing_mm);

  double Height(double x, double y) const;
  // Height and its gradient (dh/dx, dh/dy).
  double Height(double x, double y, double* dhdx, double* dhdy) const;
  // First intersection of the ray o + s d (world frame x, y, w = -h; |d| = 1, d_w > 0) with the
  // surface. Returns s, or a negative value if the ray never reaches the surface.
  double Intersect(const cv::Vec3d& o, const cv::Vec3d& d) const;
  // Same, and the surface gradient at the returned point (0 on the table), which the refinement
  // already evaluated: the renderer's normal costs no extra height lookup.
  double Intersect(const cv::Vec3d& o, const cv::Vec3d& d, double* dhdx, double* dhdy) const;

  double max_height() const { return max_height_; }
  double spacing() const { return spacing_; }
  const cv::Mat& heights() const { return heights_; }
  cv::Point2d origin() const { return origin_; }

 private:
  struct Tile {
    float min_h, max_h, slope;  // bounds of the interpolant over the tile
  };
  // horizontal: |(d_x, d_y)| of the ray.
  bool MarchTile(const cv::Vec3d& o, const cv::Vec3d& d, double horizontal, const Tile& tile, double s0, double s1,
                 double& hit, double grad[2]) const;
  // g_above, g_below: the gaps the march already evaluated at both ends (saves two Height()s);
  // grad_below: the gradient at `below`. Returns the crossing and its gradient in grad.
  double Refine(const cv::Vec3d& o, const cv::Vec3d& d, double above, double below, double g_above,
                double g_below, double grad[2]) const;

  cv::Mat heights_;
  const float* data_ = nullptr;  // heights_'s samples, row pitch step_ floats
  std::size_t step_ = 0;
  cv::Point2d origin_;
  double spacing_ = 1;
  double inv_spacing_ = 1;
  static constexpr int kTile = 8;
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<Tile> tiles_;
  double max_height_ = 0, min_height_ = 0;
};

}  // namespace fabricqa::sim
