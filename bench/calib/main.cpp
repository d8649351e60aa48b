// fabricqa-bench-calib: the calibration engine against OpenCV's own stereo_calib pipeline on the
// real OpenCV chessboard set, and against exact truth on rendered views of the reference rig.
// Prints Markdown tables for docs/benchmarks.md. Usage: fabricqa-bench-calib [scale] (default 1 =
// 3888 x 2592).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/mono_calibration.h"
#include "core/calib/stereo_calibrator.h"
#include "core/calib/synthetic_target.h"
#include "core/common/error.h"
#include "core/common/log.h"

using namespace fabricqa;

namespace {

// Processor time of this process (all threads): the reference machine is shared, wall time is not
// comparable between runs.
double CpuSeconds(std::clock_t c0) { return double(std::clock() - c0) / CLOCKS_PER_SEC; }


const int kPairs[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14};

// stereo_calib.cpp's detection: findChessboardCorners at scale 1 then 2, cornerSubPix 11x11.
bool SampleDetect(const cv::Mat& img, std::vector<cv::Point2f>& corners) {
  for (int scale = 1; scale <= 2; ++scale) {
    cv::Mat timg = img;
    if (scale > 1) cv::resize(img, timg, cv::Size(), scale, scale, cv::INTER_LINEAR_EXACT);
    if (cv::findChessboardCorners(timg, {9, 6}, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      for (auto& c : corners) c *= 1.0f / scale;
      cv::cornerSubPix(img, corners, {11, 11}, {-1, -1},
                       cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01));
      return true;
    }
  }
  return false;
}

struct SampleResult {
  double rms_left, rms_right, rms_stereo;
  cv::Vec3d T;
};

// stereo_calib.cpp's calibration flags on given detections; plus plain calibrateCamera per camera.
SampleResult SampleCalibrate(const std::vector<std::vector<cv::Point2f>>& l, const std::vector<std::vector<cv::Point2f>>& r,
                             cv::Size size) {
  std::vector<std::vector<cv::Point3f>> obj(l.size());
  for (auto& o : obj)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 9; ++x) o.emplace_back(float(x), float(y), 0.f);
  SampleResult out;
  cv::Mat K, D;
  std::vector<cv::Mat> rv, tv;
  out.rms_left = cv::calibrateCamera(obj, l, size, K, D, rv, tv);
  out.rms_right = cv::calibrateCamera(obj, r, size, K, D, rv, tv);
  cv::Mat K1 = cv::initCameraMatrix2D(obj, l, size, 0), K2 = cv::initCameraMatrix2D(obj, r, size, 0);
  cv::Mat D1, D2, R, T, E, F;
  out.rms_stereo = cv::stereoCalibrate(
      obj, l, r, K1, D1, K2, D2, size, R, T, E, F,
      cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_USE_INTRINSIC_GUESS |
          cv::CALIB_SAME_FOCAL_LENGTH | cv::CALIB_RATIONAL_MODEL | cv::CALIB_FIX_K3 | cv::CALIB_FIX_K4 | cv::CALIB_FIX_K5,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
  out.T = cv::Vec3d(T.at<double>(0), T.at<double>(1), T.at<double>(2));
  return out;
}

void RealSet() {
  const std::string dir = std::string(FABRICQA_SHARED_DIR) + "/data/calib/opencv-chessboard-stereo";
  std::vector<std::vector<cv::Point2f>> sl, sr, ol, orr;
  std::vector<TargetDetection> dl, dr;
  std::vector<std::string> names;
  TargetSpec spec;
  spec.cols = 9, spec.rows = 6, spec.spacing = 1;
  cv::Size size;
  int sample_found = 0, ours_found = 0;
  double t_sample = 0, t_ours = 0;
  for (int i : kPairs) {
    const cv::Mat a = cv::imread(dir + cv::format("/left%02d.jpg", i), cv::IMREAD_GRAYSCALE);
    const cv::Mat b = cv::imread(dir + cv::format("/right%02d.jpg", i), cv::IMREAD_GRAYSCALE);
    size = a.size();
    std::vector<cv::Point2f> ca, cb;
    std::clock_t c0 = std::clock();
    const bool fa = SampleDetect(a, ca), fb = SampleDetect(b, cb);
    t_sample += CpuSeconds(c0);
    if (fa && fb) sl.push_back(ca), sr.push_back(cb), ++sample_found;
    c0 = std::clock();
    dl.push_back(DetectTarget(a, spec));
    dr.push_back(DetectTarget(b, spec));
    t_ours += CpuSeconds(c0);
    names.push_back(cv::format("pair%02d", i));
    if (dl.back().quality.usable && dr.back().quality.usable) ++ours_found;
  }
  for (std::size_t k = 0; k < dl.size(); ++k) {
    std::vector<cv::Point2f> a = dl[k].image_points, b = dr[k].image_points;
    // The sample's stereoCalibrate call needs both views in the same point order.
    if ((a.back() - a.front()).dot(b.back() - b.front()) < 0) std::reverse(b.begin(), b.end());
    ol.push_back(a), orr.push_back(b);
  }
  const SampleResult s = SampleCalibrate(sl, sr, size);
  const SampleResult so = SampleCalibrate(ol, orr, size);
  const std::clock_t c0 = std::clock();
  const StereoCalibrationResult ours = CalibrateStereo(dl, dr, names, names, spec, {});
  const double t_cal = CpuSeconds(c0);
  CalibrationOptions reduced;
  reduced.mono.model = kModelReducedK1;
  const StereoCalibrationResult ours_reduced = CalibrateStereo(dl, dr, names, names, spec, reduced);
  std::printf("### Real images: OpenCV stereo chessboard set (13 pairs, 640 x 480, 9 x 6 corners, T in squares)\n\n");
  std::printf("| pipeline | pairs detected | calibrateCamera RMS left / right (px) | stereo RMS (px) | T (squares) | rectified vertical error RMS / max (px) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::printf("| OpenCV stereo_calib.cpp (its detection, its flags) | %d / 13 | %.3f / %.3f | %.3f | (%.3f, %.3f, %.3f) | - |\n",
              sample_found, s.rms_left, s.rms_right, s.rms_stereo, s.T[0], s.T[1], s.T[2]);
  std::printf("| OpenCV stereo_calib.cpp flags on our detections | %d / 13 | %.3f / %.3f | %.3f | (%.3f, %.3f, %.3f) | - |\n",
              ours_found, so.rms_left, so.rms_right, so.rms_stereo, so.T[0], so.T[1], so.T[2]);
  for (const StereoCalibrationResult* r : {&ours, &ours_reduced}) {
    const StereoCalibration& c = r->calibration;
    std::printf("| FabricQA calibrate, model %s (per camera, then FIX_INTRINSIC, then joint) | %zu / 13 | %.3f / %.3f | %.3f | (%.3f, %.3f, %.3f) | %.3f / %.3f |\n",
                c.meta.model.c_str(), r->report.pair_names.size(), r->report.rms_left_px, r->report.rms_right_px,
                r->report.rms_stereo_px, c.T[0], c.T[1], c.T[2], r->report.vertical_error_rms_px,
                r->report.vertical_error_max_px);
  }
  std::printf("\nDetection CPU time for the 26 images: OpenCV sample %.1f s, ours %.1f s (findChessboardCornersSB with ACCURACY + cornerSubPix + sharpness); our calibration %.2f s.\n\n",
              t_sample, t_ours, t_cal);
}

struct Case {
  std::string label;
  TargetSpec spec;
  int views;
  std::string model;
};

void Synthetic(double scale) {
  const SyntheticRig rig = ReferenceRig(scale);
  const StereoCalibration truth = rig.Truth();
  TargetSpec chess;
  chess.spacing = 15;
  TargetSpec circles = TargetSpec::DefaultFor(TargetType::kCircles);
  circles.cols = 9, circles.rows = 6, circles.spacing = 15, circles.diameter = 7;
  TargetSpec acircles = TargetSpec::DefaultFor(TargetType::kAsymmetricCircles);
  acircles.cols = 5, acircles.rows = 11, acircles.spacing = 10, acircles.diameter = 7;
  TargetSpec charuco = TargetSpec::DefaultFor(TargetType::kCharuco);
  charuco.cols = 11, charuco.rows = 7, charuco.spacing = 15, charuco.marker = 11;
  const TargetSpec twoplane = TargetSpec::TwoPlaneReference();
  const std::vector<Case> cases = {
      {"chessboard 9x6, 15 mm", chess, 10, kModelFull5},
      {"circles 9x6, 7 mm / 15 mm", circles, 10, kModelFull5},
      {"acircles 5x11, 7 mm / 10 mm", acircles, 10, kModelFull5},
      {"ChArUco 11x7, 15 mm", charuco, 10, kModelFull5},
      {"two-plane reference", twoplane, 4, kModelFull5},
      {"two-plane reference", twoplane, 1, kModelFull5},
      {"two-plane reference", twoplane, 1, kModelReducedK1},
  };
  std::printf("### Synthetic rig at the reference geometry (%d x %d, fx %.0f px, baseline %.2f mm, toed-in, distortion k1 -0.06 k2 0.12 + tangential)\n\n",
              truth.image_size.width, truth.image_size.height, truth.K1(0, 0), truth.baseline_mm());
  std::printf("Views rendered anti-aliased (8x supersampling), blur sigma 0.6 px, noise sigma 1 grey level; detected and calibrated as real views. "
              "\"true\" vertical error: exact projections of the target points rectified with the estimated calibration (no detection noise).\n\n");
  std::printf("| target | views | model | focal error L / R | baseline error | principal point error (max, px) | stereo RMS (px) | vertical error measured RMS (px) | vertical error true RMS / max (px) | CPU time, render + detect + calibrate (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases) {
    const std::clock_t t0 = std::clock();
    SyntheticImageOptions o;
    o.noise_sigma = 1.0;
    o.blur_sigma_px = 0.6;
    const std::vector<SyntheticView> views = RenderCalibrationViews(rig, c.spec, c.views, o);
    std::vector<TargetDetection> l, r;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < views.size(); ++i) {
      l.push_back(DetectTarget(views[i].left, c.spec));
      r.push_back(DetectTarget(views[i].right, c.spec));
      names.push_back("v" + std::to_string(i));
    }
    CalibrationOptions opt;
    opt.mono.model = c.model;
    try {
      const StereoCalibrationResult res = CalibrateStereo(l, r, names, names, c.spec, opt);
      const StereoCalibration& e = res.calibration;
      double vrms, vmax;
      TrueRectifiedVerticalError(e, rig, c.spec, views, vrms, vmax);
      const double pp = std::max({std::abs(e.K1(0, 2) - truth.K1(0, 2)), std::abs(e.K1(1, 2) - truth.K1(1, 2)),
                                  std::abs(e.K2(0, 2) - truth.K2(0, 2)), std::abs(e.K2(1, 2) - truth.K2(1, 2))});
      std::printf("| %s | %zu | %s | %+.3f %% / %+.3f %% | %+.3f %% | %.2f | %.3f | %.3f | %.3f / %.3f | %.0f |\n", c.label.c_str(),
                  views.size(), c.model.c_str(), 100 * (e.K1(0, 0) / truth.K1(0, 0) - 1),
                  100 * (e.K2(0, 0) / truth.K2(0, 0) - 1), 100 * (e.baseline_mm() / truth.baseline_mm() - 1), pp,
                  res.report.rms_stereo_px, res.report.vertical_error_rms_px, vrms, vmax, CpuSeconds(t0));
    } catch (const Error& err) {
      std::printf("| %s | %zu | %s | failed: %s |||||||\n", c.label.c_str(), views.size(), c.model.c_str(), err.what());
    }
    std::fflush(stdout);
  }
  std::printf("\n");
}

