#include "core/calib/stereo_calibrator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/calib/rectification.h"
#include "core/common/clock.h"
#include "core/calib/target_detection_internal.h"
#include "core/common/error.h"
#include "core/common/image_io.h"
#include "core/common/log.h"
#include "core/jobs/job.h"

namespace fabricqa {

void CalibrationOptions::Check() const {
  detection.Check();
  mono.Check();
  CheckOption(rectify_alpha >= -1 && rectify_alpha <= 1, "rectify_alpha", "-1 (OpenCV default) or in [0, 1]");
  CheckOption(coverage_cols >= 1 && coverage_cols <= 100, "coverage_cols", "between 1 and 100");
  CheckOption(coverage_rows >= 1 && coverage_rows <= 100, "coverage_rows", "between 1 and 100");
}

void CalibrationOptions::Describe(OptionSet& set) {
  detection.Describe(set);
  mono.Describe(set);
  set.Add("refine_jointly", &refine_jointly, "refine intrinsics and extrinsics together after the fixed-intrinsics step");
  set.Add("rectify_alpha", &rectify_alpha, "stereoRectify alpha: 0 valid pixels only .. 1 all pixels", -1, 1);
  set.Add("coverage_cols", &coverage_cols, "coverage map cells across", 1, 100);
  set.Add("coverage_rows", &coverage_rows, "coverage map cells down", 1, 100);
  set.Add("allow_swapped", &allow_swapped, "write the calibration even if the left camera is on the right");
  set.Add("left_serial", &left_serial, "left camera serial number (metadata)");
  set.Add("right_serial", &right_serial, "right camera serial number (metadata)");
}

Json StereoQualityReport::ToJson() const {
  Json j = Json::MakeObject();
  j["rms_left"] = rms_left_px;
  j["rms_right"] = rms_right_px;
  j["rms_stereo"] = rms_stereo_px;
  j["rms_stereo_fixed_intrinsics"] = rms_stereo_fixed_intrinsics_px;
  j["baseline_mm"] = baseline_mm;
  j["rectified_vertical_error_px"] = vertical_error_rms_px;
  j["rectified_vertical_error_max_px"] = vertical_error_max_px;
  j["median_disparity_px"] = median_disparity_px;
  j["cameras_swapped"] = cameras_swapped;
  if (!swap_message.empty()) j["swap_message"] = swap_message;
  Json cov = Json::MakeObject();
  cov["cols"] = coverage_cols;
  cov["rows"] = coverage_rows;
  cov["left"] = coverage_left;
  cov["right"] = coverage_right;
  cov["fraction_left"] = coverage_fraction_left;
  cov["fraction_right"] = coverage_fraction_right;
  j["coverage"] = cov;
  Json pairs = Json::MakeArray();
  for (std::size_t i = 0; i < pair_names.size(); ++i) {
    Json p = Json::MakeObject();
    p["view"] = pair_names[i];
    p["rms_left"] = per_pair_rms_left_px[i];
    p["rms_right"] = per_pair_rms_right_px[i];
    pairs.PushBack(p);
  }
  j["pairs"] = pairs;
  return j;
}

namespace {

Json CameraJson(const MonoCalibration& m) {
  Json j = Json::MakeObject();
  j["rms_px"] = m.rms_px;
  j["fx"] = m.K(0, 0);
  j["fy"] = m.K(1, 1);
  j["cx"] = m.K(0, 2);
  j["cy"] = m.K(1, 2);
  j["dist"] = std::vector<double>(m.D.val, m.D.val + 5);
  Json sd = Json::MakeObject();
  for (const auto& [name, value] : m.std_dev) sd[name] = value;
  j["std_dev"] = sd;
  Json views = Json::MakeArray();
  for (const auto& v : m.views) {
    Json o = Json::MakeObject();
    o["view"] = v.name;
    o["used"] = v.used;
    o["rms_px"] = v.rms_px >= 0 ? Json(v.rms_px) : Json();
    if (!v.used) o["reason"] = v.rejected_reason;
    views.PushBack(o);
  }
  j["views"] = views;
  return j;
}

std::string MakeId(const StereoCalibration& c) {
  // Versioned record id: creation time plus a digest of the numbers, so two calibrations made the
  // same second still differ.
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  };
  for (double v : c.K1.val) mix(v);
  for (double v : c.K2.val) mix(v);
  for (double v : c.T.val) mix(v);
  for (double v : c.R.val) mix(v);
  std::string stamp = c.meta.created_utc;
  stamp.erase(std::remove_if(stamp.begin(), stamp.end(), [](char ch) { return ch == '-' || ch == ':'; }), stamp.end());
  stamp = stamp.substr(0, stamp.find('.'));
  return "calib-" + stamp + "-" + cv::format("%08x", unsigned(h & 0xffffffffu));
}

void Coverage(const std::vector<std::vector<cv::Point2f>>& views, cv::Size size, int cols, int rows, std::vector<int>& cells,
              double& fraction) {
  cells.assign(cols * rows, 0);
  for (const auto& v : views)
    for (const auto& p : v) {
      const int cx = std::clamp(int(p.x * cols / size.width), 0, cols - 1);
      const int cy = std::clamp(int(p.y * rows / size.height), 0, rows - 1);
      ++cells[cy * cols + cx];
    }
  fraction = double(std::count_if(cells.begin(), cells.end(), [](int c) { return c > 0; })) / cells.size();
}

}  // namespace

