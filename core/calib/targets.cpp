#include "core/calib/targets.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/target_detection_internal.h"
#include "core/common/error.h"

namespace fabricqa {

std::string TargetTypeName(TargetType type) {
  switch (type) {
    case TargetType::kChessboard: return "chessboard";
    case TargetType::kCircles: return "circles";
    case TargetType::kAsymmetricCircles: return "acircles";
    case TargetType::kTwoPlaneCircles: return "twoplane-circles";
    case TargetType::kCharuco: return "charuco";
  }
  return "?";
}

TargetType ParseTargetType(const std::string& name) {
  for (TargetType t : {TargetType::kChessboard, TargetType::kCircles, TargetType::kAsymmetricCircles,
                       TargetType::kTwoPlaneCircles, TargetType::kCharuco}) {
    if (name == TargetTypeName(t)) return t;
  }
  ThrowUsage("unknown target '" + name +
             "': use chessboard, circles, acircles, twoplane-circles or charuco");
}

TargetSpec TargetSpec::TwoPlaneReference() {
  TargetSpec s;
  s.type = TargetType::kTwoPlaneCircles;
  s.cols = 9;
  s.rows = 6;
  s.spacing = 15;
  s.diameter = 7;
  s.fold_offset = 6.5;
  return s;
}

TargetSpec TargetSpec::DefaultFor(TargetType type) {
  if (type == TargetType::kTwoPlaneCircles) return TwoPlaneReference();
  TargetSpec s;
  s.type = type;
  switch (type) {
    case TargetType::kCircles: s.cols = 7; s.rows = 6; s.spacing = 20; s.diameter = 10; break;
    case TargetType::kAsymmetricCircles: s.cols = 4; s.rows = 11; s.spacing = 20; s.diameter = 10; break;
    case TargetType::kCharuco: s.cols = 7; s.rows = 5; s.spacing = 30; s.marker = 21; break;
    default: break;
  }
  return s;
}

void TargetSpec::Check() const {
  const int min_cols = type == TargetType::kCharuco ? 3 : 2;
  CheckOption(cols >= min_cols && cols <= 100, "cols", "between " + std::to_string(min_cols) + " and 100");
  CheckOption(rows >= min_cols && rows <= 100, "rows", "between " + std::to_string(min_cols) + " and 100");
  CheckOption(spacing > 0 && spacing < 1000, "spacing", "a length in mm, > 0 and < 1000");
  if (HasCircles()) {
    // Circles closer than 1.5 diameters merge into one blob under blur.
    CheckOption(diameter > 0 && diameter * 1.5 <= spacing * (type == TargetType::kAsymmetricCircles ? 1.41 : 1.0),
                "diameter", "> 0 mm and at most 2/3 of the circle pitch (--spacing)");
  }
  if (type == TargetType::kTwoPlaneCircles) {
    CheckOption(fold_offset > diameter / 2 && fold_offset < 1000, "fold_offset",
                "larger than the circle radius (circles must not cross the fold), in mm");
  }
  if (type == TargetType::kCharuco) {
    CheckOption(marker >= 0 && marker < spacing, "marker", "0 (= 0.7 x spacing) or a length below --spacing");
    CheckOption(dictionary.rfind("DICT_", 0) == 0, "dictionary", "an OpenCV dictionary name such as DICT_5X5_100");
  }
}

void TargetSpec::Describe(OptionSet& set) {
  set.Add("cols", &cols, "chessboard: inner corners per row; circles: per row; twoplane: along the fold; charuco: squares", 2, 100);
  set.Add("rows", &rows, "chessboard: inner corners per column; circles: per column; twoplane: away from the fold; charuco: squares", 2, 100);
  set.Add("spacing", &spacing, "square side or circle pitch (mm)", 0.01, 1000);
  set.Add("diameter", &diameter, "circle diameter (mm)", 0.01, 1000);
  set.Add("fold_offset", &fold_offset, "twoplane-circles: first row's centres from the fold line (mm)", 0.01, 1000);
  set.Add("marker", &marker, "charuco: marker side (mm); 0 = 0.7 x spacing", 0, 1000);
  set.Add("dictionary", &dictionary, "charuco: OpenCV predefined ArUco dictionary",
          {"DICT_4X4_50", "DICT_4X4_100", "DICT_4X4_250", "DICT_4X4_1000", "DICT_5X5_50", "DICT_5X5_100",
           "DICT_5X5_250", "DICT_5X5_1000", "DICT_6X6_50", "DICT_6X6_100", "DICT_6X6_250", "DICT_6X6_1000",
           "DICT_7X7_50", "DICT_7X7_100", "DICT_7X7_250", "DICT_7X7_1000", "DICT_ARUCO_ORIGINAL"});
}

std::string TargetSpec::Text() const {
  std::ostringstream s;
  s << TargetTypeName(type) << " " << cols << "x" << rows;
  switch (type) {
    case TargetType::kChessboard: s << " inner corners, " << spacing << " mm squares"; break;
    case TargetType::kCharuco:
      s << " squares, " << spacing << " mm squares, " << (marker > 0 ? marker : 0.7 * spacing) << " mm markers, "
        << dictionary;
      break;
    case TargetType::kTwoPlaneCircles:
      s << " per plane, " << diameter << " mm circles, " << spacing << " mm pitch, " << fold_offset
        << " mm fold offset";
      break;
    default: s << ", " << diameter << " mm circles, " << spacing << " mm pitch"; break;
  }
  return s.str();
}

int TargetSpec::PointCount() const {
  switch (type) {
    case TargetType::kTwoPlaneCircles: return 2 * cols * rows;
    case TargetType::kCharuco: return (cols - 1) * (rows - 1);
    default: return cols * rows;
  }
}

std::vector<cv::Point3f> TargetObjectPoints(const TargetSpec& spec) {
  std::vector<cv::Point3f> pts;
  pts.reserve(spec.PointCount());
  const double s = spec.spacing;
  switch (spec.type) {
    case TargetType::kChessboard:
    case TargetType::kCircles:
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) pts.emplace_back(float(c * s), float(r * s), 0.f);
      break;
    case TargetType::kAsymmetricCircles:
      // OpenCV's layout (samples/cpp/calibration.cpp): rows offset by half a pitch alternately.
      for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.cols; ++c) pts.emplace_back(float((2 * c + r % 2) * s), float(r * s), 0.f);
      break;
    case TargetType::kCharuco:
      // OpenCV 4.6's CharucoBoard::chessboardCorners: inner corners, row-major, origin at the first one.
      for (int r = 0; r < spec.rows - 1; ++r)
        for (int c = 0; c < spec.cols - 1; ++c) pts.emplace_back(float((c + 1) * s), float((r + 1) * s), 0.f);
      break;
    case TargetType::kTwoPlaneCircles: {
      const double k = std::sqrt(0.5);
      for (int plane = 0; plane < 2; ++plane) {
        const double sign = plane == 0 ? 1.0 : -1.0;
        for (int r = 0; r < spec.rows; ++r) {
          const double d = spec.fold_offset + r * s;
          for (int c = 0; c < spec.cols; ++c) {
            pts.emplace_back(float((c - 0.5 * (spec.cols - 1)) * s), float(sign * d * k), float(-d * k));
          }
        }
      }
      break;
    }
  }
  return pts;
}

