// ChArUco through OpenCV 4.6 contrib aruco. Pitfalls of that version, handled here:
// - 4.6.0 changed the layout of boards with an EVEN number of rows (opencv_contrib #3291): boards
//   printed with OpenCV <= 4.5.5 or bought from calib.io put the markers in the other squares,
//   and 4.6 finds their markers but interpolates no (or misplaced) corners. There is no legacy
//   switch before 4.7 (setLegacyPattern), so such a view is reported with that explanation; our
//   own printed PDF uses the 4.6 layout and is always readable.
// - interpolateCornersCharuco needs >= 2 markers next to a corner (minMarkers) and returns
//   nothing, not an error, when it has too few; a corner set that is collinear is useless for a
//   homography, so such views are rejected with the reason.
// - Marker ids beyond the dictionary's size make CharucoBoard::create fail: checked up front.
#include <algorithm>
#include <map>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/target_detection_internal.h"
#include "core/common/error.h"

namespace fabricqa {

namespace {

const std::map<std::string, cv::aruco::PREDEFINED_DICTIONARY_NAME>& Dictionaries() {
  using namespace cv::aruco;
  static const std::map<std::string, PREDEFINED_DICTIONARY_NAME> names = {
      {"DICT_4X4_50", DICT_4X4_50},       {"DICT_4X4_100", DICT_4X4_100},   {"DICT_4X4_250", DICT_4X4_250},
      {"DICT_4X4_1000", DICT_4X4_1000},   {"DICT_5X5_50", DICT_5X5_50},     {"DICT_5X5_100", DICT_5X5_100},
      {"DICT_5X5_250", DICT_5X5_250},     {"DICT_5X5_1000", DICT_5X5_1000}, {"DICT_6X6_50", DICT_6X6_50},
      {"DICT_6X6_100", DICT_6X6_100},     {"DICT_6X6_250", DICT_6X6_250},   {"DICT_6X6_1000", DICT_6X6_1000},
      {"DICT_7X7_50", DICT_7X7_50},       {"DICT_7X7_100", DICT_7X7_100},   {"DICT_7X7_250", DICT_7X7_250},
      {"DICT_7X7_1000", DICT_7X7_1000},   {"DICT_ARUCO_ORIGINAL", DICT_ARUCO_ORIGINAL}};
  return names;
}

}  // namespace

cv::Ptr<cv::aruco::CharucoBoard> MakeCharucoBoard(const TargetSpec& spec) {
  const auto it = Dictionaries().find(spec.dictionary);
  if (it == Dictionaries().end()) ThrowUsage("unknown ArUco dictionary '" + spec.dictionary + "'");
  const cv::Ptr<cv::aruco::Dictionary> dictionary = cv::aruco::getPredefinedDictionary(it->second);
  const int markers = spec.cols * spec.rows / 2;
  if (markers > dictionary->bytesList.rows) {
    ThrowUsage("a " + std::to_string(spec.cols) + " x " + std::to_string(spec.rows) + " ChArUco board needs " +
               std::to_string(markers) + " markers but " + spec.dictionary + " has only " +
               std::to_string(dictionary->bytesList.rows) + "; choose a larger dictionary");
  }
  const double marker = spec.marker > 0 ? spec.marker : 0.7 * spec.spacing;
  return cv::aruco::CharucoBoard::create(spec.cols, spec.rows, float(spec.spacing), float(marker), dictionary);
}

namespace calib_internal {

TargetDetection DetectCharuco(const cv::Mat& grey, const TargetSpec& spec, const DetectionOptions& options) {
  TargetDetection d;
  const cv::Ptr<cv::aruco::CharucoBoard> board = MakeCharucoBoard(spec);
  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  // Corners are refined by interpolateCornersCharuco (cornerSubPix on the chessboard corners),
  // marker-corner refinement would only cost time.
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  std::vector<std::vector<cv::Point2f>> marker_corners, rejected;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(grey, board->dictionary, marker_corners, marker_ids, params, rejected);
  if (marker_ids.empty()) {
    d.quality.reason = "no ArUco markers of " + spec.dictionary + " found";
    return d;
  }
  cv::aruco::refineDetectedMarkers(grey, board, marker_corners, marker_ids, rejected);
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  const int count = cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, grey, board, corners, ids);
  const bool legacy_risk = spec.rows % 2 == 0;
  if (count < 6) {
    d.quality.reason = std::to_string(marker_ids.size()) + " markers found but only " + std::to_string(count) +
                       " ChArUco corners could be interpolated (need 6)";
    if (legacy_risk && marker_ids.size() >= 4) {
      d.quality.reason += "; with an even number of rows, a board printed by OpenCV < 4.6 or bought (calib.io) "
                          "uses the legacy layout that OpenCV 4.6 cannot read: print our target PDF or use an "
                          "odd number of rows";
    }
    return d;
  }
  // OpenCV 4.6's interpolation returns corners offset by about half a pixel (opencv_contrib #3301,
  // measured here on synthetic boards: +0.5 px in x and y); a cornerSubPix pass on the chessboard
  // corners themselves removes it.
  {
    double min_step = 1e9;
    for (std::size_t i = 1; i < corners.size(); ++i) min_step = std::min<double>(min_step, cv::norm(corners[i] - corners[i - 1]));
    const double square_px = min_step > 1e8 ? 20 : min_step;
    const int half = std::clamp(int(std::lround(0.12 * square_px)), 2, 25);
    cv::cornerSubPix(grey, corners, {half, half}, {-1, -1},
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 0.001));
  }
  // Collinear corners (one row) carry no homography.
  std::vector<cv::Point2f> object2d;
  for (int id : ids) object2d.emplace_back(board->chessboardCorners[id].x, board->chessboardCorners[id].y);
  cv::Mat cov, mean;
  cv::calcCovarMatrix(cv::Mat(object2d).reshape(1), cov, mean, cv::COVAR_NORMAL | cv::COVAR_ROWS);
  cv::Mat eig;
  cv::eigen(cov, eig);
  if (eig.at<double>(1) < 1e-6 * eig.at<double>(0)) {
    d.quality.reason = "the ChArUco corners found lie on one line: not usable for calibration";
    return d;
  }
  for (int i = 0; i < count; ++i) {
    d.image_points.push_back(corners[i]);
    d.object_points.push_back(board->chessboardCorners[ids[i]]);
    d.ids.push_back(ids[i]);
  }
  d.quality.edge_width_px = -1;  // no edge profile estimator for partial ChArUco views
  JudgeQuality(grey, spec, options, d);
  return d;
}

}  // namespace calib_internal
}  // namespace fabricqa
