#include "core/stereo/cost_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include "core/stereo/ncc.h"
#include "core/stereo/phase1.h"
#include "core/stereo/warp.h"
#include "core/stereo/weighted_median.h"

namespace fabricqa::stereo {
namespace {

inline int Mirror(int i, int n) {
  if (n == 1) return 0;
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}

// One sub-pixel pass: the right image resampled along `disparity`, the filtered NCC at column
// shifts -1, 0, +1 of it, and the Gaussian through them where the centre wins (else a whole
// step towards the winner, which the next pass fits).
void RefinePass(const cv::Mat& left, const WindowStats& ls, const cv::Mat& right,
                cv::ximgproc::GuidedFilter& filter, int window_px, cv::Mat& disparity,
                cv::Mat& best_rho) {
  const int w = left.cols, h = left.rows;
  cv::Mat warped;
  WarpRight(right, disparity, cv::Mat(), warped);
  const WindowStats ws = ComputeWindowStats(warped, window_px);
  cv::Mat rho, product, box, filtered[3];
  for (int s = -1; s <= 1; ++s) {
    NccAtShift(left, ls, warped, ws, s, 0, window_px, rho, product, box);
    filter.filter(rho, filtered[s + 1]);
  }
  cv::Mat out(disparity.size(), CV_32F);
  best_rho.create(disparity.size(), CV_32F);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* d = disparity.ptr<float>(y);
      const float* rm = filtered[0].ptr<float>(y);
      const float* rc = filtered[1].ptr<float>(y);
      const float* rp = filtered[2].ptr<float>(y);
      float* o = out.ptr<float>(y);
      float* br = best_rho.ptr<float>(y);
      for (int x = 0; x < w; ++x) {
        // A shift of the resampled image is a disparity step of (1 - dD/dx) (the resampling
        // followed the slope).
        const float slope = 0.5f * (d[Mirror(x + 1, w)] - d[Mirror(x - 1, w)]);
        const float f = std::clamp(1.0f - slope, 0.5f, 1.5f);
        float step;
        if (rc[x] >= rm[x] && rc[x] >= rp[x]) {
          step = FitGaussian(rm[x], rc[x], rp[x]).offset;
          br[x] = rc[x];
        } else {
          step = rm[x] > rp[x] ? -1.0f : 1.0f;
          br[x] = std::max(rm[x], rp[x]);
        }
        o[x] = d[x] + step * f;
      }
    }
  });
  disparity = out;
}

}  // namespace

CostFilterResult CostFilterMatch(const cv::Mat& left, const cv::Mat& right, int min_d, int max_d,
                                 const MatchOptions& opt) {
  CV_Assert(left.type() == CV_32F && right.type() == CV_32F && left.size() == right.size());
  const int w = left.cols, h = left.rows;
  // The grey image as the guide: a colour guide separated the Middlebury objects a little
  // better (Tsukuba RMS 1.34 -> 1.25 px, Teddy 2.31 -> 2.48 px the other way) for 6x the filter
  // time (Aloe: ~50 s instead of ~8 s).
  cv::Ptr<cv::ximgproc::GuidedFilter> filter =
      cv::ximgproc::createGuidedFilter(left, opt.cost_filter_radius_px, opt.cost_filter_eps);
  // Windows below the thesis' texture threshold sigma_t correlate at random (up to +/- 1, as
  // strongly as texture): their NCC is 0 here, so the filter takes their cost from the textured
  // pixels around them (Tsukuba's dark shelves: bad>0.5 24.3 -> 21.1 %, RMS 1.34 -> 1.24 px).
  const WindowStats ls = ComputeWindowStats(left, opt.window_px, opt.sigma_t);
  const WindowStats rs = ComputeWindowStats(right, opt.window_px, opt.sigma_t);

  ShiftTracker track;
  track.Reset(left.size());
  // The right view's winner over the same filtered volume, for the left-right check.
  cv::Mat right_best(left.size(), CV_32F, cv::Scalar(-2.0f));
  cv::Mat right_d(left.size(), CV_32S, cv::Scalar(min_d));
  cv::Mat rho, product, box, filtered;
  for (int d = min_d; d <= max_d; ++d) {
    NccAtShift(left, ls, right, rs, d, 0, opt.window_px, rho, product, box);
    filter->filter(rho, filtered);
    track.Add(d, filtered);
    const int x0 = std::clamp(d, 0, w), x1 = std::clamp(w + d, 0, w);
    ParallelRows(h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        const float* r = filtered.ptr<float>(y);
        float* rb = right_best.ptr<float>(y);
        int* rd = right_d.ptr<int>(y);
        for (int x = x0; x < x1; ++x) {
          if (r[x] > rb[x - d]) {
            rb[x - d] = r[x];
            rd[x - d] = d;
          }
        }
      }
    });
  }
  rho.release();
  product.release();
  box.release();
  filtered.release();
  right_best.release();

  CostFilterResult out;
  out.disparity.create(left.size(), CV_32F);
  cv::Mat occluded(left.size(), CV_8U);
  const float lr_tol = static_cast<float>(opt.lr_tolerance_px);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int* bs = track.best_shift.ptr<int>(y);
      const float* br = track.best_rho.ptr<float>(y);
      const float* rb = track.rho_before.ptr<float>(y);
      const float* ra = track.rho_after.ptr<float>(y);
      const int* rd = right_d.ptr<int>(y);
      float* disp = out.disparity.ptr<float>(y);
      uchar* occ = occluded.ptr<uchar>(y);
      for (int x = 0; x < w; ++x) {
        const int d = bs[x];
        const int xr = x - d;
        occ[x] = !(xr >= 0 && xr < w && std::abs(rd[xr] - d) <= lr_tol);
        const bool inner = rb[x] > -2.0f && ra[x] > -2.0f;
        disp[x] = static_cast<float>(d) + (inner ? FitGaussian(rb[x], br[x], ra[x]).offset : 0.0f);
      }
    }
  });
  out.rho = track.best_rho;
  track = ShiftTracker{};
  for (int pass = 0; pass < opt.cost_filter_refine_passes; ++pass) {
    RefinePass(left, ls, right, *filter, opt.window_px, out.disparity, out.rho);
  }
  out.disparity.setTo(std::numeric_limits<float>::quiet_NaN(), occluded);
  if (opt.cost_filter_median_radius_px > 0) {
    // Pixels that failed the left-right check neither vote nor change. The spatial sigma is the
    // radius, the grey sigma 0.1 of the grey range (OpenCV's default for its weighted median).
    WeightedMedianParams median;
    median.radius_px = opt.cost_filter_median_radius_px;
    median.sigma_space_px = static_cast<float>(opt.cost_filter_median_radius_px);
    median.sigma_grey = 25.5f;
    WeightedMedianFilter(left, out.disparity, occluded == 0, median, out.disparity);
  }
  return out;
}

}  // namespace fabricqa::stereo
