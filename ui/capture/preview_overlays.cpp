#include "ui/capture/preview_overlays.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace fabricqa::ui {
namespace {

// Opaque red: the usual peaking colour, visible on fabric of any hue but red (for which the
// operator can still read the sharpness number).
constexpr QRgb kPeakingColour = 0xFFFF2A2A;

}  // namespace

QImage FocusPeakingOverlay(const cv::Mat& grey, int threshold) {
  QImage overlay(grey.cols, grey.rows, QImage::Format_ARGB32_Premultiplied);
  if (grey.empty()) return overlay;
  cv::Mat dx, dy, magnitude;
  cv::Sobel(grey, dx, CV_32F, 1, 0, 3);
  cv::Sobel(grey, dy, CV_32F, 0, 1, 3);
  cv::magnitude(dx, dy, magnitude);
  cv::Mat mask;
  cv::compare(magnitude, static_cast<double>(threshold), mask, cv::CMP_GT);
  for (int y = 0; y < mask.rows; ++y) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    auto* out = reinterpret_cast<QRgb*>(overlay.scanLine(y));
    for (int x = 0; x < mask.cols; ++x) out[x] = m[x] ? kPeakingColour : 0u;
  }
  return overlay;
}

int CountPeakingPixels(const QImage& overlay) {
  int count = 0;
  for (int y = 0; y < overlay.height(); ++y) {
    const auto* row = reinterpret_cast<const QRgb*>(overlay.constScanLine(y));
    for (int x = 0; x < overlay.width(); ++x) count += qAlpha(row[x]) != 0;
  }
  return count;
}

QRect LoupeSourceRect(QSize frame, QPointF center, int zoom, int size_px) {
  zoom = std::max(1, zoom);
  const int side = std::max(1, std::min({size_px / zoom, frame.width(), frame.height()}));
  const double cx = std::clamp(center.x(), 0.0, 1.0) * frame.width();
  const double cy = std::clamp(center.y(), 0.0, 1.0) * frame.height();
  const int left = std::clamp(static_cast<int>(std::lround(cx - side / 2.0)), 0, frame.width() - side);
  const int top = std::clamp(static_cast<int>(std::lround(cy - side / 2.0)), 0, frame.height() - side);
  return QRect(left, top, side, side);
}

QImage LoupeCrop(const QImage& rgb, QPointF center, int zoom, int size_px) {
  if (rgb.isNull()) return {};
  zoom = std::max(1, zoom);
  const QRect source = LoupeSourceRect(rgb.size(), center, zoom, size_px);
  const QImage crop = rgb.copy(source).convertToFormat(QImage::Format_RGB32);
  if (zoom == 1) return crop;
  // Hand-made nearest neighbour: QImage::scaled's FastTransformation does not promise whole
  // pixel replication at every size.
  QImage out(crop.width() * zoom, crop.height() * zoom, QImage::Format_RGB32);
  for (int y = 0; y < out.height(); ++y) {
    const auto* in = reinterpret_cast<const QRgb*>(crop.constScanLine(y / zoom));
    auto* o = reinterpret_cast<QRgb*>(out.scanLine(y));
    for (int x = 0; x < out.width(); ++x) o[x] = in[x / zoom];
  }
  return out;
}

}  // namespace fabricqa::ui
