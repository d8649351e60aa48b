#pragma once
// Beyond the thesis, for speed at high resolution: a fine pyramid level without phase 2. The
// right image is resampled along the upsampled estimate of the coarser level, NCC is sampled at
// shifts -1, 0, +1 of it, and where the centre is the correlation peak the Gaussian model's
// centre becomes the disparity. The coarser level's regularized estimate is already within a
// fraction of a pixel (its own sub-pixel error doubled), so the fit only has to find the peak
// next to it; a 10 Mpx level then costs one resampling and three NCC passes instead of the band
// search, the fractional re-fits and 2 x 15 descent iterations (measured: ~85 % of the time of a
// full-resolution match). Textureless or ambiguous pixels keep the upsampled estimate.
#include <functional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/stereo/match_options.h"
#include "core/stereo/ncc.h"
#include "core/stereo/refine.h"

namespace fabricqa::stereo {

struct NarrowFitResult {
  cv::Mat disparity;  // CV_32F: the fitted peak at good matches, the upsampled estimate elsewhere
  cv::Mat good;       // CV_8U, 255 = the centre was the peak and passed sigma_t / rho_t
  PeakModel model;    // the Gaussian at good matches (rho0 = 0 elsewhere)
  // CV_8U, 255 where the left window is textured (std > sigma_t) and its NCC at d_up (within
  // half a pixel of the result) is below verify_rho_t: the verification's test, which the
  // matcher applies to the pixels outside the good matches. (A mask instead of the NCC and std
  // maps it came from: 70 MB less at 10 Mpx, at the peak of a full-size match.)
  cv::Mat weak;
  // Only with keep_maps: the NCC at d_up and the std of each left window (CV_32F).
  cv::Mat rho_centre, left_std;
};

// A second pair of views of the same scene (the contrast-normalized ones,
// MatchOptions::normalized_fit_weight), fitted in the same pass along the same estimate. Where
// both pairs find the peak the disparity is (1 - weight) x the first's + weight x the second's;
// where only the second does, its estimate, model and good flag. `weak` and the kept maps stay
// the first pair's (the verification's NCC test is on the plain views).
struct NarrowFitPair {
  cv::Mat left, right;  // CV_32F, the sizes of the first pair
  float weight = 0.0f;
  // Optional (CV_32F, the left's size): the left view's local contrast energy e
  // (NormalizeLocalContrast's). Then the weight is per pixel: `weight` where the NCC window's
  // contrast is concentrated on `full_share` of its pixels or fewer, falling linearly to 0 where
  // it is spread evenly. The share is the effective pixel count (sum e)^2 / sum e^2 over the
  // window divided by its pixels: the plain fit reads the disparity of the pixels that carry
  // the contrast, which is only right when they are most of the window.
  cv::Mat left_energy;
  float full_share = 0.5f;
};

// left: this level's left image (its window stats are computed in the same pass); right: this level's right image, resampled
// inside along d_up and `vertical` (may be empty) as WarpRight does; lr_ok: the coarse left-right
// check, upsampled (CV_8U).
NarrowFitResult NarrowFit(const cv::Mat& left, const cv::Mat& right,
                          const cv::Mat& d_up, const cv::Mat& vertical, const cv::Mat& lr_ok,
                          const MatchOptions& options, bool keep_maps = false,
                          const NarrowFitPair* second = nullptr);

// NCC of each left window with the right image resampled at disparity + offsets[i] (and
// `vertical`, may be empty), i.e. NccAtShift at shift 0 on WarpRight's output, for every offset in
// one streaming pass without image-sized temporaries. rho[i]: CV_32F, the left image's size.
void NccAlongDisparity(const cv::Mat& left, const cv::Mat& right, const cv::Mat& disparity,
                       const cv::Mat& vertical, const std::vector<float>& offsets, int window_px,
                       std::vector<cv::Mat>& rho);

// One row of the band search's result, handed over once every shift of it is tracked (row
// buffers, valid during the call): ShiftTracker's fields and the NCC at shift 0.
struct BandRow {
  int y = 0;
  const int* best_shift = nullptr;
  const float* best_rho = nullptr;
  const float* rho_before = nullptr;
  const float* rho_after = nullptr;
  const float* rho_centre = nullptr;
};

// The band search of a finer level: NCC at the integer column shifts -band..band of the resampled
// right image `warped` (window stats ws), winner-take-all as NccAtShift + ShiftTracker::Add over
// the shifts in order, in one streaming pass; row_done gets each row (from the worker threads,
// each row once), so a caller that fits the peak row by row holds no image-sized tracker.
void SearchBandRows(const cv::Mat& left, const WindowStats& left_stats, const cv::Mat& warped,
                    const WindowStats& warped_stats, int band, int window_px,
                    const std::function<void(const BandRow&)>& row_done);

// The same into whole maps: `track` and the NCC at shift 0 into rho_centre.
void SearchBand(const cv::Mat& left, const WindowStats& left_stats, const cv::Mat& warped,
                const WindowStats& warped_stats, int band, int window_px, ShiftTracker& track,
                cv::Mat& rho_centre);

}  // namespace fabricqa::stereo
