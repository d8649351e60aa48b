#include "core/calib/view_guidance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <opencv2/imgproc.hpp>

namespace fabricqa {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Spans ROS' camera_calibration asks for before it calls a parameter covered.
constexpr double kSpanX = 0.7, kSpanY = 0.7, kSpanSize = 0.4, kSpanSkew = 0.5;

double Angle(const cv::Point2d& a, const cv::Point2d& b, const cv::Point2d& c) {
  const cv::Point2d ab = a - b, cb = c - b;
  const double n = cv::norm(ab) * cv::norm(cb);
  if (n <= 0) return kPi / 2;
  return std::acos(std::clamp(ab.dot(cb) / n, -1.0, 1.0));
}

// up-left, up-right, down-right, down-left of the detection as the user sees it.
bool OuterCorners(const TargetDetection& d, cv::Point2d corners[4]) {
  const int n = static_cast<int>(d.image_points.size());
  if (n < 3) return false;
  // A whole grid (ids 0..n-1 in row-major order): its four corner points keep the perspective
  // that the skew measure needs.
  const bool grid = d.ids.size() == d.image_points.size() && !d.object_points.empty() &&
                    std::all_of(d.object_points.begin(), d.object_points.end(), [](const cv::Point3f& p) { return p.z == 0; });
  if (grid) {
    // Row length: the points of the first row share the object y of point 0.
    int cols = 0;
    while (cols < n && d.object_points[cols].y == d.object_points[0].y) ++cols;
    if (cols >= 2 && n % cols == 0 && n / cols >= 2) {
      corners[0] = d.image_points[0];
      corners[1] = d.image_points[cols - 1];
      corners[2] = d.image_points[n - 1];
      corners[3] = d.image_points[n - cols];
      return true;
    }
  }
  // Otherwise the extreme points along the image diagonals.
  double best[4] = {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                    -std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  for (const cv::Point2f& p : d.image_points) {
    const double s = p.x + p.y, t = p.x - p.y;
    if (s < best[0]) best[0] = s, corners[0] = p;
    if (t > best[1]) best[1] = t, corners[1] = p;
    if (s > best[2]) best[2] = s, corners[2] = p;
    if (t < best[3]) best[3] = t, corners[3] = p;
  }
  return true;
}

double ParamDistance(const ViewParams& a, const ViewParams& b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.size - b.size) + std::abs(a.skew - b.skew);
}

}  // namespace

ViewParams ComputeViewParams(const TargetDetection& d) {
  ViewParams out;
  cv::Point2d c[4];
  if (d.image_size.area() <= 0 || !OuterCorners(d, c)) return out;
  std::vector<cv::Point2f> quad(c, c + 4);
  const double area = std::abs(cv::contourArea(quad));
  const double border = std::sqrt(area);
  const double w = d.image_size.width, h = d.image_size.height;
  double mx = 0, my = 0;
  for (const cv::Point2f& p : d.image_points) mx += p.x, my += p.y;
  mx /= d.image_points.size(), my /= d.image_points.size();
  out.x = w > border ? std::clamp((mx - border / 2) / (w - border), 0.0, 1.0) : 0.5;
  out.y = h > border ? std::clamp((my - border / 2) / (h - border), 0.0, 1.0) : 0.5;
  out.size = std::sqrt(area / (w * h));
  // The image x axis may run either way along the grid's rows: the angle is the same.
  out.skew = std::min(1.0, 2 * std::abs(kPi / 2 - Angle(c[0], c[1], c[2])));
  return out;
}

double GuidanceProgress::Min() const { return std::min({x, y, size, skew}); }

GuidanceProgress ComputeProgress(const std::vector<ViewParams>& captured) {
  GuidanceProgress p;
  if (captured.empty()) return p;
  auto span = [&](double ViewParams::*field, double needed) {
    double lo = 1e9, hi = -1e9;
    for (const ViewParams& v : captured) lo = std::min(lo, v.*field), hi = std::max(hi, v.*field);
    return std::min(1.0, (hi - lo) / needed);
  };
  p.x = span(&ViewParams::x, kSpanX);
  p.y = span(&ViewParams::y, kSpanY);
  p.size = span(&ViewParams::size, kSpanSize);
  p.skew = span(&ViewParams::skew, kSpanSkew);
  return p;
}

