#pragma once
// Live guidance while calibration views are collected, as in ROS' camera_calibration: each
// detection is summarised by where the target sits (X, Y), how much of the image it fills (size)
// and how far it is tilted (skew), all in [0, 1]; the spread of these over the captured views
// tells the user what is still missing, and a coverage grid shows where in the image target
// points have fallen. Auto-capture takes a view when the target has been still for a few
// preview frames and the view adds something (new cells or a pose unlike every captured one).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/calib/targets.h"

namespace fabricqa {

// X, Y: position of the target's centre with its own extent discounted (0 = left / top edge,
// 1 = right / bottom). size: sqrt(target area / image area). skew: 0 = seen square on, 1 = the
// outer corner angle is 45 deg or more away from 90 deg (ROS' measure).
struct ViewParams {
  double x = 0, y = 0, size = 0, skew = 0;
};

// From a usable detection (needs 3 or more points; otherwise all zero). Grid targets seen whole
// use their four outer points; partial views (ChArUco) and the two-plane target use the extreme
// points of the detection.
ViewParams ComputeViewParams(const TargetDetection& detection);

// How far the captured views span each parameter, in [0, 1] (1 = the span ROS asks for:
// 0.7 in X and Y, 0.4 in size, 0.5 in skew).
struct GuidanceProgress {
  double x = 0, y = 0, size = 0, skew = 0;
  double Min() const;
};
GuidanceProgress ComputeProgress(const std::vector<ViewParams>& captured);

// Target points per cell of a cols x rows grid over the image (row-major), summed over views.
struct CoverageGrid {
  int cols = 8, rows = 6;
  cv::Size image_size;
  std::vector<int> counts;

  CoverageGrid() = default;
  CoverageGrid(int cols, int rows, cv::Size image_size);
  int CellOf(const cv::Point2f& p) const;  // -1 outside the image
  void Add(const std::vector<cv::Point2f>& points);
  // Cells that have no point yet and would get one from `points`.
  int NewCells(const std::vector<cv::Point2f>& points) const;
  double CoveredFraction() const;
  // Centre (pixel) of the largest empty area, found as the empty cell farthest from any covered
  // one; (-1, -1) when every cell is covered.
  cv::Point2f LargestGapCentre() const;
};

// What the user should do next, most useful first. The UI translates the codes.
enum class GuidanceHint {
  kShowTarget,        // not detected in one of the cameras
  kHoldStill,         // detected but moving
  kTiltMore,          // skew span too small
  kMoveCloser,        // size span too small and the views so far are small
  kMoveFarther,       // size span too small and the views so far are large
  kMoveLeft, kMoveRight, kMoveUp, kMoveDown,  // towards the largest uncovered area
  kEnoughViews,       // every bar full and coverage good: compute
};
std::string GuidanceHintCode(GuidanceHint hint);  // "tilt_more", ... (logs, tests)

struct GuidanceOptions {
  double still_px = 2.0;          // mean point motion between preview frames counted as still
  int still_frames = 3;           // consecutive still frames before auto-capture
  double min_param_distance = 0.2;  // ROS: a view whose (x, y, size, skew) L1 distance to every
                                    // captured view is above this is a new view
  int min_new_cells = 2;          // or: it puts points into this many empty coverage cells
  double enough_coverage = 0.6;   // covered fraction of the grid counted as good
  int min_views = 8;              // views before "enough" can be said (planar targets)
};

// Mean displacement of matched points (same ids) between two detections of one camera, in px;
// a large number when they share fewer than 3 ids.
double MeanPointMotion(const TargetDetection& previous, const TargetDetection& current);

// Decides, frame by frame, whether the pair now on the preview should be captured.
class AutoCaptureGate {
 public:
  explicit AutoCaptureGate(GuidanceOptions options = {}) : options_(options) {}
  // Feed each new preview pair's detections; true when this pair should be captured now (both
  // found, still for still_frames, and new compared with the captured views).
  bool Update(const TargetDetection& left, const TargetDetection& right, const std::vector<ViewParams>& captured,
              const CoverageGrid& coverage_left, const CoverageGrid& coverage_right);
  bool still() const { return still_count_ >= options_.still_frames; }
  // Call after a capture so the same still pose is not taken twice.
  void Captured() { still_count_ = 0; }
  bool IsNewView(const ViewParams& params, const TargetDetection& left, const TargetDetection& right,
                 const std::vector<ViewParams>& captured, const CoverageGrid& coverage_left,
                 const CoverageGrid& coverage_right) const;

 private:
  GuidanceOptions options_;
  TargetDetection last_left_, last_right_;
  bool have_last_ = false;
  int still_count_ = 0;
};

// Hints for the current state: the live detections (may be unusable), the captured views and the
// left camera's coverage. `planar` = false for the two-plane target (one view suffices; only
// coverage matters).
std::vector<GuidanceHint> ComputeHints(bool found_left, bool found_right, bool still,
                                       const std::vector<ViewParams>& captured, const CoverageGrid& coverage,
                                       bool planar, const GuidanceOptions& options = {});

// Detection on a preview frame: the frame is shrunk to at most max_width_px wide for speed and the
// points are scaled back to the frame's own pixel grid.
TargetDetection DetectOnPreview(const cv::Mat& frame, const TargetSpec& spec, int max_width_px = 800);

}  // namespace fabricqa
