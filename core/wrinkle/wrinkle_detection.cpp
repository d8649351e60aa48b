#include "core/wrinkle/wrinkle_detection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/common/error.h"

namespace fabricqa {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A Hessian direction is tested only if its curvature is at least this fraction of the stronger
// one (two crossing wrinkles: comparable; along a wrinkle: nearly zero).
constexpr double kMinCurvatureRatio = 0.3;

// Least-squares plane h = a + b x + c y over valid pixels, refitted once without the samples
// beyond 3 robust sigmas so that a few high creases do not tilt it.
cv::Vec3d FitPlane(const cv::Mat& height, const cv::Mat& valid, const AnalysisGrid& grid) {
  cv::Vec3d plane(0, 0, 0);
  double cutoff = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    cv::Matx33d ata = cv::Matx33d::zeros();
    cv::Vec3d atb(0, 0, 0);
    std::vector<float> residuals;
    for (int r = 0; r < height.rows; ++r) {
      const float* h = height.ptr<float>(r);
      const unsigned char* v = valid.ptr<unsigned char>(r);
      for (int c = 0; c < height.cols; ++c) {
        if (!v[c]) continue;
        const cv::Point2d p = grid.ToMapPx(c, r);
        const double res = h[c] - (plane[0] + plane[1] * p.x + plane[2] * p.y);
        if (std::abs(res) > cutoff) continue;
        const cv::Vec3d a(1.0, p.x, p.y);
        ata += a * a.t();
        atb += a * static_cast<double>(h[c]);
      }
    }
    plane = ata.solve(atb, cv::DECOMP_SVD);
    for (int r = 0; r < height.rows; ++r) {
      const float* h = height.ptr<float>(r);
      const unsigned char* v = valid.ptr<unsigned char>(r);
      for (int c = 0; c < height.cols; ++c) {
        if (!v[c]) continue;
        const cv::Point2d p = grid.ToMapPx(c, r);
        residuals.push_back(static_cast<float>(h[c] - (plane[0] + plane[1] * p.x + plane[2] * p.y)));
      }
    }
    if (residuals.size() < 8) break;
    for (float& x : residuals) x = std::abs(x);
    std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
    const double mad = residuals[residuals.size() / 2];
    cutoff = std::max(3.0 * 1.4826 * mad, 1e-6);
  }
  return plane;
}

// Holes get the normalized-convolution average of their surroundings, growing inwards; what is
// still unreached (a map with a huge hole) gets 0, the base plane.
void FillHoles(cv::Mat& height, const cv::Mat& valid) {
  cv::Mat known;
  valid.convertTo(known, CV_32F, 1.0 / 255.0);
  cv::Mat h = height.clone();
  h.setTo(0, valid == 0);
  for (int iter = 0; iter < 256; ++iter) {
    if (cv::countNonZero(known) == static_cast<int>(known.total())) break;
    cv::Mat num, den;
    cv::boxFilter(h.mul(known), num, CV_32F, {5, 5}, {-1, -1}, false, cv::BORDER_CONSTANT);
    cv::boxFilter(known, den, CV_32F, {5, 5}, {-1, -1}, false, cv::BORDER_CONSTANT);
    bool grew = false;
    for (int r = 0; r < h.rows; ++r) {
      float* hp = h.ptr<float>(r);
      float* kp = known.ptr<float>(r);
      const float* np = num.ptr<float>(r);
      const float* dp = den.ptr<float>(r);
      for (int c = 0; c < h.cols; ++c) {
        if (kp[c] == 0.f && dp[c] > 1e-3f) {
          hp[c] = np[c] / dp[c];
          kp[c] = 2.f;  // filled in this pass: usable from the next pass on
          grew = true;
        }
      }
    }
    known.setTo(1.f, known == 2.f);
    if (!grew) break;
  }
  height = h;
}

