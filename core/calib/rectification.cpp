#include "core/calib/rectification.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <mutex>
#include <sstream>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/target_detection_internal.h"
#include "core/common/error.h"

namespace fabricqa {

StoredRectification RectifyMatrices(const StereoCalibration& c, double alpha) {
  StoredRectification r;
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, c.image_size, c.R, c.T, R1, R2, P1, P2, Q, 0, alpha,
                    c.image_size, &r.roi1, &r.roi2);
  r.R1 = calib_internal::ToMatx<3, 3>(R1);
  r.R2 = calib_internal::ToMatx<3, 3>(R2);
  r.P1 = calib_internal::ToMatx<3, 4>(P1);
  r.P2 = calib_internal::ToMatx<3, 4>(P2);
  r.Q = calib_internal::ToMatx<4, 4>(Q);
  r.alpha = alpha;
  r.valid = true;
  return r;
}

namespace {

// Extent of an image's border in a rectified view with projection [f 0 0; 0 f 0; 0 0 1] (pixels
// relative to the principal point): bounding box and the largest rectangle inside the border's
// samples (the valid region). The border is where the extremes of a distorted image lie.
struct Footprint {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;                  // bounding box
  double inner_x0 = -1e300, inner_x1 = 1e300, inner_y0 = -1e300, inner_y1 = 1e300;  // inside
};

Footprint BorderFootprint(const cv::Matx33d& K, const cv::Matx<double, 1, 5>& D, const cv::Matx33d& R, double f,
                          cv::Size size) {
  constexpr int kSamples = 64;  // per side; the border's image is smooth
  const double w = size.width - 1, h = size.height - 1;
  std::vector<cv::Point2d> left, right, top, bottom;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = static_cast<double>(i) / kSamples;
    left.emplace_back(0, t * h), right.emplace_back(w, t * h), top.emplace_back(t * w, 0), bottom.emplace_back(t * w, h);
  }
  const cv::Matx33d P(f, 0, 0, 0, f, 0, 0, 0, 1);
  const cv::TermCriteria exact(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-9);
  Footprint fp;
  const auto undistort = [&](const std::vector<cv::Point2d>& in) {
    std::vector<cv::Point2d> out;
    cv::undistortPoints(in, out, cv::Mat(K), cv::Mat(D), cv::Mat(R), cv::Mat(P), exact);
    for (const cv::Point2d& p : out) {
      fp.x0 = std::min(fp.x0, p.x), fp.x1 = std::max(fp.x1, p.x);
      fp.y0 = std::min(fp.y0, p.y), fp.y1 = std::max(fp.y1, p.y);
    }
    return out;
  };
  for (const cv::Point2d& p : undistort(left)) fp.inner_x0 = std::max(fp.inner_x0, p.x);
  for (const cv::Point2d& p : undistort(right)) fp.inner_x1 = std::min(fp.inner_x1, p.x);
  for (const cv::Point2d& p : undistort(top)) fp.inner_y0 = std::max(fp.inner_y0, p.y);
  for (const cv::Point2d& p : undistort(bottom)) fp.inner_y1 = std::min(fp.inner_y1, p.y);
  return fp;
}

cv::Rect InnerRect(const Footprint& fp, double cx, double cy, cv::Size size) {
  const cv::Rect r(cv::Point(static_cast<int>(std::ceil(fp.inner_x0 + cx)), static_cast<int>(std::ceil(fp.inner_y0 + cy))),
                   cv::Point(static_cast<int>(std::floor(fp.inner_x1 + cx)) + 1,
                             static_cast<int>(std::floor(fp.inner_y1 + cy)) + 1));
  return r & cv::Rect(cv::Point(0, 0), size);
}

}  // namespace

