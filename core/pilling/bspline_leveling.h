#pragma once
// Leveling (METHOD.md §5.1, thesis §4.3.1): a least-squares tensor-product cubic B-spline surface
// (optionally rational, i.e. NURBS) with few control points follows tilt, drape and folds but is
// too stiff for yarn texture and pills; the pilling module subtracts it from the height map.
//
// The fit is made on block means of the height map (block size fit_block_mm), which averages the
// yarn texture out and keeps the normal equations small; robust reweighting (Tukey biweight,
// IRLS) stops pills from lifting the surface; a small second-difference penalty on the control
// net keeps holes (NaN regions larger than a span) well posed. Evaluation on the full grid uses
// separable basis matrices: S = Bv * P * Bu^T.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/option_set.h"

namespace fabricqa {

struct LevelingOptions {
  // Control-point spacing. Drape and folds on a specimen have wavelengths of several cm; yarn
  // texture repeats every 0.5-3 mm and pills are 1-6 mm across. With 20 mm spacing a 5 mm,
  // 120 mm-wavelength fold is removed to 2 um RMS (15 mm: 0.6 um) while pills, down-weighted by
  // the robust fit, and the yarn texture are far too small for the spline to follow. 15 mm
  // followed part of a low fuzz patch 6-20 mm across (its flanks lie below the robust cut-off,
  // 4.685 x the 0.01 mm sigma floor) and lowered the pills on it by up to 0.06 mm
  // (fabricqa-bench-pilling).
  double control_spacing_mm = 20.0;
  double fit_block_mm = 1.0;       // block-mean size of the samples the fit is made on
  double smoothness = 1e-4;        // second-difference penalty, relative to the data term
  int robust_iterations = 4;       // IRLS passes after the first least-squares fit
  double robust_tuning = 4.685;    // Tukey biweight cut-off in robust sigmas (95 % efficiency)
  // Floor of the robust sigma. Block means average the yarn texture away, so their scatter can
  // be far below the spline's own approximation error on a steep fold; without a floor the
  // fold's crests would be rejected as outliers. Pills (>= 0.1 mm) stay well outside it.
  double robust_min_sigma_mm = 0.01;
  bool rational = false;           // NURBS: also fit the control-point weights
  int rational_iterations = 2;     // alternations weights <-> control points when rational

  void Check() const;
  void Describe(OptionSet& set);
};

// A fitted leveling surface over a height map grid of `cols` x `rows` samples. Knots are uniform
// and clamped in sample (column / row) coordinates.
struct LevelingSurface {
  int cols = 0, rows = 0;
  int spans_u = 1, spans_v = 1;       // control points per axis = spans + 3
  cv::Mat control_mm;                  // CV_64F, (spans_v + 3) x (spans_u + 3)
  cv::Mat weights;                     // CV_64F, same size; all ones unless rational
  double control_spacing_u_mm = 0, control_spacing_v_mm = 0;  // actual spacing after rounding
  int fit_samples = 0;                 // block samples the fit used
  double fit_rms_mm = 0;               // weighted RMS residual of the block samples
  double robust_sigma_mm = 0;          // final robust scale of the block residuals
  double downweighted_fraction = 0;    // block samples with weight < 0.5 (pills, outliers)

  bool empty() const { return control_mm.empty(); }
  // The surface on its full grid, CV_32F rows x cols.
  cv::Mat Evaluate() const;
  // The surface at arbitrary (fractional) sample coordinates.
  double At(double col, double row) const;
};

// Fits the leveling surface of `height_mm` (CV_32F, NaN = invalid), grid spacing spacing_mm.
// Throws Error(kMeasurement) when there are too few valid samples to fit.
LevelingSurface FitLevelingSurface(const cv::Mat& height_mm, double spacing_mm,
                                   const LevelingOptions& options);

// Values and first index of the 4 non-zero clamped uniform cubic B-spline basis functions at
// parameter t in [0, spans]. Exposed for tests (partition of unity, continuity).
struct CubicBasis {
  int first = 0;
  double value[4] = {0, 0, 0, 0};
};
CubicBasis EvaluateCubicBasis(double t, int spans);

}  // namespace fabricqa