int QuantizedStep(double angle_rad, int& dx, int& dy) {
  // Bins centred on 0 / 45 / 90 / 135 deg, 22.5 deg half-width (METHOD.md §4.3).
  double deg = angle_rad * 180.0 / kPi;
  deg = std::fmod(deg + 180.0, 180.0);
  const int bin = static_cast<int>(std::floor((deg + 22.5) / 45.0)) % 4;
  static constexpr int kDx[4] = {1, 1, 0, -1};
  static constexpr int kDy[4] = {0, 1, 1, 1};
  dx = kDx[bin];
  dy = kDy[bin];
  return bin;
}

// Bilinear read; false outside the grid or when a corner is not measured.
inline bool Sample(const cv::Mat& img, const cv::Mat& valid, double x, double y, float& out) {
  if (!(x >= 0 && y >= 0 && x <= img.cols - 1 && y <= img.rows - 1)) return false;
  const int x0 = std::min(static_cast<int>(x), img.cols - 2 < 0 ? 0 : img.cols - 2);
  const int y0 = std::min(static_cast<int>(y), img.rows - 2 < 0 ? 0 : img.rows - 2);
  const int x1 = std::min(x0 + 1, img.cols - 1), y1 = std::min(y0 + 1, img.rows - 1);
  const unsigned char* v0 = valid.ptr<unsigned char>(y0);
  const unsigned char* v1 = valid.ptr<unsigned char>(y1);
  if (!v0[x0] || !v0[x1] || !v1[x0] || !v1[x1]) return false;
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = img.ptr<float>(y0);
  const float* r1 = img.ptr<float>(y1);
  out = (r0[x0] * (1 - fx) + r0[x1] * fx) * (1 - fy) + (r1[x0] * (1 - fx) + r1[x1] * fx) * fy;
  return true;
}

}  // namespace

AnalysisGrid MakeAnalysisGrid(const HeightMap& map, const WrinkleOptions& options) {
  const cv::Mat& h = map.height_mm;
  // One pass over the full map: heights with unknowns set to 0, and the 0/1 weight of each sample.
  cv::Mat filled0(h.size(), CV_32F), weight(h.size(), CV_32F);
  std::vector<int> valid_rows(h.rows, 0);
  cv::parallel_for_(cv::Range(0, h.rows), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      const float* hp = h.ptr<float>(r);
      float* fp = filled0.ptr<float>(r);
      float* wp = weight.ptr<float>(r);
      int count = 0;
      for (int c = 0; c < h.cols; ++c) {
        const bool ok = std::isfinite(hp[c]);
        fp[c] = ok ? hp[c] : 0.f;
        wp[c] = ok ? 1.f : 0.f;
        count += ok;
      }
      valid_rows[r] = count;
    }
  });
  if (std::accumulate(valid_rows.begin(), valid_rows.end(), 0) == 0) {
    ThrowMeasurement("the height map has no valid sample (every height is NaN): the surface was not "
                     "reconstructed; check the stereo pair and calibration");
  }
  AnalysisGrid grid;
  const double factor = options.analysis_spacing_mm / map.spacing_mm;
  if (factor > 1.05) {
    const int cols = std::max(1, static_cast<int>(std::lround(h.cols / factor)));
    const int rows = std::max(1, static_cast<int>(std::lround(h.rows / factor)));
    cv::Mat w_small, hw_small;
    cv::resize(filled0, hw_small, {cols, rows}, 0, 0, cv::INTER_AREA);  // filled0 is 0 where invalid
    cv::resize(weight, w_small, {cols, rows}, 0, 0, cv::INTER_AREA);
    // Yarn relief that survived the area average (periods near the grid's Nyquist alias into
    // it) is removed on the small grid, NaN-aware: far cheaper than filtering the full map.
    if (options.texture_filter_mm > 0) {
      const double sigma = options.texture_filter_mm / (map.spacing_mm * factor);
      cv::GaussianBlur(hw_small, hw_small, {0, 0}, sigma, sigma, cv::BORDER_REPLICATE);
      cv::Mat w_blur;
      cv::GaussianBlur(w_small, w_blur, {0, 0}, sigma, sigma, cv::BORDER_REPLICATE);
      hw_small = hw_small.mul(w_small / cv::max(w_blur, 1e-6));  // so that hw / w is the blurred mean
    }
    grid.height_mm = cv::Mat(rows, cols, CV_32F, cv::Scalar(0));
    grid.valid = cv::Mat(rows, cols, CV_8U, cv::Scalar(0));
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const float w = w_small.at<float>(r, c);
        if (w >= 0.5f) {
          grid.height_mm.at<float>(r, c) = hw_small.at<float>(r, c) / w;
          grid.valid.at<unsigned char>(r, c) = 255;
        }
      }
    }
    grid.scale_x = static_cast<double>(h.cols) / cols;
    grid.scale_y = static_cast<double>(h.rows) / rows;
  } else {
    grid.height_mm = filled0;
    weight.convertTo(grid.valid, CV_8U, 255.0);
  }
  grid.spacing_mm = map.spacing_mm * 0.5 * (grid.scale_x + grid.scale_y);
  if (cv::countNonZero(grid.valid) == 0) {
    ThrowMeasurement("the height map is valid only in scattered samples (less than half of every " +
                     std::to_string(options.analysis_spacing_mm) +
                     " mm cell): too little surface to look for wrinkles");
  }
  if (options.remove_tilt) {
    grid.plane = FitPlane(grid.height_mm, grid.valid, grid);
    for (int r = 0; r < grid.height_mm.rows; ++r) {
      float* p = grid.height_mm.ptr<float>(r);
      for (int c = 0; c < grid.height_mm.cols; ++c) {
        const cv::Point2d m = grid.ToMapPx(c, r);
        p[c] -= static_cast<float>(grid.plane[0] + grid.plane[1] * m.x + grid.plane[2] * m.y);
      }
    }
  }
  FillHoles(grid.height_mm, grid.valid);
  return grid;
}

