#include "core/sim/height_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.h"

namespace fabricqa::sim {
namespace {

inline void CatmullRom(double t, double w[4]) {
  w[0] = t * (-0.5 + t * (1.0 - 0.5 * t));
  w[1] = 1.0 + t * t * (-2.5 + 1.5 * t);
  w[2] = t * (0.5 + t * (2.0 - 1.5 * t));
  w[3] = t * t * (-0.5 + 0.5 * t);
}

inline void CatmullRomDerivative(double t, double w[4]) {
  w[0] = -0.5 + t * (2.0 - 1.5 * t);
  w[1] = t * (-5.0 + 4.5 * t);
  w[2] = 0.5 + t * (4.0 - 4.5 * t);
  w[3] = t * (-1.0 + 1.5 * t);
}

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

HeightField::HeightField(cv::Mat heights, cv::Point2d origin_mm, double spacing_mm)
    : heights_(std::move(heights)), origin_(origin_mm), spacing_(spacing_mm), inv_spacing_(1.0 / spacing_mm) {
  if (heights_.type() != CV_32FC1 || heights_.rows < 8 || heights_.cols < 8 || !(spacing_mm > 0)) {
    ThrowUsage("height field: needs a float grid of at least 8 x 8 samples and a positive spacing");
  }
  // Height() runs ~7 times per ray: keep Mat::step1() (an out-of-line OpenCV call) out of it.
  data_ = heights_.ptr<float>(0);
  step_ = heights_.step1();
  // Bounds of the interpolant per tile. A cell's patch uses samples -1 .. +2 around it. Along
  // one axis the Catmull-Rom curve departs from the chord between its two middle samples by at
  // most 1/8 of the largest second difference there; the tensor product adds the other axis'
  // share, so the samples' range widened by half the largest second difference bounds the patch
  // (checked by the tests against dense evaluation). Its gradient is at most ~2 sample
  // differences per axis: |grad| <= 2 sqrt(2) max|difference| / spacing.
  const int cells_x = heights_.cols - 1, cells_y = heights_.rows - 1;
  tiles_x_ = (cells_x + kTile - 1) / kTile;
  tiles_y_ = (cells_y + kTile - 1) / kTile;
  tiles_.resize(static_cast<std::size_t>(tiles_x_) * tiles_y_);
  max_height_ = 0;
  min_height_ = 0;
  const int rows = heights_.rows, cols = heights_.cols;
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const int c0 = std::max(0, tx * kTile - 1), c1 = std::min(cols - 1, (tx + 1) * kTile + 1);
      const int r0 = std::max(0, ty * kTile - 1), r1 = std::min(rows - 1, (ty + 1) * kTile + 1);
      float lo = heights_.at<float>(r0, c0), hi = lo;
      float diff = 0, curve = 0;
      for (int r = r0; r <= r1; ++r) {
        const float* p = heights_.ptr<float>(r);
        for (int c = c0; c <= c1; ++c) {
          lo = std::min(lo, p[c]);
          hi = std::max(hi, p[c]);
          if (c < c1) diff = std::max(diff, std::abs(p[c + 1] - p[c]));
          if (r < r1) diff = std::max(diff, std::abs(heights_.at<float>(r + 1, c) - p[c]));
          if (c > c0 && c < c1) curve = std::max(curve, std::abs(p[c + 1] - 2 * p[c] + p[c - 1]));
          if (r > r0 && r < r1)
            curve = std::max(curve, std::abs(heights_.at<float>(r + 1, c) - 2 * p[c] + heights_.at<float>(r - 1, c)));
        }
      }
      // Cells next to the grid's edge evaluate to the table (0).
      if (c0 <= 1 || r0 <= 1 || c1 >= cols - 3 || r1 >= rows - 3) lo = std::min(lo, 0.0f), hi = std::max(hi, 0.0f);
      const float widen = 0.5f * curve + 1e-5f;
      Tile& t = tiles_[static_cast<std::size_t>(ty) * tiles_x_ + tx];
      t.min_h = lo - widen;
      t.max_h = hi + widen;
      t.slope = static_cast<float>(2.83 * diff * inv_spacing_);
      max_height_ = std::max(max_height_, static_cast<double>(t.max_h));
      min_height_ = std::min(min_height_, static_cast<double>(t.min_h));
    }
  }
}

double HeightField::Height(double x, double y) const { return Height(x, y, nullptr, nullptr); }

