#include "core/surface/height_resampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "core/common/error.h"

namespace fabricqa {

void HeightMapOptions::Check() const {
  CheckOption(spacing_mm == 0 || (spacing_mm >= 0.01 && spacing_mm <= 10), "height_spacing_mm",
              "0 (automatic) or in [0.01, 10]");
  CheckOption(trim_percent >= 0 && trim_percent < 20, "height_trim_percent", "in [0, 20)");
  CheckOption(fill_holes_px >= 0 && fill_holes_px <= 50, "height_fill_holes_px", "in [0, 50]");
}

void HeightMapOptions::Describe(OptionSet& set) {
  set.Add("height_spacing_mm", &spacing_mm, "height-map grid spacing (mm), 0 = from the image scale", 0, 10);
  set.Add("height_trim_percent", &trim_percent, "share of extreme points ignored for the map's extent (%)", 0, 19.9);
  set.Add("height_fill_holes_px", &fill_holes_px, "largest hole (grid cells) filled from its neighbours", 0, 50);
}

double DefaultSpacingMm(double focal_px, double working_distance_mm) {
  if (!(focal_px > 0) || !(working_distance_mm > 0)) ThrowBadInput("cannot choose a height-map spacing: no focal length / distance");
  const double footprint = working_distance_mm / focal_px;
  return std::max(0.05, std::round(1.4 * footprint / 0.05) * 0.05);
}

cv::Matx33d PlaneFrameRotation(const Plane& plane) {
  const cv::Vec3d w = -plane.normal;  // into the table
  cv::Vec3d u = cv::Vec3d(1, 0, 0) - w * w[0];
  if (cv::norm(u) < 1e-6) u = cv::Vec3d(0, 1, 0) - w * w[1];
  u /= cv::norm(u);
  const cv::Vec3d v = w.cross(u);
  return cv::Matx33d(u[0], v[0], w[0], u[1], v[1], w[1], u[2], v[2], w[2]);
}

HeightMap ResampleHeightMap(const cv::Mat& points, const Plane& plane, double spacing_mm,
                            const HeightMapOptions& options) {
  options.Check();
  if (!(spacing_mm > 0)) ThrowUsage("height-map spacing must be positive");
  if (points.type() != CV_32FC3) ThrowBadInput("height-map resampling needs CV_32FC3 points");
  const cv::Matx33d R = PlaneFrameRotation(plane);
  const cv::Matx33d Rt = R.t();
  const cv::Vec3d t = -plane.offset * plane.normal;  // the plane point closest to the camera centre

  // Plane coordinates (u, v, height) of a point, computed where needed rather than stored: a
  // full-resolution view has 11 M points, a copy of them in plane coordinates was 132 MB more at
  // the reconstruction's peak.
  const auto to_plane = [&](const cv::Vec3f& p) {
    const cv::Vec3d local = Rt * (cv::Vec3d(p[0], p[1], p[2]) - t);
    return cv::Vec3f(static_cast<float>(local[0]), static_cast<float>(local[1]), static_cast<float>(-local[2]));
  };
  // The extent comes from trimmed percentiles of a spread-out sample.
  std::vector<float> us, vs;
  for (int r = 0; r < points.rows; ++r) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    for (int c = 0; c < points.cols; ++c) {
      if (!std::isfinite(p[c][2]) || ((r * 131 + c) & 15) != 0) continue;
      const cv::Vec3f q = to_plane(p[c]);
      us.push_back(q[0]);
      vs.push_back(q[1]);
    }
  }
  if (us.size() < 16) ThrowMeasurement("too few surface points to build a height map");
  auto percentile = [](std::vector<float>& v, double p) {
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p / 100.0 * (v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return static_cast<double>(v[k]);
  };
  const double u0 = percentile(us, options.trim_percent), u1 = percentile(us, 100 - options.trim_percent);
  const double v0 = percentile(vs, options.trim_percent), v1 = percentile(vs, 100 - options.trim_percent);
  const int cols = static_cast<int>(std::floor((u1 - u0) / spacing_mm)) + 1;
  const int rows = static_cast<int>(std::floor((v1 - v0) / spacing_mm)) + 1;
  if (cols < 2 || rows < 2 || static_cast<double>(cols) * rows > 1.2e8) {
    ThrowMeasurement("height map would be " + std::to_string(cols) + " x " + std::to_string(rows) +
                     " cells: the surface extent or the spacing is implausible");
  }

  cv::Mat sum_w = cv::Mat::zeros(rows, cols, CV_32F), sum_wh = cv::Mat::zeros(rows, cols, CV_32F);
  const float inv = static_cast<float>(1.0 / spacing_mm);
  for (int r = 0; r < points.rows; ++r) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(r);
    for (int c = 0; c < points.cols; ++c) {
      if (!std::isfinite(p[c][2])) continue;
      const cv::Vec3f q = to_plane(p[c]);
      if (!std::isfinite(q[2])) continue;
      const float gx = (q[0] - static_cast<float>(u0)) * inv, gy = (q[1] - static_cast<float>(v0)) * inv;
      const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
      if (x0 < 0 || y0 < 0 || x0 >= cols - 1 || y0 >= rows - 1) continue;
      const float fx = gx - x0, fy = gy - y0, h = q[2];
      const float w00 = (1 - fx) * (1 - fy), w01 = fx * (1 - fy), w10 = (1 - fx) * fy, w11 = fx * fy;
      float* sw0 = sum_w.ptr<float>(y0);
      float* sw1 = sum_w.ptr<float>(y0 + 1);
      float* sh0 = sum_wh.ptr<float>(y0);
      float* sh1 = sum_wh.ptr<float>(y0 + 1);
      sw0[x0] += w00; sw0[x0 + 1] += w01; sw1[x0] += w10; sw1[x0 + 1] += w11;
      sh0[x0] += w00 * h; sh0[x0 + 1] += w01 * h; sh1[x0] += w10 * h; sh1[x0 + 1] += w11 * h;
    }
  }

