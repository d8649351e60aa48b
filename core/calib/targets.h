#pragma once
// Calibration targets: their geometry (object points in mm) and their detection in an image.
// A detection carries image points, the matching object points and point ids (so partial
// ChArUco views and left/right pairs can be matched), and a quality record that says why a view
// is unusable when it is.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/option_set.h"

namespace fabricqa {

enum class TargetType { kChessboard, kCircles, kAsymmetricCircles, kTwoPlaneCircles, kCharuco };

// Names as on the command line (CONTRACTS.md): chessboard, circles, acircles, twoplane-circles,
// charuco.
std::string TargetTypeName(TargetType type);
TargetType ParseTargetType(const std::string& name);  // throws Error(kUsage) listing the names

// Field names are the CLI's flags (CONTRACTS.md fixes --spacing, --diameter, --fold-offset), so
// they carry no unit suffix; every length is in mm.
struct TargetSpec {
  TargetType type = TargetType::kChessboard;
  // chessboard: inner corners per row / column. circles, acircles: circles per row / column
  // (OpenCV's pattern size). twoplane-circles: per plane, columns along the fold x rows away from
  // it. charuco: squares per row / column.
  int cols = 9, rows = 6;
  double spacing = 25;      // mm: square side (chessboard, charuco) or circle pitch
  double diameter = 7;      // mm: circle diameter (circle targets; used for sub-pixel fitting)
  double fold_offset = 6.5; // mm: twoplane-circles, first row's centres from the fold line
  double marker = 0;        // mm: charuco marker side (0 = 0.7 x spacing)
  std::string dictionary = "DICT_5X5_100";  // charuco: an OpenCV predefined dictionary

  // The reference two-plane target of METHOD.md §2 and CONTRACTS.md.
  static TargetSpec TwoPlaneReference();
  // Defaults for a target type (twoplane-circles: the reference; others: the OpenCV samples').
  static TargetSpec DefaultFor(TargetType type);

  void Check() const;
  void Describe(OptionSet& set);
  std::string Text() const;   // one line, e.g. "chessboard 9x6 inner corners, 25 mm"
  int PointCount() const;     // number of object points (ids 0 .. PointCount()-1)
  bool IsPlanar() const { return type != TargetType::kTwoPlaneCircles; }
  bool HasCircles() const {
    return type == TargetType::kCircles || type == TargetType::kAsymmetricCircles ||
           type == TargetType::kTwoPlaneCircles;
  }
};

// Object points in mm, index = point id. Planar targets lie in z = 0, ordered as OpenCV's
// detectors return them. twoplane-circles: X along the fold (centred), the cameras look along +Z
// at the fold, plane 0 runs towards +Y and plane 1 towards -Y, both rising towards the cameras
// (-Z) at 45 deg; id = plane * cols * rows + row * cols + col, row 0 nearest the fold.
std::vector<cv::Point3f> TargetObjectPoints(const TargetSpec& spec);
// Unit normal of the circle (or square) carrying each point, in the target frame.
cv::Vec3d TargetPointNormal(const TargetSpec& spec, int id);
// twoplane-circles: which plane a point id is on, and its 2D coordinates within that plane (mm;
// x along the fold, y away from it) — what a planar homography sees.
int TwoPlanePlaneOf(const TargetSpec& spec, int id);
cv::Point2f TwoPlaneLocalPoint(const TargetSpec& spec, int id);

// The id the same physical point gets when the target is read from its other end (the 180 deg
// twin: an equally valid reading for one camera), or -1 when the target has no such twin.
// Left and right readings of a pair are made to agree with it.
int TwinPointId(const TargetSpec& spec, int id);

struct ViewQuality {
  bool usable = false;
  std::string reason;                 // empty when usable, else why not (for the user)
  double edge_width_px = -1;          // mean 10-90 % edge rise width at the target; < 0 unknown
  // Saturated pixels inside the target's outline; for circle targets inside its dark circles.
  double overexposed_fraction = 0;
  int points_found = 0;
};

struct TargetDetection {
  cv::Size image_size;
  std::vector<cv::Point2f> image_points;
  std::vector<cv::Point3f> object_points;
  std::vector<int> ids;
  ViewQuality quality;
};

enum class CircleCentreMethod { kEllipseFit, kMoments, kBlob };

struct DetectionOptions {
  double max_edge_width_px = 8;          // blur limit: wider 10-90 % edges reject the view
  // Clipped whites alone do not hurt (the OpenCV sample views have up to 22 % of the target
  // saturated and calibrate well); beyond half of the target the dark parts are bleeding too.
  // Circle targets are judged on their dark circles only (clipped paper is normal there).
  double max_overexposed_fraction = 0.5;
  int saturation_level = 250;            // 8-bit grey value counted as saturated
  // Circle centres: sub-pixel ellipse fit to the grey-level edge (default), grey-weighted
  // moments inside a local threshold, or the blob detector's own estimate.
  std::string circle_centre = "ellipse";
  bool chessboard_subpixel = true;       // cornerSubPix after findChessboardCornersSB

  void Check() const;
  void Describe(OptionSet& set);
  CircleCentreMethod CentreMethod() const;
};

// Detects `spec` in an 8-bit or 16-bit, grey or colour image. Never throws for an image that
// simply does not show the target: the quality record says why.
TargetDetection DetectTarget(const cv::Mat& image, const TargetSpec& spec,
                             const DetectionOptions& options = {});

// --- building blocks, exposed for tests and the wizard's live preview ---
cv::Mat ToGrey8(const cv::Mat& image);
// Circle blobs at any image resolution: area limits scale with the image, not OpenCV's fixed
// 25..5000 px^2 defaults.
std::vector<cv::KeyPoint> DetectCircleBlobs(const cv::Mat& grey, bool dark_on_light = true);
// Refines approximate centres of dark circles of about `radius_px`; returns false for a centre
// whose edge could not be fitted (left unchanged). Also returns the mean edge width.
std::vector<bool> RefineCircleCentres(const cv::Mat& grey, std::vector<cv::Point2f>& centres,
                                      const std::vector<float>& radius_px, CircleCentreMethod method,
                                      double* mean_edge_width_px = nullptr);
// Orders blob centres of the two-plane target (108 points for the reference) into ids; empty
// when the structure is not found.
bool OrderTwoPlanePoints(const std::vector<cv::Point2f>& centres, const TargetSpec& spec,
                         std::vector<cv::Point2f>& ordered, std::string* reason);

}  // namespace fabricqa
