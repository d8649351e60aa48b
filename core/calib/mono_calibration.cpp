#include "core/calib/mono_calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/calib3d.hpp>

#include "core/calib/target_detection_internal.h"
#include "core/common/error.h"
#include "core/common/log.h"

namespace fabricqa {

void MonoCalibrationOptions::Check() const {
  CheckOption(model == kModelFull5 || model == kModelReducedK1, "model", "full5 or k1_fx=fy");
  CheckOption(outlier_factor >= 1 && outlier_factor <= 100, "outlier_factor", "between 1 and 100");
  CheckOption(outlier_min_rms_px >= 0 && outlier_min_rms_px <= 100, "outlier_min_rms_px", "between 0 and 100 px");
  CheckOption(min_views >= 1 && min_views <= 1000, "min_views", "between 1 and 1000");
  CheckOption(max_iterations >= 10 && max_iterations <= 10000, "max_iterations", "between 10 and 10000");
}

void MonoCalibrationOptions::Describe(OptionSet& set) {
  set.Add("model", &model, "distortion model: full5 (k1 k2 p1 p2 k3) or the thesis' k1_fx=fy",
          {kModelFull5, kModelReducedK1});
  set.Add("reject_outliers", &reject_outliers, "drop views whose RMS is far above the others and recalibrate");
  set.Add("outlier_factor", &outlier_factor, "outlier: view RMS above this many times the median ...", 1, 100);
  set.Add("outlier_min_rms_px", &outlier_min_rms_px, "... and above this RMS (px)", 0, 100);
  set.Add("min_views", &min_views, "fewest usable views per camera (planar targets)", 1, 1000);
  set.Add("correct_circle_bias", &correct_circle_bias, "correct the perspective offset of circle centres");
  set.Add("max_iterations", &max_iterations, "Levenberg-Marquardt iterations", 10, 10000);
}

int MonoCalibrationOptions::CalibrateFlags() const {
  if (model == kModelReducedK1) {
    return cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3;
  }
  return 0;
}

cv::Matx33d InitialCameraMatrix(const std::vector<std::vector<cv::Point3f>>& object_points,
                                const std::vector<std::vector<cv::Point2f>>& image_points,
                                const std::vector<std::vector<int>>& ids, const TargetSpec& spec, cv::Size image_size) {
  std::vector<std::vector<cv::Point3f>> planar_obj;
  std::vector<std::vector<cv::Point2f>> planar_img;
  for (std::size_t v = 0; v < object_points.size(); ++v) {
    if (spec.IsPlanar()) {
      planar_obj.push_back(object_points[v]);
      planar_img.push_back(image_points[v]);
      continue;
    }
    for (int plane = 0; plane < 2; ++plane) {
      std::vector<cv::Point3f> o;
      std::vector<cv::Point2f> i;
      for (std::size_t k = 0; k < ids[v].size(); ++k) {
        if (TwoPlanePlaneOf(spec, ids[v][k]) != plane) continue;
        const cv::Point2f local = TwoPlaneLocalPoint(spec, ids[v][k]);
        o.emplace_back(local.x, local.y, 0.f);
        i.push_back(image_points[v][k]);
      }
      if (o.size() >= 8) planar_obj.push_back(o), planar_img.push_back(i);
    }
  }
  if (planar_obj.empty()) ThrowMeasurement("no view has enough target points to start the calibration");
  const cv::Mat K = cv::initCameraMatrix2D(planar_obj, planar_img, image_size, 1.0);
  cv::Matx33d out;
  out = calib_internal::ToMatx<3, 3>(K);
  // initCameraMatrix2D can fail silently (non-finite or negative focal) on near-frontal views.
  if (!std::isfinite(out(0, 0)) || out(0, 0) <= 0) {
    const double f = std::max(image_size.width, image_size.height);
    out = cv::Matx33d(f, 0, (image_size.width - 1) / 2.0, 0, f, (image_size.height - 1) / 2.0, 0, 0, 1);
  }
  return out;
}

cv::Point2d CircleCentreBias(const cv::Matx33d& K, const cv::Matx<double, 1, 5>& D, const cv::Vec3d& rvec,
                             const cv::Vec3d& tvec, const cv::Point3d& centre, const cv::Vec3d& normal, double radius) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  const cv::Vec3d C = R * cv::Vec3d(centre.x, centre.y, centre.z) + tvec;
  const cv::Vec3d n = cv::normalize(R * normal);
  const cv::Vec3d helper = std::abs(n[0]) < 0.9 ? cv::Vec3d(1, 0, 0) : cv::Vec3d(0, 1, 0);
  const cv::Vec3d a = cv::normalize(helper - n * n.dot(helper));
  const cv::Vec3d b = n.cross(a);
  // Unit circle (x, y, 1) -> homogeneous normalised image point; its dual conic maps as H C* H^T,
  // and a conic's centre is the pole of the line at infinity: the third column of the dual.
  const cv::Matx33d H(radius * a[0], radius * b[0], C[0], radius * a[1], radius * b[1], C[1], radius * a[2],
                      radius * b[2], C[2]);
  const cv::Matx33d dual = H * cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, -1) * H.t();
  const std::vector<cv::Point3d> rays = {{dual(0, 2) / dual(2, 2), dual(1, 2) / dual(2, 2), 1.0},
                                         {C[0] / C[2], C[1] / C[2], 1.0}};
  std::vector<cv::Point2d> px;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, px);
  return px[0] - px[1];
}

