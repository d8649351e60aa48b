#include "core/stereo/segment_planes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/segmentation.hpp>

#include "core/stereo/pixel_cost.h"

namespace fabricqa::stereo {
namespace {

struct Plane {
  double a = 0.0, b = 0.0, c = 0.0;  // d = a (x - cx) + b (y - cy) + c
  double cx = 0.0, cy = 0.0;
  double At(double x, double y) const { return a * (x - cx) + b * (y - cy) + c; }
};

// Least squares through the points whose flag is set (coordinates centred for conditioning).
bool FitLeastSquares(const std::vector<cv::Point3f>& pts, const std::vector<char>& use,
                     Plane& plane) {
  double n = 0, sx = 0, sy = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!use[i]) continue;
    n += 1;
    sx += pts[i].x;
    sy += pts[i].y;
  }
  if (n < 3) return false;
  plane.cx = sx / n;
  plane.cy = sy / n;
  double xx = 0, xy = 0, yy = 0, xd = 0, yd = 0, sd = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!use[i]) continue;
    const double x = pts[i].x - plane.cx, y = pts[i].y - plane.cy, d = pts[i].z;
    xx += x * x;
    xy += x * y;
    yy += y * y;
    xd += x * d;
    yd += y * d;
    sd += d;
  }
  const double det = xx * yy - xy * xy;
  plane.c = sd / n;
  // A region one pixel wide (or all on a line) has no slope across it: keep it fronto-parallel
  // in that direction rather than extrapolating a random one.
  if (det <= 1e-6 * std::max(1.0, xx * yy)) {
    plane.a = xx > 1e-9 ? xd / xx : 0.0;
    plane.b = 0.0;
    return true;
  }
  plane.a = (xd * yy - yd * xy) / det;
  plane.b = (yd * xx - xd * xy) / det;
  return true;
}

int CountInliers(const std::vector<cv::Point3f>& pts, const Plane& p, float tol,
                 std::vector<char>* flags) {
  int count = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const bool in = std::abs(p.At(pts[i].x, pts[i].y) - pts[i].z) <= tol;
    count += in;
    if (flags) (*flags)[i] = in;
  }
  return count;
}

// RANSAC over triples, then least squares on the inliers twice (the inlier set of the refined
// plane). false: no plane with min_inliers.
bool FitRobust(const std::vector<cv::Point3f>& pts, const SegmentPlaneParams& prm,
               std::uint64_t seed, Plane& plane, int& inliers) {
  const int n = static_cast<int>(pts.size());
  if (n < std::max(3, prm.min_inliers)) return false;
  cv::RNG rng(seed);
  int best = -1;
  Plane best_plane;
  for (int it = 0; it < prm.ransac_iterations; ++it) {
    const cv::Point3f& p0 = pts[rng.uniform(0, n)];
    const cv::Point3f& p1 = pts[rng.uniform(0, n)];
    const cv::Point3f& p2 = pts[rng.uniform(0, n)];
    const double ux = p1.x - p0.x, uy = p1.y - p0.y, ud = p1.z - p0.z;
    const double vx = p2.x - p0.x, vy = p2.y - p0.y, vd = p2.z - p0.z;
    const double det = ux * vy - uy * vx;
    if (std::abs(det) < 1e-9) continue;
    Plane cand;
    cand.cx = p0.x;
    cand.cy = p0.y;
    cand.c = p0.z;
    cand.a = (ud * vy - vd * uy) / det;
    cand.b = (vd * ux - ud * vx) / det;
    const int count = CountInliers(pts, cand, prm.inlier_px, nullptr);
    if (count > best) {
      best = count;
      best_plane = cand;
    }
  }
  if (best < prm.min_inliers) return false;
  std::vector<char> flags(pts.size());
  plane = best_plane;
  for (int pass = 0; pass < 2; ++pass) {
    CountInliers(pts, plane, prm.inlier_px, &flags);
    if (!FitLeastSquares(pts, flags, plane)) return false;
  }
  inliers = CountInliers(pts, plane, prm.inlier_px, nullptr);
  return inliers >= prm.min_inliers;
}

