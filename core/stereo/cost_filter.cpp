#include "core/stereo/cost_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include "core/stereo/cross_scale.h"
#include "core/stereo/ncc.h"
#include "core/stereo/phase1.h"
#include "core/stereo/pixel_cost.h"
#include "core/stereo/segment_planes.h"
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

// The step of one sub-pixel pass from the filtered similarity at the estimate and one pixel
// either side (filtered[0..2]): the Gaussian's centre where the estimate wins, else a whole step
// towards the winner, which the next pass fits. along_slope: the samples came from the right
// image resampled along the estimate, so a one-column shift is a disparity step of (1 - dD/dx).
void StepToFilteredPeak(const cv::Mat (&filtered)[3], bool along_slope, cv::Mat& disparity,
                        cv::Mat& best_rho) {
  const int w = disparity.cols, h = disparity.rows;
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
        const float slope = along_slope ? 0.5f * (d[Mirror(x + 1, w)] - d[Mirror(x - 1, w)]) : 0.0f;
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

// The cross-scale filtered similarity, but the full-resolution term alone where keep_fine is set
// (the pixels whose full-resolution winner was kept; empty = none).
void FilterKeepingFine(CrossScaleGuidedFilter& filter, const cv::Mat& keep_fine,
                       const cv::Mat& similarity, cv::Mat& out) {
  cv::Mat fine;
  filter.Filter(similarity, out, &fine);
  if (!keep_fine.empty()) fine.copyTo(out, keep_fine);
}

// The right view's winner-take-all over the shifts of one filtered volume: the best similarity
// and its shift, per right pixel.
struct RightWinners {
  cv::Mat best, shift;
  void Reset(cv::Size size, int min_d) {
    best.create(size, CV_32F);
    best.setTo(-2.0f);
    shift.create(size, CV_32S);
    shift.setTo(min_d);
  }
};

// One sub-pixel pass of the NCC cost: the right image resampled along `disparity`, the filtered
// NCC at column shifts -1, 0, +1 of it.
void RefinePass(const cv::Mat& left, const WindowStats& ls, const cv::Mat& right,
                CrossScaleGuidedFilter& filter, const cv::Mat& keep_fine, int window_px,
                cv::Mat& disparity, cv::Mat& best_rho) {
  cv::Mat warped;
  WarpRight(right, disparity, cv::Mat(), warped);
  const WindowStats ws = ComputeWindowStats(warped, window_px);
  cv::Mat rho, product, box, filtered[3];
  for (int s = -1; s <= 1; ++s) {
    NccAtShift(left, ls, warped, ws, s, 0, window_px, rho, product, box);
    FilterKeepingFine(filter, keep_fine, rho, filtered[s + 1]);
  }
  StepToFilteredPeak(filtered, true, disparity, best_rho);
}

// The same pass for the per-pixel cost: the similarity the volume was built from, at the
// estimate and one pixel either side of it (the right view interpolated), filtered by the same
// guided filter. (The NCC pass above, after the per-pixel cost, moved Tsukuba's estimates off
// the volume's own peaks: bad>0.5 11.8 % without passes, 16.4 % with two.)
void RefinePassPixelCost(const PixelCostView& lv, const PixelCostView& rv,
                         CrossScaleGuidedFilter& filter, const cv::Mat& keep_fine,
                         cv::Mat& disparity, cv::Mat& best_rho) {
  const int w = disparity.cols, h = disparity.rows;
  cv::Mat similarity, filtered[3];
  for (int s = -1; s <= 1; ++s) {
    similarity.create(disparity.size(), CV_32F);
    ParallelRows(h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        const float* d = disparity.ptr<float>(y);
        float* o = similarity.ptr<float>(y);
        for (int x = 0; x < w; ++x) o[x] = PixelSimilarityAt(lv, rv, x, y, d[x] + static_cast<float>(s));
      }
    });
    FilterKeepingFine(filter, keep_fine, similarity, filtered[s + 1]);
  }
  StepToFilteredPeak(filtered, false, disparity, best_rho);
}

}  // namespace

