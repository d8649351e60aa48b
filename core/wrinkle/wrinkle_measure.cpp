#include "core/wrinkle/wrinkle_measure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/wrinkle/wrinkle_detection.h"
#include "core/wrinkle/wrinkle_tracing.h"

namespace fabricqa {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

// NaN-aware bilinear read of a float map; NaN outside or next to an unknown sample.
inline double Bilinear(const cv::Mat& img, double x, double y) {
  if (!(x >= 0 && y >= 0 && x <= img.cols - 1 && y <= img.rows - 1)) return kNaN;
  const int x0 = std::min(static_cast<int>(x), std::max(img.cols - 2, 0));
  const int y0 = std::min(static_cast<int>(y), std::max(img.rows - 2, 0));
  const int x1 = std::min(x0 + 1, img.cols - 1), y1 = std::min(y0 + 1, img.rows - 1);
  const double fx = x - x0, fy = y - y0;
  const float* r0 = img.ptr<float>(y0);
  const float* r1 = img.ptr<float>(y1);
  return (r0[x0] * (1 - fx) + r0[x1] * fx) * (1 - fy) + (r1[x0] * (1 - fx) + r1[x1] * fx) * fy;
}

// The map the profiles are read from: full resolution, tilt removed, lightly smoothed (NaN-aware),
// NaN where the height is unknown.
cv::Mat ProfileSource(const HeightMap& map, const AnalysisGrid& grid, const WrinkleOptions& options,
                      std::size_t& valid_count) {
  const cv::Mat& h = map.height_mm;
  cv::Mat level(h.size(), CV_32F), weight(h.size(), CV_32F);
  std::vector<std::size_t> counts(h.rows, 0);
  cv::parallel_for_(cv::Range(0, h.rows), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      const float* hp = h.ptr<float>(r);
      float* lp = level.ptr<float>(r);
      float* wp = weight.ptr<float>(r);
      for (int c = 0; c < h.cols; ++c) {
        const bool ok = std::isfinite(hp[c]);
        lp[c] = ok ? hp[c] - static_cast<float>(grid.plane[0] + grid.plane[1] * c + grid.plane[2] * r) : 0.f;
        wp[c] = ok ? 1.f : 0.f;
        counts[r] += ok;
      }
    }
  });
  valid_count = std::accumulate(counts.begin(), counts.end(), std::size_t{0});
  const bool complete = valid_count == h.total();
  const double sigma_px = options.profile_smoothing_mm / map.spacing_mm;
  if (sigma_px >= 0.3) {
    cv::GaussianBlur(level, level, {0, 0}, sigma_px, sigma_px, cv::BORDER_REPLICATE);
    if (!complete) {
      cv::Mat den;
      cv::GaussianBlur(weight, den, {0, 0}, sigma_px, sigma_px, cv::BORDER_REPLICATE);
      cv::divide(level, cv::max(den, 1e-6), level);
    }
  }
  if (!complete) level.setTo(std::numeric_limits<float>::quiet_NaN(), weight == 0);
  return level;
}

struct ProfileFeatures {
  double amplitude_mm = kNaN;
  double sharpness = kNaN;
};

// METHOD.md §4.6-7. The amplitude is max - min of the profile read at the map's own sampling:
// the 20-sample vector steps over the crest of a sharp crease and would miss part of it.
// Sharpness eta is the mean of the 20-sample vector normalized to [0, 1]; a valley's profile is
// turned upside down first so that eta means the same for both (low = sharp).
ProfileFeatures MeasureProfile(const cv::Mat& source, cv::Point2d centre, cv::Point2d across,
                               double length_px, double averaging_px, int samples, bool valley,
                               std::vector<double>& dense, std::vector<double>& vec) {
  ProfileFeatures f;
  const cv::Point2d along(across.y, -across.x);
  const int n_along = averaging_px >= 1 ? std::min(15, static_cast<int>(std::ceil(averaging_px / 0.5)) | 1) : 1;
  auto read = [&](double t) {
    double sum = 0;
    for (int k = 0; k < n_along; ++k) {
      const double s = n_along > 1 ? averaging_px * (static_cast<double>(k) / (n_along - 1) - 0.5) : 0.0;
      const double v = Bilinear(source, centre.x + t * across.x + s * along.x, centre.y + t * across.y + s * along.y);
      if (!std::isfinite(v)) return kNaN;
      sum += v;
    }
    return sum / n_along;
  };
  const int n_dense = std::max(samples, static_cast<int>(std::ceil(length_px)) + 1);
  dense.resize(n_dense);
  for (int i = 0; i < n_dense; ++i) {
    dense[i] = read(-0.5 * length_px + length_px * i / (n_dense - 1));
    if (!std::isfinite(dense[i])) return f;
  }
  const auto [lo, hi] = std::minmax_element(dense.begin(), dense.end());
  const double amplitude = *hi - *lo;
  vec.resize(samples);
  double vmin = 1e30, vmax = -1e30;
  for (int i = 0; i < samples; ++i) {
    vec[i] = read(-0.5 * length_px + length_px * i / (samples - 1));
    if (valley) vec[i] = -vec[i];
    vmin = std::min(vmin, vec[i]);
    vmax = std::max(vmax, vec[i]);
  }
  if (!(vmax - vmin > 1e-9)) return f;
  double sum = 0;
  for (double v : vec) sum += (v - vmin) / (vmax - vmin);
  f.amplitude_mm = amplitude;
  f.sharpness = sum / samples;
  return f;
}

