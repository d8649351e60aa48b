// Circle targets: blob detection sized for the image, sub-pixel centres, and the grid orderings
// (OpenCV's findCirclesGrid for planar grids, our own row finder for the two-plane target, which
// findCirclesGrid cannot read because its two grids are not related by one homography).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/target_detection_internal.h"
#include "core/calib/targets.h"

namespace fabricqa {
namespace {

// Hands findCirclesGrid blobs we already found (and refined the sizes of) instead of letting it
// run its own 25..5000 px^2 detector.
class CachedKeypoints : public cv::Feature2D {
 public:
  explicit CachedKeypoints(std::vector<cv::KeyPoint> keypoints) : keypoints_(std::move(keypoints)) {}
  void detect(cv::InputArray, std::vector<cv::KeyPoint>& keypoints, cv::InputArray = cv::noArray()) override {
    keypoints = keypoints_;
  }

 private:
  std::vector<cv::KeyPoint> keypoints_;
};

float Bilinear(const cv::Mat& grey, float x, float y) {
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= grey.cols || y0 + 1 >= grey.rows) return -1.f;
  const float ax = x - x0, ay = y - y0;
  const uchar* r0 = grey.ptr<uchar>(y0);
  const uchar* r1 = grey.ptr<uchar>(y0 + 1);
  return (1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x0 + 1]) + ay * ((1 - ax) * r1[x0] + ax * r1[x0 + 1]);
}

struct EdgeFit {
  bool ok = false;
  cv::Point2f centre;
  double edge_width = -1;
};

// Casts rays from the approximate centre, finds where each crosses the level half-way between the
// dark inside and the bright surround (linear interpolation: sub-pixel), and fits an ellipse to
// those edge points. The half-level crossing of a symmetrically blurred edge is unbiased.
EdgeFit FitEllipseToEdge(const cv::Mat& grey, cv::Point2f centre, float radius) {
  EdgeFit fit;
  constexpr int kRays = 96;
  const float step = std::max(0.2f, radius / 60.f);
  const float t_max = 1.7f * radius;
  const int samples = int(t_max / step) + 1;
  std::vector<float> profile(samples);
  for (int pass = 0; pass < 2; ++pass) {
    // Levels from the profile ends: inside < 0.35 r, surround beyond 1.4 r.
    std::vector<std::vector<float>> profiles(kRays);
    double inner_sum = 0, outer_sum = 0;
    int inner_n = 0, outer_n = 0;
    for (int k = 0; k < kRays; ++k) {
      const float a = float(2 * CV_PI * k / kRays);
      const float dx = std::cos(a), dy = std::sin(a);
      auto& p = profiles[k];
      p.resize(samples);
      for (int i = 0; i < samples; ++i) {
        const float t = i * step;
        p[i] = Bilinear(grey, centre.x + t * dx, centre.y + t * dy);
        if (p[i] < 0) continue;
        if (t < 0.35f * radius) inner_sum += p[i], ++inner_n;
        else if (t > 1.4f * radius) outer_sum += p[i], ++outer_n;
      }
    }
    if (inner_n == 0 || outer_n == 0) return fit;
    const float inner = float(inner_sum / inner_n), outer = float(outer_sum / outer_n);
    if (outer - inner < 10) return fit;  // no contrast: not a circle edge
    const float mid = 0.5f * (inner + outer);
    const float lo = inner + 0.1f * (outer - inner), hi = inner + 0.9f * (outer - inner);
    std::vector<cv::Point2f> edge;
    double width_sum = 0;
    int width_n = 0;
    for (int k = 0; k < kRays; ++k) {
      const auto& p = profiles[k];
      const float a = float(2 * CV_PI * k / kRays);
      const float dx = std::cos(a), dy = std::sin(a);
      int cross = -1;
      for (int i = 1; i < samples; ++i) {
        if (p[i - 1] < 0 || p[i] < 0) break;
        if (p[i - 1] < mid && p[i] >= mid) { cross = i; break; }
      }
      if (cross < 0) continue;
      const float t = step * (cross - 1 + (mid - p[cross - 1]) / (p[cross] - p[cross - 1]));
      edge.emplace_back(centre.x + t * dx, centre.y + t * dy);
      int i10 = cross - 1, i90 = cross;
      while (i10 > 0 && p[i10] > lo) --i10;
      while (i90 + 1 < samples && p[i90] >= 0 && p[i90] < hi) ++i90;
      if (p[i10] <= lo && p[i90] >= hi) {
        const float t10 = step * (i10 + (lo - p[i10]) / std::max(1e-3f, p[i10 + 1] - p[i10]));
        const float t90 = step * (i90 - 1 + (hi - p[i90 - 1]) / std::max(1e-3f, p[i90] - p[i90 - 1]));
        width_sum += t90 - t10;
        ++width_n;
      }
    }
    if (int(edge.size()) < kRays * 2 / 3) return fit;
    const cv::RotatedRect e = cv::fitEllipseDirect(edge);
    if (!std::isfinite(e.center.x) || !std::isfinite(e.center.y) || cv::norm(e.center - centre) > radius) return fit;
    centre = e.center;
    fit.ok = true;
    fit.centre = centre;
    fit.edge_width = width_n > 0 ? width_sum / width_n : -1;
  }
  return fit;
}