Json StereoCalibrationResult::RejectedViewsJson() const {
  Json j = Json::MakeObject();
  for (const MonoCalibration* m : {&left, &right}) {
    Json list = Json::MakeArray();
    for (int i = 0; i < int(m->views.size()); ++i) {
      const CalibrationView& v = m->views[i];
      if (std::find(report.pair_indices.begin(), report.pair_indices.end(), i) != report.pair_indices.end()) continue;
      Json o = Json::MakeObject();
      o["view"] = v.name;
      o["reason"] = v.used ? "the other camera's view of this pair is unusable or shares too few points"
                           : v.rejected_reason;
      list.PushBack(o);
    }
    j[m->camera] = list;
  }
  return j;
}

Json StereoCalibrationResult::SummaryJson() const {
  Json j = Json::MakeObject();
  j["rms_left"] = report.rms_left_px;
  j["rms_right"] = report.rms_right_px;
  j["rms_stereo"] = report.rms_stereo_px;
  j["views_used"] = int(report.pair_names.size());
  j["views_rejected"] = RejectedViewsJson();
  j["baseline_mm"] = report.baseline_mm;
  j["rectified_vertical_error_px"] = report.vertical_error_rms_px;
  j["rectified_vertical_error_max_px"] = report.vertical_error_max_px;
  j["cameras_swapped"] = report.cameras_swapped;
  if (!report.swap_message.empty()) j["swap_message"] = report.swap_message;
  j["calibration_id"] = calibration.meta.id;
  j["target"] = calibration.meta.target;
  j["model"] = calibration.meta.model;
  j["image_size"] = std::vector<int>{calibration.image_size.width, calibration.image_size.height};
  j["T"] = std::vector<double>(calibration.T.val, calibration.T.val + 3);
  j["left"] = CameraJson(left);
  j["right"] = CameraJson(right);
  j["quality"] = report.ToJson();
  return j;
}