void CheckCancel(const CancellationToken* cancel) {
  if (cancel && cancel->cancelled()) throw JobCancelled();
}

}  // namespace

WrinkleResult MeasureWrinkles(const HeightMap& map, const WrinkleOptions& options,
                              const WrinkleProgress& progress, const CancellationToken* cancel) {
  options.Check();
  if (map.empty()) ThrowBadInput("the height map is empty (0 x 0 samples); nothing to measure");
  if (map.height_mm.type() != CV_32FC1) ThrowBadInput("the height map must be a 1-channel float32 map (mm)");
  if (!(map.spacing_mm > 0) || !std::isfinite(map.spacing_mm)) {
    ThrowBadInput("the height map's spacing_mm must be a positive number");
  }
  const double width_mm = map.cols() * map.spacing_mm, height_mm = map.rows() * map.spacing_mm;
  if (std::min(width_mm, height_mm) < options.profile_length_mm) {
    ThrowMeasurement("the specimen (" + std::to_string(width_mm) + " x " + std::to_string(height_mm) +
                     " mm) is smaller than the wrinkle profile length " +
                     std::to_string(options.profile_length_mm) +
                     " mm; measure a larger specimen or lower --profile-length-mm");
  }
  auto report = [&](double f, const char* stage) {
    CheckCancel(cancel);
    if (progress) progress(f, stage);
  };
  WrinkleResult result;
  Stopwatch total, stage;

  report(0.0, "analysis grid");
  const AnalysisGrid grid = MakeAnalysisGrid(map, options);
  result.analysis_spacing_mm = grid.spacing_mm;
  result.timings_ms.emplace_back("analysis_grid", stage.ElapsedMs());
  stage.Restart();

  report(0.15, "ridge and valley detection");
  const WrinkleMap wmap = DetectWrinkleMap(grid, options);
  result.wrinkle_map = wmap.type;
  result.noise_mm = wmap.noise_mm;
  result.mean_gradient = wmap.mean_gradient;
  result.timings_ms.emplace_back("detection", stage.ElapsedMs());
  stage.Restart();

  report(0.45, "tracing wrinkles");
  struct Traced {
    WrinkleType type;
    std::vector<cv::Point2d> analysis_pts;
  };
  std::vector<Traced> traced;
  for (WrinkleType type : {WrinkleType::kRidge, WrinkleType::kValley}) {
    const unsigned char kind = type == WrinkleType::kRidge ? kWrinkleMapRidge : kWrinkleMapValley;
    const double gap_px = options.link_gap_mm / grid.spacing_mm;
    const int spur_px = std::max(3, static_cast<int>(std::lround(options.min_spur_mm / grid.spacing_mm)));
    for (auto& chain :
         LinkChains(TraceWrinkleChains(wmap.type == kind, spur_px), gap_px, options.link_angle_deg)) {
      if (chain.size() < 2) continue;
      traced.push_back({type, SmoothChain(chain)});
    }
  }
  result.timings_ms.emplace_back("tracing", stage.ElapsedMs());
  stage.Restart();

  report(0.55, "transverse profiles");
  std::size_t valid_count = 0;
  const cv::Mat source = ProfileSource(map, grid, options, valid_count);
  result.specimen_area_cm2 = static_cast<double>(valid_count) * map.spacing_mm * map.spacing_mm / 100.0;
  const double length_px = options.profile_length_mm / map.spacing_mm;
  const double averaging_px = options.profile_averaging_mm / map.spacing_mm;
  result.wrinkles.resize(traced.size());
  std::vector<std::vector<double>> amplitudes(traced.size()), sharpnesses(traced.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(traced.size())), [&](const cv::Range& range) {
    std::vector<double> dense, vec;
    for (int w = range.start; w < range.end; ++w) {
      const Traced& t = traced[w];
      Wrinkle& out = result.wrinkles[w];
      out.id = w + 1;
      out.type = t.type;
      const int n = static_cast<int>(t.analysis_pts.size());
      out.points_px.reserve(n);
      out.point_amplitude_mm.assign(n, kNaN);
      out.point_sharpness.assign(n, kNaN);
      for (const auto& p : t.analysis_pts) out.points_px.push_back(grid.ToMapPx(p.x, p.y));
      for (int i = 0; i < n; ++i) {
        const cv::Point2d& p = out.points_px[i];
        out.points_mm.push_back(map.PlanePoint(p.x, p.y));
        out.heights_mm.push_back(Bilinear(map.height_mm, p.x, p.y));
        const cv::Point2d tangent = out.points_px[std::min(i + 2, n - 1)] - out.points_px[std::max(i - 2, 0)];
        const double norm = cv::norm(tangent);
        if (norm < 1e-9) continue;
        const cv::Point2d across(-tangent.y / norm, tangent.x / norm);
        const ProfileFeatures f = MeasureProfile(source, p, across, length_px, averaging_px,
                                                 options.profile_samples, t.type == WrinkleType::kValley,
                                                 dense, vec);
        out.point_amplitude_mm[i] = f.amplitude_mm;
        out.point_sharpness[i] = f.sharpness;
        if (!std::isfinite(f.amplitude_mm)) continue;
        amplitudes[w].push_back(f.amplitude_mm);
        sharpnesses[w].push_back(f.sharpness);
      }
      out.length_mm = ChainLength(out.points_mm);
      // Principal direction of the points (covariance, doubled angle).
      cv::Point2d mean(0, 0);
      for (const auto& p : out.points_mm) mean += p;
      mean /= static_cast<double>(n);
      double cxx = 0, cxy = 0, cyy = 0;
      for (const auto& p : out.points_mm) {
        const cv::Point2d d = p - mean;
        cxx += d.x * d.x;
        cxy += d.x * d.y;
        cyy += d.y * d.y;
      }
      double deg = 0.5 * std::atan2(2 * cxy, cxx - cyy) * 180.0 / kPi;
      out.orientation_deg = std::fmod(deg + 180.0, 180.0);
      out.profile_count = static_cast<int>(amplitudes[w].size());
      double sa = 0, ss = 0;
      for (std::size_t i = 0; i < amplitudes[w].size(); ++i) {
        sa += amplitudes[w][i];
        ss += sharpnesses[w][i];
      }
      out.mean_amplitude_mm = out.profile_count ? sa / out.profile_count : kNaN;
      out.mean_sharpness = out.profile_count ? ss / out.profile_count : kNaN;
    }
  });
  result.timings_ms.emplace_back("profiles", stage.ElapsedMs());
  report(0.95, "features");

  result.amplitude_histogram.min = 0;
  result.amplitude_histogram.max = 3.0;
  result.amplitude_histogram.counts.assign(30, 0);
  result.sharpness_histogram.min = 0;
  result.sharpness_histogram.max = 1.0;
  result.sharpness_histogram.counts.assign(20, 0);
  double sum_a = 0, sum_s = 0;
  std::size_t count = 0;
  for (std::size_t w = 0; w < traced.size(); ++w) {
    const Wrinkle& wr = result.wrinkles[w];
    result.total_length_mm += wr.length_mm;
    (wr.type == WrinkleType::kRidge ? result.ridge_count : result.valley_count)++;
    for (std::size_t i = 0; i < amplitudes[w].size(); ++i) {
      sum_a += amplitudes[w][i];
      sum_s += sharpnesses[w][i];
      result.amplitude_histogram.Add(amplitudes[w][i]);
      result.sharpness_histogram.Add(sharpnesses[w][i]);
      ++count;
    }
  }
  result.amplitude_mm = count ? sum_a / count : 0.0;
  result.sharpness = count ? sum_s / count : kNaN;
  result.density_mm_per_cm2 = result.specimen_area_cm2 > 0 ? result.total_length_mm / result.specimen_area_cm2 : 0.0;
  result.timings_ms.emplace_back("total", total.ElapsedMs());
  if (progress) progress(1.0, "done");
  return result;
}

}  // namespace fabricqa