// Grey-weighted centroid of the darkness inside 1.35 r: for an anti-aliased or blurred ellipse this
// is its area centroid, i.e. its centre.
EdgeFit MomentsCentre(const cv::Mat& grey, cv::Point2f centre, float radius) {
  EdgeFit fit;
  const float reach = 1.35f * radius;
  const cv::Rect box = cv::Rect(cvFloor(centre.x - reach), cvFloor(centre.y - reach), cvCeil(2 * reach) + 2,
                                cvCeil(2 * reach) + 2) & cv::Rect(0, 0, grey.cols, grey.rows);
  if (box.area() == 0) return fit;
  // Surround level from the ring between 1.45 r and 1.7 r, inside level from the core.
  double outer = 0, inner = 0;
  int on = 0, in = 0;
  const cv::Rect wide = cv::Rect(cvFloor(centre.x - 1.7f * radius), cvFloor(centre.y - 1.7f * radius),
                                 cvCeil(3.4f * radius) + 2, cvCeil(3.4f * radius) + 2) & cv::Rect(0, 0, grey.cols, grey.rows);
  for (int y = wide.y; y < wide.br().y; ++y)
    for (int x = wide.x; x < wide.br().x; ++x) {
      const float r = float(cv::norm(cv::Point2f(float(x), float(y)) - centre));
      const uchar v = grey.at<uchar>(y, x);
      if (r > 1.45f * radius && r < 1.7f * radius) outer += v, ++on;
      else if (r < 0.4f * radius) inner += v, ++in;
    }
  if (on == 0 || in == 0) return fit;
  outer /= on;
  inner /= in;
  if (outer - inner < 10) return fit;
  double sw = 0, sx = 0, sy = 0;
  for (int y = box.y; y < box.br().y; ++y)
    for (int x = box.x; x < box.br().x; ++x) {
      if (cv::norm(cv::Point2f(float(x), float(y)) - centre) > reach) continue;
      const double w = std::clamp((outer - grey.at<uchar>(y, x)) / (outer - inner), 0.0, 1.0);
      sw += w, sx += w * x, sy += w * y;
    }
  if (sw <= 0) return fit;
  fit.ok = true;
  fit.centre = cv::Point2f(float(sx / sw), float(sy / sw));
  return fit;
}

std::vector<float> RadiiFor(const std::vector<cv::Point2f>& centres, const std::vector<cv::KeyPoint>& blobs) {
  std::vector<float> radii;
  for (const auto& c : centres) {
    float best = 1e30f, size = 0;
    for (const auto& b : blobs) {
      const float d = float(cv::norm(b.pt - c));
      if (d < best) best = d, size = b.size;
    }
    radii.push_back(0.5f * size);
  }
  return radii;
}

std::vector<cv::KeyPoint> ConsistentSizes(const std::vector<cv::KeyPoint>& blobs) {
  if (blobs.size() < 3) return blobs;
  std::vector<float> sizes;
  for (const auto& b : blobs) sizes.push_back(b.size);
  std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
  const float median = sizes[sizes.size() / 2];
  std::vector<cv::KeyPoint> kept;
  for (const auto& b : blobs)
    if (b.size > 0.5f * median && b.size < 2.0f * median) kept.push_back(b);
  return kept;
}

double MeanPositive(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (x > 0) s += x, ++n;
  return n ? s / n : -1;
}

}  // namespace

