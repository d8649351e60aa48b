#include "core/sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/sim/procedural_noise.h"

namespace fabricqa::sim {
namespace {

constexpr int kChunkRows = 64;  // rows per parallel batch, between progress reports
constexpr int kLut = 65536;      // encoding steps: keep the darkest fabrics' grey levels exact

struct Flash {
  cv::Vec3d position;
  double normalization;  // makes a level surface at the table centre receive 1
  double ambient;

  double Light(const cv::Vec3d& p, const cv::Vec3d& n) const {
    const cv::Vec3d to_flash = position - p;
    const double r2 = to_flash.dot(to_flash);
    const double cosine = std::max(0.0, n.dot(to_flash) / std::sqrt(r2));
    return ambient + (1 - ambient) * normalization * cosine / r2;
  }
};

Flash MakeFlash(const VirtualRig& rig, double ambient) {
  Flash f{rig.flash_world(), 1.0, ambient};
  const cv::Vec3d to_flash = f.position;  // from the table centre (0, 0, 0)
  const double r2 = to_flash.dot(to_flash);
  const double cosine = -to_flash[2] / std::sqrt(r2);
  f.normalization = r2 / cosine;
  return f;
}

}  // namespace

void RenderOptions::Check() const {
  CheckOption(supersampling >= 1 && supersampling <= 8, "supersampling", "in [1, 8]");
  CheckOption(target_supersampling >= 1 && target_supersampling <= 8, "target_supersampling", "in [1, 8]");
  CheckOption(ambient >= 0 && ambient <= 1, "ambient", "in [0, 1]");
}

void RenderOptions::Describe(OptionSet& set) {
  set.Add("supersampling", &supersampling, "N x N reflectance samples per pixel (specimens)", 1, 8);
  set.Add("target_supersampling", &target_supersampling, "N x N exact samples per pixel (calibration targets)", 1, 8);
  set.Add("ambient", &ambient, "share of light that is not the flash", 0, 1);
  set.Add("sensor_noise", &sensor_noise, "add the rig's sensor noise");
}

Renderer::Renderer(const VirtualRig& rig, RenderOptions options) : rig_(rig), options_(options) {
  options_.Check();
  encode_lut_.resize(kLut + 1);
  for (int i = 0; i <= kLut; ++i)
    encode_lut_[i] = static_cast<float>(255.0 * std::pow(static_cast<double>(i) / kLut, 1.0 / rig_.spec().gamma));
  for (int i = 0; i < 2; ++i) {
    const VirtualCamera& cam = rig_.camera(i);
    cv::Mat rays(cam.image_size.height + 1, cam.image_size.width + 1, CV_32FC2);
    cv::parallel_for_(cv::Range(0, rays.rows), [&](const cv::Range& range) {
      for (int r = range.start; r < range.end; ++r) {
        cv::Vec2f* out = rays.ptr<cv::Vec2f>(r);
        // Corner (c, r) of the grid is pixel coordinate (c - 0.5, r - 0.5).
        const double v = r - 0.5;
        for (int c = 0; c < rays.cols; ++c) {
          const double u = c - 0.5;
          const double yd = (v - cam.K(1, 2)) / cam.K(1, 1);
          const double xd = (u - cam.K(0, 2) - cam.K(0, 1) * yd) / cam.K(0, 0);
          const cv::Point2d n = cam.Undistort({xd, yd});
          out[c] = cv::Vec2f(static_cast<float>(n.x), static_cast<float>(n.y));
        }
      }
    });
    corner_rays_[i] = rays;
  }
}

const cv::Mat& Renderer::CornerRays(int index) const { return corner_rays_[index == 0 ? 0 : 1]; }

cv::Mat Renderer::RenderRadiance(const Scene& scene, int index, cv::Mat* xyz_left,
                                 const RenderProgress& progress) const {
  const VirtualCamera& cam = rig_.camera(index);
  const VirtualCamera& left = rig_.left();
  const cv::Size size = cam.image_size;
  const cv::Mat& rays = CornerRays(index);
  const cv::Matx33d to_world = cam.R.t();
  const cv::Vec3d origin = cam.center_world();
  const Flash flash = MakeFlash(rig_, options_.ambient);
  const bool exact = scene.exact_supersamples();
  const int n = exact ? options_.target_supersampling : options_.supersampling;
  const double inv_f = 1.0 / cam.K(0, 0);
  const double cx = cam.K(0, 2), cy = cam.K(1, 2);
  const double corner2 = std::max(cx, size.width - 1 - cx) * std::max(cx, size.width - 1 - cx) +
                         std::max(cy, size.height - 1 - cy) * std::max(cy, size.height - 1 - cy);
  const cv::Vec3f gain = cv::Vec3f(cam.gain_rgb) * static_cast<float>(rig_.spec().exposure);
  const float vignetting = static_cast<float>(rig_.spec().vignetting);
  const double inv_corner2 = 1.0 / corner2;

  if (!exact) scene.PrepareAlbedo(rig_.pixel_footprint_mm() / n, rig_.pixel_footprint_mm());

  cv::Mat radiance(size, CV_32FC3);
  if (xyz_left) xyz_left->create(size, CV_32FC3);
  const float nan = std::numeric_limits<float>::quiet_NaN();

  // Ray through fraction (a, b) of pixel c, by bilinear interpolation of its corner rays.
  auto ray_unnormalized = [&](const cv::Vec2f* top, const cv::Vec2f* bottom, int c, double a, double b) {
    const cv::Vec2f t = top[c] * static_cast<float>(1 - a) + top[c + 1] * static_cast<float>(a);
    const cv::Vec2f l = bottom[c] * static_cast<float>(1 - a) + bottom[c + 1] * static_cast<float>(a);
    const cv::Vec2f m = t * static_cast<float>(1 - b) + l * static_cast<float>(b);
    return to_world * cv::Vec3d(m[0], m[1], 1.0);
  };
  auto ray = [&](const cv::Vec2f* top, const cv::Vec2f* bottom, int c, double a, double b) {
    const cv::Vec3d d = ray_unnormalized(top, bottom, c, a, b);
    return d / cv::norm(d);
  };

  // Height fields: the pixel-corner rays of two corner rows turned into the world frame once
  // (the rotation commutes with the bilinear interpolation between corners), the supersamples'
  // reflectance asked for in one call.
  const double inv_n = 1.0 / n;
  auto world_row = [&](int r, std::vector<cv::Vec3d>& out) {
    const cv::Vec2f* m = rays.ptr<cv::Vec2f>(r);
    for (int c = 0; c <= size.width; ++c) out[c] = to_world * cv::Vec3d(m[c][0], m[c][1], 1.0);
  };
  // The truth of a pixel: the specimen's surface point it sees, in the left camera frame; NaN
  // where it sees no specimen.
  const auto truth_xyz = [&](bool has_hit, const SurfaceHit& hit) {
    if (!has_hit || hit.surface != 1) return cv::Vec3f(nan, nan, nan);
    const cv::Vec3d X = left.R * hit.point + left.t;
    return cv::Vec3f(static_cast<float>(X[0]), static_cast<float>(X[1]), static_cast<float>(X[2]));
  };

  auto render_field_rows = [&](const cv::Range& range) {
    std::vector<cv::Vec3d> top(size.width + 1), bottom(size.width + 1);
    cv::Vec3d points[64];
    world_row(range.start, bottom);
    for (int r = range.start; r < range.end; ++r) {
      std::swap(top, bottom);
      world_row(r + 1, bottom);
      cv::Vec3f* out = radiance.ptr<cv::Vec3f>(r);
      cv::Vec3f* xyz = xyz_left ? xyz_left->ptr<cv::Vec3f>(r) : nullptr;
      const double dv = r - cy;
      for (int c = 0; c < size.width; ++c) {
        const cv::Vec3d &t0 = top[c], &t1 = top[c + 1], &b0 = bottom[c], &b1 = bottom[c + 1];
        auto dir_at = [&](double a, double b) { return (t0 * (1 - a) + t1 * a) * (1 - b) + (b0 * (1 - a) + b1 * a) * b; };
        const cv::Vec3d centre_raw = (t0 + t1 + b0 + b1) * 0.25;
        const cv::Vec3d centre_dir = centre_raw * (1.0 / std::sqrt(centre_raw.dot(centre_raw)));
        SurfaceHit hit;
        const bool has_hit = scene.Intersect(origin, centre_dir, hit);
        if (xyz) xyz[c] = truth_xyz(has_hit, hit);
        cv::Vec3f sum(0, 0, 0);
        if (has_hit) {
          const double facing = std::abs(hit.normal.dot(centre_dir));
          const double footprint = hit.distance * inv_f * inv_n / std::max(0.2, facing);
          const double plane = hit.normal.dot(hit.point - origin);
          int count = 0;
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
              cv::Vec3d& p = points[count++];
              p = hit.point;
              if (n > 1) {
                // The pixel's footprint on the tangent plane of its centre hit.
                // Any length will do for a ray-plane intersection.
                const cv::Vec3d d = dir_at((i + 0.5) * inv_n, (j + 0.5) * inv_n);
                const double denom = hit.normal.dot(d);
                if (std::abs(denom) > 1e-6) p = origin + (plane / denom) * d;
              }
            }
          sum = scene.AlbedoMean(hit, points, count, footprint) * static_cast<float>(flash.Light(hit.point, hit.normal));
        }
        const double du = c - cx;
        const float v = 1.0f - vignetting * static_cast<float>((du * du + dv * dv) * inv_corner2);
        out[c] = cv::Vec3f(sum[0] * gain[0] * v, sum[1] * gain[1] * v, sum[2] * gain[2] * v);
      }
    }
  };

