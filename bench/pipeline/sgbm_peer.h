#pragma once
// The peer both pipeline benchmarks run beside ours: OpenCV StereoSGBM (MODE_SGBM_3WAY, 5 x 5,
// P1 200, P2 800, uniqueness 10, speckle 100 / 2) on the same rectified pair and disparity range,
// with its own sub-pixel estimate; and the process CPU clock both time with.
#include <ctime>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/stopwatch.h"

namespace fabricqa::bench {

// Process CPU time (all threads): the machine is shared, so wall time alone says little.
inline double CpuMs() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Float disparity in our convention (+inf where SGBM found no match); the wall and CPU time of
// the compute call alone.
inline cv::Mat SgbmDisparity(const cv::Mat& left, const cv::Mat& right, int dmin, int dmax, double* wall_ms,
                             double* cpu_ms) {
  cv::Mat gl = left, gr = right;
  if (left.channels() == 3) cv::cvtColor(left, gl, cv::COLOR_BGR2GRAY);
  if (right.channels() == 3) cv::cvtColor(right, gr, cv::COLOR_BGR2GRAY);
  const int range = ((dmax - dmin + 15) / 16) * 16;
  auto sgbm = cv::StereoSGBM::create(dmin, range, 5, 8 * 25, 32 * 25, 1, 63, 10, 100, 2, cv::StereoSGBM::MODE_SGBM_3WAY);
  Stopwatch watch;
  const double cpu0 = CpuMs();
  cv::Mat d16;
  sgbm->compute(gl, gr, d16);
  *wall_ms = watch.ElapsedMs();
  *cpu_ms = CpuMs() - cpu0;
  cv::Mat d;
  d16.convertTo(d, CV_32F, 1.0 / 16);
  // SGBM marks unmatched pixels with (minDisparity - 1) * 16.
  d.setTo(std::numeric_limits<float>::infinity(), d16 <= (dmin - 1) * 16);
  return d;
}

}  // namespace fabricqa::bench