namespace {

struct Run {
  cv::Matx33d K;
  cv::Matx<double, 1, 5> D;
  std::vector<cv::Vec3d> rvecs, tvecs;
  std::vector<double> per_view;
  std::vector<double> std_dev;
  double rms = -1;
};

Run RunCalibration(const std::vector<std::vector<cv::Point3f>>& obj, const std::vector<std::vector<cv::Point2f>>& img,
                   cv::Size size, const cv::Matx33d* K_guess, const cv::Matx<double, 1, 5>* D_guess,
                   const MonoCalibrationOptions& options) {
  int flags = options.CalibrateFlags();
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D = cv::Mat::zeros(1, 5, CV_64F);
  if (K_guess) {
    cv::Mat(*K_guess).copyTo(K);
    if (options.model == kModelReducedK1) {
      const double f = 0.5 * (K.at<double>(0, 0) + K.at<double>(1, 1));
      K.at<double>(0, 0) = K.at<double>(1, 1) = f;
    }
    flags |= cv::CALIB_USE_INTRINSIC_GUESS;
  }
  if (D_guess) cv::Mat(*D_guess).copyTo(D);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_intr, std_extr, per_view;
  Run run;
  run.rms = cv::calibrateCamera(obj, img, size, K, D, rvecs, tvecs, std_intr, std_extr, per_view, flags,
                                cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                                 options.max_iterations, 1e-12));
  run.K = calib_internal::ToMatx<3, 3>(K);
  D = D.reshape(1, 1);
  for (int i = 0; i < 5; ++i) run.D(0, i) = i < D.cols ? D.at<double>(0, i) : 0.0;
  for (std::size_t v = 0; v < rvecs.size(); ++v) {
    run.rvecs.emplace_back(rvecs[v].reshape(1, 3));
    run.tvecs.emplace_back(tvecs[v].reshape(1, 3));
    run.per_view.push_back(per_view.at<double>(int(v)));
  }
  for (int i = 0; i < 9 && i < int(std_intr.total()); ++i) run.std_dev.push_back(std_intr.at<double>(i));
  return run;
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

MonoCalibration CalibrateCamera(const std::vector<TargetDetection>& detections, const std::vector<std::string>& names,
                                const TargetSpec& spec, const MonoCalibrationOptions& options,
                                const std::string& camera) {
  options.Check();
  spec.Check();
  MonoCalibration out;
  out.camera = camera;
  const int n = int(detections.size());
  out.views.resize(n);
  out.rvecs.assign(n, cv::Vec3d());
  out.tvecs.assign(n, cv::Vec3d());
  out.image_points.assign(n, {});
  const int min_points = spec.IsPlanar() ? 6 : 12;
  std::vector<int> active;
  for (int i = 0; i < n; ++i) {
    out.views[i].name = i < int(names.size()) ? names[i] : std::to_string(i);
    const TargetDetection& d = detections[i];
    if (out.image_size.area() == 0 && !d.image_points.empty()) out.image_size = d.image_size;
    if (!d.quality.usable) {
      out.views[i].rejected_reason = d.quality.reason.empty() ? "target not found" : d.quality.reason;
    } else if (int(d.image_points.size()) < min_points) {
      out.views[i].rejected_reason = "only " + std::to_string(d.image_points.size()) + " target points";
    } else if (d.image_size != out.image_size) {
      out.views[i].rejected_reason = "image size differs from the camera's other views";
    } else {
      active.push_back(i);
    }
  }
  const int min_views = spec.IsPlanar() ? std::max(options.min_views, 2) : 1;
  auto too_few = [&](const std::string& what) {
    std::ostringstream m;
    m << camera << " camera: " << what << " " << active.size() << " usable view(s) of " << n << ", need at least "
      << min_views;
    for (const auto& v : out.views)
      if (!v.rejected_reason.empty()) m << "; " << v.name << ": " << v.rejected_reason;
    ThrowMeasurement(m.str());
  };
  if (int(active.size()) < min_views) too_few("only");

  // Measured circle centres stay as detected; `points` holds what the calibration uses.
  std::vector<std::vector<cv::Point2f>> measured(n);
  for (int i : active) measured[i] = detections[i].image_points;
  std::vector<std::vector<cv::Point2f>> points = measured;
  auto gather = [&](const std::vector<int>& set, std::vector<std::vector<cv::Point3f>>& obj,
                    std::vector<std::vector<cv::Point2f>>& img, std::vector<std::vector<int>>& ids) {
    obj.clear(), img.clear(), ids.clear();
    for (int i : set) {
      obj.push_back(detections[i].object_points);
      img.push_back(points[i]);
      ids.push_back(detections[i].ids);
    }
  };
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img;
  std::vector<std::vector<int>> ids;
  gather(active, obj, img, ids);
  // Non-planar targets need a starting K (OpenCV's closed form is planar only); planar targets
  // get Zhang's closed form inside calibrateCamera.
  cv::Matx33d K0;
  const bool need_guess = !spec.IsPlanar();
  if (need_guess) K0 = InitialCameraMatrix(obj, img, ids, spec, out.image_size);
  Run run;
  try {
    run = RunCalibration(obj, img, out.image_size, need_guess ? &K0 : nullptr, nullptr, options);
  } catch (const cv::Exception& e) {
    ThrowMeasurement(camera + " camera: calibration failed (" + std::string(e.err) +
                     "); add views with the target tilted and covering more of the image");
  }
  ++out.rounds;

  // Outlier rejection: drop the views far above the median, recalibrate, until none is.
  for (int round = 0; options.reject_outliers && round < 5; ++round) {
    const double median = Median(run.per_view);
    const double limit = std::max(options.outlier_factor * median, options.outlier_min_rms_px);
    std::vector<int> keep;
    std::vector<int> dropped;
    for (std::size_t k = 0; k < active.size(); ++k) {
      (run.per_view[k] > limit ? dropped : keep).push_back(active[k]);
    }
    if (dropped.empty() || int(keep.size()) < min_views) break;
    for (std::size_t k = 0; k < active.size(); ++k) {
      if (run.per_view[k] <= limit) continue;
      CalibrationView& v = out.views[active[k]];
      v.rms_px = run.per_view[k];
      v.rejected_reason = cv::format("outlier: view RMS %.3f px > max(%.1f x median %.3f, %.2f) px", run.per_view[k],
                                     options.outlier_factor, median, options.outlier_min_rms_px);
      FQA_LOG_INFO << camera << " camera: dropping " << v.name << " (" << v.rejected_reason << ")";
    }
    active = keep;
    gather(active, obj, img, ids);
    run = RunCalibration(obj, img, out.image_size, need_guess ? &K0 : nullptr, nullptr, options);
    ++out.rounds;
  }

  // Circle-centre perspective bias: the poses are good now, so compute each circle's offset,
  // subtract it from the measurement, and recalibrate from the current solution.
  if (options.correct_circle_bias && spec.HasCircles()) {
    const std::vector<cv::Point3f> all_obj = TargetObjectPoints(spec);
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t k = 0; k < active.size(); ++k) {
        const int v = active[k];
        const TargetDetection& d = detections[v];
        for (std::size_t p = 0; p < d.ids.size(); ++p) {
          const cv::Point3f& c = all_obj[d.ids[p]];
          const cv::Point2d bias = CircleCentreBias(run.K, run.D, run.rvecs[k], run.tvecs[k], cv::Point3d(c.x, c.y, c.z),
                                                    TargetPointNormal(spec, d.ids[p]), spec.diameter / 2);
          points[v][p] = cv::Point2f(float(measured[v][p].x - bias.x), float(measured[v][p].y - bias.y));
        }
      }
      gather(active, obj, img, ids);
      const cv::Matx33d K_now = run.K;
      const cv::Matx<double, 1, 5> D_now = run.D;
      run = RunCalibration(obj, img, out.image_size, &K_now, &D_now, options);
      ++out.rounds;
    }
  }

  out.K = run.K;
  out.D = run.D;
  out.rms_px = run.rms;
  static const char* kNames[] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
  for (std::size_t i = 0; i < run.std_dev.size(); ++i) out.std_dev.emplace_back(kNames[i], run.std_dev[i]);
  for (std::size_t k = 0; k < active.size(); ++k) {
    const int v = active[k];
    out.views[v].used = true;
    out.views[v].rms_px = run.per_view[k];
    out.views[v].rejected_reason.clear();
    out.rvecs[v] = run.rvecs[k];
    out.tvecs[v] = run.tvecs[k];
    out.image_points[v] = points[v];
  }
  FQA_LOG_INFO << camera << " camera: RMS " << cv::format("%.3f", out.rms_px) << " px from " << active.size()
               << " views, fx " << cv::format("%.2f", out.K(0, 0)) << " fy " << cv::format("%.2f", out.K(1, 1));
  return out;
}

}  // namespace fabricqa
