#include "core/calib/stereo_calibration.h"

#include <cmath>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

template <int R, int C>
cv::Matx<double, R, C> ReadMatrix(const cv::FileStorage& fs, const std::string& key,
                                  const std::string& path) {
  cv::Mat m;
  fs[key] >> m;
  if (m.empty()) ThrowBadInput("calibration '" + path + "' has no '" + key + "' matrix");
  if (m.total() != static_cast<std::size_t>(R * C)) {
    ThrowBadInput("calibration '" + path + "': '" + key + "' must have " + std::to_string(R * C) +
                  " elements, has " + std::to_string(m.total()));
  }
  m.convertTo(m, CV_64F);
  m = m.reshape(1, R);
  cv::Matx<double, R, C> out;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) out(r, c) = m.at<double>(r, c);
  return out;
}

std::string ReadString(const cv::FileStorage& fs, const std::string& key) {
  const cv::FileNode n = fs[key];
  return n.isString() ? static_cast<std::string>(n) : std::string();
}

}  // namespace

StereoCalibration StereoCalibration::ForImageSize(cv::Size size) const {
  if (size == image_size) return *this;
  if (size.width <= 0 || size.height <= 0 || image_size.width % size.width != 0 ||
      image_size.height % size.height != 0 ||
      image_size.width / size.width != image_size.height / size.height) {
    ThrowBadInput("images are " + std::to_string(size.width) + " x " + std::to_string(size.height) +
                  " but the calibration is for " + std::to_string(image_size.width) + " x " +
                  std::to_string(image_size.height) +
                  " (only exact integer down-scales are accepted); recalibrate for this size");
  }
  const double s = 1.0 / (image_size.width / size.width);
  StereoCalibration out = *this;
  out.image_size = size;
  for (cv::Matx33d* K : {&out.K1, &out.K2}) {
    (*K)(0, 0) *= s;
    (*K)(1, 1) *= s;
    (*K)(0, 1) *= s;
    // Pixel centres: x_small + 0.5 = (x_big + 0.5) * s.
    (*K)(0, 2) = ((*K)(0, 2) + 0.5) * s - 0.5;
    (*K)(1, 2) = ((*K)(1, 2) + 0.5) * s - 0.5;
  }
  return out;
}

void StereoCalibration::Validate(const std::string& where) const {
  auto finite = [](const auto& m) {
    for (int i = 0; i < m.rows * m.cols; ++i)
      if (!std::isfinite(m.val[i])) return false;
    return true;
  };
  if (image_size.width <= 0 || image_size.height <= 0) ThrowBadInput(where + ": image size is missing or invalid");
  if (!finite(K1) || !finite(K2) || !finite(D1) || !finite(D2) || !finite(R) || !std::isfinite(T[0]) ||
      !std::isfinite(T[1]) || !std::isfinite(T[2])) {
    ThrowBadInput(where + ": calibration contains non-finite numbers");
  }
  for (const cv::Matx33d* K : {&K1, &K2}) {
    if ((*K)(0, 0) <= 0 || (*K)(1, 1) <= 0 || std::abs((*K)(2, 2) - 1.0) > 1e-9 || (*K)(2, 0) != 0 ||
        (*K)(2, 1) != 0) {
      ThrowBadInput(where + ": K1/K2 is not a camera matrix (positive focal lengths, last row 0 0 1)");
    }
  }
  const cv::Matx33d should_be_identity = R * R.t();
  if (cv::norm(should_be_identity - cv::Matx33d::eye()) > 1e-6 || std::abs(cv::determinant(R) - 1.0) > 1e-6) {
    ThrowBadInput(where + ": R is not a rotation matrix");
  }
  if (cv::norm(T) <= 0) ThrowBadInput(where + ": T (baseline) is zero");
}

