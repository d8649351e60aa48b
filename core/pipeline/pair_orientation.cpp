#include "core/pipeline/pair_orientation.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/rectification.h"
#include "core/pipeline/reconstruct.h"

namespace fabricqa {
namespace {

// At about this width the specimen's texture is still there for a 9 x 9 block matcher while a
// few pixels of residual vertical disparity have shrunk below one; a full-resolution pair is
// checked in some tens of milliseconds. Measured on the simulated rig's renders: 320-480 columns
// separate the orientations best.
constexpr int kCheckWidthPx = 400;

// The largest integer down-scale to about kCheckWidthPx columns that the calibration accepts.
int DownScale(cv::Size size) {
  for (int f = std::max(1, size.width / kCheckWidthPx); f > 1; --f) {
    if (size.width % f == 0 && size.height % f == 0) return f;
  }
  return 1;
}

cv::Mat SmallGrey(const cv::Mat& image, int factor) {
  cv::Mat grey;
  if (image.channels() == 1) grey = image;
  else cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  if (grey.depth() != CV_8U) grey.convertTo(grey, CV_8U, grey.depth() == CV_16U ? 1.0 / 257 : 1.0);
  if (factor == 1) return grey;
  cv::Mat small;
  cv::resize(grey, small, {grey.cols / factor, grey.rows / factor}, 0, 0, cv::INTER_AREA);
  return small;
}

double AcceptedShare(const Rectification& r, const cv::Mat& left, const cv::Mat& right, int min_disparity,
                     int num_disparities) {
  cv::Mat l, rr;
  r.RectifyPair(left, right, l, rr);
  const cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create(num_disparities, 9);
  bm->setMinDisparity(min_disparity);
  bm->setUniquenessRatio(15);
  bm->setTextureThreshold(10);
  bm->setSpeckleWindowSize(0);
  cv::Mat disparity;
  bm->compute(l, rr, disparity);
  // StereoBM marks rejected pixels with (min_disparity - 1) * 16.
  return static_cast<double>(cv::countNonZero(disparity >= min_disparity * 16)) /
         static_cast<double>(disparity.total());
}

}  // namespace

PairOrientation CheckPairOrientation(const cv::Mat& left, const cv::Mat& right, const StereoCalibration& calibration,
                                     double min_depth_mm, double max_depth_mm) {
  PairOrientation o;
  const int factor = DownScale(left.size());
  const cv::Mat l = SmallGrey(left, factor), r = SmallGrey(right, factor);
  const Rectification rect = ComputeRectification(calibration.ForImageSize(left.size()).ForImageSize(l.size()),
                                                  l.size(), 0);
  const auto [dmin, dmax] = DisparityRangeForDepths(rect.Q, min_depth_mm, max_depth_mm);
  const int num = std::max(16, (dmax - dmin + 16) / 16 * 16);
  if (num >= l.cols - 16) return o;  // no room to match at this size: nothing to say
  o.as_given_share = AcceptedShare(rect, l, r, dmin, num);
  o.swapped_share = AcceptedShare(rect, r, l, dmin, num);
  // Periodic texture gives either orientation some matches; the right one gets 2.4-7x more on the
  // simulated fabrics (quarter scale: knit 0.45 / 0.06, print 0.60 / 0.20, plain weave 0.09-0.13 /
  // 0.04, the weakest texture).
  o.swapped = o.swapped_share >= 0.05 && o.swapped_share > 2 * o.as_given_share;
  return o;
}

}  // namespace fabricqa
