#include "ui/viewer/surface_probe.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fabricqa::ui {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Samples the finite heights on a stride so that at most about max_values are kept.
std::vector<float> FiniteSamples(const HeightMap& map, size_t max_values) {
  std::vector<float> values;
  const size_t total = static_cast<size_t>(map.rows()) * map.cols();
  const int stride = std::max(1, static_cast<int>(std::ceil(std::sqrt(
                                     static_cast<double>(total) / std::max<size_t>(1, max_values)))));
  values.reserve(total / (static_cast<size_t>(stride) * stride) + 1);
  for (int r = 0; r < map.rows(); r += stride) {
    const float* row = map.height_mm.ptr<float>(r);
    for (int c = 0; c < map.cols(); c += stride) {
      if (std::isfinite(row[c])) {
        values.push_back(row[c]);
      }
    }
  }
  return values;
}

}  // namespace

HeightRange ComputeHeightRange(const HeightMap& map) {
  HeightRange range;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int r = 0; r < map.rows(); ++r) {
    const float* row = map.height_mm.ptr<float>(r);
    for (int c = 0; c < map.cols(); ++c) {
      const float h = row[c];
      if (std::isfinite(h)) {
        lo = std::min<double>(lo, h);
        hi = std::max<double>(hi, h);
      }
    }
  }
  if (lo <= hi) {
    range = {lo, hi, true};
  }
  return range;
}