cv::Vec3d TargetPointNormal(const TargetSpec& spec, int id) {
  if (spec.type != TargetType::kTwoPlaneCircles) return {0, 0, 1};
  const double k = std::sqrt(0.5);
  return TwoPlanePlaneOf(spec, id) == 0 ? cv::Vec3d(0, k, k) : cv::Vec3d(0, -k, k);
}

int TwoPlanePlaneOf(const TargetSpec& spec, int id) { return id / (spec.cols * spec.rows); }

cv::Point2f TwoPlaneLocalPoint(const TargetSpec& spec, int id) {
  const int in_plane = id % (spec.cols * spec.rows);
  const int r = in_plane / spec.cols, c = in_plane % spec.cols;
  return {float((c - 0.5 * (spec.cols - 1)) * spec.spacing), float(spec.fold_offset + r * spec.spacing)};
}

int TwinPointId(const TargetSpec& spec, int id) {
  const int n = spec.PointCount();
  switch (spec.type) {
    case TargetType::kChessboard:
    case TargetType::kCircles: return n - 1 - id;
    case TargetType::kAsymmetricCircles: return spec.rows % 2 == 0 ? n - 1 - id : -1;
    case TargetType::kTwoPlaneCircles: {
      const int per_plane = spec.cols * spec.rows;
      const int plane = id / per_plane, row = (id % per_plane) / spec.cols, col = id % spec.cols;
      return (1 - plane) * per_plane + row * spec.cols + (spec.cols - 1 - col);
    }
    case TargetType::kCharuco: return -1;
  }
  return -1;
}