  auto render_rows = [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      const cv::Vec2f* top = rays.ptr<cv::Vec2f>(r);
      const cv::Vec2f* bottom = rays.ptr<cv::Vec2f>(r + 1);
      cv::Vec3f* out = radiance.ptr<cv::Vec3f>(r);
      cv::Vec3f* xyz = xyz_left ? xyz_left->ptr<cv::Vec3f>(r) : nullptr;
      for (int c = 0; c < size.width; ++c) {
        const cv::Vec3d centre_dir = ray(top, bottom, c, 0.5, 0.5);
        SurfaceHit hit;
        const bool has_hit = scene.Intersect(origin, centre_dir, hit);
        if (xyz) xyz[c] = truth_xyz(has_hit, hit);
        // Calibration targets: every supersample intersected exactly.
        cv::Vec3f sum(0, 0, 0);
        {
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
              const cv::Vec3d d = ray(top, bottom, c, (i + 0.5) / n, (j + 0.5) / n);
              SurfaceHit sub;
              if (!scene.Intersect(origin, d, sub)) continue;
              const double footprint = sub.distance * inv_f / n / std::max(0.2, std::abs(sub.normal.dot(d)));
              sum += scene.Albedo(sub, footprint) * static_cast<float>(flash.Light(sub.point, sub.normal));
            }
          sum *= 1.0f / static_cast<float>(n * n);
        }
        const double du = c - cx, dv = r - cy;
        const float v = 1.0f - vignetting * static_cast<float>((du * du + dv * dv) * inv_corner2);
        out[c] = cv::Vec3f(sum[0] * gain[0] * v, sum[1] * gain[1] * v, sum[2] * gain[2] * v);
      }
    }
  };

  for (int r0 = 0; r0 < size.height; r0 += kChunkRows) {
    const int r1 = std::min(size.height, r0 + kChunkRows);
    if (exact) {
      cv::parallel_for_(cv::Range(r0, r1), render_rows, r1 - r0);
    } else {
      // Strips of rows: each strip turns its first corner row once, then one per row.
      cv::parallel_for_(cv::Range(r0, r1), render_field_rows, std::max(1, (r1 - r0) / 8));
    }
    if (progress) progress(static_cast<double>(r1) / size.height, "rendering " + cam.name + " camera");
  }
  return radiance;
}