HeightRange ComputeHeightQuantiles(const HeightMap& map, double lower, double upper) {
  std::vector<float> values = FiniteSamples(map, 1u << 20);
  if (values.empty()) {
    return {};
  }
  auto quantile = [&values](double q) {
    const size_t k = static_cast<size_t>(std::clamp(q, 0.0, 1.0) * (values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return static_cast<double>(values[k]);
  };
  HeightRange range{quantile(lower), quantile(upper), true};
  if (range.max_mm <= range.min_mm) {
    range.max_mm = range.min_mm + 1e-3;
  }
  return range;
}

double SampleHeight(const HeightMap& map, double col, double row) {
  if (map.empty() || !(col >= 0.0) || !(row >= 0.0) || col > map.cols() - 1 ||
      row > map.rows() - 1) {
    return kNaN;
  }
  const int c0 = std::min(static_cast<int>(col), map.cols() - 1);
  const int r0 = std::min(static_cast<int>(row), map.rows() - 1);
  const int c1 = std::min(c0 + 1, map.cols() - 1);
  const int r1 = std::min(r0 + 1, map.rows() - 1);
  const double fc = col - c0;
  const double fr = row - r0;
  const float* top = map.height_mm.ptr<float>(r0);
  const float* bottom = map.height_mm.ptr<float>(r1);
  const double h00 = top[c0], h01 = top[c1], h10 = bottom[c0], h11 = bottom[c1];
  // NaN propagates: an unknown neighbour makes the sample unknown.
  return (1 - fr) * ((1 - fc) * h00 + fc * h01) + fr * ((1 - fc) * h10 + fc * h11);
}

double SampleHeightAtPlane(const HeightMap& map, const cv::Point2d& uv_mm) {
  return SampleHeight(map, (uv_mm.x - map.origin_mm.x) / map.spacing_mm,
                      (uv_mm.y - map.origin_mm.y) / map.spacing_mm);
}

std::optional<SurfacePoint> IntersectRay(const HeightMap& map, const HeightRange& range,
                                         const cv::Vec3d& origin, const cv::Vec3d& direction) {
  if (map.empty() || !range.valid || cv::norm(direction) == 0.0) {
    return std::nullopt;
  }
  const double margin = 1e-6 + 1e-3 * (range.max_mm - range.min_mm);
  const double lo[3] = {map.origin_mm.x, map.origin_mm.y, range.min_mm - margin};
  const double hi[3] = {map.origin_mm.x + (map.cols() - 1) * map.spacing_mm,
                        map.origin_mm.y + (map.rows() - 1) * map.spacing_mm,
                        range.max_mm + margin};
  double t_enter = 0.0;
  double t_exit = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-15) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) {
        return std::nullopt;
      }
      continue;
    }
    double t0 = (lo[axis] - origin[axis]) / direction[axis];
    double t1 = (hi[axis] - origin[axis]) / direction[axis];
    if (t0 > t1) {
      std::swap(t0, t1);
    }
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  if (!(t_enter <= t_exit)) {
    return std::nullopt;
  }

  auto above_surface = [&](double t, bool& known) {
    const cv::Vec3d p = origin + t * direction;
    const double h = SampleHeightAtPlane(map, {p[0], p[1]});
    known = std::isfinite(h);
    return known ? p[2] - h : 0.0;
  };
  // Half a sample per step in the plane, so no sample cell is skipped.
  const double planar_speed = std::hypot(direction[0], direction[1]);
  const double planar_length = planar_speed * (t_exit - t_enter);
  const int steps = std::clamp(static_cast<int>(std::ceil(planar_length / (0.5 * map.spacing_mm))),
                               2, 400000);
  const double dt = (t_exit - t_enter) / steps;

  double previous_t = t_enter;
  bool previous_known = false;
  double previous_gap = 0.0;
  for (int i = 0; i <= steps; ++i) {
    const double t = t_enter + i * dt;
    bool known = false;
    const double gap = above_surface(t, known);
    if (known && gap <= 0.0) {
      double hit_t = t;
      if (previous_known && previous_gap > 0.0) {
        double a = previous_t, b = t;
        for (int k = 0; k < 40; ++k) {
          const double mid = 0.5 * (a + b);
          bool mid_known = false;
          const double mid_gap = above_surface(mid, mid_known);
          if (mid_known && mid_gap <= 0.0) {
            b = mid;
          } else {
            a = mid;
          }
        }
        hit_t = b;
      }
      const cv::Vec3d p = origin + hit_t * direction;
      SurfacePoint hit;
      hit.uv_mm = {p[0], p[1]};
      hit.pixel = {(p[0] - map.origin_mm.x) / map.spacing_mm,
                   (p[1] - map.origin_mm.y) / map.spacing_mm};
      hit.height_mm = SampleHeight(map, hit.pixel.x, hit.pixel.y);
      if (!std::isfinite(hit.height_mm)) {
        hit.height_mm = SampleHeight(map, std::round(hit.pixel.x), std::round(hit.pixel.y));
      }
      return hit;
    }
    previous_t = t;
    previous_known = known;
    previous_gap = gap;
  }
  return std::nullopt;
}

HeightProfile SampleProfile(const HeightMap& map, const cv::Point2d& start_uv_mm,
                            const cv::Point2d& end_uv_mm, double step_mm, int max_samples) {
  HeightProfile profile;
  profile.start_uv_mm = start_uv_mm;
  profile.end_uv_mm = end_uv_mm;
  if (map.empty()) {
    return profile;
  }
  const double length = cv::norm(end_uv_mm - start_uv_mm);
  if (step_mm <= 0.0) {
    step_mm = map.spacing_mm;
  }
  const int count = std::clamp(static_cast<int>(std::round(length / step_mm)) + 1, 2,
                               std::max(2, max_samples));
  profile.distance_mm.resize(count);
  profile.height_mm.resize(count);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int i = 0; i < count; ++i) {
    const double f = static_cast<double>(i) / (count - 1);
    const cv::Point2d uv = start_uv_mm + f * (end_uv_mm - start_uv_mm);
    const double h = SampleHeightAtPlane(map, uv);
    profile.distance_mm[i] = f * length;
    profile.height_mm[i] = h;
    if (std::isfinite(h)) {
      ++profile.known_samples;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  }
  profile.amplitude_mm = profile.known_samples > 0 ? hi - lo : 0.0;
  return profile;
}

}  // namespace fabricqa::ui
