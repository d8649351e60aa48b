#include "core/calib/synthetic_target.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/target_detection_internal.h"

namespace fabricqa {
namespace {

std::vector<cv::Point3d> Quad(double x0, double y0, double x1, double y1) {
  return {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
}

std::vector<cv::Point3d> Circle(const cv::Point3d& c, const cv::Vec3d& a, const cv::Vec3d& b, double r, int n) {
  std::vector<cv::Point3d> poly;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * CV_PI * k / n;
    const cv::Vec3d p = cv::Vec3d(c.x, c.y, c.z) + r * (std::cos(t) * a + std::sin(t) * b);
    poly.emplace_back(p[0], p[1], p[2]);
  }
  return poly;
}

// Edges subdivided so lens distortion bends them.
std::vector<cv::Point3d> Densify(const std::vector<cv::Point3d>& poly, double max_edge) {
  std::vector<cv::Point3d> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const cv::Point3d a = poly[i], b = poly[(i + 1) % poly.size()];
    const int n = std::max(1, int(std::ceil(cv::norm(b - a) / max_edge)));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (double(k) / n));
  }
  return out;
}

// Fills the hi-res pixels whose centres lie inside the polygon (even-odd rule). cv::fillPoly is not
// used: it rounds vertices to whole pixels and fills both end pixels of every span, which grows
// each shape by one hi-res pixel and moved centres by 1/16 px at 8x (measured).
void FillPixelCentres(cv::Mat& tile, const std::vector<cv::Point2d>& poly) {
  std::vector<double> xs;
  for (int y = 0; y < tile.rows; ++y) {
    const double yc = y + 0.5;
    xs.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const cv::Point2d& a = poly[i];
      const cv::Point2d& b = poly[(i + 1) % poly.size()];
      if ((a.y <= yc) != (b.y <= yc)) xs.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    uchar* row = tile.ptr<uchar>(y);
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int j0 = std::max(0, int(std::ceil(xs[k] - 0.5)));
      const int j1 = std::min(tile.cols - 1, int(std::ceil(xs[k + 1] - 0.5)) - 1);
      for (int j = j0; j <= j1; ++j) row[j] = 255;
    }
  }
}

void AccumulatePolygon(cv::Mat1f& coverage, const std::vector<cv::Point2d>& poly, int ss) {
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (const auto& p : poly) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  const cv::Rect box = cv::Rect(cv::Point(int(std::floor(x0)) - 1, int(std::floor(y0)) - 1),
                                cv::Point(int(std::ceil(x1)) + 2, int(std::ceil(y1)) + 2)) &
                       cv::Rect(0, 0, coverage.cols, coverage.rows);
  if (box.area() == 0) return;
  cv::Mat tile = cv::Mat::zeros(box.height * ss, box.width * ss, CV_8U);
  // Low-res pixel i covers [i - 0.5, i + 0.5); in tile units pixel box.x covers [0, ss).
  std::vector<cv::Point2d> hi;
  for (const auto& p : poly) hi.emplace_back((p.x - box.x + 0.5) * ss, (p.y - box.y + 0.5) * ss);
  FillPixelCentres(tile, hi);
  cv::Mat tile_f, small;
  tile.convertTo(tile_f, CV_32F, 1.0 / 255);
  cv::resize(tile_f, small, box.size(), 0, 0, cv::INTER_AREA);
  cv::Mat1f roi = coverage(box);
  roi += small;
}

}  // namespace