double HeightField::Height(double x, double y, double* dhdx, double* dhdy) const {
  const double gx = (x - origin_.x) * inv_spacing_, gy = (y - origin_.y) * inv_spacing_;
  const double fx = std::floor(gx), fy = std::floor(gy);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  if (ix < 1 || iy < 1 || ix + 2 >= heights_.cols || iy + 2 >= heights_.rows) {
    if (dhdx) *dhdx = 0, *dhdy = 0;
    return 0.0;  // the table around the grid
  }
  double wx[4], wy[4];
  CatmullRom(gx - fx, wx);
  CatmullRom(gy - fy, wy);
  const std::size_t step = step_;
  const float* p = data_ + static_cast<std::size_t>(iy - 1) * step + (ix - 1);
  double rows[4];
  for (int r = 0; r < 4; ++r, p += step) rows[r] = wx[0] * p[0] + wx[1] * p[1] + wx[2] * p[2] + wx[3] * p[3];
  const double h = wy[0] * rows[0] + wy[1] * rows[1] + wy[2] * rows[2] + wy[3] * rows[3];
  if (dhdx) {
    double dx[4], dy[4];
    CatmullRomDerivative(gx - fx, dx);
    CatmullRomDerivative(gy - fy, dy);
    const float* q = data_ + static_cast<std::size_t>(iy - 1) * step + (ix - 1);
    double gxs = 0;
    for (int r = 0; r < 4; ++r, q += step) gxs += wy[r] * (dx[0] * q[0] + dx[1] * q[1] + dx[2] * q[2] + dx[3] * q[3]);
    *dhdx = gxs * inv_spacing_;
    *dhdy = (dy[0] * rows[0] + dy[1] * rows[1] + dy[2] * rows[2] + dy[3] * rows[3]) * inv_spacing_;
  }
  return h;
}

double HeightField::Refine(const cv::Vec3d& o, const cv::Vec3d& d, double a, double b, double ga, double gb,
                           double grad[2]) const {
  // Gap g(s) = ray height - surface height, positive above; g'(s) = -d_w - grad h . (d_x, d_y).
  // A secant step inside the bracket, then Newton steps (each evaluation brings the gradient),
  // falling back to false position whenever Newton would leave the bracket. Ends on an evaluated
  // point so that its gradient is the normal's.
  double hx = 0, hy = 0;
  auto eval = [&](double s, double& slope) {
    const double g = -(o[2] + s * d[2]) - Height(o[0] + s * d[0], o[1] + s * d[1], &hx, &hy);
    slope = -d[2] - (hx * d[0] + hy * d[1]);
    return g;
  };
  double slope = 0;
  double m = (ga - gb) != 0 ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
  double best = m, best_abs = kInf, best_hx = 0, best_hy = 0;
  int side = 0;
  for (int it = 0; it < 40; ++it) {
    const double gm = eval(m, slope);
    if (std::abs(gm) < best_abs) best = m, best_abs = std::abs(gm), best_hx = hx, best_hy = hy;
    if (best_abs < 1e-6 || b - a < 1e-7) break;
    if (gm > 0) {
      a = m, ga = gm;
      if (side == 1) gb *= 0.5;  // Illinois: halve the weight of an end point kept twice
      side = 1;
    } else {
      b = m, gb = gm;
      if (side == -1) ga *= 0.5;
      side = -1;
    }
    const double newton = slope != 0 ? m - gm / slope : kInf;
    if (newton > a && newton < b) {
      m = newton;
    } else {
      m = (ga - gb) != 0 ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
    }
  }
  grad[0] = best_hx, grad[1] = best_hy;
  return best;
}

bool HeightField::MarchTile(const cv::Vec3d& o, const cv::Vec3d& d, double horizontal, const Tile& tile, double s0,
                            double s1, double& hit, double grad[2]) const {
  const double rate = d[2] + tile.slope * horizontal;  // fastest closing speed of ray and surface
  const double min_step = horizontal > 1e-12 ? 0.5 * spacing_ / horizontal : kInf;
  double s = s0;
  double g = -(o[2] + s * d[2]) - Height(o[0] + s * d[0], o[1] + s * d[1]);
  if (g <= 0) {
    hit = s;
    Height(o[0] + s * d[0], o[1] + s * d[1], &grad[0], &grad[1]);
    return true;
  }
  while (s < s1) {
    const double next = std::min(s1, s + std::max(g / rate, min_step));
    const double gn = -(o[2] + next * d[2]) - Height(o[0] + next * d[0], o[1] + next * d[1]);
    if (gn <= 0) {
      hit = Refine(o, d, s, next, g, gn, grad);
      return true;
    }
    s = next;
    g = gn;
  }
  return false;
}