cv::Mat AnisotropicDiffusion(const cv::Mat& height_mm, const cv::Mat& valid, double k_mm, int iterations) {
  CV_Assert(height_mm.type() == CV_32FC1 && valid.type() == CV_8UC1 && height_mm.size() == valid.size());
  cv::Mat image = height_mm.clone();
  cv::Mat known;
  valid.convertTo(known, CV_32F, 1.0 / 255.0);
  const cv::Mat kernel = cv::Mat::ones(3, 3, CV_8U);
  const float inv_two_k2 = static_cast<float>(1.0 / (2.0 * k_mm * k_mm));
  cv::Mat dilated, eroded, g, w, num, den;
  for (int t = 0; t < iterations; ++t) {
    cv::dilate(image, dilated, kernel, {-1, -1}, 1, cv::BORDER_REPLICATE);
    cv::erode(image, eroded, kernel, {-1, -1}, 1, cv::BORDER_REPLICATE);
    // G = max over the 8 neighbours of |I(x) - I(n)| = max(max(I) - I, I - min(I)).
    cv::Mat up = dilated - image, down = image - eroded;
    cv::max(up, down, g);
    cv::multiply(g, g, g, -inv_two_k2);
    cv::exp(g, w);
    w = w.mul(known);
    cv::boxFilter(image.mul(w), num, CV_32F, {3, 3}, {-1, -1}, false, cv::BORDER_CONSTANT);
    cv::boxFilter(w, den, CV_32F, {3, 3}, {-1, -1}, false, cv::BORDER_CONSTANT);
    for (int r = 0; r < image.rows; ++r) {
      float* ip = image.ptr<float>(r);
      const float* np = num.ptr<float>(r);
      const float* dp = den.ptr<float>(r);
      for (int c = 0; c < image.cols; ++c) {
        if (dp[c] > 1e-12f) ip[c] = np[c] / dp[c];
      }
    }
  }
  return image;
}