StereoCalibrationResult CalibrateStereo(const std::vector<TargetDetection>& left_det,
                                        const std::vector<TargetDetection>& right_det,
                                        const std::vector<std::string>& left_names,
                                        const std::vector<std::string>& right_names, const TargetSpec& spec,
                                        const CalibrationOptions& options, const CalibrationProgress& progress) {
  options.Check();
  spec.Check();
  if (left_det.size() != right_det.size()) {
    ThrowBadInput("unequal number of views: " + std::to_string(left_det.size()) + " left, " +
                  std::to_string(right_det.size()) + " right; every left image needs its right partner");
  }
  auto report_progress = [&](double f, const std::string& stage) {
    if (progress) progress(f, stage);
  };
  StereoCalibrationResult result;
  report_progress(0.55, "calibrating left camera");
  result.left = CalibrateCamera(left_det, left_names, spec, options.mono, "left");
  report_progress(0.7, "calibrating right camera");
  result.right = CalibrateCamera(right_det, right_names, spec, options.mono, "right");
  if (result.left.image_size != result.right.image_size) {
    ThrowBadInput("left images are " + std::to_string(result.left.image_size.width) + " x " +
                  std::to_string(result.left.image_size.height) + " but right images are " +
                  std::to_string(result.right.image_size.width) + " x " + std::to_string(result.right.image_size.height));
  }
  report_progress(0.8, "calibrating the pair");

  // Pairs used by both cameras, matched by point id.
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img_l, img_r;
  StereoQualityReport& q = result.report;
  for (std::size_t v = 0; v < left_det.size(); ++v) {
    if (!result.left.views[v].used || !result.right.views[v].used) continue;
    std::map<int, std::size_t> right_index;
    for (std::size_t k = 0; k < right_det[v].ids.size(); ++k) right_index[right_det[v].ids[k]] = k;
    // The two cameras may have read a symmetric target from opposite ends: compare the direction
    // of one row in both images and, if they disagree, re-label the right view with the twin ids.
    {
      std::map<int, std::size_t> left_index;
      for (std::size_t k = 0; k < left_det[v].ids.size(); ++k) left_index[left_det[v].ids[k]] = k;
      const int a = 0, b = spec.type == TargetType::kTwoPlaneCircles ? spec.cols - 1 : spec.PointCount() - 1;
      if (TwinPointId(spec, a) >= 0 && left_index.count(a) && left_index.count(b) && right_index.count(a) &&
          right_index.count(b)) {
        const cv::Point2f dl = result.left.image_points[v][left_index[b]] - result.left.image_points[v][left_index[a]];
        const cv::Point2f dr =
            result.right.image_points[v][right_index[b]] - result.right.image_points[v][right_index[a]];
        if (dl.dot(dr) < 0) {
          std::map<int, std::size_t> twin;
          for (const auto& [id, k] : right_index) twin[TwinPointId(spec, id)] = k;
          right_index.swap(twin);
        }
      }
    }
    std::vector<cv::Point3f> o;
    std::vector<cv::Point2f> l, r;
    for (std::size_t k = 0; k < left_det[v].ids.size(); ++k) {
      const auto it = right_index.find(left_det[v].ids[k]);
      if (it == right_index.end()) continue;
      o.push_back(left_det[v].object_points[k]);
      l.push_back(result.left.image_points[v][k]);
      r.push_back(result.right.image_points[v][it->second]);
    }
    if (o.size() < 6) continue;
    obj.push_back(o);
    img_l.push_back(l);
    img_r.push_back(r);
    q.pair_names.push_back(result.left.views[v].name);
    q.pair_indices.push_back(int(v));
  }
  if (obj.empty()) {
    ThrowMeasurement("no view pair has the target usable in both cameras (see the per-camera reasons: left " +
                     result.left.camera + ", right): capture pairs where both cameras see the whole target");
  }

  const cv::Size size = result.left.image_size;
  cv::Mat K1(result.left.K), D1(result.left.D), K2(result.right.K), D2(result.right.D);
  K1 = K1.clone(), D1 = D1.clone(), K2 = K2.clone(), D2 = D2.clone();
  cv::Mat R, T, E, F, per_view;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, options.mono.max_iterations, 1e-12);
  double rms = 0;
  try {
    rms = cv::stereoCalibrate(obj, img_l, img_r, K1, D1, K2, D2, size, R, T, E, F, per_view, cv::CALIB_FIX_INTRINSIC,
                              criteria);
    q.rms_stereo_fixed_intrinsics_px = rms;
    if (options.refine_jointly) {
      cv::Mat K1j = K1.clone(), D1j = D1.clone(), K2j = K2.clone(), D2j = D2.clone(), Rj = R.clone(), Tj = T.clone();
      cv::Mat per_view_j;
      const int flags = cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_USE_EXTRINSIC_GUESS | options.mono.CalibrateFlags();
      const double rms_j = cv::stereoCalibrate(obj, img_l, img_r, K1j, D1j, K2j, D2j, size, Rj, Tj, E, F, per_view_j,
                                               flags, criteria);
      if (std::isfinite(rms_j) && rms_j <= rms) {
        rms = rms_j;
        K1 = K1j, D1 = D1j, K2 = K2j, D2 = D2j, R = Rj, T = Tj, per_view = per_view_j;
      }
    }
  } catch (const cv::Exception& e) {
    ThrowMeasurement(std::string("stereo calibration failed: ") + e.err +
                     "; capture more pairs with the target tilted in different directions");
  }

  StereoCalibration& c = result.calibration;
  c.image_size = size;
  c.K1 = calib_internal::ToMatx<3, 3>(K1);
  c.K2 = calib_internal::ToMatx<3, 3>(K2);
  c.D1 = calib_internal::ToMatx<1, 5>(D1);
  c.D2 = calib_internal::ToMatx<1, 5>(D2);
  c.R = calib_internal::ToMatx<3, 3>(R);
  c.T = cv::Vec3d(T.at<double>(0), T.at<double>(1), T.at<double>(2));
  c.rms = rms;
  c.rectification = RectifyMatrices(c, options.rectify_alpha);

  // Quality: residual vertical disparity of the matched target points after rectification.
  const StoredRectification& rect = c.rectification;
  std::vector<double> dy_all, disparity;
  double sum2 = 0, max_dy = 0;
  for (std::size_t v = 0; v < obj.size(); ++v) {
    std::vector<cv::Point2f> ul, ur;
    cv::undistortPoints(img_l[v], ul, c.K1, c.D1, rect.R1, rect.P1);
    cv::undistortPoints(img_r[v], ur, c.K2, c.D2, rect.R2, rect.P2);
    for (std::size_t k = 0; k < ul.size(); ++k) {
      const double dy = ul[k].y - ur[k].y;
      sum2 += dy * dy;
      max_dy = std::max(max_dy, std::abs(dy));
      dy_all.push_back(dy);
      // Relative to each rectified principal point: OpenCV offsets them for a converged rig even
      // with CALIB_ZERO_DISPARITY (P2(0,2) != P1(0,2), Q accounts for it), and only this
      // geometric part says which camera is on which side.
      disparity.push_back((ul[k].x - rect.P1(0, 2)) - (ur[k].x - rect.P2(0, 2)));
    }
  }
  q.vertical_error_rms_px = std::sqrt(sum2 / dy_all.size());
  q.vertical_error_max_px = max_dy;
  std::nth_element(disparity.begin(), disparity.begin() + disparity.size() / 2, disparity.end());
  q.median_disparity_px = disparity[disparity.size() / 2];
  q.rms_left_px = result.left.rms_px;
  q.rms_right_px = result.right.rms_px;
  q.rms_stereo_px = rms;
  q.baseline_mm = c.baseline_mm();
  for (int v = 0; v < per_view.rows; ++v) {
    q.per_pair_rms_left_px.push_back(per_view.at<double>(v, 0));
    q.per_pair_rms_right_px.push_back(per_view.at<double>(v, 1));
  }
  q.coverage_cols = options.coverage_cols;
  q.coverage_rows = options.coverage_rows;
  Coverage(img_l, size, q.coverage_cols, q.coverage_rows, q.coverage_left, q.coverage_fraction_left);
  Coverage(img_r, size, q.coverage_cols, q.coverage_rows, q.coverage_right, q.coverage_fraction_right);
  // With the right camera at +x of the left (the standard rig), T.x < 0 in OpenCV's convention
  // and rectified disparities are positive.
  q.cameras_swapped = c.T[0] > 0 || q.median_disparity_px < 0;
  if (q.cameras_swapped) {
    q.swap_message = cv::format(
        "the camera given as left is to the right of the one given as right (T.x = %+.1f mm, median rectified "
        "disparity f*b/Z %.1f px; expected T.x < 0 and positive disparity): swap the --left and --right images or "
        "the cameras' cables",
        c.T[0], q.median_disparity_px);
  }

  CalibrationMetadata& m = c.meta;
  m.created_utc = UtcNowIso8601();
  m.left_serial = options.left_serial;
  m.right_serial = options.right_serial;
  m.target = spec.Text();
  m.model = options.mono.model;
  m.source = "calibrate";
  m.views = q.pair_names;
  for (const auto& v : result.left.views)
    if (v.used) m.per_view_rms_left.push_back(v.rms_px);
  for (const auto& v : result.right.views)
    if (v.used) m.per_view_rms_right.push_back(v.rms_px);
  m.rectified_vertical_error_px = q.vertical_error_rms_px;
  m.id = MakeId(c);
  c.Validate("new calibration");
  FQA_LOG_INFO << "stereo RMS " << cv::format("%.3f", rms) << " px, baseline " << cv::format("%.2f", q.baseline_mm)
               << " mm, rectified vertical error " << cv::format("%.3f", q.vertical_error_rms_px) << " px RMS";
  if (q.cameras_swapped && !options.allow_swapped) {
    ThrowMeasurement(q.swap_message + " (or pass --allow-swapped to keep it)");
  }
  report_progress(1.0, "done");
  return result;
}

