#include "core/pilling/cluster_split.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

namespace fabricqa {
namespace {

// The window a pill's base is fitted over, in radii of the dome at half its height above the
// fabric: a (1 - r^2/R^2)^2 dome reaches its foot R at 1.85 of that radius, and the fit takes the
// ring from 2 to 3.5 of them (1.1-1.9 R). Wider, the quadratic follows a 3-10 mm patch less well
// (fabricqa-bench-pilling, areas outside 10 %: 5 radii 10 pills, 4 radii 3, 3.5 and 3 radii 2).
constexpr double kBaseWindowPerHalfRadius = 3.5;
// The dome with its skirt, left out of that fit: its foot and a little more (1.08 R).
constexpr double kFootPerHalfRadius = 2.0;
// A pill whose fitted base stands less than this above the fabric level at its top stands on the
// fabric (within the fit's error, 2.5 % of a pill's area); unless its cluster reaches beyond its
// foot onto something else, the cluster is left as it is.
constexpr double kRaisedBaseMm = 0.005;

// Union-find over the samples of one component's bounding box, reused between components.
struct Flood {
  std::vector<int> parent;   // -1: not visited yet
  std::vector<float> peak;   // per root: the highest value of its region
  std::vector<float> value;
  std::vector<int> order;
  int Find(int i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
};

// Floods component `id` within `box` from its highest sample down; returns the number of regions.
int FloodComponent(const cv::Mat& surface, const cv::Mat& labels, int id, const cv::Rect& box, double prominence,
                   Flood& f) {
  const int w = box.width, n = box.width * box.height;
  f.parent.assign(n, -1);
  f.peak.resize(n);
  f.value.resize(n);
  f.order.clear();
  for (int r = 0; r < box.height; ++r) {
    const int* l = labels.ptr<int>(box.y + r) + box.x;
    const float* s = surface.ptr<float>(box.y + r) + box.x;
    for (int c = 0; c < w; ++c) {
      if (l[c] != id) continue;
      f.value[r * w + c] = s[c];
      f.order.push_back(r * w + c);
    }
  }
  std::sort(f.order.begin(), f.order.end(), [&](int a, int b) { return f.value[a] > f.value[b]; });
  int regions = 0;
  for (const int p : f.order) {
    const float v = f.value[p];
    const int pr = p / w, pc = p % w;
    int roots[8], nr = 0, steepest = -1;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = pr + dr, cc = pc + dc;
        if ((dr == 0 && dc == 0) || rr < 0 || cc < 0 || rr >= box.height || cc >= w) continue;
        const int q = rr * w + cc;
        if (f.parent[q] < 0) continue;
        if (steepest < 0 || f.value[q] > f.value[steepest]) steepest = q;
        const int root = f.Find(q);
        if (std::find(roots, roots + nr, root) == roots + nr) roots[nr++] = root;
      }
    }
    if (nr == 0) {  // a new local maximum
      f.parent[p] = p;
      f.peak[p] = v;
      ++regions;
      continue;
    }
    int top = roots[0];
    for (int k = 1; k < nr; ++k)
      if (f.peak[roots[k]] > f.peak[top]) top = roots[k];
    // The level of p is the saddle between the regions meeting here: a lower peak that does not
    // stand prominence above it is a bump of the higher region, not a pill of its own.
    for (int k = 0; k < nr; ++k) {
      if (roots[k] != top && f.peak[roots[k]] - v < prominence) {
        f.parent[roots[k]] = top;
        --regions;
      }
    }
    // Watershed assignment: p belongs where its steepest ascent leads.
    f.parent[p] = f.Find(steepest);
  }
  return regions;
}

}  // namespace

std::vector<LabelStats> ComputeLabelStats(const cv::Mat& labels, int label_count) {
  std::vector<LabelStats> stats(static_cast<std::size_t>(std::max(1, label_count)));
  std::vector<cv::Point> lo(stats.size(), {labels.cols, labels.rows}), hi(stats.size(), {-1, -1});
  std::vector<double> sx(stats.size(), 0), sy(stats.size(), 0);
  for (int r = 0; r < labels.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    for (int c = 0; c < labels.cols; ++c) {
      const int id = l[c];
      if (id <= 0) continue;
      ++stats[id].area_px;
      sx[id] += c;
      sy[id] += r;
      lo[id] = {std::min(lo[id].x, c), std::min(lo[id].y, r)};
      hi[id] = {std::max(hi[id].x, c), std::max(hi[id].y, r)};
    }
  }
  for (std::size_t id = 1; id < stats.size(); ++id) {
    LabelStats& s = stats[id];
    if (s.area_px == 0) continue;
    s.bbox = {lo[id].x, lo[id].y, hi[id].x - lo[id].x + 1, hi[id].y - lo[id].y + 1};
    s.centroid = {sx[id] / s.area_px, sy[id] / s.area_px};
  }
  return stats;
}