StoredRectification RectifyCovering(const StereoCalibration& c, cv::Size* rectified_size) {
  StoredRectification r = RectifyMatrices(c, 0);  // the rotations; the framing is replaced
  if (std::abs(r.P2(1, 3)) > std::abs(r.P2(0, 3))) {
    ThrowBadInput("the calibration describes cameras one above the other; the rectified framing that keeps every "
                  "pixel needs them side by side (use rectify_alpha framing instead)");
  }
  const double native_f = 0.25 * (c.K1(0, 0) + c.K1(1, 1) + c.K2(0, 0) + c.K2(1, 1));
  const double max_w = 1.5 * c.image_size.width, max_h = 1.5 * c.image_size.height;
  double f = native_f;
  Footprint left, right;
  double width = 0, height = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    left = BorderFootprint(c.K1, c.D1, r.R1, f, c.image_size);
    right = BorderFootprint(c.K2, c.D2, r.R2, f, c.image_size);
    width = std::max(left.x1 - left.x0, right.x1 - right.x0);
    height = std::max(left.y1, right.y1) - std::min(left.y0, right.y0);
    const double shrink = std::min(max_w / (width + 1), max_h / (height + 1));
    if (shrink >= 1) break;
    f *= shrink * 0.999;  // the footprint scales with f
  }
  // One pixel of margin around the footprints: the border pixels' bilinear neighbours.
  constexpr double kMarginPx = 1;
  const double cx1 = kMarginPx - left.x0, cx2 = kMarginPx - right.x0;
  const double cy = kMarginPx - std::min(left.y0, right.y0);
  const cv::Size size(static_cast<int>(std::ceil(width + 2 * kMarginPx)) + 1,
                      static_cast<int>(std::ceil(height + 2 * kMarginPx)) + 1);
  // stereoRectify's P2(0, 3) = f * Tx with the rectified baseline Tx; Q as stereoRectify builds it.
  const double tx = r.P2(0, 3) / r.P2(0, 0);
  r.P1 = cv::Matx34d(f, 0, cx1, 0, 0, f, cy, 0, 0, 0, 1, 0);
  r.P2 = cv::Matx34d(f, 0, cx2, f * tx, 0, f, cy, 0, 0, 0, 1, 0);
  r.Q = cv::Matx44d(1, 0, 0, -cx1, 0, 1, 0, -cy, 0, 0, 0, f, 0, 0, -1 / tx, (cx1 - cx2) / tx);
  r.roi1 = InnerRect(left, cx1, cy, size);
  r.roi2 = InnerRect(right, cx2, cy, size);
  r.alpha = 0;
  if (rectified_size) *rectified_size = size;
  return r;
}

namespace {

std::string CacheKey(const StereoCalibration& c, cv::Size size, double alpha, bool cover) {
  // The id alone is not trusted: a test or the wizard may edit a calibration in memory.
  std::ostringstream key;
  key.precision(17);
  key << c.meta.id << '|' << size.width << 'x' << size.height << '|' << (cover ? "cover" : "alpha") << alpha << '|'
      << c.image_size.width << 'x' << c.image_size.height;
  for (const double* m : {c.K1.val, c.K2.val, c.R.val}) for (int i = 0; i < 9; ++i) key << ',' << m[i];
  for (const double* m : {c.D1.val, c.D2.val}) for (int i = 0; i < 5; ++i) key << ',' << m[i];
  for (int i = 0; i < 3; ++i) key << ',' << c.T[i];
  return key.str();
}

std::mutex g_cache_mutex;
std::list<std::pair<std::string, Rectification>> g_cache;  // most recent first
constexpr std::size_t kCacheEntries = 4;                     // a 10-Mpixel pair's maps are ~120 MB

}  // namespace