StereoCalibrationResult CalibrateStereoFromFiles(const std::vector<std::string>& left_paths,
                                                 const std::vector<std::string>& right_paths, const TargetSpec& spec,
                                                 const CalibrationOptions& options, const CalibrationProgress& progress,
                                                 const CancellationToken* cancel) {
  options.Check();
  spec.Check();
  if (left_paths.empty() || right_paths.empty()) {
    ThrowBadInput(std::string("no ") + (left_paths.empty() ? "left" : "right") + " images given");
  }
  if (left_paths.size() != right_paths.size()) {
    ThrowBadInput("unequal number of images: " + std::to_string(left_paths.size()) + " left, " +
                  std::to_string(right_paths.size()) + " right; every left image needs its right partner");
  }
  const int n = int(left_paths.size());
  std::vector<std::string> paths(left_paths);
  paths.insert(paths.end(), right_paths.begin(), right_paths.end());
  // All images are read (and their sizes compared) before any detection, so a corrupt file or
  // a stray size fails in seconds, not after minutes of detection.
  std::vector<cv::Mat> images(paths.size());
  std::vector<std::string> errors(paths.size());
  cv::parallel_for_(cv::Range(0, int(paths.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      try {
        images[i] = ReadImage(paths[i], cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
      } catch (const Error& e) {
        errors[i] = e.what();
      }
    }
  });
  for (const auto& e : errors)
    if (!e.empty()) ThrowBadInput(e);
  for (int i = 1; i < int(paths.size()); ++i) {
    if (images[i].size() != images[0].size()) {
      ThrowBadInput("images of different sizes: '" + paths[0] + "' is " + std::to_string(images[0].cols) + " x " +
                    std::to_string(images[0].rows) + " but '" + paths[i] + "' is " + std::to_string(images[i].cols) +
                    " x " + std::to_string(images[i].rows) + "; all views must come from the same camera settings");
    }
  }
  std::vector<TargetDetection> detections(paths.size());
  std::atomic<int> done{0};
  // Whole images in parallel: detection of one view is mostly sequential OpenCV code.
  cv::parallel_for_(cv::Range(0, int(paths.size())), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      if (cancel && cancel->cancelled()) return;
      detections[i] = DetectTarget(images[i], spec, options.detection);
      images[i].release();
      const int d = ++done;
      if (progress) progress(0.5 * d / paths.size(), "detecting the target");
    }
  });
  if (cancel && cancel->cancelled()) throw Error(ErrorKind::kCancelled, "calibration cancelled");
  std::vector<TargetDetection> left(detections.begin(), detections.begin() + n),
      right(detections.begin() + n, detections.end());
  std::vector<std::string> left_names, right_names;
  for (const auto& p : left_paths) left_names.push_back(std::filesystem::path(p).filename().string());
  for (const auto& p : right_paths) right_names.push_back(std::filesystem::path(p).filename().string());
  for (int i = 0; i < n; ++i) {
    if (!left[i].quality.usable) FQA_LOG_INFO << "left " << left_names[i] << ": " << left[i].quality.reason;
    if (!right[i].quality.usable) FQA_LOG_INFO << "right " << right_names[i] << ": " << right[i].quality.reason;
  }
  // Pairs are named after the left file in the stereo report.
  StereoCalibrationResult result = CalibrateStereo(left, right, left_names, right_names, spec, options, progress);
  return result;
}