int SplitAtSaddles(const cv::Mat& surface, const cv::Mat& other_surface, cv::Mat& labels, int label_count,
                   const std::vector<LabelStats>& stats, double prominence_mm) {
  Flood f;
  int next = label_count;
  for (int id = 1; id < label_count; ++id) {
    const LabelStats& s = stats[static_cast<std::size_t>(id)];
    if (s.area_px < 2) continue;
    const int regions = FloodComponent(surface, labels, id, s.bbox, prominence_mm, f);
    if (regions < 2) continue;
    if (!other_surface.empty()) {
      // Flooded again on the other surface; the split stands only if it shows there too, and
      // the smoother surface (fewer regions) draws it.
      Flood g;
      const int other_regions = FloodComponent(other_surface, labels, id, s.bbox, prominence_mm, g);
      if (other_regions < 2) continue;
      if (other_regions < regions) std::swap(f, g);
    }
    // The region of the highest peak keeps the component's label.
    int highest = -1;
    for (const int p : f.order) {
      if (f.parent[p] == p && (highest < 0 || f.peak[p] > f.peak[highest])) highest = p;
    }
    std::vector<std::pair<int, int>> root_label;  // few regions per component: a linear map
    for (const int p : f.order) {
      const int root = f.Find(p);
      int label = id;
      if (root != highest) {
        auto it = std::find_if(root_label.begin(), root_label.end(), [&](const auto& e) { return e.first == root; });
        if (it == root_label.end()) {
          root_label.emplace_back(root, next++);
          it = root_label.end() - 1;
        }
        label = it->second;
      }
      labels.at<int>(s.bbox.y + p / s.bbox.width, s.bbox.x + p % s.bbox.width) = label;
    }
  }
  return next;
}

double PillBase::At(int row, int col) const {
  if (!local) return fabric_level_mm;
  const double x = col - origin.x, y = row - origin.y;
  return std::max(fabric_level_mm, c[0] + c[1] * x + c[2] * y + c[3] * x * x + c[4] * x * y + c[5] * y * y);
}

PillBase FitPillBase(const cv::Mat& surface, cv::Point peak, double peak_mm, double reference_mm,
                     double fabric_level_mm, int foot_radius_px, int window_radius_px, double outlier_mm) {
  PillBase base;
  base.fabric_level_mm = fabric_level_mm;
  base.origin = peak;
  base.radius_px = window_radius_px;
  const int R = std::max(1, window_radius_px);
  const cv::Rect window = cv::Rect(peak.x - R, peak.y - R, 2 * R + 1, 2 * R + 1) &
                          cv::Rect(0, 0, surface.cols, surface.rows);
  // At most ~32 x 32 samples: six terms need far fewer, and the fit runs for every pill.
  const int stride = (2 * R + 1 + 31) / 32;
  const double dome = 0.5 * (peak_mm + reference_mm);
  const double foot2 = double(foot_radius_px) * foot_radius_px;
  std::vector<Eigen::Matrix<double, 6, 1>> rows;
  std::vector<double> z;
  rows.reserve(1089);
  z.reserve(1089);
  for (int r = window.y; r < window.y + window.height; r += stride) {
    const float* s = surface.ptr<float>(r);
    for (int c = window.x; c < window.x + window.width; c += stride) {
      const double x = c - peak.x, y = r - peak.y;
      if (!std::isfinite(s[c]) || s[c] > dome || x * x + y * y < foot2) continue;
      Eigen::Matrix<double, 6, 1> row;
      row << 1, x, y, x * x, x * y, y * y;
      rows.push_back(row);
      z.push_back(s[c]);
    }
  }
  const std::size_t n = z.size();
  if (n < 40) return base;
  std::vector<double> w(n, 1.0), abs_residual(n);
  Eigen::Matrix<double, 6, 1> coef = Eigen::Matrix<double, 6, 1>::Zero();
  constexpr int kIterations = 4;
  constexpr double kTukey = 4.685;
  for (int it = 0; it < kIterations; ++it) {
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
    double weight = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (w[k] <= 0) continue;
      normal.selfadjointView<Eigen::Upper>().rankUpdate(rows[k], w[k]);
      rhs.noalias() += w[k] * z[k] * rows[k];
      weight += w[k];
    }
    if (weight < 30) return base;
    coef = normal.selfadjointView<Eigen::Upper>().ldlt().solve(rhs);
    for (std::size_t k = 0; k < n; ++k) abs_residual[k] = std::abs(z[k] - rows[k].dot(coef));
    std::vector<double> sorted = abs_residual;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double cutoff = std::max(outlier_mm, kTukey * 1.4826 * sorted[n / 2]);
    for (std::size_t k = 0; k < n; ++k) {
      const double u = abs_residual[k] / cutoff;
      w[k] = u < 1 ? (1 - u * u) * (1 - u * u) : 0.0;
    }
  }
  if (!coef.allFinite()) return base;
  base.local = true;
  for (int k = 0; k < 6; ++k) base.c[k] = coef[k];
  return base;
}

