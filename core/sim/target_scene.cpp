#include "core/sim/target_scene.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>

#include "core/common/error.h"
#include "core/sim/procedural_noise.h"

namespace fabricqa::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kPaper = 0.85f, kInk = 0.04f;
const double kHalfSqrt2 = std::sqrt(0.5);

// Two-plane target: direction away from the fold within plane k (target frame), and the plane's
// normal towards the cameras.
cv::Vec3d TwoPlaneAway(int k) { return {0, k == 0 ? kHalfSqrt2 : -kHalfSqrt2, -kHalfSqrt2}; }
cv::Vec3d TwoPlaneNormal(int k) { return {0, k == 0 ? -kHalfSqrt2 : kHalfSqrt2, -kHalfSqrt2}; }

cv::Matx33d Rodrigues(const cv::Vec3d& r) {
  cv::Mat R;
  cv::Rodrigues(r, R);
  return cv::Matx33d(R);
}

}  // namespace

const std::vector<std::string>& SimTargetNames() {
  static const std::vector<std::string> names{"chessboard", "circles", "acircles", "twoplane-circles"};
  return names;
}

SimTargetSpec SimTargetSpec::DefaultFor(const std::string& type) {
  SimTargetSpec s;
  s.type = type;
  if (type == "chessboard") {
    s.cols = 9, s.rows = 6, s.spacing = 15;
  } else if (type == "circles") {
    s.cols = 9, s.rows = 6, s.spacing = 15, s.diameter = 7;
  } else if (type == "acircles") {
    s.cols = 4, s.rows = 11, s.spacing = 12, s.diameter = 7;
  } else {
    s.cols = 9, s.rows = 6, s.spacing = 15, s.diameter = 7, s.fold_offset = 6.5;
  }
  return s;
}

void SimTargetSpec::Check() const {
  const auto& names = SimTargetNames();
  CheckOption(std::find(names.begin(), names.end(), type) != names.end(), "target",
              "one of chessboard, circles, acircles, twoplane-circles");
  CheckOption(cols >= 2 && cols <= 40, "cols", "in [2, 40]");
  CheckOption(rows >= 2 && rows <= 40, "rows", "in [2, 40]");
  CheckOption(spacing >= 2 && spacing <= 100, "spacing", "in [2, 100] mm");
  if (type != "chessboard") {
    const double pitch = type == "acircles" ? spacing * std::sqrt(2.0) : spacing;
    CheckOption(diameter > 0.5 && diameter < 0.8 * pitch, "diameter",
                "positive and below 0.8 of the nearest circle distance (" + std::to_string(0.8 * pitch) + " mm)");
  }
  if (type == "twoplane-circles") {
    CheckOption(fold_offset >= 0.5 * diameter && fold_offset <= 50, "fold_offset",
                "at least half the diameter and at most 50 mm");
  }
}

void SimTargetSpec::Describe(OptionSet& set) {
  set.Add("target", &type, "calibration target", SimTargetNames());
  set.Add("cols", &cols, "chessboard inner corners / circles per row / two-plane columns along the fold", 2, 40);
  set.Add("rows", &rows, "chessboard inner corners / circles per column / two-plane rows per plane", 2, 40);
  set.Add("spacing", &spacing, "square side or circle pitch (mm)", 2, 100);
  set.Add("diameter", &diameter, "circle diameter (mm)", 0.5, 80);
  set.Add("fold_offset", &fold_offset, "two-plane target: first row's centres from the fold (mm)", 0, 50);
}

std::string SimTargetSpec::Text() const {
  char buffer[160];
  if (type == "chessboard") {
    std::snprintf(buffer, sizeof buffer, "chessboard %dx%d inner corners, %.3g mm squares", cols, rows, spacing);
  } else if (type == "twoplane-circles") {
    std::snprintf(buffer, sizeof buffer, "twoplane-circles %dx%d per plane, %.3g mm circles, %.3g mm pitch, %.3g mm fold offset",
                  cols, rows, diameter, spacing, fold_offset);
  } else {
    std::snprintf(buffer, sizeof buffer, "%s %dx%d, %.3g mm circles, %.3g mm pitch", type.c_str(), cols, rows, diameter, spacing);
  }
  return buffer;
}

std::vector<cv::Point3d> SimTargetObjectPoints(const SimTargetSpec& spec) {
  std::vector<cv::Point3d> points;
  const double s = spec.spacing;
  if (spec.type == "twoplane-circles") {
    for (int k = 0; k < 2; ++k)
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) {
          const double x = (c - 0.5 * (spec.cols - 1)) * s, rho = spec.fold_offset + r * s;
          const cv::Vec3d p = cv::Vec3d(x, 0, 0) + rho * TwoPlaneAway(k);
          points.emplace_back(p[0], p[1], p[2]);
        }
    return points;
  }
  for (int i = 0; i < spec.rows; ++i)
    for (int j = 0; j < spec.cols; ++j)
      points.emplace_back(spec.type == "acircles" ? (2 * j + i % 2) * s : j * s, i * s, 0.0);
  return points;
}