WrinkleMap DetectWrinkleMap(const AnalysisGrid& grid, const WrinkleOptions& options) {
  WrinkleMap out;
  const cv::Mat& raw = grid.height_mm;
  const double a = grid.spacing_mm;
  out.smoothed_mm = AnisotropicDiffusion(raw, grid.valid, options.diffusion_k_mm, options.diffusion_iterations);
  const cv::Mat& I = out.smoothed_mm;

  // Sobel in slope units (mm of height per mm along the plane).
  cv::Mat gx, gy;
  cv::Sobel(I, gx, CV_32F, 1, 0, 3, 1.0 / (8.0 * a), 0, cv::BORDER_REPLICATE);
  cv::Sobel(I, gy, CV_32F, 0, 1, 3, 1.0 / (8.0 * a), 0, cv::BORDER_REPLICATE);
  cv::Mat magnitude = cv::abs(gx) + cv::abs(gy);

  // Pixels whose 3 x 3 neighbourhood is fully measured: the only ones the operators describe.
  cv::Mat inner;
  cv::erode(grid.valid, inner, cv::Mat::ones(3, 3, CV_8U), {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  out.mean_gradient = cv::mean(magnitude, inner)[0];
  // On a nearly smooth specimen the mean gradient is the noise's, and fractions of it would cut
  // every crest to pieces; the floor keeps the thresholds at wrinkle scale there.
  const double reference_gradient = std::max(out.mean_gradient, options.mean_gradient_floor);
  const float low = static_cast<float>(options.hysteresis_low_fraction * reference_gradient);
  const float high = static_cast<float>(options.hysteresis_high_fraction * reference_gradient);
  // The gradient used for hysteresis is read at the crest itself: the vertex of the parabola
  // through the pixel and its two neighbours across the wrinkle. A crest rarely passes through a
  // pixel centre, and next to a narrow crease the pixel's own gradient is large.
  cv::Mat crest_gradient(I.size(), CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));

  // At a crest the gradient flips sign, so its raw direction is noise there; the orientation of
  // the gradient averaged over a small neighbourhood (structure tensor, doubled angle) is the
  // direction across the wrinkle on both flanks and at the crest.
  cv::Mat jxx, jxy, jyy;
  const double sigma_j = 1.5;
  cv::GaussianBlur(gx.mul(gx), jxx, {0, 0}, sigma_j);
  cv::GaussianBlur(gx.mul(gy), jxy, {0, 0}, sigma_j);
  cv::GaussianBlur(gy.mul(gy), jyy, {0, 0}, sigma_j);
  out.across_rad = cv::Mat(I.size(), CV_32F);
  for (int r = 0; r < I.rows; ++r) {
    float* ap = out.across_rad.ptr<float>(r);
    const float* xx = jxx.ptr<float>(r);
    const float* xy = jxy.ptr<float>(r);
    const float* yy = jyy.ptr<float>(r);
    for (int c = 0; c < I.cols; ++c) ap[c] = 0.5f * std::atan2(2.f * xy[c], xx[c] - yy[c]);
  }

  // Local noise: RMS residual of a 5 x 5 quadratic least-squares fit (Savitzky-Golay) to the
  // undiffused heights. A quadratic surface leaves no residual, so wrinkle curvature does not
  // pass for noise the way it would in "raw minus smoothed".
  cv::Mat sg(5, 5, CV_32F);
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) sg.at<float>(i + 2, j + 2) = (270.f - 50.f * (i * i + j * j)) / 1750.f;
  }
  cv::Mat fitted;
  cv::filter2D(raw, fitted, CV_32F, sg, {-1, -1}, 0, cv::BORDER_REPLICATE);
  cv::Mat residual = raw - fitted;
  residual.setTo(0, inner == 0);
  cv::Mat res2 = residual.mul(residual), local_ms, local_count, known;
  inner.convertTo(known, CV_32F, 1.0 / 255.0);
  int window = static_cast<int>(std::lround(options.profile_length_mm / a)) | 1;
  window = std::max(window, 5);
  cv::boxFilter(res2, local_ms, CV_32F, {window, window}, {-1, -1}, false, cv::BORDER_CONSTANT);
  cv::boxFilter(known, local_count, CV_32F, {window, window}, {-1, -1}, false, cv::BORDER_CONSTANT);
  // Residual variance of the fit is (1 - 270/1750) of the noise variance.
  const float residual_to_noise = 1.f / std::sqrt(1.f - 270.f / 1750.f);
  cv::Mat noise(I.size(), CV_32F);
  std::vector<float> noise_samples;
  noise_samples.reserve(I.total() / 16 + 1);
  for (int r = 0; r < I.rows; ++r) {
    for (int c = 0; c < I.cols; ++c) {
      const float n = local_count.at<float>(r, c) > 0
                          ? residual_to_noise * std::sqrt(local_ms.at<float>(r, c) / local_count.at<float>(r, c))
                          : 0.f;
      noise.at<float>(r, c) = n;
      if (inner.at<unsigned char>(r, c) && ((r * 7 + c) & 15) == 0) noise_samples.push_back(n);
    }
  }
  if (!noise_samples.empty()) {
    std::nth_element(noise_samples.begin(), noise_samples.begin() + noise_samples.size() / 2, noise_samples.end());
    out.noise_mm = noise_samples[noise_samples.size() / 2];
  }

  // Fabric level: the median of blocks of baseline_block_mm, interpolated bilinearly between the
  // block centres. The median ignores the wrinkles as long as they cover less than half a block.
  // Between two close parallel ridges the surface is at fabric level but lower than both sides
  // (a "valley" only by contrast, no wrinkle), likewise between two valleys: a true ridge stands
  // above the fabric level, a true valley lies below it.
  cv::Mat baseline;
  if (options.min_level_fraction > 0) {
    const int block = std::max(4, static_cast<int>(std::lround(options.baseline_block_mm / a)));
    const int bx = std::max(1, (I.cols + block - 1) / block), by = std::max(1, (I.rows + block - 1) / block);
    cv::Mat medians(by, bx, CV_32F, cv::Scalar(0)), known_block(by, bx, CV_8U, cv::Scalar(0));
    std::vector<float> values;
    for (int j = 0; j < by; ++j) {
      for (int i = 0; i < bx; ++i) {
        values.clear();
        for (int r = j * block; r < std::min(I.rows, (j + 1) * block); ++r) {
          for (int c = i * block; c < std::min(I.cols, (i + 1) * block); ++c) {
            if (inner.at<unsigned char>(r, c)) values.push_back(I.at<float>(r, c));
          }
        }
        if (values.empty()) continue;
        std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
        medians.at<float>(j, i) = values[values.size() / 2];
        known_block.at<unsigned char>(j, i) = 255;
      }
    }
    if (cv::countNonZero(known_block) > 0) medians.setTo(cv::mean(medians, known_block), known_block == 0);
    // Blocks without samples take the mean of the known ones (holes, rim).
    cv::resize(medians, baseline, {bx * block, by * block}, 0, 0, cv::INTER_LINEAR);
    baseline = baseline(cv::Rect(0, 0, I.cols, I.rows)).clone();
  }

  // Where two wrinkles cross, the structure tensor follows the stronger one: near the crossing
  // its "across" direction runs along the weaker wrinkle, which then fails the extremum test and
  // is cut in two. The principal directions of the local Hessian separate the two curvatures, so
  // a pixel is also tested across them; all the other conditions stay the same, so that
  // a flat area or a flank still fails whichever direction is tried.
  cv::Mat hxx, hxy, hyy;
  {
    const double s2 = 1.0 / (a * a);
    cv::Sobel(I, hxx, CV_32F, 2, 0, 3, s2, 0, cv::BORDER_REPLICATE);
    cv::Sobel(I, hxy, CV_32F, 1, 1, 3, 0.25 * s2, 0, cv::BORDER_REPLICATE);
    cv::Sobel(I, hyy, CV_32F, 0, 2, 3, s2, 0, cv::BORDER_REPLICATE);
    const double sigma_h = 1.0;
    cv::GaussianBlur(hxx, hxx, {0, 0}, sigma_h);
    cv::GaussianBlur(hxy, hxy, {0, 0}, sigma_h);
    cv::GaussianBlur(hyy, hyy, {0, 0}, sigma_h);
  }

  // Candidates: a local extremum across the tested direction whose gradient at the crest is
  // below the hysteresis high threshold, and prominent on both sides at wrinkle scale: a flat
  // area has zero gradient too, but neither side of it is lower (or higher) by more than the noise.
  const double half_px = 0.5 * options.profile_length_mm / a;
  std::array<double, 3> radii{half_px / 3.0, 2.0 * half_px / 3.0, half_px};
  for (double& rr : radii) rr = std::max(rr, 2.0);
  cv::Mat candidate(I.size(), CV_8U, cv::Scalar(kWrinkleMapNone));
  // Tests the pixel (c, r) for a crest across `angle`; on success returns the type and the
  // gradient across the wrinkle at the crest.
  auto test_crest = [&](int r, int c, double angle, float& g_crest) -> unsigned char {
    int dx = 0, dy = 0;
    QuantizedStep(angle, dx, dy);
    const double nx = std::cos(angle), ny = std::sin(angle);
    const float centre = I.at<float>(r, c);
    const float n1 = I.at<float>(r + dy, c + dx), n2 = I.at<float>(r - dy, c - dx);
    bool is_max = centre >= std::max(n1, n2);
    bool is_min = centre <= std::min(n1, n2);
    if (!is_max && !is_min) {
      // The quantized step can be 22 deg off the true across direction; test that one too
      // (bilinear, one pixel either side) so a crest at an in-between angle is not gapped.
      float b1, b2;
      if (Sample(I, grid.valid, c + nx, r + ny, b1) && Sample(I, grid.valid, c - nx, r - ny, b2)) {
        is_max = centre >= std::max(b1, b2);
        is_min = centre <= std::min(b1, b2);
      }
    }
    if (!is_max && !is_min) return kWrinkleMapNone;
    const float curvature = n1 - 2.f * centre + n2;
    float offset = std::abs(curvature) > 1e-12f ? 0.5f * (n2 - n1) / curvature : 0.f;
    offset = std::clamp(offset, -0.5f, 0.5f);
    const int sx = offset >= 0 ? dx : -dx, sy = offset >= 0 ? dy : -dy;
    const float f = std::abs(offset);
    const float gxc = (1 - f) * gx.at<float>(r, c) + f * gx.at<float>(r + sy, c + sx);
    const float gyc = (1 - f) * gy.at<float>(r, c) + f * gy.at<float>(r + sy, c + sx);
    // Only the gradient across the wrinkle has to vanish: a ridge running down the flank of a
    // larger wrinkle keeps that flank's slope along itself and is still a ridge.
    g_crest = std::abs(static_cast<float>(gxc * nx + gyc * ny));
    if (g_crest >= high) return kWrinkleMapNone;
    double best = -1e30;
    for (double rr : radii) {
      float s1, s2;
      if (!Sample(I, grid.valid, c + rr * nx, r + rr * ny, s1)) continue;
      if (!Sample(I, grid.valid, c - rr * nx, r - rr * ny, s2)) continue;
      const double prominence = is_max ? centre - std::max(s1, s2) : std::min(s1, s2) - centre;
      best = std::max(best, prominence);
    }
    const double threshold = std::max(options.min_prominence_mm, options.noise_factor * noise.at<float>(r, c));
    if (!baseline.empty()) {
      const double level = baseline.at<float>(r, c);
      const double beyond = is_max ? centre - level : level - centre;
      if (beyond < options.min_level_fraction * best) return kWrinkleMapNone;
    }
    if (!(best >= threshold && best > 0)) return kWrinkleMapNone;
    return is_max ? kWrinkleMapRidge : kWrinkleMapValley;
  };
  auto angle_apart = [](double a1, double a2) {
    const double d = std::abs(std::remainder(a1 - a2, kPi));
    return d > kPi / 8.0;
  };
  cv::parallel_for_(cv::Range(1, std::max(1, I.rows - 1)), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      const float* ap = out.across_rad.ptr<float>(r);
      const unsigned char* vp = inner.ptr<unsigned char>(r);
      unsigned char* cp = candidate.ptr<unsigned char>(r);
      for (int c = 1; c < I.cols - 1; ++c) {
        if (!vp[c]) continue;
        float g_crest = 0;
        unsigned char kind = test_crest(r, c, ap[c], g_crest);
        if (kind == kWrinkleMapNone && options.hessian_directions) {
          // Across each principal direction of the Hessian whose curvature has the crest's sign
          // (negative: ridge, positive: valley) and is not negligible next to the other one:
          // along a wrinkle the curvature is tiny, and testing across it would make every bump
          // in the wrinkle's amplitude a short crest across the wrinkle.
          const double xx = hxx.at<float>(r, c), xy = hxy.at<float>(r, c), yy = hyy.at<float>(r, c);
          const double theta = 0.5 * std::atan2(2.0 * xy, xx - yy);  // eigenvector of lambda_1
          const double mean = 0.5 * (xx + yy);
          const double radius = std::sqrt(0.25 * (xx - yy) * (xx - yy) + xy * xy);
          const double lambda_1 = mean + radius, lambda_2 = mean - radius;
          const double strongest = std::max(std::abs(lambda_1), std::abs(lambda_2));
          const double angles[2] = {theta, theta + 0.5 * kPi};
          const double lambdas[2] = {lambda_1, lambda_2};
          const int order[2] = {std::abs(lambda_1) >= std::abs(lambda_2) ? 0 : 1,
                                std::abs(lambda_1) >= std::abs(lambda_2) ? 1 : 0};
          for (int k : order) {
            if (std::abs(lambdas[k]) < kMinCurvatureRatio * strongest || !angle_apart(angles[k], ap[c])) continue;
            kind = test_crest(r, c, angles[k], g_crest);
            if ((kind == kWrinkleMapRidge && lambdas[k] >= 0) || (kind == kWrinkleMapValley && lambdas[k] <= 0)) {
              kind = kWrinkleMapNone;
            }
            if (kind != kWrinkleMapNone) break;
          }
        }
        if (kind != kWrinkleMapNone) {
          cp[c] = kind;
          crest_gradient.at<float>(r, c) = g_crest;
        }
      }
    }
  });

  // Hysteresis: a connected candidate component survives if it holds a seed (gradient below the
  // low threshold); pruning drops components smaller than the minimum area.
  const double min_area_px = options.min_component_area_mm2 / (a * a);
  out.type = cv::Mat(I.size(), CV_8U, cv::Scalar(kWrinkleMapNone));
  // Components are formed on the candidates thickened by one pixel: a crest at an angle between
  // two quantized directions leaves one-pixel gaps, which would otherwise cut a wrinkle into
  // pieces small enough to be pruned. The area that is pruned is the candidates' own.
  const cv::Mat bridge = cv::Mat::ones(3, 3, CV_8U);
  for (unsigned char kind : {kWrinkleMapRidge, kWrinkleMapValley}) {
    cv::Mat mask = candidate == kind, thick, labels;
    cv::dilate(mask, thick, bridge);
    const int n = cv::connectedComponents(thick, labels, 8, CV_32S);
    std::vector<unsigned char> seeded(n, 0);
    std::vector<int> area(n, 0);
    for (int r = 0; r < I.rows; ++r) {
      const int* lp = labels.ptr<int>(r);
      const float* gp = crest_gradient.ptr<float>(r);
      const unsigned char* mp = mask.ptr<unsigned char>(r);
      for (int c = 0; c < I.cols; ++c) {
        if (!mp[c]) continue;
        area[lp[c]]++;
        if (gp[c] < low) seeded[lp[c]] = 1;
      }
    }
    for (int r = 0; r < I.rows; ++r) {
      const int* lp = labels.ptr<int>(r);
      unsigned char* tp = out.type.ptr<unsigned char>(r);
      for (int c = 0; c < I.cols; ++c) {
        const int l = lp[c];
        if (l > 0 && tp[c] == kWrinkleMapNone && seeded[l] && area[l] >= min_area_px) tp[c] = kind;
      }
    }
  }
  return out;
}

}  // namespace fabricqa
