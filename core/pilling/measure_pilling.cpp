#include "core/pilling/measure_pilling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/stopwatch.h"
#include "core/pilling/cluster_split.h"
#include "core/pilling/surface_statistics.h"
#include "core/pilling/yarn_texture.h"

namespace fabricqa {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

void Report(const PillingProgress& progress, const CancellationToken* cancel, double fraction,
            const std::string& stage) {
  if (cancel && cancel->cancelled()) throw JobCancelled();
  if (progress) progress(fraction, stage);
}

// The analysed region: finite samples at least edge_margin_mm inside the valid area.
cv::Mat AnalysedMask(const cv::Mat& height_mm, double spacing_mm, double margin_mm) {
  cv::Mat valid(height_mm.size(), CV_8U);
  for (int r = 0; r < height_mm.rows; ++r) {
    const float* p = height_mm.ptr<float>(r);
    uchar* v = valid.ptr<uchar>(r);
    for (int c = 0; c < height_mm.cols; ++c) v[c] = std::isfinite(p[c]) ? 255 : 0;
  }
  const int margin = static_cast<int>(std::lround(margin_mm / spacing_mm));
  if (margin > 0) {
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {2 * margin + 1, 2 * margin + 1});
    cv::erode(valid, valid, kernel, {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  }
  return valid;
}

// Height of a cluster's top: the sample where `smooth` is highest within the cluster, then a
// least-squares quadratic z = c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2 over the
// (2w+1)^2 finite samples of `surface` around it; the height is the quadratic's maximum (kept
// within the window), or c0 when the fit is no dome.
double PeakHeight(const cv::Mat& surface, const cv::Mat& smooth, const cv::Mat& labels, int id, const cv::Rect& bbox,
                  int w, cv::Point& peak_px) {
  float best = -std::numeric_limits<float>::infinity();
  for (int r = bbox.y; r < bbox.y + bbox.height; ++r) {
    const int* l = labels.ptr<int>(r);
    const float* s = smooth.ptr<float>(r);
    for (int c = bbox.x; c < bbox.x + bbox.width; ++c) {
      if (l[c] == id && s[c] > best) {
        best = s[c];
        peak_px = {c, r};
      }
    }
  }
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  int n = 0;
  for (int dy = -w; dy <= w; ++dy) {
    const int r = peak_px.y + dy;
    if (r < 0 || r >= surface.rows) continue;
    for (int dx = -w; dx <= w; ++dx) {
      const int c = peak_px.x + dx;
      if (c < 0 || c >= surface.cols) continue;
      const float z = surface.at<float>(r, c);
      if (!std::isfinite(z)) continue;
      Eigen::Matrix<double, 6, 1> row;
      row << 1, dx, dy, dx * dx, dx * dy, dy * dy;
      normal.noalias() += row * row.transpose();
      rhs.noalias() += row * z;
      ++n;
    }
  }
  const float at_peak = surface.at<float>(peak_px.y, peak_px.x);
  if (n < 9) return std::isfinite(at_peak) ? at_peak : best;
  const Eigen::Matrix<double, 6, 1> c = normal.ldlt().solve(rhs);
  // The top of the fitted dome, not its value at the sample: on a pill 0.5 mm across the sample
  // nearest the top can be 0.07 mm from it, 10 % of the height down the flank
  // (fabricqa-bench-pilling: mean height error -0.0034 -> -0.0009 mm, P95 0.0173 -> 0.0158 mm).
  const double hxx = 2 * c[3], hxy = c[4], hyy = 2 * c[5];
  const double det = hxx * hyy - hxy * hxy;
  if (!(hxx < 0 && det > 0)) return c[0];  // not a dome: no top to find
  const double x = std::clamp((-c[1] * hyy + c[2] * hxy) / det, -double(w), double(w));
  const double y = std::clamp((-c[2] * hxx + c[1] * hxy) / det, -double(w), double(w));
  return c[0] + c[1] * x + c[2] * y + c[3] * x * x + c[4] * x * y + c[5] * y * y;
}

// Whether the yarn relief shows on a cluster: a fibre ball hides the yarn under it (the
// de-textured surface would then carry the negative relief on the pill), fuzz or a thin pill
// can follow it. Over the cluster, z = quartic(x, y) + beta * relief is fitted by least squares;
// beta near 1 means the relief is there, near 0 that it is hidden. A quartic, not a quadratic:
// a pill's dome is not a paraboloid, and what a quadratic leaves of it over a cluster a few
// yarn periods across correlates with the relief by chance; that drove beta below 0.5 on 2.5 %
// of plain-weave pills whose relief was plainly there. The decision also needs beta to be
// determined: its standard error is the residual scatter over the root of the relief energy the
// polynomial cannot absorb, which on a cluster about one yarn period across (the relief itself
// nearly a low-order polynomial there) or on a noisy one can exceed the gap between 0 and 1.
// Then the de-textured surface, the measurement's default, is kept: reading the raw surface
// instead needs evidence that the relief is absent.
bool YarnReliefVisible(const cv::Mat& leveled, const cv::Mat& relief, const cv::Mat& labels, int id,
                       const cv::Rect& bbox) {
  constexpr int kTerms = 16;  // 15 monomials up to degree 4 + the relief
  // Largest standard error of beta that still tells 0 from 1 (two standard errors apart from 0.5).
  constexpr double kMaxBetaError = 0.25;
  using Vector = Eigen::Matrix<double, kTerms, 1>;
  Eigen::Matrix<double, kTerms, kTerms> normal = Eigen::Matrix<double, kTerms, kTerms>::Zero();
  Vector rhs = Vector::Zero();
  const double cx = bbox.x + 0.5 * bbox.width, cy = bbox.y + 0.5 * bbox.height;
  const double scale = 0.5 * std::max(bbox.width, bbox.height) + 1.0;
  double z2 = 0;
  int n = 0;
  for (int r = bbox.y; r < bbox.y + bbox.height; ++r) {
    const int* l = labels.ptr<int>(r);
    const float* z = leveled.ptr<float>(r);
    const float* t = relief.ptr<float>(r);
    for (int c = bbox.x; c < bbox.x + bbox.width; ++c) {
      if (l[c] != id || !std::isfinite(z[c]) || !std::isfinite(t[c])) continue;
      const double x = (c - cx) / scale, y = (r - cy) / scale;
      const double x2 = x * x, y2 = y * y;
      Vector row;
      row << 1, x, y, x2, x * y, y2, x2 * x, x2 * y, x * y2, y2 * y, x2 * x2, x2 * x * y, x2 * y2, x * y2 * y,
          y2 * y2, t[c];
      normal.noalias() += row * row.transpose();
      rhs.noalias() += row * z[c];
      z2 += static_cast<double>(z[c]) * z[c];
      ++n;
    }
  }
  if (n < 3 * kTerms || normal(kTerms - 1, kTerms - 1) <= 1e-12) return true;
  // The relief's energy left after projecting it on the polynomial (Schur complement).
  const auto poly = normal.topLeftCorner<kTerms - 1, kTerms - 1>();
  const Eigen::Matrix<double, kTerms - 1, 1> cross = normal.block<kTerms - 1, 1>(0, kTerms - 1);
  const double independent = normal(kTerms - 1, kTerms - 1) - cross.dot(poly.ldlt().solve(cross));
  if (!(independent > 1e-12)) return true;
  const Vector coef = normal.ldlt().solve(rhs);
  const double residual_var = std::max(0.0, z2 - coef.dot(rhs)) / (n - kTerms);
  const double beta_error = std::sqrt(residual_var / independent);
  if (beta_error > kMaxBetaError) return true;
  return coef[kTerms - 1] > 0.5;
}

// A cluster's projected area above the plane with sub-sample precision: each sample on the
// cluster's rim counts with the share of it that lies above the plane, from the height's linear
// change across the sample, (0.5 + (z - reference) / |grad z|) clamped to [0, 1]; samples inside
// count fully. Pixel counting alone is off by about half the rim, which for a pill 0.6 mm across
// at 0.1 mm sampling is +-15 % of its area. Samples of the cluster and its 8-neighbours that
// belong to no other cluster are visited.
// A pill cut down to its dome (PillBase) has the plane at its base + `offset` instead, and its
// outside neighbours in the fuzz left of its patch (`remainder`) count too.
double SubsampleArea(const cv::Mat& surface, const cv::Mat& labels, int id, const cv::Rect& bbox, double reference,
                     const PillBase& base, double offset, const std::vector<char>& remainder, double pixel_area) {
  const cv::Rect roi = cv::Rect(bbox.x - 1, bbox.y - 1, bbox.width + 2, bbox.height + 2) &
                       cv::Rect(0, 0, surface.cols, surface.rows);
  auto in_cluster = [&](int r, int c) { return labels.at<int>(r, c) == id; };
  double area_px = 0;
  for (int r = roi.y; r < roi.y + roi.height; ++r) {
    for (int c = roi.x; c < roi.x + roi.width; ++c) {
      const int l = labels.at<int>(r, c);
      if (l != id && l != 0 && !(base.local && remainder[static_cast<std::size_t>(l)])) continue;
      bool rim = false, touches = l == id;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr, cc = c + dc;
          if (rr < 0 || cc < 0 || rr >= surface.rows || cc >= surface.cols) continue;
          const bool inside = in_cluster(rr, cc);
          touches = touches || inside;
          rim = rim || inside != (l == id);
        }
      }
      if (!touches) continue;
      if (l == id && !rim) {
        area_px += 1.0;
        continue;
      }
      const float z = surface.at<float>(r, c);
      if (!std::isfinite(z)) continue;
      auto at = [&](int rr, int cc) {
        rr = std::clamp(rr, 0, surface.rows - 1);
        cc = std::clamp(cc, 0, surface.cols - 1);
        const float v = surface.at<float>(rr, cc);
        return std::isfinite(v) ? v : z;
      };
      const double gx = 0.5 * (at(r, c + 1) - at(r, c - 1)), gy = 0.5 * (at(r + 1, c) - at(r - 1, c));
      const double g = std::sqrt(gx * gx + gy * gy);
      // The linear ramp across a sample spans |gx| + |gy| at most; beyond that the sample is
      // wholly above or below.
      const double level = base.local ? base.At(r, c) + offset : reference;
      const double share = g > 1e-9 ? std::clamp(0.5 + (z - level) / (std::abs(gx) + std::abs(gy)), 0.0, 1.0)
                                    : (z > level ? 1.0 : 0.0);
      area_px += share;
    }
  }
  return area_px * pixel_area;
}

}  // namespace