cv::Mat DomeFootprint(const cv::Mat& surface, const cv::Mat& smooth, const cv::Mat& labels, int id,
                      const cv::Rect& bbox, cv::Point peak, const PillBase& base, double offset) {
  cv::Mat dome(bbox.size(), CV_8U, cv::Scalar(0));
  auto inside = [&](int r, int c) {
    return r >= bbox.y && c >= bbox.x && r < bbox.y + bbox.height && c < bbox.x + bbox.width &&
           std::abs(r - peak.y) <= base.radius_px && std::abs(c - peak.x) <= base.radius_px &&
           labels.at<int>(r, c) == id && surface.at<float>(r, c) > base.At(r, c) + offset;
  };
  if (!inside(peak.y, peak.x)) return dome;
  // No tolerance for climbing: the patch beside a pill rises only ~0.013 mm above the pill's foot
  // (fabricqa-bench-pilling's plain_weave_g1_2), and 0.002 mm let it in already (docs/benchmarks.md).
  std::vector<cv::Point> stack{peak};
  dome.at<uchar>(peak.y - bbox.y, peak.x - bbox.x) = 255;
  while (!stack.empty()) {
    const cv::Point p = stack.back();
    stack.pop_back();
    const float top = smooth.at<float>(p.y, p.x);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int r = p.y + dr, c = p.x + dc;
        if ((dr == 0 && dc == 0) || !inside(r, c)) continue;
        uchar& d = dome.at<uchar>(r - bbox.y, c - bbox.x);
        if (d || smooth.at<float>(r, c) > top) continue;
        d = 255;
        stack.push_back({c, r});
      }
    }
  }
  return dome;
}