std::vector<std::vector<cv::Point3d>> TargetDarkPolygons(const TargetSpec& spec, int circle_vertices) {
  std::vector<std::vector<cv::Point3d>> polys;
  const double s = spec.spacing;
  switch (spec.type) {
    case TargetType::kChessboard:
      for (int j = -1; j < spec.rows; ++j)
        for (int i = -1; i < spec.cols; ++i)
          if (((i + j) % 2 + 2) % 2 == 0) polys.push_back(Quad(i * s, j * s, (i + 1) * s, (j + 1) * s));
      break;
    case TargetType::kCircles:
    case TargetType::kAsymmetricCircles:
      for (const auto& p : TargetObjectPoints(spec))
        polys.push_back(Circle(cv::Point3d(p.x, p.y, p.z), {1, 0, 0}, {0, 1, 0}, spec.diameter / 2, circle_vertices));
      break;
    case TargetType::kTwoPlaneCircles: {
      const std::vector<cv::Point3f> pts = TargetObjectPoints(spec);
      const double k = std::sqrt(0.5);
      for (int id = 0; id < int(pts.size()); ++id) {
        const cv::Vec3d along = TwoPlanePlaneOf(spec, id) == 0 ? cv::Vec3d(0, k, -k) : cv::Vec3d(0, -k, -k);
        polys.push_back(Circle(cv::Point3d(pts[id].x, pts[id].y, pts[id].z), {1, 0, 0}, along, spec.diameter / 2,
                               circle_vertices));
      }
      break;
    }
    case TargetType::kCharuco: {
      const cv::Ptr<cv::aruco::CharucoBoard> board = MakeCharucoBoard(spec);
      const double marker = spec.marker > 0 ? spec.marker : 0.7 * spec.spacing;
      const int bits = board->dictionary->markerSize;
      std::vector<bool> has_marker(spec.cols * spec.rows, false);
      for (std::size_t m = 0; m < board->objPoints.size(); ++m) {
        const auto& c = board->objPoints[m];
        const cv::Point2d tl(c[0].x, c[0].y);
        const cv::Point2d centre = (cv::Point2d(c[0].x, c[0].y) + cv::Point2d(c[2].x, c[2].y)) * 0.5;
        has_marker[int(centre.y / s) * spec.cols + int(centre.x / s)] = true;
        cv::Mat bitmap;
        cv::aruco::drawMarker(board->dictionary, board->ids[m], bits + 2, bitmap, 1);
        // objPoints corner 0 is the marker's top-left in the bitmap's orientation; the board's y
        // axis runs along the bitmap's rows.
        const double cell = marker / (bits + 2);
        const double dir_y = c[3].y > c[0].y ? 1.0 : -1.0;
        for (int r = 0; r < bits + 2; ++r)
          for (int q = 0; q < bits + 2; ++q)
            if (bitmap.at<uchar>(r, q) < 128)
              polys.push_back(Quad(tl.x + q * cell, tl.y + dir_y * r * cell, tl.x + (q + 1) * cell,
                                   tl.y + dir_y * (r + 1) * cell));
      }
      for (int j = 0; j < spec.rows; ++j)
        for (int i = 0; i < spec.cols; ++i)
          if (!has_marker[j * spec.cols + i]) polys.push_back(Quad(i * s, j * s, (i + 1) * s, (j + 1) * s));
      break;
    }
  }
  return polys;
}

cv::Mat RenderTargetImage(const TargetSpec& spec, const SyntheticCamera& camera, const cv::Vec3d& rvec,
                          const cv::Vec3d& tvec, const SyntheticImageOptions& options) {
  cv::Mat1f coverage = cv::Mat1f::zeros(camera.image_size);
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  const double max_edge = std::max(0.2, spec.spacing / 16);
  for (const auto& poly3 : TargetDarkPolygons(spec)) {
    const std::vector<cv::Point3d> dense = Densify(poly3, max_edge);
    bool visible = true;
    for (const auto& p : dense) visible = visible && (R * cv::Vec3d(p.x, p.y, p.z) + tvec)[2] > 1;
    if (!visible) continue;
    std::vector<cv::Point2d> image;
    cv::projectPoints(dense, rvec, tvec, camera.K, camera.D, image);
    AccumulatePolygon(coverage, image, options.supersample);
  }
  cv::min(coverage, 1.0, coverage);
  cv::Mat1f grey = options.paper_grey - coverage * (options.paper_grey - options.ink_grey);
  if (options.blur_sigma_px > 0) cv::GaussianBlur(grey, grey, cv::Size(), options.blur_sigma_px);
  if (options.noise_sigma > 0) {
    cv::Mat1f noise(grey.size());
    cv::RNG rng(options.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0, options.noise_sigma);
    grey += noise;
  }
  cv::Mat out;
  grey.convertTo(out, CV_8U);  // rounds and saturates
  return out;
}