void DetectionOptions::Check() const {
  CheckOption(max_edge_width_px > 0 && max_edge_width_px <= 1000, "max_edge_width_px", "in (0, 1000] px");
  CheckOption(max_overexposed_fraction >= 0 && max_overexposed_fraction <= 1, "max_overexposed_fraction",
              "between 0 and 1");
  CheckOption(saturation_level >= 1 && saturation_level <= 255, "saturation_level", "between 1 and 255");
  CheckOption(circle_centre == "ellipse" || circle_centre == "moments" || circle_centre == "blob",
              "circle_centre", "ellipse, moments or blob");
}

void DetectionOptions::Describe(OptionSet& set) {
  set.Add("max_edge_width_px", &max_edge_width_px, "reject views whose target edges are wider (blur), px", 0.1, 1000);
  set.Add("max_overexposed_fraction", &max_overexposed_fraction,
          "reject views with more saturated pixels on the target", 0, 1);
  set.Add("saturation_level", &saturation_level, "8-bit grey level counted as saturated", 1, 255);
  set.Add("circle_centre", &circle_centre, "circle centre estimator", {"ellipse", "moments", "blob"});
  set.Add("chessboard_subpixel", &chessboard_subpixel, "refine chessboard corners with cornerSubPix");
}

CircleCentreMethod DetectionOptions::CentreMethod() const {
  if (circle_centre == "moments") return CircleCentreMethod::kMoments;
  if (circle_centre == "blob") return CircleCentreMethod::kBlob;
  return CircleCentreMethod::kEllipseFit;
}

cv::Mat ToGrey8(const cv::Mat& image) {
  cv::Mat grey = image;
  if (grey.channels() == 3) cv::cvtColor(grey, grey, cv::COLOR_BGR2GRAY);
  else if (grey.channels() == 4) cv::cvtColor(grey, grey, cv::COLOR_BGRA2GRAY);
  if (grey.depth() == CV_16U) grey.convertTo(grey, CV_8U, 1.0 / 257.0);
  else if (grey.depth() == CV_32F || grey.depth() == CV_64F) grey.convertTo(grey, CV_8U, 255.0);
  else if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U);
  return grey;
}