// A region's plane for the assignment: least squares, then twice on the estimates within
// max(inlier_px, 2.5 x the median residual) of it (a region's estimates after the layers are
// mostly planar already; the few off it are left out).
bool FitAdaptive(const std::vector<cv::Point3f>& pts, const SegmentPlaneParams& prm, Plane& plane) {
  if (static_cast<int>(pts.size()) < prm.min_inliers) return false;
  std::vector<char> use(pts.size(), 1);
  std::vector<float> residual(pts.size());
  for (int pass = 0; pass < 3; ++pass) {
    if (!FitLeastSquares(pts, use, plane)) return false;
    if (pass == 2) break;
    for (size_t i = 0; i < pts.size(); ++i) residual[i] = std::abs(plane.At(pts[i].x, pts[i].y) - pts[i].z);
    std::vector<float> sorted = residual;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const float tol = std::max(prm.inlier_px, 2.5f * sorted[sorted.size() / 2]);
    for (size_t i = 0; i < pts.size(); ++i) use[i] = residual[i] <= tol;
  }
  return true;
}

}  // namespace

void SegmentPlaneParams::Check() const {
  auto fail = [](const char* name, const char* what) {
    throw std::invalid_argument(std::string("core/stereo/segment_planes: ") + name + " must be " + what);
  };
  if (min_area_px < 0) fail("min_area_px", ">= 0 (0 = off)");
  if (!(colour_k > 0.0)) fail("colour_k", "> 0");
  if (!(inlier_px > 0.0f)) fail("inlier_px", "> 0 px");
  if (!(min_support >= 0.0 && min_support <= 1.0)) fail("min_support", "in [0, 1]");
  if (min_inliers < 3) fail("min_inliers", ">= 3");
  if (!(layer_fraction > 0.0 && layer_fraction <= 1.0)) fail("layer_fraction", "in (0, 1]");
  if (layer_min_points < 1) fail("layer_min_points", ">= 1");
  if (ransac_iterations < 1) fail("ransac_iterations", ">= 1");
}

cv::Mat SegmentLabels(const cv::Mat& guide, const SegmentPlaneParams& prm) {
  CV_Assert(guide.depth() == CV_32F && (guide.channels() == 1 || guide.channels() == 3));
  cv::Mat img8;
  guide.convertTo(img8, guide.channels() == 3 ? CV_8UC3 : CV_8U);
  auto segmenter = cv::ximgproc::segmentation::createGraphSegmentation(
      0.8, static_cast<float>(prm.colour_k), std::max(1, prm.min_area_px));
  cv::Mat labels;
  segmenter->processImage(img8, labels);
  return labels;
}

int FitSegmentPlanes(const cv::Mat& guide, cv::Mat& disparity, float min_d, float max_d,
                     const SegmentPlaneParams& prm, const PixelCostView* left,
                     const PixelCostView* right) {
  prm.Check();
  if (prm.min_area_px == 0) return 0;
  return FitPlanesToSegments(SegmentLabels(guide, prm), disparity, min_d, max_d, prm, left, right);
}

namespace {

// Least-squares sums of a plane d = a x + b y + c (x, y relative to the image centre).
struct PlaneSums {
  double n = 0, x = 0, y = 0, d = 0, xx = 0, xy = 0, yy = 0, xd = 0, yd = 0;
  void Add(double px, double py, double pd) {
    n += 1; x += px; y += py; d += pd; xx += px * px; xy += px * py; yy += py * py;
    xd += px * pd; yd += py * pd;
  }
  bool Solve(double& a, double& b, double& c) const {
    cv::Matx33d m(xx, xy, x, xy, yy, y, x, y, n);
    cv::Vec3d r(xd, yd, d), sol;
    if (n < 3 || !cv::solve(m, r, sol, cv::DECOMP_CHOLESKY)) return false;
    a = sol[0]; b = sol[1]; c = sol[2];
    return true;
  }
};

}  // namespace