void LookAt(const cv::Vec3d& eye, const cv::Vec3d& look_at, const cv::Vec3d& up, cv::Matx33d& R, cv::Vec3d& t) {
  const cv::Vec3d z = cv::normalize(look_at - eye);
  const cv::Vec3d x = cv::normalize(z.cross(up));
  const cv::Vec3d y = z.cross(x);
  R = cv::Matx33d(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
  t = -(R * eye);
}

}  // namespace fabricqa

namespace fabricqa {

StereoCalibration SyntheticRig::Truth() const {
  StereoCalibration c;
  c.image_size = left.image_size;
  c.K1 = left.K, c.D1 = left.D, c.K2 = right.K, c.D2 = right.D;
  c.R = R_world_to_right * R_world_to_left.t();
  c.T = t_world_to_right - c.R * t_world_to_left;
  c.meta.id = "synthetic-rig";
  c.meta.source = "synthetic rig";
  return c;
}

SyntheticRig ReferenceRig(double scale, bool distortion) {
  SyntheticRig rig;
  const cv::Size size(int(std::lround(3888 * scale)), int(std::lround(2592 * scale)));
  rig.left.image_size = rig.right.image_size = size;
  const double cx = (size.width - 1) / 2.0, cy = (size.height - 1) / 2.0;
  rig.left.K = cv::Matx33d(4900 * scale, 0, cx + 14 * scale, 0, 4900 * scale, cy - 9 * scale, 0, 0, 1);
  rig.right.K = cv::Matx33d(4920 * scale, 0, cx - 11 * scale, 0, 4920 * scale, cy + 7 * scale, 0, 0, 1);
  if (distortion) {
    rig.left.D = {-0.06, 0.12, 0.0004, -0.0003, 0};
    rig.right.D = {-0.055, 0.10, -0.0002, 0.0005, 0};
  }
  // World: origin mid-baseline, x towards the right camera, y down, z forward.
  LookAt({-65, 0, 0}, {0, 0, 350}, {0, -1, 0}, rig.R_world_to_left, rig.t_world_to_left);
  LookAt({65, 0.5, 1}, {0, 0, 350}, {0, -1, 0}, rig.R_world_to_right, rig.t_world_to_right);
  return rig;
}

std::vector<SyntheticView> RenderCalibrationViews(const SyntheticRig& rig, const TargetSpec& spec, int count,
                                                  const SyntheticImageOptions& options, std::uint64_t seed) {
  const std::vector<cv::Point3f> obj = TargetObjectPoints(spec);
  cv::Point3d centre(0, 0, 0);
  for (const auto& p : obj) centre += cv::Point3d(p.x, p.y, p.z);
  centre *= 1.0 / obj.size();
  cv::RNG rng(seed);
  const bool planar = spec.IsPlanar();
  const double tilt = planar ? 0.42 : 0.15;  // rad; the two-plane target is already oblique
  std::vector<SyntheticView> views;
  for (int attempt = 0; attempt < 50 * count && int(views.size()) < count; ++attempt) {
    const int k = int(views.size());
    // Tilt about x, then y, then both, alternating sign; a little random spin and offset.
    const double ax = (k % 4 == 0 || k % 4 == 2) ? tilt * ((k / 4) % 2 ? -1 : 1) : rng.uniform(-0.1, 0.1);
    const double ay = (k % 4 == 1 || k % 4 == 2) ? tilt * ((k / 2) % 2 ? -1 : 1) : rng.uniform(-0.1, 0.1);
    const double az = rng.uniform(-0.3, 0.3);
    const cv::Vec3d where(rng.uniform(-35.0, 35.0), rng.uniform(-25.0, 25.0), rng.uniform(320.0, 380.0));
    cv::Matx33d Rx, Ry, Rz;
    cv::Rodrigues(cv::Vec3d(ax, 0, 0), Rx);
    cv::Rodrigues(cv::Vec3d(0, ay, 0), Ry);
    cv::Rodrigues(cv::Vec3d(0, 0, az), Rz);
    const cv::Matx33d R = Rx * Ry * Rz;
    const cv::Vec3d t = where - R * cv::Vec3d(centre.x, centre.y, centre.z);
    SyntheticView view;
    cv::Rodrigues(R, view.rvec_world);
    view.tvec_world = t;
    bool inside = true;
    cv::Vec3d rl, rr, tl, tr;
    for (int cam = 0; cam < 2; ++cam) {
      const cv::Matx33d& Rc = cam == 0 ? rig.R_world_to_left : rig.R_world_to_right;
      const cv::Vec3d& tc = cam == 0 ? rig.t_world_to_left : rig.t_world_to_right;
      const SyntheticCamera& camera = cam == 0 ? rig.left : rig.right;
      cv::Vec3d rvec;
      cv::Rodrigues(Rc * R, rvec);
      const cv::Vec3d tvec = Rc * t + tc;
      std::vector<cv::Point3d> corners;
      for (const auto& poly : TargetDarkPolygons(spec, 16))
        for (const auto& p : poly) corners.push_back(p);
      std::vector<cv::Point2d> px;
      cv::projectPoints(corners, rvec, tvec, camera.K, camera.D, px);
      const double margin = 0.03 * camera.image_size.width;
      for (const auto& p : px) {
        inside = inside && p.x > margin && p.y > margin && p.x < camera.image_size.width - margin &&
                 p.y < camera.image_size.height - margin;
      }
      (cam == 0 ? rl : rr) = rvec;
      (cam == 0 ? tl : tr) = tvec;
    }
    if (!inside) continue;
    SyntheticImageOptions o = options;
    o.seed = options.seed + 2 * k;
    view.left = RenderTargetImage(spec, rig.left, rl, tl, o);
    o.seed = options.seed + 2 * k + 1;
    view.right = RenderTargetImage(spec, rig.right, rr, tr, o);
    views.push_back(std::move(view));
  }
  return views;
}

}  // namespace fabricqa