PillingResult MeasurePilling(const HeightMap& map, const PillingOptions& options,
                             const PillingProgress& progress, const CancellationToken* cancel) {
  options.Check();
  if (map.empty() || map.height_mm.type() != CV_32FC1) {
    ThrowBadInput("pilling needs a non-empty float32 height map");
  }
  if (!(map.spacing_mm > 0)) ThrowBadInput("pilling: the height map's spacing_mm must be positive");
  PillingResult result;
  Stopwatch total, stage;
  const double spacing = map.spacing_mm;
  const double pixel_area_mm2 = spacing * spacing;
  Report(progress, cancel, 0.0, "leveling");

  const cv::Mat analysed = AnalysedMask(map.height_mm, spacing, options.edge_margin_mm);
  const int analysed_count = cv::countNonZero(analysed);
  if (analysed_count == 0) {
    ThrowMeasurement("pilling: the height map has no valid samples " +
                     std::string(options.edge_margin_mm > 0 ? "inside the edge margin " : "") +
                     "(all NaN); reconstruct the surface first or lower edge_margin_mm");
  }
  const cv::Rect extent = cv::boundingRect(analysed);
  const double extent_w_mm = extent.width * spacing, extent_h_mm = extent.height * spacing;
  if (extent_w_mm < options.min_extent_mm || extent_h_mm < options.min_extent_mm) {
    ThrowMeasurement("pilling: the valid area is only " + std::to_string(extent_w_mm) + " x " +
                     std::to_string(extent_h_mm) + " mm; at least " + std::to_string(options.min_extent_mm) +
                     " mm each way is needed to level the surface (min_extent_mm)");
  }
  cv::Mat work(map.height_mm.size(), CV_32F, cv::Scalar(kNaN));
  map.height_mm.copyTo(work, analysed);
  result.analysed_area_cm2 = analysed_count * pixel_area_mm2 / 100.0;

  // 1. Leveling.
  result.leveling = FitLevelingSurface(work, spacing, options.leveling);
  const cv::Mat surface = result.leveling.Evaluate();
  result.leveled_mm = work - surface;  // NaN stays NaN
  result.timings_ms.emplace_back("leveling", stage.ElapsedMs());
  Report(progress, cancel, 0.5, "reference plane");
  stage.Restart();

  // 2. Yarn texture and reference plane.
  const ArealStatistics stats = ComputeArealStatistics(result.leveled_mm);
  cv::Mat clusters_surface = result.leveled_mm;  // what the pill map and heights are taken on
  YarnTexture texture;
  if (options.texture_removal == "spectral") {
    YarnTextureOptions texture_options;
    texture_options.max_period_mm = options.texture_max_period_mm;
    texture_options.peak_ratio = options.texture_peak_ratio;
    texture = EstimateYarnTexture(result.leveled_mm, spacing, texture_options);
    // A new buffer: assigning the expression to the shared header would overwrite leveled_mm.
    if (texture.peaks > 0) clusters_surface = cv::Mat(result.leveled_mm - texture.relief_mm);
    result.texture_peaks = texture.peaks;
    result.texture_period_mm = texture.dominant_period_mm;
  }
  result.timings_ms.emplace_back("texture", stage.ElapsedMs());
  stage.Restart();
  Report(progress, cancel, 0.55, "reference plane");
  const HeightPercentiles pct = ComputeHeightPercentiles(clusters_surface, options.reference_tail_percent);
  const double residual_extent = pct.median_mm - pct.low_tail_mm;
  result.texture_relief_mm = texture.peaks > 0 ? texture.upper_extent_mm : residual_extent;
  double reference = 0;
  if (options.reference_mode == "fixed") {
    reference = stats.mean_mm + options.reference_offset_mm;
    result.reference_source = "fixed: leveled mean + reference_offset_mm";
  } else if (texture.peaks > 0) {
    reference = pct.median_mm + std::max(texture.upper_extent_mm, options.reference_factor * residual_extent);
    result.reference_source = texture.upper_extent_mm >= options.reference_factor * residual_extent
                                  ? "auto: median + yarn relief crest (P99.9 of the periodic texture)"
                                  : "auto: median + reference_factor * (median - P_low) of the de-textured surface";
  } else {
    reference = pct.median_mm + options.reference_factor * residual_extent;
    result.reference_source = "auto: median + reference_factor * (median - P_low)";
  }
  // The floor stands above the median, the fabric level, not above the leveled mean: pills raise
  // the mean (by 0.02 mm on a grade-1 plain weave), and a floor riding on it put the plane 0.053
  // instead of 0.030 mm above the fabric there, shrinking every pill's area with the pill load.
  if (options.reference_mode != "fixed" && reference - pct.median_mm < options.min_reference_offset_mm) {
    reference = pct.median_mm + options.min_reference_offset_mm;
    result.reference_source = "auto, raised to min_reference_offset_mm";
  }
  if (result.texture_relief_mm < options.min_relief_mm) {
    result.warnings.push_back("no texture relief: the leveled surface varies by only " +
                              std::to_string(result.texture_relief_mm) +
                              " mm; the reference plane is at the minimum offset and "
                              "clusters are whatever stands above it");
  }
  Report(progress, cancel, 0.6, "clusters");

  // 3. Clusters above the plane.
  cv::Mat above(result.leveled_mm.size(), CV_8U, cv::Scalar(0));
  for (int r = 0; r < above.rows; ++r) {
    const float* p = clusters_surface.ptr<float>(r);
    uchar* a = above.ptr<uchar>(r);
    for (int c = 0; c < above.cols; ++c) a[c] = p[c] > reference ? 255 : 0;  // NaN compares false
  }
  cv::Mat labels;
  int label_count = cv::connectedComponents(above, labels, 8, CV_32S);

  // Peaks are located on a lightly smoothed surface (the maximum of raw samples is biased upwards
  // by reconstruction noise) and their height is a least-squares quadratic at that sample, which
  // unlike the smoothed value does not cut the top off a small pill.
  const int k = 2 * options.peak_smoothing_px + 1;
  auto smoothed = [&](const cv::Mat& surface_mm) {
    cv::Mat filled = surface_mm.clone(), out;
    filled.setTo(cv::Scalar(pct.median_mm), ~analysed);
    if (k > 1) cv::blur(filled, out, {k, k}, {-1, -1}, cv::BORDER_REPLICATE);
    else out = filled;
    return out;
  };
  const bool detextured = texture.peaks > 0;
  const cv::Mat smooth = smoothed(clusters_surface);
  const cv::Mat smooth_raw = detextured ? smoothed(result.leveled_mm) : cv::Mat();
  // Fabric level: the leveled mean where no fibre cluster stands.
  double fabric_sum = 0;
  long long fabric_n = 0;
  for (int r = 0; r < labels.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    const float* p = clusters_surface.ptr<float>(r);
    for (int c = 0; c < labels.cols; ++c) {
      if (l[c] == 0 && std::isfinite(p[c])) {
        fabric_sum += p[c];
        ++fabric_n;
      }
    }
  }
  const double fabric_level = fabric_n > 0 ? fabric_sum / static_cast<double>(fabric_n) : stats.mean_mm;

  // Two pills joined by a fuzz patch (or by each other's flanks) are one component above the
  // plane: split at the saddles.
  std::vector<LabelStats> label_stats = ComputeLabelStats(labels, label_count);
  label_count = SplitAtSaddles(smooth, smooth_raw, labels, label_count, label_stats, options.split_prominence_mm);
  label_stats = ComputeLabelStats(labels, label_count);

  // A pill standing on a fuzz patch: its area is its dome's footprint above the patch plus the
  // plane's offset above the fabric, not the patch's part above the plane, which is fuzz.
  const int min_pixels = std::max(1, static_cast<int>(std::ceil(options.min_cluster_area_mm2 / pixel_area_mm2)));
  const double offset = reference - fabric_level;
  DomeCut domes;
  domes.bases.resize(static_cast<std::size_t>(label_count));
  domes.remainder.assign(static_cast<std::size_t>(label_count), 0);
  if (options.pill_on_patch_base) {
    DomeCutOptions cut;
    cut.pill_min_height_mm = options.pill_min_height_mm;
    cut.outlier_mm = options.split_prominence_mm;  // what stands out more is another pill, not the patch
    cut.min_pixels = min_pixels;
    // The ring the base is fitted on spans at least two yarn periods (1 mm without a periodic
    // relief): over less, what the relief removal leaves of the yarn biases a small pill's base.
    cut.min_ring_px = static_cast<int>(std::ceil((texture.peaks > 0 ? 2 * texture.dominant_period_mm : 1.0) / spacing));
    domes = CutPillsToDomes(clusters_surface, smooth, smooth_raw, labels, label_count, label_stats, reference,
                            fabric_level, cut, [&](int id) {
                              return !YarnReliefVisible(result.leveled_mm, texture.relief_mm, labels, id,
                                                        label_stats[static_cast<std::size_t>(id)].bbox);
                            });
  }
  const std::vector<PillBase>& bases = domes.bases;
  const std::vector<char>& remainder = domes.remainder;

  result.cluster_mask = cv::Mat::zeros(labels.size(), CV_8U);
  for (int id = 1; id < label_count; ++id) {
    const LabelStats& ls = label_stats[static_cast<std::size_t>(id)];
    const int area_px = ls.area_px;
    if (area_px < min_pixels) continue;
    const PillBase& base = bases[static_cast<std::size_t>(id)];
    FibreCluster cluster;
    cluster.bbox_px = ls.bbox;
    cluster.center_px = ls.centroid;
    cluster.center_mm = map.PlanePoint(cluster.center_px.x, cluster.center_px.y);
    cluster.area_mm2 = options.subsample_area
                           ? SubsampleArea(clusters_surface, labels, id, cluster.bbox_px, reference, base, offset,
                                           remainder, pixel_area_mm2)
                           : area_px * pixel_area_mm2;
    cluster.yarn_relief_on_top =
        detextured && YarnReliefVisible(result.leveled_mm, texture.relief_mm, labels, id, cluster.bbox_px);
    const bool use_raw = detextured && !cluster.yarn_relief_on_top;
    const double peak = PeakHeight(use_raw ? result.leveled_mm : clusters_surface, use_raw ? smooth_raw : smooth,
                                   labels, id, cluster.bbox_px, std::max(1, options.peak_smoothing_px),
                                   cluster.peak_px);
    cluster.height_mm = peak - fabric_level;
    cluster.height_above_reference_mm = std::max(0.0, peak - reference);
    // What is left of a patch around a dome stays fuzz: its top is the dome's foot.
    cluster.kind = !remainder[static_cast<std::size_t>(id)] && cluster.height_mm >= options.pill_min_height_mm &&
                           cluster.area_mm2 >= options.pill_min_area_mm2
                       ? ClusterKind::kPill
                       : ClusterKind::kFuzz;
    // The centre on the specimen's actual (unleveled) surface, at the pill's top.
    const int cc = std::clamp(static_cast<int>(std::lround(cluster.center_px.x)), 0, map.cols() - 1);
    const int cr = std::clamp(static_cast<int>(std::lround(cluster.center_px.y)), 0, map.rows() - 1);
    double h = map.height_mm.at<float>(cr, cc);
    if (!std::isfinite(h)) h = surface.at<float>(cr, cc) + peak;
    cluster.center_left_mm = map.ToLeftCamera(cluster.center_px.x, cluster.center_px.y, h);

    const cv::Mat roi_labels = labels(cluster.bbox_px);
    cv::Mat roi_mask = roi_labels == id;
    result.cluster_mask(cluster.bbox_px).setTo(cv::Scalar(255), roi_mask);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(roi_mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE,
                     cluster.bbox_px.tl());
    if (!contours.empty()) {
      const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& lhs, const auto& rhs) {
        return lhs.size() < rhs.size();
      });
      std::vector<cv::Point> poly;
      cv::approxPolyDP(*largest, poly, 0.5, true);
      for (const auto& p : poly) cluster.outline_px.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    }
    result.clusters.push_back(std::move(cluster));
  }
  std::sort(result.clusters.begin(), result.clusters.end(),
            [](const FibreCluster& a, const FibreCluster& b) { return a.height_mm > b.height_mm; });
  result.timings_ms.emplace_back("clusters", stage.ElapsedMs());
  Report(progress, cancel, 0.85, "features");
  stage.Restart();

  // 4. Features.
  PillingFeatures& f = result.features;
  f.Sq_mm = stats.Sq_mm;
  f.Ssk = stats.Ssk;
  f.Sku = stats.Sku;
  f.Sp_mm = stats.Sp_mm;
  f.Sv_mm = stats.Sv_mm;
  f.Sz_mm = stats.Sz_mm;
  f.Rq_mm = stats.Sq_mm;
  f.Sk = stats.Ssk;
  f.tp = MaterialRatio(result.leveled_mm, stats.mean_mm, options.bearing_height_mm);
  f.Smr = MaterialRatio(result.leveled_mm, stats.mean_mm, options.smr_height_mm);
  f.Np = static_cast<int>(result.clusters.size());
  double height_sum = 0, pill_height_sum = 0, pill_area_sum = 0, fuzz_area_sum = 0;
  std::vector<double> fuzz_heights;
  for (const auto& c : result.clusters) {
    f.Sa_mm2 += c.area_mm2;
    height_sum += c.height_above_reference_mm;
    if (c.kind == ClusterKind::kPill) {
      ++f.pill_count;
      pill_height_sum += c.height_mm;
      pill_area_sum += c.area_mm2;
    } else {
      ++f.fuzz_count;
      fuzz_area_sum += c.area_mm2;
      fuzz_heights.push_back(c.height_mm);
    }
  }
  if (!fuzz_heights.empty()) {
    f.fuzz_mean_height_mm = std::accumulate(fuzz_heights.begin(), fuzz_heights.end(), 0.0) / fuzz_heights.size();
    const auto p90 = fuzz_heights.begin() + static_cast<std::ptrdiff_t>(0.9 * (fuzz_heights.size() - 1));
    std::nth_element(fuzz_heights.begin(), p90, fuzz_heights.end());
    f.fuzz_p90_height_mm = *p90;
    f.fuzz_mean_area_mm2 = fuzz_area_sum / fuzz_heights.size();
  }
  f.fuzz_coverage_percent = 100.0 * fuzz_area_sum / (result.analysed_area_cm2 * 100.0);
  f.Ha_mm = f.Np > 0 ? height_sum / f.Np : 0.0;
  f.Np_per_cm2 = f.Np / result.analysed_area_cm2;
  f.Sa_percent = 100.0 * f.Sa_mm2 / (result.analysed_area_cm2 * 100.0);
  f.pills_per_cm2 = f.pill_count / result.analysed_area_cm2;
  f.fuzz_per_cm2 = f.fuzz_count / result.analysed_area_cm2;
  f.pill_mean_height_mm = f.pill_count > 0 ? pill_height_sum / f.pill_count : 0.0;
  f.pill_mean_area_mm2 = f.pill_count > 0 ? pill_area_sum / f.pill_count : 0.0;

  PillingOverlay& o = result.overlay;
  o.reference_height_mm = reference;
  o.reference_offset_mm = reference - stats.mean_mm;
  o.fabric_level_mm = fabric_level;
  o.leveled_mean_mm = stats.mean_mm;
  o.grid_step_px = std::max(1.0, options.overlay_grid_mm / spacing);
  const int grid_cols = static_cast<int>(std::floor((map.cols() - 1) / o.grid_step_px)) + 1;
  const int grid_rows = static_cast<int>(std::floor((map.rows() - 1) / o.grid_step_px)) + 1;
  o.leveling_grid_mm.create(grid_rows, grid_cols, CV_32F);
  for (int r = 0; r < grid_rows; ++r) {
    for (int c = 0; c < grid_cols; ++c) {
      o.leveling_grid_mm.at<float>(r, c) = static_cast<float>(result.leveling.At(c * o.grid_step_px, r * o.grid_step_px));
    }
  }
  result.timings_ms.emplace_back("features", stage.ElapsedMs());
  result.timings_ms.emplace_back("total", total.ElapsedMs());
  for (const auto& w : result.warnings) FQA_LOG_WARNING << "pilling: " << w;
  Report(progress, cancel, 1.0, "done");
  return result;
}

}  // namespace fabricqa
