#include "core/pipeline/report_images.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

namespace fabricqa {
namespace {

std::pair<float, float> Percentiles(const cv::Mat& h) {
  std::vector<float> values;
  values.reserve(h.total() / 7 + 1);
  for (int r = 0; r < h.rows; r += 3) {
    const float* p = h.ptr<float>(r);
    for (int c = 0; c < h.cols; c += 3)
      if (std::isfinite(p[c])) values.push_back(p[c]);
  }
  if (values.empty()) return {0.f, 1.f};
  const auto at = [&](double q) {
    const std::size_t k = static_cast<std::size_t>(q * (values.size() - 1));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return values[k];
  };
  const float lo = at(0.01), hi = at(0.99);
  return {lo, hi > lo ? hi : lo + 1e-3f};
}

cv::Mat Normalized8(const HeightMap& map, cv::Mat* unknown) {
  const auto [lo, hi] = Percentiles(map.height_mm);
  cv::Mat eight(map.height_mm.size(), CV_8U);
  *unknown = cv::Mat::zeros(map.height_mm.size(), CV_8U);
  for (int r = 0; r < eight.rows; ++r) {
    const float* p = map.height_mm.ptr<float>(r);
    uchar* q = eight.ptr<uchar>(r);
    uchar* u = unknown->ptr<uchar>(r);
    for (int c = 0; c < eight.cols; ++c) {
      if (!std::isfinite(p[c])) {
        q[c] = 0;
        u[c] = 255;
        continue;
      }
      q[c] = cv::saturate_cast<uchar>(255.0f * (p[c] - lo) / (hi - lo));
    }
  }
  return eight;
}

}  // namespace

cv::Mat RangeMapImage(const HeightMap& map) {
  cv::Mat unknown;
  const cv::Mat eight = Normalized8(map, &unknown);
  cv::Mat colour;
  cv::applyColorMap(eight, colour, cv::COLORMAP_VIRIDIS);
  colour.setTo(cv::Scalar(60, 60, 60), unknown);
  return colour;
}

cv::Mat WrinkleMapImage(const HeightMap& map, const WrinkleResult& wrinkles) {
  cv::Mat unknown;
  cv::Mat grey = Normalized8(map, &unknown), out;
  grey = grey / 2 + 64;
  cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  const int thickness = std::max(1, map.cols() / 600);
  for (const Wrinkle& w : wrinkles.wrinkles) {
    std::vector<cv::Point> points;
    for (const auto& p : w.points_px) points.emplace_back(cvRound(p.x), cvRound(p.y));
    if (points.size() < 2) continue;
    const cv::Scalar colour = w.type == WrinkleType::kRidge ? cv::Scalar(40, 40, 230) : cv::Scalar(230, 120, 30);
    cv::polylines(out, points, false, colour, thickness, cv::LINE_AA);
  }
  return out;
}

cv::Mat PillMapImage(const HeightMap& map, const PillingResult& pilling) {
  cv::Mat unknown;
  cv::Mat grey = Normalized8(map, &unknown), out;
  grey = grey / 2 + 64;
  cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  const int thickness = std::max(1, map.cols() / 800);
  for (const FibreCluster& c : pilling.clusters) {
    std::vector<cv::Point> outline;
    for (const auto& p : c.outline_px) outline.emplace_back(cvRound(p.x), cvRound(p.y));
    if (outline.size() < 3) continue;
    const cv::Scalar colour = c.kind == ClusterKind::kPill ? cv::Scalar(0, 220, 255) : cv::Scalar(230, 220, 0);
    cv::polylines(out, outline, true, colour, thickness, cv::LINE_AA);
  }
  return out;
}

cv::Mat SurfacePhotoImage(const cv::Mat& left, const HeightMap& map, const StereoCalibration& calibration) {
  if (left.empty() || map.empty()) return {};
  const StereoCalibration at_size = calibration.ForImageSize(left.size());
  const cv::Mat K(at_size.K1), D(at_size.D1);
  cv::Mat map_x(map.rows(), map.cols(), CV_32FC1), map_y(map.rows(), map.cols(), CV_32FC1);
  cv::parallel_for_(cv::Range(0, map.rows()), [&](const cv::Range& span) {
    std::vector<cv::Point3d> points(static_cast<std::size_t>(map.cols()));
    std::vector<cv::Point2d> pixels;
    for (int r = span.start; r < span.end; ++r) {
      const float* h = map.height_mm.ptr<float>(r);
      for (int c = 0; c < map.cols(); ++c) {
        const cv::Vec3d x = map.ToLeftCamera(c, r, std::isfinite(h[c]) ? h[c] : 0.0);
        points[static_cast<std::size_t>(c)] = {x[0], x[1], x[2]};
      }
      cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, pixels);
      float* mx = map_x.ptr<float>(r);
      float* my = map_y.ptr<float>(r);
      for (int c = 0; c < map.cols(); ++c) {
        mx[c] = static_cast<float>(pixels[static_cast<std::size_t>(c)].x);
        my[c] = static_cast<float>(pixels[static_cast<std::size_t>(c)].y);
      }
    }
  });
  cv::Mat photo;
  cv::remap(left, photo, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return photo;
}

}  // namespace fabricqa