namespace calib_internal {

double SaturatedFraction(const cv::Mat& grey, const std::vector<cv::Point2f>& outline, double grow,
                         int level) {
  cv::Mat mask = cv::Mat::zeros(grey.size(), CV_8U);
  if (outline.size() >= 3) {
    std::vector<cv::Point2f> hull;
    cv::convexHull(outline, hull);
    cv::Point2f centre(0, 0);
    for (const auto& p : hull) centre += p;
    centre *= 1.0f / hull.size();
    std::vector<cv::Point> poly;
    for (const auto& p : hull) {
      const cv::Point2f q = centre + (p - centre) * float(grow);
      poly.emplace_back(cvRound(q.x), cvRound(q.y));
    }
    cv::fillConvexPoly(mask, poly, 255);
  } else {
    mask.setTo(255);
  }
  const int total = cv::countNonZero(mask);
  if (total == 0) return 0;
  cv::Mat saturated = (grey >= level) & mask;
  return double(cv::countNonZero(saturated)) / total;
}

double SaturatedCircleFraction(const cv::Mat& grey, const TargetDetection& d, double diameter_mm, int level) {
  cv::Mat mask = cv::Mat::zeros(grey.size(), CV_8U);
  const std::size_t n = d.image_points.size();
  for (std::size_t i = 0; i < n; ++i) {
    // The local image scale from the nearest neighbour on the target (px per mm), so tilted
    // views and both planes of the two-plane target get their own circle size.
    double best_mm = 0, best_px = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const cv::Point3f dm = d.object_points[j] - d.object_points[i];
      const double mm = std::sqrt(double(dm.dot(dm)));
      if (mm > 0 && (best_mm == 0 || mm < best_mm)) {
        best_mm = mm;
        best_px = cv::norm(d.image_points[j] - d.image_points[i]);
      }
    }
    if (best_mm <= 0) continue;
    // 0.8 of the radius: the inside of the circle, without the edge band that blur shares with the paper.
    const int radius = std::max(1, cvRound(0.8 * 0.5 * diameter_mm * best_px / best_mm));
    cv::circle(mask, cv::Point(cvRound(d.image_points[i].x), cvRound(d.image_points[i].y)), radius, 255, cv::FILLED);
  }
  const int total = cv::countNonZero(mask);
  if (total == 0) return 0;
  cv::Mat saturated = (grey >= level) & mask;
  return double(cv::countNonZero(saturated)) / total;
}

void CanonicalGridOrder(std::vector<cv::Point2f>& points) {
  // A grid read from its other end is the same grid turned 180 deg: equally valid for one camera,
  // but left and right must agree, so the first point is always the one towards the image's left
  // (top for a grid seen upright).
  if (points.size() < 2) return;
  const cv::Point2f d = points.back() - points.front();
  if (std::abs(d.x) >= std::abs(d.y) ? d.x < 0 : d.y < 0) std::reverse(points.begin(), points.end());
}

void JudgeQuality(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options,
                  TargetDetection& d) {
  ViewQuality& q = d.quality;
  q.points_found = int(d.image_points.size());
  const double grow = spec.type == TargetType::kChessboard ? 1.25 : 1.1;
  // A circle target is mostly white paper, which clips under the flash at ordinary exposures
  // without harming the centres; what spoils them is light bleeding into the dark circles, so
  // only their insides are counted.
  const bool circles = spec.HasCircles() && d.image_points.size() >= 2 && d.object_points.size() == d.image_points.size();
  q.overexposed_fraction = circles ? SaturatedCircleFraction(grey, d, spec.diameter, options.saturation_level)
                                   : SaturatedFraction(grey, d.image_points, grow, options.saturation_level);
  std::ostringstream why;
  if (q.edge_width_px > options.max_edge_width_px) {
    why << "blurred: target edges are " << cv::format("%.1f", q.edge_width_px) << " px wide (limit "
        << options.max_edge_width_px << " px); refocus or hold still";
  } else if (q.overexposed_fraction > options.max_overexposed_fraction) {
    why << "over-exposed: " << cv::format("%.1f", 100 * q.overexposed_fraction)
        << (circles ? " % of the inside of the target's dark circles is saturated (limit "
                    : " % of the target's pixels are saturated (limit ")
        << 100 * options.max_overexposed_fraction
        << " %); reduce exposure";
  }
  q.reason = why.str();
  q.usable = q.reason.empty();
}

}  // namespace calib_internal