std::vector<cv::KeyPoint> DetectCircleBlobs(const cv::Mat& grey, bool dark_on_light) {
  // Above ~4 MP the blobs are found on a half-size copy (4x less work); the centres are refined
  // at full resolution afterwards anyway.
  const bool halve = grey.total() > 4'000'000;
  cv::Mat work = grey;
  if (halve) cv::resize(grey, work, cv::Size(grey.cols / 2, grey.rows / 2), 0, 0, cv::INTER_AREA);
  const double area = double(work.total());
  cv::SimpleBlobDetector::Params p;
  p.filterByColor = true;
  p.blobColor = dark_on_light ? 0 : 255;
  p.minThreshold = 30;
  p.maxThreshold = 230;
  p.thresholdStep = 10;
  p.minRepeatability = 2;
  p.filterByArea = true;
  p.minArea = float(std::max(9.0, area * 1.5e-6));
  p.maxArea = float(area * 0.02);
  p.minDistBetweenBlobs = float(std::max(3.0, std::sqrt(area) * 0.002));
  p.filterByCircularity = true;
  p.minCircularity = 0.6f;
  p.filterByInertia = true;
  p.minInertiaRatio = 0.15f;  // 45 deg two-plane circles and oblique views are elongated
  p.filterByConvexity = true;
  p.minConvexity = 0.85f;
  std::vector<cv::KeyPoint> blobs;
  cv::SimpleBlobDetector::create(p)->detect(work, blobs);
  if (halve) {
    for (auto& b : blobs) {
      b.pt = cv::Point2f((b.pt.x + 0.5f) * 2 - 0.5f, (b.pt.y + 0.5f) * 2 - 0.5f);
      b.size *= 2;
    }
  }
  return blobs;
}

std::vector<bool> RefineCircleCentres(const cv::Mat& grey, std::vector<cv::Point2f>& centres,
                                      const std::vector<float>& radius_px, CircleCentreMethod method,
                                      double* mean_edge_width_px) {
  std::vector<bool> ok(centres.size(), method == CircleCentreMethod::kBlob);
  std::vector<double> widths(centres.size(), -1);
  cv::parallel_for_(cv::Range(0, int(centres.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      const float r = std::max(1.5f, radius_px[i]);
      const EdgeFit edge = FitEllipseToEdge(grey, centres[i], r);
      widths[i] = edge.edge_width;
      if (method == CircleCentreMethod::kEllipseFit) {
        if (edge.ok) centres[i] = edge.centre, ok[i] = true;
      } else if (method == CircleCentreMethod::kMoments) {
        const EdgeFit m = MomentsCentre(grey, edge.ok ? edge.centre : centres[i], r);
        if (m.ok) centres[i] = m.centre, ok[i] = true;
      }
    }
  });
  if (mean_edge_width_px) *mean_edge_width_px = MeanPositive(widths);
  return ok;
}