namespace fabricqa {

void TrueRectifiedVerticalError(const StereoCalibration& estimated, const SyntheticRig& rig, const TargetSpec& spec,
                                const std::vector<SyntheticView>& views, double& rms_px, double& max_px) {
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(estimated.K1, estimated.D1, estimated.K2, estimated.D2, estimated.image_size, estimated.R,
                    estimated.T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  const std::vector<cv::Point3f> obj = TargetObjectPoints(spec);
  double s2 = 0;
  int n = 0;
  max_px = 0;
  for (const auto& v : views) {
    cv::Matx33d R;
    cv::Rodrigues(v.rvec_world, R);
    std::vector<cv::Point2d> px[2];
    for (int cam = 0; cam < 2; ++cam) {
      const cv::Matx33d& Rc = cam == 0 ? rig.R_world_to_left : rig.R_world_to_right;
      const cv::Vec3d& tc = cam == 0 ? rig.t_world_to_left : rig.t_world_to_right;
      const SyntheticCamera& camera = cam == 0 ? rig.left : rig.right;
      cv::Vec3d rvec;
      cv::Rodrigues(Rc * R, rvec);
      std::vector<cv::Point3d> o(obj.begin(), obj.end());
      cv::projectPoints(o, rvec, Rc * v.tvec_world + tc, camera.K, camera.D, px[cam]);
    }
    std::vector<cv::Point2d> ul, ur;
    cv::undistortPoints(px[0], ul, estimated.K1, estimated.D1, R1, P1);
    cv::undistortPoints(px[1], ur, estimated.K2, estimated.D2, R2, P2);
    for (std::size_t k = 0; k < ul.size(); ++k) {
      const double dy = ul[k].y - ur[k].y;
      s2 += dy * dy;
      max_px = std::max(max_px, std::abs(dy));
      ++n;
    }
  }
  rms_px = n ? std::sqrt(s2 / n) : -1;
}

}  // namespace fabricqa