  HeightMap map;
  map.spacing_mm = spacing_mm;
  map.origin_mm = {u0, v0};
  map.plane_to_left_R = R;
  map.plane_to_left_t = t;
  map.height_mm.create(rows, cols, CV_32F);
  // A cell is known when enough splat weight reached it (a single far corner is not enough).
  constexpr float kMinWeight = 0.05f;
  for (int r = 0; r < rows; ++r) {
    const float* sw = sum_w.ptr<float>(r);
    const float* sh = sum_wh.ptr<float>(r);
    float* h = map.height_mm.ptr<float>(r);
    for (int c = 0; c < cols; ++c) h[c] = sw[c] >= kMinWeight ? sh[c] / sw[c] : NAN;
  }

  if (options.fill_holes_px > 0) {
    // Normalized convolution fills only cells whose neighbourhood is mostly known.
    cv::Mat known = (sum_w >= kMinWeight);
    cv::Mat known_f, value = map.height_mm.clone();
    known.convertTo(known_f, CV_32F, 1.0 / 255);
    value.setTo(0, ~known);
    const int k = 2 * options.fill_holes_px + 1;
    cv::Mat num, den;
    cv::boxFilter(value, num, CV_32F, {k, k}, {-1, -1}, false);
    cv::boxFilter(known_f, den, CV_32F, {k, k}, {-1, -1}, false);
    const float min_known = 0.5f * k * k;
    for (int r = 0; r < rows; ++r) {
      float* h = map.height_mm.ptr<float>(r);
      const float* n = num.ptr<float>(r);
      const float* d = den.ptr<float>(r);
      for (int c = 0; c < cols; ++c) {
        if (std::isnan(h[c]) && d[c] >= min_known) h[c] = n[c] / d[c];
      }
    }
  }
  return map;
}

}  // namespace fabricqa