CostFilterResult CostFilterMatch(const cv::Mat& left, const cv::Mat& right,
                                 const cv::Mat& left_input, const cv::Mat& right_input, int min_d,
                                 int max_d, const MatchOptions& opt) {
  CV_Assert(left.type() == CV_32F && right.type() == CV_32F && left.size() == right.size());
  CV_Assert(left_input.size() == left.size() && right_input.size() == right.size() &&
            left_input.channels() == right_input.channels());
  const int w = left.cols, h = left.rows;
  const bool ncc = opt.cost_filter_cost == "ncc";
  const PixelCostView lv = PreparePixelCostView(left_input, left);
  const PixelCostView rv = PreparePixelCostView(right_input, right);
  // The colour image as the guide where there is one: the grey projection can nearly cancel
  // the difference between objects (Tsukuba's orange lamp arm and the grey poster behind it:
  // 98 against 105-120 grey levels). Middlebury, NCC cost: bad>0.5 / RMS tsukuba 19.70 / 1.216
  // -> 19.34 / 1.198, teddy 15.79 / 2.163 -> 14.82 / 2.108, venus 1.93 / 0.483 -> 1.76 / 0.464;
  // the filter takes ~6x as long.
  const cv::Mat& guide = lv.colour.empty() ? left : lv.colour;
  CrossScaleGuidedFilter filter(guide, opt.cost_filter_radius_px, opt.cost_filter_eps,
                                opt.cost_filter_scales, opt.cost_filter_scale_lambda);
  // Windows below the thesis' texture threshold sigma_t correlate at random (up to +/- 1, as
  // strongly as texture): their NCC is 0 here, so the filter takes their cost from the textured
  // pixels around them (Tsukuba's dark shelves: bad>0.5 24.3 -> 21.1 %, RMS 1.34 -> 1.24 px).
  const WindowStats ls = ComputeWindowStats(left, opt.window_px, opt.sigma_t);
  const WindowStats rs = ComputeWindowStats(right, opt.window_px, opt.sigma_t);

  ShiftTracker track;
  track.Reset(left.size());
  // The right view's winner, for the left-right check, from the same similarities filtered in
  // the right view's coordinates with the right image as the guide: read from the left-guided
  // volume, a right pixel on a thin object takes the filtered similarity of the background
  // pixel it would pair with (a whole window of good background matches) and the check fails
  // on the object (tests/core/stereo: the thin bar; Tsukuba RMS 0.877 -> 0.841 px).
  const cv::Mat& right_guide = rv.colour.empty() ? right : rv.colour;
  CrossScaleGuidedFilter right_filter(right_guide, opt.cost_filter_radius_px, opt.cost_filter_eps,
                                      opt.cost_filter_scales, opt.cost_filter_scale_lambda);
  // With coarser scales, the full-resolution volume's own winner is tracked as well, and the
  // similarity it has at the cross-scale winner: where it beats that by more than
  // cost_filter_fine_margin, the full resolution is sure and is kept (a thin object: the coarse
  // scales do not resolve it and would take it for the background behind it).
  const bool gated = filter.coarse_scales() > 0;
  ShiftTracker fine_track;
  cv::Mat fine_at_winner, right_fine_at_winner;
  RightWinners right_cs, right_fine;
  right_cs.Reset(left.size(), min_d);
  if (gated) {
    fine_track.Reset(left.size());
    fine_at_winner.create(left.size(), CV_32F);
    right_fine_at_winner.create(left.size(), CV_32F);
    right_fine_at_winner.setTo(-2.0f);  // a right pixel no shift reaches: not kept
    right_fine.Reset(left.size(), min_d);
  }
  cv::Mat rho, product, box, filtered, fine, shifted(left.size(), CV_32F), right_filtered, right_fine_filtered;
  for (int d = min_d; d <= max_d; ++d) {
    if (ncc) {
      NccAtShift(left, ls, right, rs, d, 0, opt.window_px, rho, product, box);
    } else {
      PixelSimilarityAtShift(lv, rv, d, rho);
    }
    filter.Filter(rho, filtered, &fine);
    track.Add(d, filtered);
    if (gated) {
      fine_track.Add(d, fine);
      ParallelRows(h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const int* bs = track.best_shift.ptr<int>(y);
          const float* f = fine.ptr<float>(y);
          float* at = fine_at_winner.ptr<float>(y);
          for (int x = 0; x < w; ++x) {
            if (bs[x] == d) at[x] = f[x];
          }
        }
      });
    }
    // Right pixel xr pairs with left pixel xr + d; beyond the left image: no similarity (0).
    const int n = std::clamp(w - d, 0, w), first = std::clamp(-d, 0, w);
    shifted.setTo(0.0f);
    if (n > first) rho.colRange(first + d, n + d).copyTo(shifted.colRange(first, n));
    right_filter.Filter(shifted, right_filtered, &right_fine_filtered);
    ParallelRows(h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        const float* r = right_filtered.ptr<float>(y);
        const float* rf = right_fine_filtered.ptr<float>(y);
        float* rb = right_cs.best.ptr<float>(y);
        int* rd = right_cs.shift.ptr<int>(y);
        float* rfb = gated ? right_fine.best.ptr<float>(y) : nullptr;
        int* rfd = gated ? right_fine.shift.ptr<int>(y) : nullptr;
        float* rat = gated ? right_fine_at_winner.ptr<float>(y) : nullptr;
        for (int xr = first; xr < n; ++xr) {
          if (r[xr] > rb[xr]) {
            rb[xr] = r[xr];
            rd[xr] = d;
            if (gated) rat[xr] = rf[xr];
          }
          if (gated && rf[xr] > rfb[xr]) {
            rfb[xr] = rf[xr];
            rfd[xr] = d;
          }
        }
      }
    });
  }
  rho.release();
  product.release();
  box.release();
  filtered.release();
  shifted.release();
  right_filtered.release();

  // Where the full resolution is sure (see above): its winner, in both views.
  const float margin = static_cast<float>(opt.cost_filter_fine_margin);
  cv::Mat keep_fine;
  cv::Mat right_d = right_cs.shift;
  if (gated) {
    keep_fine = (fine_track.best_rho - fine_at_winner) > margin;
    const cv::Mat right_keep_fine = (right_fine.best - right_fine_at_winner) > margin;
    right_fine.shift.copyTo(right_d, right_keep_fine);
    fine_track.best_shift.copyTo(track.best_shift, keep_fine);
    fine_track.best_rho.copyTo(track.best_rho, keep_fine);
    fine_track.rho_before.copyTo(track.rho_before, keep_fine);
    fine_track.rho_after.copyTo(track.rho_after, keep_fine);
  }
  fine_track = ShiftTracker{};
  right_cs.best.release();
  right_fine = RightWinners{};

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
    if (ncc) {
      RefinePass(left, ls, right, filter, keep_fine, opt.window_px, out.disparity, out.rho);
    } else {
      RefinePassPixelCost(lv, rv, filter, keep_fine, out.disparity, out.rho);
    }
  }
  out.disparity.setTo(std::numeric_limits<float>::quiet_NaN(), occluded);
  if (opt.cost_filter_median_radius_px > 0) {
    // Pixels that failed the left-right check neither vote nor change. The spatial sigma is the
    // radius, the grey sigma 0.1 of the grey range (OpenCV's default for its weighted median).
    WeightedMedianParams median;
    median.radius_px = opt.cost_filter_median_radius_px;
    median.sigma_space_px = static_cast<float>(opt.cost_filter_median_radius_px);
    median.sigma_grey = 25.5f;
    WeightedMedianFilter(guide, out.disparity, occluded == 0, median, out.disparity);
  }
  if (opt.cost_filter_segment_min_area_px > 0) {
    // (core/stereo/segment_planes.h) After the median: the planes are fitted to its estimates.
    SegmentPlaneParams planes;
    planes.min_area_px = opt.cost_filter_segment_min_area_px;
    planes.inlier_px = static_cast<float>(opt.cost_filter_plane_inlier_px);
    FitSegmentPlanes(guide, out.disparity, static_cast<float>(min_d), static_cast<float>(max_d),
                     planes, &lv, &rv);
  }
  return out;
}

}  // namespace fabricqa::stereo