CoverageGrid::CoverageGrid(int cols_in, int rows_in, cv::Size size)
    : cols(std::max(1, cols_in)), rows(std::max(1, rows_in)), image_size(size), counts(cols * rows, 0) {}

int CoverageGrid::CellOf(const cv::Point2f& p) const {
  if (image_size.area() <= 0 || p.x < 0 || p.y < 0 || p.x >= image_size.width || p.y >= image_size.height) return -1;
  const int cx = std::min(cols - 1, static_cast<int>(p.x * cols / image_size.width));
  const int cy = std::min(rows - 1, static_cast<int>(p.y * rows / image_size.height));
  return cy * cols + cx;
}

void CoverageGrid::Add(const std::vector<cv::Point2f>& points) {
  for (const cv::Point2f& p : points) {
    const int cell = CellOf(p);
    if (cell >= 0) ++counts[cell];
  }
}

int CoverageGrid::NewCells(const std::vector<cv::Point2f>& points) const {
  std::vector<char> hit(counts.size(), 0);
  for (const cv::Point2f& p : points) {
    const int cell = CellOf(p);
    if (cell >= 0 && counts[cell] == 0) hit[cell] = 1;
  }
  return static_cast<int>(std::count(hit.begin(), hit.end(), 1));
}

double CoverageGrid::CoveredFraction() const {
  if (counts.empty()) return 0;
  return double(std::count_if(counts.begin(), counts.end(), [](int c) { return c > 0; })) / counts.size();
}

cv::Point2f CoverageGrid::LargestGapCentre() const {
  int best = -1;
  double best_distance = -1;
  const bool any_covered = std::any_of(counts.begin(), counts.end(), [](int c) { return c > 0; });
  for (int i = 0; i < static_cast<int>(counts.size()); ++i) {
    if (counts[i] > 0) continue;
    double nearest = std::numeric_limits<double>::max();
    if (any_covered) {
      for (int j = 0; j < static_cast<int>(counts.size()); ++j) {
        if (counts[j] == 0) continue;
        nearest = std::min(nearest, std::hypot(i % cols - j % cols, i / cols - j / cols));
      }
    } else {
      // Nothing covered yet: the centre of the image is where to start.
      nearest = -std::hypot(i % cols - (cols - 1) / 2.0, i / cols - (rows - 1) / 2.0);
    }
    if (nearest > best_distance) best_distance = nearest, best = i;
  }
  if (best < 0) return {-1, -1};
  return {float((best % cols + 0.5) * image_size.width / cols), float((best / cols + 0.5) * image_size.height / rows)};
}

std::string GuidanceHintCode(GuidanceHint hint) {
  switch (hint) {
    case GuidanceHint::kShowTarget: return "show_target";
    case GuidanceHint::kHoldStill: return "hold_still";
    case GuidanceHint::kTiltMore: return "tilt_more";
    case GuidanceHint::kMoveCloser: return "move_closer";
    case GuidanceHint::kMoveFarther: return "move_farther";
    case GuidanceHint::kMoveLeft: return "move_left";
    case GuidanceHint::kMoveRight: return "move_right";
    case GuidanceHint::kMoveUp: return "move_up";
    case GuidanceHint::kMoveDown: return "move_down";
    case GuidanceHint::kEnoughViews: return "enough_views";
  }
  return "unknown";
}

double MeanPointMotion(const TargetDetection& previous, const TargetDetection& current) {
  constexpr double kFar = 1e9;
  if (previous.ids.empty() || current.ids.empty()) return kFar;
  std::map<int, cv::Point2f> before;
  for (std::size_t i = 0; i < previous.ids.size() && i < previous.image_points.size(); ++i)
    before[previous.ids[i]] = previous.image_points[i];
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < current.ids.size() && i < current.image_points.size(); ++i) {
    const auto it = before.find(current.ids[i]);
    if (it == before.end()) continue;
    sum += cv::norm(current.image_points[i] - it->second);
    ++n;
  }
  return n >= 3 ? sum / n : kFar;
}

bool AutoCaptureGate::IsNewView(const ViewParams& params, const TargetDetection& left, const TargetDetection& right,
                                const std::vector<ViewParams>& captured, const CoverageGrid& coverage_left,
                                const CoverageGrid& coverage_right) const {
  if (captured.empty()) return true;
  double nearest = std::numeric_limits<double>::max();
  for (const ViewParams& v : captured) nearest = std::min(nearest, ParamDistance(params, v));
  if (nearest > options_.min_param_distance) return true;
  return std::max(coverage_left.NewCells(left.image_points), coverage_right.NewCells(right.image_points)) >=
         options_.min_new_cells;
}