DomeCut CutPillsToDomes(const cv::Mat& surface, const cv::Mat& smooth, const cv::Mat& other_smooth, cv::Mat& labels,
                        int& label_count, std::vector<LabelStats>& stats, double reference_mm, double fabric_level_mm,
                        const DomeCutOptions& options, const std::function<bool(int id)>& use_other_surface) {
  DomeCut out;
  out.bases.resize(static_cast<std::size_t>(label_count));
  const double offset = reference_mm - fabric_level_mm;
  bool any_remainder = false;
  for (int id = 1; id < label_count; ++id) {
    const LabelStats& ls = stats[static_cast<std::size_t>(id)];
    if (ls.area_px < options.min_pixels) continue;
    cv::Point peak_px;
    float peak = -std::numeric_limits<float>::infinity();
    for (int r = ls.bbox.y; r < ls.bbox.y + ls.bbox.height; ++r) {
      const int* l = labels.ptr<int>(r);
      const float* z = smooth.ptr<float>(r);
      for (int c = ls.bbox.x; c < ls.bbox.x + ls.bbox.width; ++c) {
        if (l[c] == id && z[c] > peak) {
          peak = z[c];
          peak_px = {c, r};
        }
      }
    }
    if (peak - fabric_level_mm < options.pill_min_height_mm) continue;
    const float mid = static_cast<float>(0.5 * (peak + fabric_level_mm));
    int above_mid = 0;
    for (int r = ls.bbox.y; r < ls.bbox.y + ls.bbox.height; ++r) {
      const int* l = labels.ptr<int>(r);
      const float* z = smooth.ptr<float>(r);
      for (int c = ls.bbox.x; c < ls.bbox.x + ls.bbox.width; ++c) above_mid += l[c] == id && z[c] > mid ? 1 : 0;
    }
    const double half_radius_px = std::sqrt(above_mid / CV_PI);
    const int foot_px = static_cast<int>(std::ceil(kFootPerHalfRadius * half_radius_px)) + 1;
    const int window_px = std::max(foot_px + options.min_ring_px,
                                   static_cast<int>(std::ceil(kBaseWindowPerHalfRadius * half_radius_px)) + 2);
    const PillBase base = FitPillBase(surface, peak_px, peak, reference_mm, fabric_level_mm, foot_px, window_px,
                                      options.outlier_mm);
    if (!base.local) continue;
    // A pill on the fabric whose cluster ends at its foot is its cluster, as it was.
    int beyond_foot = 0;
    for (int r = ls.bbox.y; r < ls.bbox.y + ls.bbox.height; ++r) {
      const int* l = labels.ptr<int>(r);
      const double dy = r - peak_px.y;
      for (int c = ls.bbox.x; c < ls.bbox.x + ls.bbox.width; ++c) {
        const double dx = c - peak_px.x;
        beyond_foot += l[c] == id && dx * dx + dy * dy > double(foot_px) * foot_px ? 1 : 0;
      }
    }
    if (base.At(peak_px.y, peak_px.x) - fabric_level_mm < kRaisedBaseMm && beyond_foot < options.min_pixels) continue;
    const bool other = !other_smooth.empty() && use_other_surface && use_other_surface(id);
    cv::Mat dome = DomeFootprint(surface, other ? other_smooth : smooth, labels, id, ls.bbox, peak_px, base, offset);
    // Pieces left off the dome that rise more than outlier_mm above its base + offset are flank
    // the no-climb rule cut off (a dip of the de-textured surface where a fibre ball hides the
    // yarn), not patch: they stay with the pill.
    cv::Mat rest = cv::Mat::zeros(ls.bbox.size(), CV_8U);
    for (int r = 0; r < ls.bbox.height; ++r) {
      const int* l = labels.ptr<int>(ls.bbox.y + r) + ls.bbox.x;
      const uchar* d = dome.ptr<uchar>(r);
      uchar* o = rest.ptr<uchar>(r);
      for (int c = 0; c < ls.bbox.width; ++c) o[c] = l[c] == id && !d[c] ? 255 : 0;
    }
    cv::Mat pieces;
    const int piece_count = cv::connectedComponents(rest, pieces, 8, CV_32S);
    if (piece_count > 1) {
      std::vector<double> rise(static_cast<std::size_t>(piece_count), -1e9);
      for (int r = 0; r < ls.bbox.height; ++r) {
        const int* q = pieces.ptr<int>(r);
        const float* z = surface.ptr<float>(ls.bbox.y + r) + ls.bbox.x;
        for (int c = 0; c < ls.bbox.width; ++c) {
          if (q[c] > 0) {
            double& m = rise[static_cast<std::size_t>(q[c])];
            m = std::max(m, z[c] - base.At(ls.bbox.y + r, ls.bbox.x + c) - offset);
          }
        }
      }
      for (int r = 0; r < ls.bbox.height; ++r) {
        const int* q = pieces.ptr<int>(r);
        uchar* d = dome.ptr<uchar>(r);
        for (int c = 0; c < ls.bbox.width; ++c)
          if (q[c] > 0 && rise[static_cast<std::size_t>(q[c])] > options.outlier_mm) d[c] = 255;
      }
    }
    if (!dome.at<uchar>(peak_px.y - ls.bbox.y, peak_px.x - ls.bbox.x)) continue;  // top below the base: fuzz, whole
    out.bases[static_cast<std::size_t>(id)] = base;
    for (int r = 0; r < ls.bbox.height; ++r) {
      int* l = labels.ptr<int>(ls.bbox.y + r) + ls.bbox.x;
      const uchar* d = dome.ptr<uchar>(r);
      for (int c = 0; c < ls.bbox.width; ++c) {
        if (l[c] == id && !d[c]) {
          l[c] = -1;
          any_remainder = true;
        }
      }
    }
  }
  out.remainder.assign(static_cast<std::size_t>(label_count), 0);
  if (!any_remainder) return out;
  // The patches' parts left around the domes: one fuzz cluster per connected piece.
  cv::Mat rest_labels;
  const int rest_count = cv::connectedComponents(labels == -1, rest_labels, 8, CV_32S);
  for (int r = 0; r < labels.rows; ++r) {
    int* l = labels.ptr<int>(r);
    const int* q = rest_labels.ptr<int>(r);
    for (int c = 0; c < labels.cols; ++c)
      if (l[c] == -1) l[c] = label_count - 1 + q[c];
  }
  label_count += rest_count - 1;
  out.bases.resize(static_cast<std::size_t>(label_count));
  out.remainder.resize(static_cast<std::size_t>(label_count), 1);
  stats = ComputeLabelStats(labels, label_count);
  return out;
}

}  // namespace fabricqa