int FitPlanesToSegments(const cv::Mat& labels, cv::Mat& disparity, float min_d, float max_d,
                        const SegmentPlaneParams& prm, const PixelCostView* left,
                        const PixelCostView* right) {
  CV_Assert(disparity.type() == CV_32F && disparity.isContinuous() && labels.type() == CV_32S &&
            labels.size() == disparity.size());
  const int w = labels.cols, h = labels.rows;
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  const int regions = static_cast<int>(max_label) + 1;
  // Pixels of each region, by a counting sort of the labels.
  std::vector<int> start(regions + 1, 0);
  for (int y = 0; y < h; ++y) {
    const int* l = labels.ptr<int>(y);
    for (int x = 0; x < w; ++x) ++start[l[x] + 1];
  }
  for (int r = 0; r < regions; ++r) start[r + 1] += start[r];
  std::vector<int> order(labels.total());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int y = 0; y < h; ++y) {
      const int* l = labels.ptr<int>(y);
      for (int x = 0; x < w; ++x) order[fill[l[x]]++] = y * w + x;
    }
  }
  const cv::Mat input = disparity.clone();
  const float* in = input.ptr<float>();
  const double cx = 0.5 * (w - 1), cy = 0.5 * (h - 1);
  // The reliable estimates of each region (x, y relative to the image centre).
  std::vector<std::vector<cv::Point3f>> pts(regions);
  for (int r = 0; r < regions; ++r) {
    for (int k = start[r]; k < start[r + 1]; ++k) {
      const int i = order[k];
      if (std::isfinite(in[i])) pts[r].emplace_back(i % w - cx, i / w - cy, in[i]);
    }
  }
  // Each region's own plane; trusted when enough of the region supports it.
  std::vector<Plane> own(regions);
  std::vector<int> own_inliers(regions, 0);
  std::vector<char> trusted(regions, 0);
  cv::parallel_for_(cv::Range(0, regions), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      const int size = start[r + 1] - start[r];
      if (size == 0) continue;
      if (!FitRobust(pts[r], prm, prm.seed + static_cast<std::uint64_t>(r), own[r], own_inliers[r])) continue;
      trusted[r] = own_inliers[r] >= prm.min_support * size;
    }
  });
  // Region adjacency (4-neighbours).
  std::vector<std::vector<int>> adj(regions);
  for (int y = 0; y < h; ++y) {
    const int* l = labels.ptr<int>(y);
    const int* ln = y + 1 < h ? labels.ptr<int>(y + 1) : nullptr;
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w && l[x + 1] != l[x]) { adj[l[x]].push_back(l[x + 1]); adj[l[x + 1]].push_back(l[x]); }
      if (ln && ln[x] != l[x]) { adj[l[x]].push_back(ln[x]); adj[ln[x]].push_back(l[x]); }
    }
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  // Layers: from the best-supported trusted region, neighbours join while their reliable
  // estimates lie on the layer's plane (refitted after each join).
  std::vector<int> seeds;
  for (int r = 0; r < regions; ++r) if (trusted[r]) seeds.push_back(r);
  std::stable_sort(seeds.begin(), seeds.end(), [&](int a, int b) { return own_inliers[a] > own_inliers[b]; });
  std::vector<int> layer(regions, -1);
  std::vector<Plane> layer_plane;
  for (int seed : seeds) {
    if (layer[seed] >= 0) continue;
    const int id = static_cast<int>(layer_plane.size());
    Plane p = own[seed];
    p.cx = p.cy = 0.0;
    // own[seed] is centred on its own centroid: re-express relative to the image centre.
    p.c = own[seed].At(0.0, 0.0);
    PlaneSums sums;
    for (const auto& q : pts[seed]) if (std::abs(own[seed].At(q.x, q.y) - q.z) <= prm.inlier_px) sums.Add(q.x, q.y, q.z);
    layer[seed] = id;
    std::vector<int> queue = {seed};
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      for (int nb : adj[queue[qi]]) {
        if (layer[nb] >= 0) continue;
        const auto& np = pts[nb];
        if (static_cast<int>(np.size()) < prm.layer_min_points) continue;
        int in_count = 0;
        for (const auto& q : np) in_count += std::abs(p.At(q.x, q.y) - q.z) <= prm.inlier_px;
        if (in_count < prm.layer_fraction * np.size()) continue;
        for (const auto& q : np) if (std::abs(p.At(q.x, q.y) - q.z) <= prm.inlier_px) sums.Add(q.x, q.y, q.z);
        double a, b, c;
        if (sums.Solve(a, b, c)) { p.a = a; p.b = b; p.c = c; }
        layer[nb] = id;
        queue.push_back(nb);
      }
    }
    layer_plane.push_back(p);
  }
  float* out = disparity.ptr<float>();
  for (int r = 0; r < regions; ++r) {
    if (layer[r] < 0) continue;
    const Plane& p = layer_plane[layer[r]];
    for (int k = start[r]; k < start[r + 1]; ++k) {
      const int i = order[k];
      const float fit = static_cast<float>(std::clamp(p.At(i % w - cx, i / w - cy), double(min_d), double(max_d)));
      if (std::isfinite(in[i]) && std::abs(in[i] - fit) <= prm.inlier_px) out[i] = fit;
    }
  }
  if (left == nullptr || right == nullptr) return static_cast<int>(layer_plane.size());
  // Plane assignment by the matching cost (Klaus et al.): a region whose estimates the filtered
  // winner placed off as a whole (a dark patch of little texture: the filter carried its
  // neighbours' cost in) takes a neighbouring region's plane when the per-pixel similarity summed
  // over its reliable pixels is higher there than at its own estimates. Decided for all regions
  // from the same map.
  CV_Assert(left->grey.size() == disparity.size() && right->grey.size() == disparity.size());
  const cv::Mat after = disparity.clone();
  const float* af = after.ptr<float>();
  std::vector<Plane> fitted(regions);
  std::vector<char> has_plane(regions, 0);
  cv::parallel_for_(cv::Range(0, regions), [&](const cv::Range& range) {
    std::vector<cv::Point3f> p;
    for (int r = range.start; r < range.end; ++r) {
      p.clear();
      for (int k = start[r]; k < start[r + 1]; ++k) {
        const int i = order[k];
        if (std::isfinite(af[i])) p.emplace_back(i % w - cx, i / w - cy, af[i]);
      }
      has_plane[r] = FitAdaptive(p, prm, fitted[r]);
    }
  });
  cv::parallel_for_(cv::Range(0, regions), [&](const cv::Range& range) {
    for (int r = range.start; r < range.end; ++r) {
      double current = 0.0;
      int n = 0;
      for (int k = start[r]; k < start[r + 1]; ++k) {
        const int i = order[k];
        if (!std::isfinite(af[i])) continue;
        current += PixelSimilarityAt(*left, *right, i % w, i / w, af[i]);
        ++n;
      }
      if (n < prm.min_inliers) continue;
      double best = current;
      int winner = -1;
      for (int c : adj[r]) {
        if (!has_plane[c]) continue;
        double sum = 0.0;
        for (int k = start[r]; k < start[r + 1]; ++k) {
          const int i = order[k];
          if (!std::isfinite(af[i])) continue;
          const int x = i % w, y = i / w;
          const float d = static_cast<float>(std::clamp(fitted[c].At(x - cx, y - cy), double(min_d), double(max_d)));
          sum += PixelSimilarityAt(*left, *right, x, y, d);
        }
        if (sum > best) {
          best = sum;
          winner = c;
        }
      }
      if (winner < 0) continue;
      for (int k = start[r]; k < start[r + 1]; ++k) {
        const int i = order[k];
        if (!std::isfinite(af[i])) continue;
        out[i] = static_cast<float>(std::clamp(fitted[winner].At(i % w - cx, i / w - cy), double(min_d), double(max_d)));
      }
    }
  });
  return static_cast<int>(layer_plane.size());
}

}  // namespace fabricqa::stereo