bool OrderTwoPlanePoints(const std::vector<cv::Point2f>& pts, const TargetSpec& spec, std::vector<cv::Point2f>& ordered,
                         std::string* reason) {
  const int n = int(pts.size());
  const int need = 2 * spec.cols * spec.rows;
  auto fail = [&](const std::string& why) {
    if (reason) *reason = why;
    return false;
  };
  if (n < need) {
    return fail("two-plane target not found: " + std::to_string(n) + " circles seen, " + std::to_string(need) +
                " needed (both planes fully in view?)");
  }
  auto nearest = [&](cv::Point2f q, int& best) {
    double bd = 1e30;
    best = -1;
    for (int k = 0; k < n; ++k) {
      const double d = cv::norm(pts[k] - q);
      if (d < bd) bd = d, best = k;
    }
    return bd;
  };
  // Rows along the fold are straight lines of `cols` evenly spaced circles: walk chains from every
  // point towards each of its nearest neighbours and keep the chains of exactly that length.
  struct Chain {
    std::vector<int> idx;
    double angle;
  };
  std::vector<Chain> chains;
  std::set<std::vector<int>> seen;
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<double, int>> near;
    for (int j = 0; j < n; ++j)
      if (j != i) near.emplace_back(cv::norm(pts[j] - pts[i]), j);
    std::partial_sort(near.begin(), near.begin() + std::min<int>(6, int(near.size())), near.end());
    for (int k = 0; k < std::min<int>(6, int(near.size())); ++k) {
      const int j = near[k].second;
      std::vector<int> chain = {i, j};
      auto walk = [&](std::vector<int>& c, int from, cv::Point2f step) {
        int cur = from;
        while (int(c.size()) <= spec.cols) {
          int next;
          const double d = nearest(pts[cur] + step, next);
          if (d > 0.25 * cv::norm(step) || std::find(c.begin(), c.end(), next) != c.end()) break;
          c.push_back(next);
          step = pts[next] - pts[cur];
          cur = next;
        }
      };
      walk(chain, j, pts[j] - pts[i]);
      std::vector<int> back = {i};
      walk(back, i, pts[i] - pts[j]);
      std::vector<int> full(back.rbegin(), back.rend() - 1);
      full.insert(full.end(), chain.begin(), chain.end());
      if (int(full.size()) != spec.cols) continue;
      std::vector<int> key = full;
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) continue;
      const cv::Point2f d = pts[full.back()] - pts[full.front()];
      double a = std::atan2(d.y, d.x);
      if (a < 0) a += CV_PI;
      if (a >= CV_PI) a -= CV_PI;
      chains.push_back({full, a});
    }
  }
  if (chains.empty()) return fail("two-plane target not found: no row of " + std::to_string(spec.cols) + " circles");
  // The rows share one direction (up to perspective); diagonals that happen to have `cols` circles
  // do not.
  auto angle_diff = [](double a, double b) {
    double d = std::abs(a - b);
    return std::min(d, CV_PI - d);
  };
  int best = 0, best_count = -1;
  for (int i = 0; i < int(chains.size()); ++i) {
    int count = 0;
    for (const auto& c : chains) count += angle_diff(c.angle, chains[i].angle) < 15 * CV_PI / 180;
    if (count > best_count) best_count = count, best = i;
  }
  std::vector<Chain> rows;
  std::vector<bool> used(n, false);
  for (const auto& c : chains) {
    if (angle_diff(c.angle, chains[best].angle) >= 15 * CV_PI / 180) continue;
    if (std::any_of(c.idx.begin(), c.idx.end(), [&](int k) { return used[k]; })) continue;
    for (int k : c.idx) used[k] = true;
    rows.push_back(c);
  }
  if (int(rows.size()) != 2 * spec.rows) {
    return fail("two-plane target not found: " + std::to_string(rows.size()) + " rows of " + std::to_string(spec.cols) +
                " circles along the fold, " + std::to_string(2 * spec.rows) + " expected");
  }
  // Orient all rows like the first, then order them across: see TargetObjectPoints for the frame.
  const cv::Point2f u0 = pts[rows[0].idx.back()] - pts[rows[0].idx.front()];
  cv::Point2f u(0, 0);
  for (auto& r : rows) {
    const cv::Point2f d = pts[r.idx.back()] - pts[r.idx.front()];
    if (d.dot(u0) < 0) std::reverse(r.idx.begin(), r.idx.end());
    u += pts[r.idx.back()] - pts[r.idx.front()];
  }
  // The target's 180 deg twin (swap the planes, reverse the columns) is the same geometry; fix the
  // choice so left and right views agree: columns run towards the image's right (down if upright).
  if (std::abs(u.x) >= std::abs(u.y) ? u.x < 0 : u.y < 0) {
    u = -u;
    for (auto& r : rows) std::reverse(r.idx.begin(), r.idx.end());
  }
  u *= float(1.0 / cv::norm(u));
  const cv::Point2f normal(-u.y, u.x);
  auto across = [&](const Chain& r) {
    double s = 0;
    for (int k : r.idx) s += pts[k].dot(normal);
    return s / r.idx.size();
  };
  std::sort(rows.begin(), rows.end(), [&](const Chain& a, const Chain& b) { return across(a) < across(b); });
  ordered.assign(need, cv::Point2f());
  const int per_plane = spec.cols * spec.rows;
  for (int k = 0; k < 2 * spec.rows; ++k) {
    const int plane = k < spec.rows ? 1 : 0;
    const int row = plane == 1 ? spec.rows - 1 - k : k - spec.rows;
    for (int c = 0; c < spec.cols; ++c) ordered[plane * per_plane + row * spec.cols + c] = pts[rows[k].idx[c]];
  }
  // Each plane must be one projective grid.
  for (int plane = 0; plane < 2; ++plane) {
    std::vector<cv::Point2f> local, image;
    for (int id = plane * per_plane; id < (plane + 1) * per_plane; ++id) {
      local.push_back(TwoPlaneLocalPoint(spec, id));
      image.push_back(ordered[id]);
    }
    const cv::Mat H = cv::findHomography(local, image, 0);
    if (H.empty()) return fail("two-plane target not found: plane " + std::to_string(plane) + " is degenerate");
    std::vector<cv::Point2f> back;
    cv::perspectiveTransform(local, back, H);
    const double pitch_px = cv::norm(image[1] - image[0]);
    for (int i = 0; i < per_plane; ++i) {
      if (cv::norm(back[i] - image[i]) > 0.2 * pitch_px) {
        return fail("two-plane target not found: the circles of plane " + std::to_string(plane) +
                    " do not form a regular grid");
      }
    }
  }
  return true;
}