Rectification ComputeRectification(const StereoCalibration& calibration, cv::Size image_size, double alpha,
                                   bool cover) {
  const std::string key = CacheKey(calibration, image_size, alpha, cover);
  {
    std::lock_guard<std::mutex> lock(g_cache_mutex);
    for (auto it = g_cache.begin(); it != g_cache.end(); ++it) {
      if (it->first == key) {
        g_cache.splice(g_cache.begin(), g_cache, it);
        return g_cache.front().second;
      }
    }
  }
  const StereoCalibration c = calibration.ForImageSize(image_size);
  StoredRectification m;
  cv::Size rectified_size = image_size;
  if (cover) {
    m = RectifyCovering(c, &rectified_size);
  } else if (calibration.rectification.valid && calibration.image_size == image_size &&
             calibration.rectification.alpha == alpha) {
    m = calibration.rectification;
  } else {
    m = RectifyMatrices(c, alpha);
  }
  Rectification r;
  r.image_size = image_size;
  r.rectified_size = rectified_size;
  r.alpha = alpha;
  r.cover = cover;
  r.R1 = m.R1, r.R2 = m.R2, r.P1 = m.P1, r.P2 = m.P2, r.Q = m.Q, r.roi1 = m.roi1, r.roi2 = m.roi2;
  r.K1 = c.K1, r.K2 = c.K2, r.D1 = c.D1, r.D2 = c.D2;
  cv::initUndistortRectifyMap(c.K1, c.D1, r.R1, r.P1, rectified_size, CV_16SC2, r.left_map1, r.left_map2);
  cv::initUndistortRectifyMap(c.K2, c.D2, r.R2, r.P2, rectified_size, CV_16SC2, r.right_map1, r.right_map2);
  // Inside = all four bilinear neighbours in the image: a white image stays 255 exactly there.
  const cv::Mat white(image_size, CV_8U, cv::Scalar(255));
  cv::remap(white, r.left_inside, r.left_map1, r.left_map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::remap(white, r.right_inside, r.right_map1, r.right_map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
  cv::compare(r.left_inside, 255, r.left_inside, cv::CMP_EQ);
  cv::compare(r.right_inside, 255, r.right_inside, cv::CMP_EQ);
  std::lock_guard<std::mutex> lock(g_cache_mutex);
  g_cache.emplace_front(key, r);
  if (g_cache.size() > kCacheEntries) g_cache.pop_back();
  return r;
}

void Rectification::RectifyPair(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_rectified,
                                cv::Mat& right_rectified, int interpolation) const {
  if (left.size() != image_size || right.size() != image_size) {
    ThrowBadInput("cannot rectify: images are " + std::to_string(left.cols) + " x " + std::to_string(left.rows) +
                  " and " + std::to_string(right.cols) + " x " + std::to_string(right.rows) +
                  " but the rectification is for " + std::to_string(image_size.width) + " x " +
                  std::to_string(image_size.height));
  }
  // Covering views have areas outside each image. Black there puts a strong edge along every
  // image border that the coarse pyramid levels match (half-scale plain weave: valid 0.956 ->
  // 0.971, RMS 0.557 -> 0.266 mm with replicated borders); what is matched there is removed
  // afterwards with left_inside / right_inside (core/pipeline reconstruct).
  const int border = cover ? cv::BORDER_REPLICATE : cv::BORDER_CONSTANT;
  cv::remap(left, left_rectified, left_map1, left_map2, interpolation, border);
  cv::remap(right, right_rectified, right_map1, right_map2, interpolation, border);
}

cv::Point2d Rectification::RectifiedLeftToOriginal(const cv::Point2d& p) const {
  // Rectified pixel -> ray in the rectified frame -> left camera frame (R1^T) -> distort, project.
  const double f = P1(0, 0), fy = P1(1, 1), cx = P1(0, 2), cy = P1(1, 2);
  const cv::Vec3d ray_rect((p.x - cx) / f, (p.y - cy) / fy, 1.0);
  const cv::Vec3d ray = R1.t() * ray_rect;
  std::vector<cv::Point3d> pts = {{ray[0], ray[1], ray[2]}};
  std::vector<cv::Point2d> out;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K1, D1, out);
  return out[0];
}

cv::Point2d Rectification::OriginalLeftToRectified(const cv::Point2d& p) const {
  std::vector<cv::Point2d> in = {p}, out;
  cv::undistortPoints(in, out, K1, D1, R1, P1);
  return out[0];
}

const cv::Mat& Rectification::OriginalLeftToRectifiedMap() const {
  LazyMap& lazy = *original_to_rectified_;
  std::call_once(lazy.once, [&] { lazy.map = OriginalToRectifiedGridMap(K1, cv::Mat(D1), R1, P1, image_size); });
  return lazy.map;
}

cv::Mat OriginalToRectifiedGridMap(const cv::Matx33d& K, const cv::Mat& D, const cv::Matx33d& R, const cv::Matx34d& P,
                                   cv::Size size, int step) {
  if (step < 1) ThrowUsage("grid_step_px must be at least 1");
  const int w = size.width, h = size.height;
  const int gw = (w - 1 + step - 1) / step + 1, gh = (h - 1 + step - 1) / step + 1;
  std::vector<cv::Point2f> coarse;
  coarse.reserve(static_cast<std::size_t>(gw) * gh);
  for (int j = 0; j < gh; ++j)
    for (int i = 0; i < gw; ++i)
      coarse.emplace_back(static_cast<float>(std::min(i * step, w - 1)), static_cast<float>(std::min(j * step, h - 1)));
  std::vector<cv::Point2f> rectified;
  cv::undistortPoints(coarse, rectified, cv::Mat(K), D, cv::Mat(R), cv::Mat(P),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 1e-6));
  cv::Mat map(h, w, CV_32FC2);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const int j0 = std::min(y / step, gh - 2 < 0 ? 0 : gh - 2);
      const float y0 = static_cast<float>(std::min(j0 * step, h - 1));
      const float y1 = static_cast<float>(std::min((j0 + 1) * step, h - 1));
      const float fy = gh > 1 && y1 > y0 ? (y - y0) / (y1 - y0) : 0.f;
      cv::Vec2f* out = map.ptr<cv::Vec2f>(y);
      for (int x = 0; x < w; ++x) {
        const int i0 = std::min(x / step, gw - 2 < 0 ? 0 : gw - 2);
        const float x0 = static_cast<float>(std::min(i0 * step, w - 1));
        const float x1 = static_cast<float>(std::min((i0 + 1) * step, w - 1));
        const float fx = gw > 1 && x1 > x0 ? (x - x0) / (x1 - x0) : 0.f;
        const int j1 = std::min(j0 + 1, gh - 1), i1 = std::min(i0 + 1, gw - 1);
        const cv::Point2f& a = rectified[j0 * gw + i0];
        const cv::Point2f& b = rectified[j0 * gw + i1];
        const cv::Point2f& c = rectified[j1 * gw + i0];
        const cv::Point2f& d = rectified[j1 * gw + i1];
        out[x] = cv::Vec2f((1 - fy) * ((1 - fx) * a.x + fx * b.x) + fy * ((1 - fx) * c.x + fx * d.x),
                           (1 - fy) * ((1 - fx) * a.y + fx * b.y) + fy * ((1 - fx) * c.y + fx * d.y));
      }
    }
  });
  return map;
}

}  // namespace fabricqa