std::vector<std::string> CalibrationWarnings(const StereoCalibration& active, std::chrono::system_clock::time_point now,
                                             std::chrono::hours max_age, const std::string& left_serial,
                                             const std::string& right_serial) {
  std::vector<std::string> warnings;
  std::tm tm{};
  if (active.meta.created_utc.size() >= 19 &&
      (std::istringstream(active.meta.created_utc.substr(0, 19)) >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S"))) {
    const auto created = std::chrono::system_clock::from_time_t(timegm(&tm));
    const auto age = std::chrono::duration_cast<std::chrono::hours>(now - created);
    if (age > max_age) {
      warnings.push_back("the active calibration " + active.meta.id + " is " + std::to_string(age.count() / 24) +
                         " days old (limit " + std::to_string(max_age.count() / 24) + " days): recalibrate the rig");
    }
  } else {
    warnings.push_back("the active calibration has no creation date: its age cannot be checked");
  }
  auto check = [&](const std::string& side, const std::string& stored, const std::string& now_serial) {
    if (!stored.empty() && !now_serial.empty() && stored != now_serial) {
      warnings.push_back("the " + side + " camera (serial " + now_serial + ") is not the one calibrated (serial " +
                         stored + "): recalibrate");
    }
  };
  check("left", active.meta.left_serial, left_serial);
  check("right", active.meta.right_serial, right_serial);
  return warnings;
}

}  // namespace fabricqa
