#include "core/stereo/matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/log.h"
#include "core/jobs/job.h"
#include "core/stereo/bspline.h"
#include "core/stereo/cost_filter.h"
#include "core/stereo/fast_math.h"
#include "core/stereo/grey.h"
#include "core/stereo/hot_loop.h"
#include "core/stereo/contrast_normalize.h"
#include "core/stereo/narrow_fit.h"
#include "core/stereo/peak_rows.h"
#include "core/stereo/ncc.h"
#include "core/stereo/phase1.h"
#include "core/stereo/plane_prior.h"
#include "core/stereo/refine.h"
#include "core/stereo/stage_clock.h"
#include "core/stereo/validity.h"
#include "core/stereo/vertical.h"
#include "core/stereo/warp.h"

namespace fabricqa::stereo {
namespace {

std::string SizeText(const cv::Mat& m) {
  return std::to_string(m.cols) + " x " + std::to_string(m.rows);
}

void CheckInputs(const cv::Mat& left, const cv::Mat& right, int min_d, int max_d) {
  if (left.empty() || right.empty()) {
    ThrowBadInput(std::string("the ") + (left.empty() ? "left" : "right") +
                  " image is empty; pass a readable rectified image");
  }
  if (left.size() != right.size()) {
    ThrowBadInput("the left image is " + SizeText(left) + " px but the right image is " +
                  SizeText(right) + " px; a rectified pair must have one size");
  }
  if (left.type() != right.type()) {
    ThrowBadInput("the left and right images differ in type (channels or bit depth); save both "
                  "views the same way");
  }
  const int depth = left.depth();
  if (depth != CV_8U && depth != CV_16U && depth != CV_32F) {
    ThrowBadInput("images must be 8-bit, 16-bit or float");
  }
  if (left.channels() != 1 && left.channels() != 3 && left.channels() != 4) {
    ThrowBadInput("images must be grey or colour (1, 3 or 4 channels)");
  }
  if (min_d > max_d) {
    ThrowUsage("--min-disparity (" + std::to_string(min_d) + ") is larger than --max-disparity (" +
               std::to_string(max_d) + ")");
  }
  if (max_d - min_d >= left.cols || std::abs(min_d) >= left.cols || std::abs(max_d) >= left.cols) {
    ThrowUsage("disparity range [" + std::to_string(min_d) + ", " + std::to_string(max_d) +
               "] does not fit an image " + std::to_string(left.cols) +
               " px wide; give the range the specimen actually spans");
  }
}

int PyramidLevels(cv::Size size, const MatchOptions& o) {
  int levels = 1;
  while (levels < o.pyramid_levels &&
         std::min(size.width, size.height) / (1 << levels) >= o.min_coarse_px) {
    ++levels;
  }
  return levels;
}

// 21 x 21 is the thesis' window for a 243 x 162 coarse map; on small images (Middlebury, low
// scales) the coarsest level is smaller, and a window beyond 1/6 of its side would erase whole
// objects.
int MedianSize(cv::Size coarse, int median_px) {
  int cap = std::min(coarse.width, coarse.height) / 6;
  if (cap % 2 == 0) --cap;
  return std::max(1, std::min(median_px, cap));
}

inline int Mirror(int i, int n) {
  if (n == 1) return 0;
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}

// The Gaussian model's 1/k (per px^2). A 5 x 5 NCC peak on real texture is about a pixel wide;
// fits through a near-zero neighbour give absurdly sharp models whose gradients would make the
// descent unstable, and flat tops give no pull at all.
inline float ClampInvK(float inv_k) { return std::clamp(inv_k, 0.02f, 4.0f); }

struct BandResult {
  cv::Mat good;       // CV_8U
  PeakModel model;
  cv::Mat init;       // phase-1 disparity: the peak at good matches, the upsampled estimate else
  cv::Mat rho_centre; // NCC at the upsampled estimate (shift 0)
  cv::Mat best_shift; // CV_32S, winning shift of the band
  // With keep_neighbours: NCC one shift below / above the winner (-2 where not measured).
  cv::Mat rho_minus, rho_plus;
};

// Phase 1 at a finer level: NCC in a band of +/- band_px around the upsampled estimate, with
// the right image resampled along that estimate (so each window follows the current surface and
// the peak is sampled at fractional disparities).
BandResult MatchBand(const cv::Mat& left, const WindowStats& ls, const cv::Mat& warped,
                     const WindowStats& ws, const cv::Mat& d_up, const cv::Mat& lr_ok,
                     const MatchOptions& opt, bool keep_neighbours) {
  const int w = left.cols, band = opt.band_px;
  BandResult out;
  if (keep_neighbours) {
    out.rho_minus.create(left.size(), CV_32F);
    out.rho_plus.create(left.size(), CV_32F);
  }
  out.best_shift.create(left.size(), CV_32S);
  out.rho_centre.create(left.size(), CV_32F);
  out.good.create(left.size(), CV_8U);
  out.init.create(left.size(), CV_32F);
  out.model.mu.create(left.size(), CV_32F);
  out.model.inv_k.create(left.size(), CV_32F);
  out.model.rho0.create(left.size(), CV_32F);
  const float sigma_t = static_cast<float>(opt.sigma_t), rho_t = static_cast<float>(opt.rho_t);
  // The fit row by row as the search finishes each (no image-sized tracker).
  SearchBandRows(left, ls, warped, ws, band, opt.window_px, [&](const BandRow& row) {
    const int y = row.y;
    std::copy(row.best_shift, row.best_shift + w, out.best_shift.ptr<int>(y));
    std::copy(row.rho_centre, row.rho_centre + w, out.rho_centre.ptr<float>(y));
    if (keep_neighbours) {
      std::copy(row.rho_before, row.rho_before + w, out.rho_minus.ptr<float>(y));
      std::copy(row.rho_after, row.rho_after + w, out.rho_plus.ptr<float>(y));
    }
    BandFitRow(row.best_shift, row.best_rho, row.rho_before, row.rho_after, ls.std.ptr<float>(y),
               lr_ok.ptr<uchar>(y), d_up.ptr<float>(y), w, band, sigma_t, rho_t,
               out.good.ptr<uchar>(y), out.init.ptr<float>(y), out.model.mu.ptr<float>(y),
               out.model.inv_k.ptr<float>(y), out.model.rho0.ptr<float>(y));
  });
  return out;
}

// The data term at fractional disparity: NCC of the left image with the right image resampled
// at the current estimate and at +/- step, and the Gaussian model fitted to those three values.
// Iterated around an ever better estimate this converges on the true correlation maximum,
// where a fit through integer shifts keeps a bias that depends on the window content.
// centre_rho: the NCC at `disparity` when already known (else empty). only: CV_32S map, refit
// only where it is 0 (empty = everywhere).
void RefitModel(const cv::Mat& left, const cv::Mat& right,
                const cv::Mat& disparity, const cv::Mat& vertical, const cv::Mat& good,
                const cv::Mat& centre_rho, const cv::Mat& only, float step,
                const MatchOptions& opt, PeakModel& model, cv::Mat& init) {
  const int w = left.cols, h = left.rows;
  cv::Mat rho[3];
  std::vector<cv::Mat> sampled;
  if (!centre_rho.empty()) {
    NccAlongDisparity(left, right, disparity, vertical, {-step, step}, opt.window_px, sampled);
    rho[0] = sampled[0];
    rho[1] = centre_rho;
    rho[2] = sampled[1];
  } else {
    NccAlongDisparity(left, right, disparity, vertical, {-step, 0.0f, step}, opt.window_px, sampled);
    for (int k = 0; k < 3; ++k) rho[k] = sampled[k];
  }
  if (init.empty()) init = disparity.clone();
  const float rho_t = static_cast<float>(opt.rho_t);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      RefitRow(rho[0].ptr<float>(y), rho[1].ptr<float>(y), rho[2].ptr<float>(y),
               disparity.ptr<float>(y), good.ptr<uchar>(y),
               only.empty() ? nullptr : only.ptr<int>(y), w, step, rho_t,
               model.mu.ptr<float>(y), model.inv_k.ptr<float>(y), model.rho0.ptr<float>(y),
               init.ptr<float>(y));
    }
  });
}

}  // namespace