void WriteCalibration(const std::string& path, const StereoCalibration& c) {
  c.Validate("calibration to write to '" + path + "'");
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "image_width" << c.image_size.width;
  fs << "image_height" << c.image_size.height;
  fs << "K1" << cv::Mat(c.K1) << "D1" << cv::Mat(c.D1);
  fs << "K2" << cv::Mat(c.K2) << "D2" << cv::Mat(c.D2);
  fs << "R" << cv::Mat(c.R) << "T" << cv::Mat(c.T);
  fs << "rms" << c.rms;
  fs << "baseline_mm" << c.baseline_mm();
  const CalibrationMetadata& m = c.meta;
  fs << "calibration_id" << m.id << "created_utc" << m.created_utc;
  fs << "left_serial" << m.left_serial << "right_serial" << m.right_serial;
  fs << "target" << m.target << "model" << m.model << "source" << m.source;
  if (!m.per_view_rms_left.empty()) fs << "per_view_rms_left" << m.per_view_rms_left;
  if (!m.per_view_rms_right.empty()) fs << "per_view_rms_right" << m.per_view_rms_right;
  if (!m.views.empty()) fs << "views" << m.views;
  if (m.rectified_vertical_error_px >= 0) fs << "rectified_vertical_error_px" << m.rectified_vertical_error_px;
  const StoredRectification& r = c.rectification;
  if (r.valid) {
    fs << "rectify_alpha" << r.alpha;
    fs << "R1" << cv::Mat(r.R1) << "R2" << cv::Mat(r.R2) << "P1" << cv::Mat(r.P1) << "P2" << cv::Mat(r.P2);
    fs << "Q" << cv::Mat(r.Q) << "roi1" << r.roi1 << "roi2" << r.roi2;
  }
  WriteFileAtomically(path, fs.releaseAndGetString());
}

StereoCalibration ReadCalibration(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) {
      ThrowBadInput("cannot open calibration '" + path + "': missing or not OpenCV YAML/XML");
    }
  } catch (const cv::Exception& e) {
    ThrowBadInput("calibration '" + path + "' is corrupt: " + e.what());
  }
  StereoCalibration c;
  try {
    if (fs["image_width"].empty() || fs["image_height"].empty()) {
      ThrowBadInput("calibration '" + path + "' has no image_width / image_height");
    }
    c.image_size = {static_cast<int>(fs["image_width"]), static_cast<int>(fs["image_height"])};
    c.K1 = ReadMatrix<3, 3>(fs, "K1", path);
    c.K2 = ReadMatrix<3, 3>(fs, "K2", path);
    c.D1 = ReadMatrix<1, 5>(fs, "D1", path);
    c.D2 = ReadMatrix<1, 5>(fs, "D2", path);
    c.R = ReadMatrix<3, 3>(fs, "R", path);
    const auto T = ReadMatrix<3, 1>(fs, "T", path);
    c.T = cv::Vec3d(T(0), T(1), T(2));
    if (!fs["rms"].empty()) c.rms = static_cast<double>(fs["rms"]);
    c.meta.id = ReadString(fs, "calibration_id");
    c.meta.created_utc = ReadString(fs, "created_utc");
    c.meta.left_serial = ReadString(fs, "left_serial");
    c.meta.right_serial = ReadString(fs, "right_serial");
    c.meta.target = ReadString(fs, "target");
    c.meta.model = ReadString(fs, "model");
    c.meta.source = ReadString(fs, "source");
    if (!fs["per_view_rms_left"].empty()) fs["per_view_rms_left"] >> c.meta.per_view_rms_left;
    if (!fs["per_view_rms_right"].empty()) fs["per_view_rms_right"] >> c.meta.per_view_rms_right;
    if (!fs["views"].empty()) fs["views"] >> c.meta.views;
    if (!fs["rectified_vertical_error_px"].empty()) {
      c.meta.rectified_vertical_error_px = static_cast<double>(fs["rectified_vertical_error_px"]);
    }
    if (!fs["R1"].empty() && !fs["P1"].empty() && !fs["R2"].empty() && !fs["P2"].empty() && !fs["Q"].empty()) {
      StoredRectification& r = c.rectification;
      r.R1 = ReadMatrix<3, 3>(fs, "R1", path);
      r.R2 = ReadMatrix<3, 3>(fs, "R2", path);
      r.P1 = ReadMatrix<3, 4>(fs, "P1", path);
      r.P2 = ReadMatrix<3, 4>(fs, "P2", path);
      r.Q = ReadMatrix<4, 4>(fs, "Q", path);
      if (!fs["roi1"].empty()) fs["roi1"] >> r.roi1;
      if (!fs["roi2"].empty()) fs["roi2"] >> r.roi2;
      if (!fs["rectify_alpha"].empty()) r.alpha = static_cast<double>(fs["rectify_alpha"]);
      r.valid = true;
    }
  } catch (const cv::Exception& e) {
    ThrowBadInput("calibration '" + path + "' is corrupt: " + e.what());
  }
  c.Validate("calibration '" + path + "'");
  return c;
}

}  // namespace fabricqa