TargetScene::TargetScene(const SimTargetSpec& spec, const TargetPose& pose, uint64_t seed)
    : spec_(spec), pose_(pose), table_seed_(seed) {
  spec.Check();
  const double s = spec.spacing;
  if (spec.type == "chessboard") {
    // (cols + 1) x (rows + 1) squares around the inner corners, and a one-square white margin.
    board_ = {-2 * s, -2 * s, (spec.cols + 3) * s, (spec.rows + 3) * s};
  } else if (spec.type == "circles") {
    board_ = {-s, -s, (spec.cols + 1) * s, (spec.rows + 1) * s};
  } else if (spec.type == "acircles") {
    board_ = {-s, -s, (2 * spec.cols + 1) * s, (spec.rows + 1) * s};
  } else {
    const double half = 0.5 * (spec.cols - 1) * s + s;
    board_ = {-half, 0, 2 * half, spec.fold_offset + (spec.rows - 1) * s + s};
  }
}

std::vector<cv::Vec3d> TargetScene::WorldPoints() const {
  std::vector<cv::Vec3d> out;
  for (const cv::Point3d& p : SimTargetObjectPoints(spec_)) out.push_back(pose_.R * cv::Vec3d(p.x, p.y, p.z) + pose_.t);
  return out;
}

float TargetScene::PatternAlbedo(const cv::Vec3d& p, int part) const {
  const double s = spec_.spacing, r = 0.5 * spec_.diameter;
  if (spec_.type == "chessboard") {
    const double x = p[0], y = p[1];
    if (x < -s || y < -s || x >= spec_.cols * s || y >= spec_.rows * s) return kPaper;  // margin
    const int i = static_cast<int>(std::floor(x / s)), j = static_cast<int>(std::floor(y / s));
    return ((i + j) & 1) == 0 ? kInk : kPaper;
  }
  if (spec_.type == "circles") {
    const int j = std::clamp(static_cast<int>(std::lround(p[0] / s)), 0, spec_.cols - 1);
    const int i = std::clamp(static_cast<int>(std::lround(p[1] / s)), 0, spec_.rows - 1);
    return std::hypot(p[0] - j * s, p[1] - i * s) < r ? kInk : kPaper;
  }
  if (spec_.type == "acircles") {
    const int i0 = static_cast<int>(std::lround(p[1] / s));
    for (int i = std::max(0, i0 - 1); i <= std::min(spec_.rows - 1, i0 + 1); ++i) {
      const int j = std::clamp(static_cast<int>(std::lround((p[0] / s - i % 2) / 2)), 0, spec_.cols - 1);
      if (std::hypot(p[0] - (2 * j + i % 2) * s, p[1] - i * s) < r) return kInk;
    }
    return kPaper;
  }
  // Two-plane: p is (x along the fold, distance from it) on plane `part`.
  (void)part;
  const int c = std::clamp(static_cast<int>(std::lround(p[0] / s + 0.5 * (spec_.cols - 1))), 0, spec_.cols - 1);
  const int row = std::clamp(static_cast<int>(std::lround((p[1] - spec_.fold_offset) / s)), 0, spec_.rows - 1);
  const double cx = (c - 0.5 * (spec_.cols - 1)) * s, cy = spec_.fold_offset + row * s;
  return std::hypot(p[0] - cx, p[1] - cy) < r ? kInk : kPaper;
}

bool TargetScene::Intersect(const cv::Vec3d& o, const cv::Vec3d& d, SurfaceHit& hit) const {
  // In the target frame.
  const cv::Vec3d ot = pose_.R.t() * (o - pose_.t), dt = pose_.R.t() * d;
  double best = std::numeric_limits<double>::infinity();
  if (spec_.planar()) {
    if (std::abs(dt[2]) > 1e-12) {
      const double s = -ot[2] / dt[2];
      const cv::Vec3d p = ot + s * dt;
      if (s > 0 && board_.contains({p[0], p[1]}) && p[0] < board_.x + board_.width && p[1] < board_.y + board_.height) {
        best = s;
        hit.part = 0;
        hit.normal = pose_.R * cv::Vec3d(0, 0, dt[2] > 0 ? -1.0 : 1.0);
      }
    }
  } else {
    for (int k = 0; k < 2; ++k) {
      const cv::Vec3d n = TwoPlaneNormal(k);
      const double denom = n.dot(dt);
      if (std::abs(denom) < 1e-12) continue;
      const double s = -n.dot(ot) / denom;
      if (!(s > 0) || s >= best) continue;
      const cv::Vec3d p = ot + s * dt;
      const double rho = p.dot(TwoPlaneAway(k));
      if (rho < 0 || rho > board_.height || std::abs(p[0]) > 0.5 * board_.width) continue;
      best = s;
      hit.part = k;
      hit.normal = pose_.R * (denom < 0 ? n : -n);
    }
  }
  // The table (h = 0) below.
  const double s_table = d[2] > 1e-12 ? -o[2] / d[2] : -1;
  if (best < std::numeric_limits<double>::infinity() && (s_table < 0 || best <= s_table)) {
    hit.distance = best;
    hit.point = o + best * d;
    hit.surface = 1;
    return true;
  }
  if (s_table < 0) return false;
  hit.distance = s_table;
  hit.point = o + s_table * d;
  hit.normal = {0, 0, -1};
  hit.surface = 0;
  hit.part = 0;
  return true;
}

