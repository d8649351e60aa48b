#pragma once
// The calibration of a stereo rig and its file, calib.yaml (CONTRACTS.md): OpenCV FileStorage
// YAML with image_width, image_height, K1, D1, K2, D2, R, T (left -> right, mm) and rms, plus our
// metadata keys. Readable by cv::FileStorage and OpenCV's Python bindings.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace fabricqa {

struct CalibrationMetadata {
  std::string id;            // unique id of this calibration record
  std::string created_utc;   // ISO 8601
  std::string left_serial, right_serial;
  std::string target;        // e.g. "chessboard 9x6 25mm"
  std::string model;         // distortion model, e.g. "full5" or "k1_fx=fy"
  std::string source;        // "calibrate", "simulated rig", ...
  std::vector<double> per_view_rms_left, per_view_rms_right;
  std::vector<std::string> views;     // file names of the view pairs used
  double rectified_vertical_error_px = -1;  // RMS; < 0 when unknown
};

// stereoRectify's output for image_size, stored with the calibration (keys R1 R2 P1 P2 Q roi1
// roi2 rectify_alpha) so every consumer rectifies identically. Optional: absent in files from
// other tools, then recomputed.
struct StoredRectification {
  bool valid = false;
  double alpha = 0;
  cv::Matx33d R1 = cv::Matx33d::eye(), R2 = cv::Matx33d::eye();
  cv::Matx34d P1 = cv::Matx34d::zeros(), P2 = cv::Matx34d::zeros();
  cv::Matx44d Q = cv::Matx44d::zeros();
  cv::Rect roi1, roi2;
};

struct StereoCalibration {
  cv::Size image_size;
  cv::Matx33d K1 = cv::Matx33d::eye(), K2 = cv::Matx33d::eye();
  cv::Matx<double, 1, 5> D1 = cv::Matx<double, 1, 5>::zeros(), D2 = cv::Matx<double, 1, 5>::zeros();
  cv::Matx33d R = cv::Matx33d::eye();  // left camera frame -> right camera frame
  cv::Vec3d T;                          // mm, stereoCalibrate's convention (X_r = R X_l + T)
  double rms = -1;                      // stereo reprojection RMS (px); < 0 when unknown
  CalibrationMetadata meta;
  StoredRectification rectification;

  double baseline_mm() const { return cv::norm(T); }
  // A calibration for image_size, applied to an exact integer down-scale (1/2, 1/3, ...) of it:
  // K scaled about the pixel-centre convention. Throws Error(kBadInput) for any other size.
  StereoCalibration ForImageSize(cv::Size size) const;
  // Throws Error(kBadInput) if matrices are not finite, K is not a camera matrix, or R is not a
  // rotation.
  void Validate(const std::string& where) const;
};

void WriteCalibration(const std::string& path, const StereoCalibration& calibration);  // atomic
StereoCalibration ReadCalibration(const std::string& path);  // throws Error(kBadInput) naming key

}  // namespace fabricqa