namespace calib_internal {

TargetDetection DetectCircleGrid(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options) {
  TargetDetection d;
  const std::vector<cv::KeyPoint> blobs = ConsistentSizes(DetectCircleBlobs(grey, true));
  const cv::Size pattern(spec.cols, spec.rows);
  std::vector<cv::Point2f> centres;
  const int flags = spec.type == TargetType::kAsymmetricCircles ? cv::CALIB_CB_ASYMMETRIC_GRID : cv::CALIB_CB_SYMMETRIC_GRID;
  bool found = false;
  try {
    found = cv::findCirclesGrid(grey, pattern, centres, flags, cv::makePtr<CachedKeypoints>(blobs));
  } catch (const cv::Exception&) {
    found = false;
  }
  if (!found) {
    d.quality.reason = std::string(spec.type == TargetType::kAsymmetricCircles ? "asymmetric" : "symmetric") +
                       " circle grid " + std::to_string(spec.cols) + " x " + std::to_string(spec.rows) +
                       " not found (" + std::to_string(blobs.size()) + " circles seen)";
    return d;
  }
  // The symmetric grid's 180 deg twin is the same geometry; the asymmetric one's (odd rows) is not,
  // and findCirclesGrid already orders it uniquely.
  if (spec.type == TargetType::kCircles) CanonicalGridOrder(centres);
  const std::vector<float> radii = RadiiFor(centres, blobs);
  double width = -1;
  const std::vector<bool> ok = RefineCircleCentres(grey, centres, radii, options.CentreMethod(), &width);
  const std::vector<cv::Point3f> object = TargetObjectPoints(spec);
  for (int i = 0; i < int(centres.size()); ++i) {
    if (!ok[i]) continue;
    d.image_points.push_back(centres[i]);
    d.object_points.push_back(object[i]);
    d.ids.push_back(i);
  }
  d.quality.edge_width_px = width;
  if (int(d.ids.size()) < spec.PointCount() * 3 / 4) {
    d.quality.reason = "circle grid found but only " + std::to_string(d.ids.size()) + " of " +
                       std::to_string(spec.PointCount()) + " circle edges could be fitted (blur or glare?)";
    d.image_points.clear();
    return d;
  }
  JudgeQuality(grey, spec, options, d);
  return d;
}

TargetDetection DetectTwoPlane(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options) {
  TargetDetection d;
  const std::vector<cv::KeyPoint> blobs = ConsistentSizes(DetectCircleBlobs(grey, true));
  std::vector<cv::Point2f> pts;
  for (const auto& b : blobs) pts.push_back(b.pt);
  std::vector<cv::Point2f> ordered;
  if (!OrderTwoPlanePoints(pts, spec, ordered, &d.quality.reason)) return d;
  const std::vector<float> radii = RadiiFor(ordered, blobs);
  double width = -1;
  const std::vector<bool> ok = RefineCircleCentres(grey, ordered, radii, options.CentreMethod(), &width);
  const std::vector<cv::Point3f> object = TargetObjectPoints(spec);
  for (int i = 0; i < int(ordered.size()); ++i) {
    if (!ok[i]) continue;
    d.image_points.push_back(ordered[i]);
    d.object_points.push_back(object[i]);
    d.ids.push_back(i);
  }
  d.quality.edge_width_px = width;
  if (int(d.ids.size()) < spec.PointCount() * 3 / 4) {
    d.quality.reason = "two-plane target found but only " + std::to_string(d.ids.size()) + " of " +
                       std::to_string(spec.PointCount()) + " circle edges could be fitted (blur or glare?)";
    d.image_points.clear();
    return d;
  }
  JudgeQuality(grey, spec, options, d);
  return d;
}

}  // namespace calib_internal
}  // namespace fabricqa