namespace {

using namespace calib_internal;

TargetDetection DetectChessboard(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options) {
  TargetDetection d;
  const cv::Size pattern(spec.cols, spec.rows);
  // findChessboardCornersSB takes 5 s on a 2-Mpixel view (ACCURACY flag, measured); on a copy no
  // larger than 1000 px without that flag it takes 0.2 s, and cornerSubPix at full resolution
  // restores the precision.
  const double work_scale = std::min(1.0, 1000.0 / std::max(grey.cols, grey.rows));
  cv::Mat work = grey;
  if (work_scale < 1) cv::resize(grey, work, cv::Size(), work_scale, work_scale, cv::INTER_AREA);
  std::vector<cv::Point2f> corners;
  bool found = false;
  try {
    const int accuracy = work_scale < 1 ? 0 : cv::CALIB_CB_ACCURACY;
    found = cv::findChessboardCornersSB(work, pattern, corners, cv::CALIB_CB_NORMALIZE_IMAGE | accuracy);
    if (!found) {
      found = cv::findChessboardCornersSB(work, pattern, corners,
                                          cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | accuracy);
    }
  } catch (const cv::Exception&) {
    found = false;
  }
  if (!found) {
    // The classic detector copes with some low-resolution, strongly distorted views SB misses.
    found = cv::findChessboardCorners(work, pattern, corners,
                                      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    if (found) {
      cv::cornerSubPix(work, corners, {5, 5}, {-1, -1},
                       cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
    }
  }
  if (!found) {
    d.quality.reason = "chessboard with " + std::to_string(spec.cols) + " x " + std::to_string(spec.rows) +
                       " inner corners not found";
    return d;
  }
  for (auto& c : corners) c = cv::Point2f(float((c.x + 0.5) / work_scale - 0.5), float((c.y + 0.5) / work_scale - 0.5));
  CanonicalGridOrder(corners);
  if (options.chessboard_subpixel || work_scale < 1) {
    double min_step = 1e9;
    for (int r = 0; r < spec.rows; ++r)
      for (int c = 0; c + 1 < spec.cols; ++c)
        min_step = std::min<double>(min_step, cv::norm(corners[r * spec.cols + c + 1] - corners[r * spec.cols + c]));
    const int half = std::clamp(int(std::lround(0.25 * min_step)), 2, 25);
    cv::cornerSubPix(grey, corners, {half, half}, {-1, -1},
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 0.001));
  }
  const std::vector<cv::Point3f> object = TargetObjectPoints(spec);
  d.image_points = corners;
  d.object_points = object;
  for (int i = 0; i < int(corners.size()); ++i) d.ids.push_back(i);
  try {
    const cv::Scalar sharp = cv::estimateChessboardSharpness(grey, pattern, corners);
    d.quality.edge_width_px = sharp[0];
  } catch (const cv::Exception&) {
    d.quality.edge_width_px = -1;
  }
  JudgeQuality(grey, spec, options, d);
  return d;
}

}  // namespace

TargetDetection DetectTarget(const cv::Mat& image, const TargetSpec& spec, const DetectionOptions& options) {
  spec.Check();
  options.Check();
  if (image.empty()) ThrowBadInput("empty image given to target detection");
  const cv::Mat grey = ToGrey8(image);
  TargetDetection d;
  switch (spec.type) {
    case TargetType::kChessboard: d = DetectChessboard(grey, spec, options); break;
    case TargetType::kCircles:
    case TargetType::kAsymmetricCircles: d = DetectCircleGrid(grey, spec, options); break;
    case TargetType::kTwoPlaneCircles: d = DetectTwoPlane(grey, spec, options); break;
    case TargetType::kCharuco: d = DetectCharuco(grey, spec, options); break;
  }
  d.image_size = grey.size();
  if (d.image_points.empty()) {
    d.quality.usable = false;
    const double saturated = SaturatedFraction(grey, {}, 1, options.saturation_level);
    if (saturated > 0.3) {
      d.quality.reason += cv::format(" (the image looks over-exposed: %.0f %% saturated)", 100 * saturated);
    }
  }
  return d;
}

}  // namespace fabricqa
