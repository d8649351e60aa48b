#pragma once
// Areal statistics of a leveled surface (ISO 25178-2 amplitude and material-ratio parameters; the
// thesis' ISO 4287-style Rq, Sk, tp) and the height percentiles the reference plane is derived
// from. Formulas: docs/pilling.md.
#include <opencv2/core.hpp>

namespace fabricqa {

struct ArealStatistics {
  long long valid_samples = 0;
  double mean_mm = 0;   // mean of the leveled surface: the ISO mean plane
  double Sq_mm = 0;     // RMS height about the mean (= thesis Rq)
  double Ssk = 0;       // skewness (= thesis Sk)
  double Sku = 0;       // kurtosis
  double Sp_mm = 0;     // highest peak above the mean
  double Sv_mm = 0;     // deepest pit below the mean (positive)
  double Sz_mm = 0;     // Sp + Sv
};

// Over the finite samples of `leveled_mm` (CV_32F). All zero when no sample is finite.
ArealStatistics ComputeArealStatistics(const cv::Mat& leveled_mm);

// Areal material ratio Smr(c): fraction of valid samples higher than mean + c_mm (the thesis'
// bearing ratio tp at the height c_mm).
double MaterialRatio(const cv::Mat& leveled_mm, double mean_mm, double c_mm);

// Percentiles (0..100) of the finite samples, computed on an even subsample of at most
// max_samples values (exact when the map is smaller).
struct HeightPercentiles {
  double median_mm = 0;
  double low_tail_mm = 0;   // the requested low percentile
};
HeightPercentiles ComputeHeightPercentiles(const cv::Mat& leveled_mm, double low_percent,
                                           int max_samples = 400000);

}  // namespace fabricqa