bool AutoCaptureGate::Update(const TargetDetection& left, const TargetDetection& right,
                             const std::vector<ViewParams>& captured, const CoverageGrid& coverage_left,
                             const CoverageGrid& coverage_right) {
  const bool found = left.quality.usable && right.quality.usable;
  if (!found) {
    have_last_ = false;
    still_count_ = 0;
    return false;
  }
  if (have_last_ && MeanPointMotion(last_left_, left) <= options_.still_px &&
      MeanPointMotion(last_right_, right) <= options_.still_px) {
    ++still_count_;
  } else {
    still_count_ = 1;  // this frame is the first of a possibly still run
  }
  last_left_ = left, last_right_ = right, have_last_ = true;
  if (still_count_ < options_.still_frames) return false;
  return IsNewView(ComputeViewParams(left), left, right, captured, coverage_left, coverage_right);
}

std::vector<GuidanceHint> ComputeHints(bool found_left, bool found_right, bool still,
                                       const std::vector<ViewParams>& captured, const CoverageGrid& coverage,
                                       bool planar, const GuidanceOptions& options) {
  std::vector<GuidanceHint> hints;
  if (!found_left || !found_right) hints.push_back(GuidanceHint::kShowTarget);
  else if (!still) hints.push_back(GuidanceHint::kHoldStill);
  const GuidanceProgress p = ComputeProgress(captured);
  const bool coverage_ok = coverage.CoveredFraction() >= options.enough_coverage;
  const bool enough = planar ? (static_cast<int>(captured.size()) >= options.min_views && p.Min() >= 1 && coverage_ok)
                             : (!captured.empty() && coverage_ok);
  if (enough) {
    hints.push_back(GuidanceHint::kEnoughViews);
    return hints;
  }
  if (planar && !captured.empty() && p.skew < 1) hints.push_back(GuidanceHint::kTiltMore);
  if (planar && !captured.empty() && p.size < 1) {
    double mean_size = 0;
    for (const ViewParams& v : captured) mean_size += v.size / captured.size();
    hints.push_back(mean_size < 0.5 ? GuidanceHint::kMoveCloser : GuidanceHint::kMoveFarther);
  }
  const cv::Point2f gap = coverage.LargestGapCentre();
  if (gap.x >= 0 && !captured.empty()) {
    // Towards the gap from the centre of what is covered so far, along the larger offset.
    double sx = 0, sy = 0, n = 0;
    for (int i = 0; i < static_cast<int>(coverage.counts.size()); ++i) {
      if (coverage.counts[i] == 0) continue;
      sx += (i % coverage.cols + 0.5) * coverage.image_size.width / coverage.cols;
      sy += (i / coverage.cols + 0.5) * coverage.image_size.height / coverage.rows;
      ++n;
    }
    const double dx = gap.x - sx / std::max(1.0, n), dy = gap.y - sy / std::max(1.0, n);
    if (std::abs(dx) / coverage.image_size.width >= std::abs(dy) / coverage.image_size.height)
      hints.push_back(dx < 0 ? GuidanceHint::kMoveLeft : GuidanceHint::kMoveRight);
    else
      hints.push_back(dy < 0 ? GuidanceHint::kMoveUp : GuidanceHint::kMoveDown);
  }
  return hints;
}

TargetDetection DetectOnPreview(const cv::Mat& frame, const TargetSpec& spec, int max_width_px) {
  if (frame.empty() || frame.cols <= max_width_px || max_width_px <= 0) return DetectTarget(frame, spec);
  const double f = double(max_width_px) / frame.cols;
  cv::Mat small;
  cv::resize(frame, small, cv::Size(), f, f, cv::INTER_AREA);
  TargetDetection d = DetectTarget(small, spec);
  // Pixel centres at integer coordinates on both grids.
  for (cv::Point2f& p : d.image_points) p = cv::Point2f(float((p.x + 0.5) / f - 0.5), float((p.y + 0.5) / f - 0.5));
  d.image_size = frame.size();
  return d;
}

}  // namespace fabricqa
