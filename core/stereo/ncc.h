#pragma once
// Normalized cross-correlation over a square window, computed for a whole image at once with
// box filters (running sums), float32, rows in parallel.
#include <functional>

#include <opencv2/core/mat.hpp>

namespace fabricqa::stereo {

// Runs fn(row_begin, row_end) over [0, rows) in parallel stripes.
void ParallelRows(int rows, const std::function<void(int, int)>& fn);

// Window mean and 1/std of an image (std below `min_std` -> inv_std = 0, which makes every NCC
// of that window 0). `std` keeps the standard deviation itself.
struct WindowStats {
  cv::Mat mean, inv_std, std;
};
WindowStats ComputeWindowStats(const cv::Mat& image, int window_px, double min_std = 1e-3);

// Box mean of src into dst (preallocated CV_32F of the same size), rows in parallel; pixels
// outside the image are mirrored.
void BoxMean(const cv::Mat& src, cv::Mat& dst, int window_px);

// NCC of the left window at (x, y) with the right window at (x - shift_x, y + shift_y), for every
// left pixel; 0 where that right window centre leaves the image. `product` and `box` are scratch
// buffers (CV_32F, image size) reused between calls.
void NccAtShift(const cv::Mat& left, const WindowStats& left_stats, const cv::Mat& right,
                const WindowStats& right_stats, int shift_x, int shift_y, int window_px,
                cv::Mat& rho, cv::Mat& product, cv::Mat& box);

// Winner-take-all over a sequence of shifts, keeping each pixel's best NCC and its neighbours
// along the shift axis (for the sub-pixel fit). Shifts must be fed in increasing order.
struct ShiftTracker {
  cv::Mat best_shift;  // CV_32S
  cv::Mat best_rho, rho_before, rho_after;  // CV_32F; rho_after/before = -2 when not measured
  cv::Mat last_rho;    // previous shift's rho (scratch)
  void Reset(cv::Size size);
  void Add(int shift, const cv::Mat& rho);
};

}  // namespace fabricqa::stereo