cv::Vec3f TargetScene::Albedo(const SurfaceHit& hit, double footprint_mm) const {
  if (hit.surface == 0) return TableAlbedo(hit.point[0], hit.point[1], footprint_mm, table_seed_);
  const cv::Vec3d p = pose_.R.t() * (hit.point - pose_.t);
  float a;
  if (spec_.planar()) {
    a = PatternAlbedo(p, 0);
  } else {
    a = PatternAlbedo(cv::Vec3d(p[0], p.dot(TwoPlaneAway(hit.part)), 0), hit.part);
  }
  return {a, a, a};
}

bool TargetVisible(const VirtualRig& rig, const SimTargetSpec& spec, const TargetPose& pose, double margin_px) {
  TargetScene scene(spec, pose);
  // The board's corners too, so the white margin that detectors need is in view.
  std::vector<cv::Vec3d> points = scene.WorldPoints();
  const double s = spec.spacing;
  const std::vector<cv::Point3d> object = SimTargetObjectPoints(spec);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& p : object) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  if (spec.planar()) {
    const double m = spec.type == "chessboard" ? 1.5 * s : 0.8 * s;
    for (double x : {x0 - m, x1 + m})
      for (double y : {y0 - m, y1 + m}) points.push_back(pose.R * cv::Vec3d(x, y, 0) + pose.t);
  }
  for (int c = 0; c < 2; ++c) {
    const VirtualCamera& cam = rig.camera(c);
    const cv::Vec3d centre = cam.center_world();
    for (const cv::Vec3d& p : points) {
      if (cam.ToCamera(p)[2] <= 1) return false;
      const cv::Point2d px = cam.Project(p);
      if (px.x < margin_px || px.y < margin_px || px.x > cam.image_size.width - 1 - margin_px ||
          px.y > cam.image_size.height - 1 - margin_px)
        return false;
      (void)centre;
    }
  }
  return true;
}

std::vector<TargetPose> RandomTargetPoses(const VirtualRig& rig, const SimTargetSpec& spec, int views, uint64_t seed) {
  spec.Check();
  CheckOption(views >= 1 && views <= 200, "views", "in [1, 200]");
  SimRng rng(SplitMix64(seed ^ 0x7A6E7ull));
  const std::vector<cv::Point3d> object = SimTargetObjectPoints(spec);
  cv::Point3d centre(0, 0, 0);
  for (const auto& p : object) centre += p * (1.0 / object.size());
  const double margin = 0.03 * rig.image_size().width;
  std::vector<TargetPose> poses;
  for (int v = 0; v < views; ++v) {
    bool found = false;
    for (int attempt = 0; attempt < 2000 && !found; ++attempt) {
      // Milder poses when the first tries fail, so big targets still find a place.
      const double mild = attempt < 1000 ? 1.0 : 0.4;
      const double max_tilt = (spec.planar() ? 30.0 : 12.0) * mild * kPi / 180;
      const double yaw = rng.Uniform(-20, 20) * mild * kPi / 180;
      const double axis = rng.Uniform(0, 2 * kPi), tilt = max_tilt * std::sqrt(rng.Uniform());
      const cv::Matx33d R = Rodrigues({0, 0, yaw}) * Rodrigues({tilt * std::cos(axis), tilt * std::sin(axis), 0});
      const double lift = spec.planar() ? rng.Uniform(20, 80) : rng.Uniform(10, 40);
      const cv::Vec3d where(rng.Uniform(-40, 40) * mild, rng.Uniform(-30, 30) * mild, -lift);
      TargetPose pose;
      pose.R = R;
      pose.t = where - R * cv::Vec3d(centre.x, centre.y, centre.z);
      // The whole target must stay above the table.
      bool above = true;
      for (const auto& p : object) above = above && (R * cv::Vec3d(p.x, p.y, p.z) + pose.t)[2] < -2;
      if (above && TargetVisible(rig, spec, pose, margin)) {
        poses.push_back(pose);
        found = true;
      }
    }
    if (!found) {
      ThrowUsage("target '" + spec.Text() + "' does not fit in both cameras' views at the simulated rig's geometry; "
                 "use fewer rows/columns or a smaller --spacing");
    }
  }
  return poses;
}

}  // namespace fabricqa::sim
