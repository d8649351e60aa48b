#pragma once
// Focus and framing aids of one camera's live view: focus peaking (edges above a threshold
// tinted), a grid (rule of thirds or a fine grid) and a loupe (a crop of live-view pixels at 1:1
// or 2:1 around a chosen point).
//
// The GUI thread edits the options; the camera's thread reads a copy of them for each frame and
// computes the peaking overlay and the loupe crop there, so that the finished frame carries
// immutable QImages and the GUI only paints. The grid is a few lines and is painted on the GUI.
#include <QImage>
#include <QPointF>

#include <mutex>

namespace cv {
class Mat;
}

namespace fabricqa::ui {

enum class PreviewGrid { kOff, kThirds, kFine };

struct PreviewOverlayOptions {
  bool peaking = false;
  int peaking_threshold = 60;  // Sobel gradient magnitude of the grey image (0..~1440)
  PreviewGrid grid = PreviewGrid::kOff;
  bool loupe = false;
  QPointF loupe_center{0.5, 0.5};  // in the frame, 0..1 on each axis
  int loupe_zoom = 1;              // 1 = 1:1 (one live-view pixel per screen pixel), 2 = 2:1
  int loupe_size_px = 160;         // side of the loupe on screen
};

// Shared between the GUI (writer) and the camera's thread (reader).
class PreviewOverlaySettings {
 public:
  PreviewOverlayOptions get() const {
    std::lock_guard lock(mutex_);
    return options_;
  }
  void set(const PreviewOverlayOptions& options) {
    std::lock_guard lock(mutex_);
    options_ = options;
  }

 private:
  mutable std::mutex mutex_;
  PreviewOverlayOptions options_;
};

// Premultiplied ARGB image of the frame's size: opaque tint where the grey image's gradient
// magnitude exceeds `threshold`, transparent elsewhere. `grey` is CV_8UC1.
QImage FocusPeakingOverlay(const cv::Mat& grey, int threshold);
// Number of pixels FocusPeakingOverlay tints (for the status line and tests).
int CountPeakingPixels(const QImage& overlay);

// The loupe: `size_px / zoom` live-view pixels around `center` (0..1), each repeated `zoom`
// times on both axes (nearest neighbour: pixels stay pixels). Near the border the crop is
// shifted inwards so it stays inside the frame. `rgb` is the RGB888 frame.
QImage LoupeCrop(const QImage& rgb, QPointF center, int zoom, int size_px);
// The frame rectangle LoupeCrop takes, in frame pixels.
QRect LoupeSourceRect(QSize frame, QPointF center, int zoom, int size_px);

}  // namespace fabricqa::ui