void CircleCentres(double scale) {
  // Centre estimators on one rendered two-plane view, against the exact centre of each circle's
  // image (projected centre + perspective offset) and against the projected centre itself.
  const SyntheticRig rig = ReferenceRig(scale);
  const TargetSpec spec = TargetSpec::TwoPlaneReference();
  SyntheticImageOptions o;
  o.noise_sigma = 2.0;
  o.blur_sigma_px = 1.0;
  const std::vector<SyntheticView> views = RenderCalibrationViews(rig, spec, 1, o, 11);
  cv::Matx33d R;
  cv::Rodrigues(views[0].rvec_world, R);
  cv::Vec3d rvec;
  cv::Rodrigues(rig.R_world_to_left * R, rvec);
  const cv::Vec3d tvec = rig.R_world_to_left * views[0].tvec_world + rig.t_world_to_left;
  std::printf("### Circle centre estimators (two-plane target, left view, blur 1 px, noise 2 grey levels)\n\n");
  std::printf("| estimator | RMS vs centre of the circle's image (px) | RMS vs projected circle centre (px) |\n|---|---|---|\n");
  for (const char* method : {"ellipse", "moments", "blob"}) {
    DetectionOptions d;
    d.circle_centre = method;
    const TargetDetection det = DetectTarget(views[0].left, spec, d);
    if (!det.quality.usable) {
      std::printf("| %s | not detected: %s | |\n", method, det.quality.reason.c_str());
      continue;
    }
    std::vector<cv::Point3d> obj(det.object_points.begin(), det.object_points.end());
    std::vector<cv::Point2d> proj;
    cv::projectPoints(obj, rvec, tvec, rig.left.K, rig.left.D, proj);
    double e1 = 0, e2 = 0;
    for (std::size_t i = 0; i < proj.size(); ++i) {
      const cv::Point2d bias = CircleCentreBias(rig.left.K, rig.left.D, rvec, tvec, obj[i],
                                                TargetPointNormal(spec, det.ids[i]), spec.diameter / 2);
      const cv::Point2d p(det.image_points[i]);
      e1 += std::pow(cv::norm(p - (proj[i] + bias)), 2);
      e2 += std::pow(cv::norm(p - proj[i]), 2);
    }
    std::printf("| %s | %.4f | %.4f |\n", method, std::sqrt(e1 / proj.size()), std::sqrt(e2 / proj.size()));
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  SetStderrLogLevel(LogLevel::kWarning);
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  try {
    RealSet();
    CircleCentres(scale);
    Synthetic(scale);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