cv::Mat Renderer::ApplySensor(const cv::Mat& radiance, int index, uint64_t noise_seed) const {
  CV_Assert(radiance.type() == CV_32FC3);
  const float sigma = options_.sensor_noise ? static_cast<float>(rig_.spec().noise_sigma) : 0.0f;
  const std::vector<float>& lut = encode_lut_;
  cv::Mat image(radiance.size(), CV_8UC3);
  const uint64_t seed = SplitMix64(noise_seed * 2 + static_cast<uint64_t>(index));
  cv::parallel_for_(cv::Range(0, radiance.rows), [&](const cv::Range& range) {
    cv::Mat noise(1, radiance.cols * 3, CV_32F, cv::Scalar(0));
    for (int r = range.start; r < range.end; ++r) {
      // One generator per row: the noise does not depend on how rows are split over threads.
      cv::RNG rng(SplitMix64(seed ^ static_cast<uint64_t>(r) * 0x9E3779B97F4A7C15ull));
      if (sigma > 0) rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
      const float* n = noise.ptr<float>(0);
      const cv::Vec3f* in = radiance.ptr<cv::Vec3f>(r);
      cv::Vec3b* out = image.ptr<cv::Vec3b>(r);
      for (int c = 0; c < radiance.cols; ++c) {
        for (int k = 0; k < 3; ++k) {
          const float x = std::min(1.0f, std::max(0.0f, in[c][k]));
          out[c][2 - k] = cv::saturate_cast<uchar>(lut[static_cast<int>(x * kLut + 0.5f)] + n[3 * c + k]);  // RGB -> BGR
        }
      }
    }
  });
  return image;
}

RenderedPair Renderer::RenderPair(const Scene& scene, uint64_t noise_seed, const RenderProgress& progress) const {
  RenderedPair pair;
  for (int i = 0; i < 2; ++i) {
    Stopwatch clock;
    RenderedView& view = i == 0 ? pair.left : pair.right;
    auto sub_progress = [&](double f, const std::string& stage) {
      if (progress) progress(0.5 * i + 0.5 * f, stage);
    };
    const cv::Mat radiance = RenderRadiance(scene, i, i == 0 ? &view.xyz : nullptr, sub_progress);
    view.image = ApplySensor(radiance, i, noise_seed);
    view.render_ms = clock.ElapsedMs();
  }
  return pair;
}

}  // namespace fabricqa::sim