double HeightField::Intersect(const cv::Vec3d& o, const cv::Vec3d& d) const {
  double hx = 0, hy = 0;
  return Intersect(o, d, &hx, &hy);
}

double HeightField::Intersect(const cv::Vec3d& o, const cv::Vec3d& d, double* dhdx, double* dhdy) const {
  *dhdx = 0, *dhdy = 0;
  if (!(d[2] > 1e-9)) return -1;  // only rays going down reach a height field
  // Ray height above the table: h(s) = -(o_w + s d_w).
  // Reciprocals once per ray: a division costs as much as a height evaluation's arithmetic.
  const double inv_dw = 1.0 / d[2];
  auto s_at_height = [&](double h) { return (-h - o[2]) * inv_dw; };
  const double s_table = s_at_height(0.0);
  if (s_table < 0) return -1;  // starts below the table
  double s_in = std::max(0.0, s_at_height(max_height_));
  double s_out = s_at_height(min_height_);
  // Clip to the grid's cell rectangle.
  const double x0 = origin_.x, x1 = origin_.x + (heights_.cols - 1) * spacing_;
  const double y0 = origin_.y, y1 = origin_.y + (heights_.rows - 1) * spacing_;
  auto clip = [&](double oc, double dc, double lo, double hi) {
    if (std::abs(dc) < 1e-15) {
      if (oc < lo || oc > hi) s_out = -kInf;
      return;
    }
    const double inv = 1.0 / dc;
    double a = (lo - oc) * inv, b = (hi - oc) * inv;
    if (a > b) std::swap(a, b);
    s_in = std::max(s_in, a);
    s_out = std::min(s_out, b);
  };
  clip(o[0], d[0], x0, x1);
  clip(o[1], d[1], y0, y1);
  if (!(s_in < s_out) || s_table <= s_in) return s_table;  // the table outside the grid

  // 2-D DDA over tiles (Amanatides & Woo).
  const double tile_mm = kTile * spacing_, inv_tile_mm = 1.0 / tile_mm;
  const double px = o[0] + s_in * d[0], py = o[1] + s_in * d[1];
  int tx = std::clamp(static_cast<int>(std::floor((px - x0) * inv_tile_mm)), 0, tiles_x_ - 1);
  int ty = std::clamp(static_cast<int>(std::floor((py - y0) * inv_tile_mm)), 0, tiles_y_ - 1);
  const int step_x = d[0] > 0 ? 1 : -1, step_y = d[1] > 0 ? 1 : -1;
  auto next_boundary = [&](int t, int step, double oc, double dc, double base) {
    if (std::abs(dc) < 1e-15) return kInf;
    const double edge = base + (step > 0 ? t + 1 : t) * tile_mm;
    return (edge - oc) / dc;
  };
  double sx = next_boundary(tx, step_x, o[0], d[0], x0), sy = next_boundary(ty, step_y, o[1], d[1], y0);
  const double dsx = std::abs(d[0]) < 1e-15 ? kInf : tile_mm / std::abs(d[0]);
  const double dsy = std::abs(d[1]) < 1e-15 ? kInf : tile_mm / std::abs(d[1]);
  const double horizontal = std::hypot(d[0], d[1]);  // once per ray, not per tile
  double s = s_in;
  while (s < s_out) {
    const double s_exit = std::min({sx, sy, s_out});
    const Tile& tile = tiles_[static_cast<std::size_t>(ty) * tiles_x_ + tx];
    const double h_exit = -(o[2] + s_exit * d[2]);
    if (h_exit <= tile.max_h) {
      const double a = std::max(s, s_at_height(tile.max_h));
      const double b = std::min(s_exit, s_at_height(tile.min_h));
      double hit = 0, grad[2] = {0, 0};
      if (a <= b && MarchTile(o, d, horizontal, tile, a, b, hit, grad)) {
        *dhdx = grad[0], *dhdy = grad[1];
        return hit;
      }
    }
    s = s_exit;
    if (sx < sy) {
      tx += step_x;
      sx += dsx;
    } else {
      ty += step_y;
      sy += dsy;
    }
    if (tx < 0 || ty < 0 || tx >= tiles_x_ || ty >= tiles_y_) break;
  }
  return s_table;  // left the grid above the table
}

}  // namespace fabricqa::sim