MatchResult Match(const cv::Mat& left_in, const cv::Mat& right_in, int min_d, int max_d,
                  const MatchOptions& opt, const MatchProgress& progress,
                  const CancellationToken* cancel) {
  opt.Check();
  CheckInputs(left_in, right_in, min_d, max_d);
  ThreadScope threads(opt.threads);
  auto check_cancel = [&] {
    if (cancel && cancel->cancelled()) throw JobCancelled();
  };
  auto report = [&](double f, const std::string& stage) {
    if (progress) progress(f, stage);
  };

  MatchResult result;
  result.method = opt.subpixel_method();
  StageClock clock(result.timings_ms);
  const int w = left_in.cols, h = left_in.rows;

  report(0.0, "grey conversion");
  auto [grey_l, grey_r] = MatchingGrey(left_in, right_in);
  clock.Lap("grey");

  const bool proposed = result.method == SubpixelMethod::kProposed;
  const int levels = proposed ? PyramidLevels(left_in.size(), opt) : 1;
  result.levels = levels;
  std::vector<cv::Mat> pl(levels), pr(levels);
  pl[0] = grey_l;
  pr[0] = grey_r;
  for (int l = 1; l < levels; ++l) {
    cv::pyrDown(pl[l - 1], pl[l]);
    cv::pyrDown(pr[l - 1], pr[l]);
  }
  grey_l.release();
  grey_r.release();
  clock.Lap("pyramid");
  check_cancel();

  // Work share of each level for the progress report (pixels, the coarse level searching the
  // whole range counted a few times over).
  std::vector<double> share(levels);
  double total_share = 0.0;
  for (int l = 0; l < levels; ++l) {
    share[l] = static_cast<double>(pl[l].total()) * (l == levels - 1 ? 3.0 : 1.0);
    total_share += share[l];
  }
  double done = 0.0;

  const RefineParams refine{opt.lambda0, opt.beta, opt.alpha, opt.iterations_per_level};
  const int coarse = levels - 1;
  const double scale = static_cast<double>(1 << coarse);
  const int d_lo = static_cast<int>(std::floor(min_d / scale)) - 1;
  const int d_hi = static_cast<int>(std::ceil(max_d / scale)) + 1;

  // Coarsest level: full search, checks, scanline interpolation, median, refinement.
  report(0.02, "level " + std::to_string(coarse) + ": block matching");
  WindowStats ls = ComputeWindowStats(pl[coarse], opt.window_px);
  Phase1Result p1 = MatchFullRange(pl[coarse], ls, pr[coarse], d_lo, d_hi, opt, result.method);
  if (p1.good_fraction <= 0.0) {
    throw MatchFailure("no texture to match: not one window of the left image passed the "
                       "texture, correlation and left-right checks (valid fraction 0); check "
                       "that the images show the textured specimen, are not blank or "
                       "saturated, and that the disparity range is right",
                       0.0);
  }
  // The flat set-up prior: a plane through the coarse matches, then the search again within the
  // relief of it (a false match off the plane can no longer win).
  DisparityPlane plane;
  bool use_plane = false;
  if (opt.plane_relief_px > 0.0) {
    const double relief = opt.plane_relief_px / scale;
    double plane_share = 0.0;
    use_plane = FitDisparityPlane(p1.model.mu, p1.good, std::max(relief, 1.0), 0.3, plane,
                                  &plane_share);
    if (use_plane) {
      p1 = MatchFullRange(pl[coarse], ls, pr[coarse], d_lo, d_hi, opt, result.method, &plane,
                          relief + 1.0);
      FQA_LOG_INFO << "stereo: flat set-up prior, plane through " << plane_share * 100.0
                   << " % of the coarse matches, good after the prior search " << p1.good_fraction;
    } else {
      FQA_LOG_INFO << "stereo: no plane holds the coarse matches (best " << plane_share * 100.0
                   << " %); matching without the flat set-up prior";
    }
    if (p1.good_fraction <= 0.0) use_plane = false;
  }
  FillScanlines(p1.disparity, p1.good);
  clock.Lap("level" + std::to_string(coarse) + "_phase1");
  check_cancel();

  cv::Mat good = p1.good, lr_ok = p1.lr_ok, disparity, vertical;
  PeakModel model = p1.model;
  cv::Mat control;
  if (proposed) {
    MedianFilterFloat(p1.disparity, MedianSize(pl[coarse].size(), opt.median_px));
    control = p1.disparity;
    BsplinePrefilter(control);
    RefineControlVertices(control, model, refine, cancel);
    clock.Lap("level" + std::to_string(coarse) + "_phase2");
  } else {
    disparity = p1.disparity;
  }
  p1 = Phase1Result{};
  done += share[coarse];
  report(done / total_share, "level " + std::to_string(coarse) + " done");

  cv::Mat final_weak;  // the narrow fit's verification test at the final level, when it ran
  for (int l = coarse - 1; l >= 0; --l) {
    check_cancel();
    const cv::Size size = pl[l].size();
    // The coarser level's spline on this grid, in this level's pixels. (Its control vertices on
    // this grid are not needed: phase 1 below starts the spline afresh from its matches.)
    cv::Mat d_up = BsplineUpsample(control, size, 2.0f);
    control.release();
    const DisparityPlane level_plane = plane.Scaled(static_cast<double>(1 << (coarse - l)));
    const double level_relief = opt.plane_relief_px / (1 << l);
    if (use_plane) ClampToPlaneBand(level_plane, level_relief, d_up, cv::Mat());
    if (!vertical.empty()) {
      cv::Mat v;
      cv::resize(vertical, v, size, 0, 0, cv::INTER_LINEAR);
      v *= 2.0;  // in place: no second image-sized buffer
      vertical = v;
    }
    {
      cv::Mat m;
      cv::resize(lr_ok, m, size, 0, 0, cv::INTER_NEAREST);
      lr_ok = m;
    }
    clock.Lap("level" + std::to_string(l) + "_upsample");
    if (static_cast<double>(size.area()) > opt.phase2_max_pixels) {
      // The coarser level's window stats, matches and model are replaced below: freed first,
      // they leave room in the heap for this level's outputs (the peak of a full-size match).
      ls = WindowStats{};
      good.release();
      model = PeakModel{};
      NarrowFitResult fit;
      if (opt.normalized_fit_weight > 0.0) {
        NarrowFitPair normalized;
        normalized.left = NormalizeLocalContrast(pl[l], opt.normalized_fit_window_px,
                                                 opt.normalized_fit_floor_grey, &normalized.left_energy);
        normalized.right = NormalizeLocalContrast(pr[l], opt.normalized_fit_window_px,
                                                  opt.normalized_fit_floor_grey);
        normalized.weight = static_cast<float>(opt.normalized_fit_weight);
        normalized.full_share = static_cast<float>(opt.normalized_fit_full_share);
        clock.Lap("level" + std::to_string(l) + "_normalize");
        fit = NarrowFit(pl[l], pr[l], d_up, vertical, lr_ok, opt, false, &normalized);
      } else {
        fit = NarrowFit(pl[l], pr[l], d_up, vertical, lr_ok, opt);
      }
      d_up.release();
      // The verification needs only the narrow fit's weak mask from here on.
      ls = WindowStats{};
      if (use_plane) {
        ClampToPlaneBand(level_plane, level_relief, fit.disparity, fit.good);
        fit.model.rho0.setTo(0.0f, fit.good == 0);
      }
      good = fit.good;
      model = fit.model;
      if (l == 0) {
        disparity = fit.disparity;
        final_weak = fit.weak;
        control.release();
      } else {
        control = fit.disparity.clone();
        BsplinePrefilter(control);
      }
      clock.Lap("level" + std::to_string(l) + "_narrow_fit");
      done += share[l];
      report(done / total_share, "level " + std::to_string(l) + " done");
      continue;
    }
    ls = ComputeWindowStats(pl[l], opt.window_px);
    cv::Mat warped;
    WarpRight(pr[l], d_up, vertical, warped);
    // One set of window stats of the resampled image for the band and the vertical search.
    const WindowStats ws = ComputeWindowStats(warped, opt.window_px);
    const bool search_vertical = l > 0 && opt.vertical_search_px > 0.0;
    BandResult band = MatchBand(pl[l], ls, warped, ws, d_up, lr_ok, opt, search_vertical);
    clock.Lap("level" + std::to_string(l) + "_band");
    if (l > 0 && opt.vertical_search_px > 0.0) {
      // Limit in this level's pixels, with room for the estimate to overshoot while it settles.
      const double limit = opt.vertical_search_px / (1 << l) * 1.5 + 0.25;
      UpdateVertical(pl[l], ls, warped, ws,
                     {band.rho_minus, band.rho_plus, band.rho_centre, band.best_shift, band.good},
                     limit, opt.window_px, vertical);
      // On a twill the fit can find a vertical offset that is not there (the denim of the
      // simulated rig, exact calibration: -0.25 px on average, 0.06 mm of height bias); it is
      // kept only where it makes the views correlate clearly better (core/stereo/vertical.h).
      if (opt.vertical_check && !vertical.empty() &&
          !(VerticalFieldGain(pl[l], pr[l], d_up, vertical, band.good, opt.window_px) > opt.vertical_min_gain)) {
        vertical.setTo(0.0f);
      }
    }
    warped.release();
    clock.Lap("level" + std::to_string(l) + "_vertical");
    // Where the band's winner is the upsampled estimate itself, the peak lies within a pixel of
    // it: fit the model to NCC sampled at d_up and d_up +/- refit_step_px instead of the
    // integer shifts.
    RefitModel(pl[l], pr[l], d_up, vertical, band.good, band.rho_centre, band.best_shift,
               static_cast<float>(opt.refit_step_px), opt, band.model, band.init);
    if (use_plane) {
      // A band winner off the plane is a false match: not in M, the estimate clamped.
      ClampToPlaneBand(level_plane, level_relief, band.init, band.good);
      band.model.rho0.setTo(0.0f, band.good == 0);
    }
    d_up.release();
    clock.Lap("level" + std::to_string(l) + "_phase1");
    control = band.init;
    good = band.good;
    model = band.model;
    band = BandResult{};
    BsplinePrefilter(control);
    RefineControlVertices(control, model, refine, cancel);
    // Before a narrow-fit level the re-fit pass is skipped: that level samples the NCC peak
    // around this estimate again anyway, and needs it within a pixel, not within a tenth
    // (full-size plane: RMS 0.1084 -> 0.1088 px for 1.1 s less CPU, a quarter of the match).
    const bool next_is_narrow =
        l > 0 && static_cast<double>(pl[l - 1].total()) > opt.phase2_max_pixels;
    const int refits = next_is_narrow ? 0 : opt.refits_per_level;
    for (int pass = 0; pass < refits; ++pass) {
      cv::Mat current, init;
      BsplineEvaluate(control, current);
      RefitModel(pl[l], pr[l], current, vertical, good, cv::Mat(), cv::Mat(),
                 static_cast<float>(opt.refit_step_px), opt, model, init);
      control = init;
      BsplinePrefilter(control);
      RefineControlVertices(control, model, refine, cancel);
    }
    clock.Lap("level" + std::to_string(l) + "_phase2");
    done += share[l];
    report(done / total_share, "level " + std::to_string(l) + " done");
  }
  if (proposed && !control.empty()) BsplineEvaluate(control, disparity);
  control.release();
  const bool cost_filter = proposed && opt.cost_filter_radius_px > 0;
  if (cost_filter) {
    // (core/stereo/cost_filter.h) Its left-right failures are NaN: invalid below.
    disparity = CostFilterMatch(pl[0], pr[0], left_in, right_in, min_d, max_d, opt).disparity;
    clock.Lap("cost_filter");
  }
  // Verification (beyond the thesis): a textured left window outside M that does not correlate
  // with the right view at its final disparity holds a wrong estimate, whatever its neighbours
  // say. (Good matches are left alone: at quarter scale aliased weaves correlate weakly even at
  // the right disparity, and refuting them cost up to 60 % of the valid pixels; there even the
  // pixels outside M correlate weakly where they are right, hence verify_min_pixels.) On the
  // simulated rig these were the pixels beyond the right view's edge that the smoothing had
  // carried in, 3-9 px off (most of the height RMS along that edge).
  cv::Mat refuted;
  if (proposed && !cost_filter && opt.verify_rho_t > -1.0 && static_cast<double>(w) * h >= opt.verify_min_pixels) {
    if (!final_weak.empty()) {
      refuted = final_weak & (good == 0);
    } else {
      cv::Mat rho, warped, product, box;
      WarpRight(pr[0], disparity, vertical, warped);
      const WindowStats ws = ComputeWindowStats(warped, opt.window_px);
      NccAtShift(pl[0], ls, warped, ws, 0, 0, opt.window_px, rho, product, box);
      refuted = (ls.std > opt.sigma_t) & (rho < opt.verify_rho_t) & (good == 0);
    }
    clock.Lap("verify");
  }
  pl.clear();
  pr.clear();

  // Validity and confidence at full resolution (core/stereo/validity.h).
  const ValiditySummary summary =
      ValidateDisparity(disparity, good, model, refuted, opt.support_radius_px,
                        static_cast<float>(min_d) - 1.0f, static_cast<float>(max_d) + 1.0f,
                        result.confidence);
  const long long valid = summary.valid, good_count = cv::countNonZero(good);
  result.valid_fraction = static_cast<double>(valid) / (static_cast<double>(w) * h);
  result.good_fraction = static_cast<double>(good_count) / (static_cast<double>(w) * h);
  result.min_found = summary.min;
  result.max_found = summary.max;
  result.disparity = disparity;
  result.good_match = good;
  result.vertical_disparity = vertical.empty() ? cv::Mat::zeros(disparity.size(), CV_32F) : vertical;
  clock.Lap("finish");
  double total = 0.0;
  for (const auto& [name, ms] : result.timings_ms) total += ms;
  result.timings_ms.emplace_back("total", total);
  if (result.valid_fraction < opt.min_valid_fraction) {
    std::ostringstream msg;
    msg << "no texture to match: only " << result.valid_fraction * 100.0
        << " % of the left image could be matched (valid fraction " << result.valid_fraction
        << ", minimum " << opt.min_valid_fraction
        << "); check that the images show the textured specimen, are not blank or saturated, "
           "and that the disparity range is right";
    throw MatchFailure(msg.str(), result.valid_fraction);
  }
  report(1.0, "done");
  FQA_LOG_INFO << "stereo match " << w << " x " << h << " (" << SubpixelMethodName(result.method)
               << ", " << levels << " levels): valid " << result.valid_fraction << ", "
               << total << " ms; CPU ms per stage:" << clock.CpuText()
               << "; minor page faults per stage:" << clock.FaultText();
  return result;
}

}  // namespace fabricqa::stereo
