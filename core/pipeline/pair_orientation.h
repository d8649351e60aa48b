#pragma once
// Whether a pair was taken the wrong way round. A pair whose left and right images (or cameras)
// are swapped still rectifies, and the matcher still finds scattered matches in it (a fifth of
// the pixels on a simulated knit), so the result would look like a bad surface instead of a
// mistake. Rectified with the right camera's maps, the swapped images do line up: a quick block
// matching of both orientations at a reduced size tells which one the images really have.
#include <opencv2/core.hpp>

#include "core/calib/stereo_calibration.h"

namespace fabricqa {

struct PairOrientation {
  double as_given_share = 0;  // pixels block matching accepts in the pair as given
  double swapped_share = 0;   // ... with left and right exchanged
  bool swapped = false;
};

// left / right: the raw (unrectified) images the calibration is for; disparities searched for
// depths in [min_depth_mm, max_depth_mm] from the left camera.
PairOrientation CheckPairOrientation(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration,
                                     double min_depth_mm, double max_depth_mm);

}  // namespace fabricqa
