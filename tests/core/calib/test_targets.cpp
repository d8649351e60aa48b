#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <unistd.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calib/mono_calibration.h"
#include "core/calib/synthetic_target.h"
#include "core/calib/target_pdf.h"
#include "core/calib/target_detection_internal.h"
#include "core/calib/targets.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

SyntheticCamera Camera(double scale) {
  SyntheticCamera cam;
  cam.image_size = cv::Size(int(3888 * scale), int(2592 * scale));
  cam.K = cv::Matx33d(4900 * scale, 0, cam.image_size.width / 2.0 + 3, 0, 4900 * scale, cam.image_size.height / 2.0 - 2,
                      0, 0, 1);
  cam.D = {-0.05, 0.05, 0.0003, -0.0002, 0};
  return cam;
}

TargetSpec SpecFor(TargetType t) {
  TargetSpec s = TargetSpec::DefaultFor(t);
  switch (t) {
    case TargetType::kChessboard: s.spacing = 15; break;
    case TargetType::kCircles: s.cols = 9, s.rows = 6, s.spacing = 15, s.diameter = 7; break;
    case TargetType::kAsymmetricCircles: s.cols = 5, s.rows = 11, s.spacing = 10, s.diameter = 7; break;
    case TargetType::kCharuco: s.cols = 11, s.rows = 7, s.spacing = 15, s.marker = 11; break;
    default: break;
  }
  return s;
}

// Pose putting the target's centroid 350 mm in front of the camera, tilted.
void Pose(const TargetSpec& spec, const cv::Vec3d& rvec, cv::Vec3d& tvec) {
  cv::Point3d c(0, 0, 0);
  const auto obj = TargetObjectPoints(spec);
  for (const auto& p : obj) c += cv::Point3d(p.x, p.y, p.z);
  c *= 1.0 / obj.size();
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  tvec = cv::Vec3d(8, -5, 350) - R * cv::Vec3d(c.x, c.y, c.z);
}

// RMS distance of detected points to the truth: for circles the truth is the centre of the
// circle's image (projected centre + exact perspective offset), which is what the detector
// estimates.
double DetectionError(const TargetDetection& d, const TargetSpec& spec, const SyntheticCamera& cam, const cv::Vec3d& rvec,
                      const cv::Vec3d& tvec) {
  std::vector<cv::Point3d> obj(d.object_points.begin(), d.object_points.end());
  std::vector<cv::Point2d> truth;
  cv::projectPoints(obj, rvec, tvec, cam.K, cam.D, truth);
  double s2 = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    cv::Point2d t = truth[i];
    if (spec.HasCircles()) {
      t += CircleCentreBias(cam.K, cam.D, rvec, tvec, obj[i], TargetPointNormal(spec, d.ids[i]), spec.diameter / 2);
    }
    const double e = cv::norm(cv::Point2d(d.image_points[i]) - t);
    s2 += e * e;
  }
  return std::sqrt(s2 / truth.size());
}

}  // namespace

TEST(TargetGeometry, TwoPlaneReferenceIsTwoPerpendicularNineBySixGrids) {
  const TargetSpec spec = TargetSpec::TwoPlaneReference();
  const auto pts = TargetObjectPoints(spec);
  ASSERT_EQ(pts.size(), 108u);
  // Within a plane: 15 mm pitch along the fold and away from it.
  EXPECT_NEAR(cv::norm(pts[1] - pts[0]), 15.0, 1e-5);
  EXPECT_NEAR(cv::norm(pts[9] - pts[0]), 15.0, 1e-5);
  // The first rows' centres are 6.5 mm from the fold (the X axis).
  EXPECT_NEAR(std::hypot(pts[0].y, pts[0].z), 6.5, 1e-5);
  EXPECT_NEAR(std::hypot(pts[54].y, pts[54].z), 6.5, 1e-5);
  // The two planes' "away from the fold" directions are perpendicular and both rise to -Z.
  const cv::Point3f a = pts[9] - pts[0], b = pts[54 + 9] - pts[54];
  EXPECT_NEAR(a.dot(b), 0.0, 1e-4);
  EXPECT_LT(a.z, 0);
  EXPECT_LT(b.z, 0);
  // Normals are perpendicular to their plane's grid directions.
  for (int id : {0, 60}) {
    const cv::Vec3d n = TargetPointNormal(spec, id);
    const cv::Point3f along = pts[id + 9] - pts[id];
    EXPECT_NEAR(n.dot(cv::Vec3d(along.x, along.y, along.z)), 0.0, 1e-4);
  }
  // The 180 deg twin maps the point set onto itself (a rotation about Z).
  for (int id = 0; id < 108; ++id) {
    const cv::Point3f p = pts[id], q = pts[TwinPointId(spec, id)];
    EXPECT_NEAR(q.x, -p.x, 1e-4);
    EXPECT_NEAR(q.y, -p.y, 1e-4);
    EXPECT_NEAR(q.z, p.z, 1e-4);
  }
}

TEST(TargetGeometry, SpecChecksNameTheOption) {
  TargetSpec s = TargetSpec::DefaultFor(TargetType::kCircles);
  s.diameter = s.spacing;
  try {
    s.Check();
    FAIL() << "a diameter equal to the pitch must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
    EXPECT_NE(std::string(e.what()).find("diameter"), std::string::npos);
  }
  EXPECT_THROW(ParseTargetType("hexagons"), Error);
  EXPECT_EQ(ParseTargetType("twoplane-circles"), TargetType::kTwoPlaneCircles);
}

class DetectsSynthetic : public ::testing::TestWithParam<TargetType> {};

TEST_P(DetectsSynthetic, PointsWithinATenthOfAPixel) {
  const TargetType type = GetParam();
  const TargetSpec spec = SpecFor(type);
  const SyntheticCamera cam = Camera(0.4);
  const cv::Vec3d rvec = type == TargetType::kTwoPlaneCircles ? cv::Vec3d(0.1, -0.15, 0.05) : cv::Vec3d(0.3, -0.25, 0.1);
  cv::Vec3d tvec;
  Pose(spec, rvec, tvec);
  SyntheticImageOptions o;
  o.noise_sigma = 1.0;
  o.blur_sigma_px = 0.7;
  const cv::Mat image = RenderTargetImage(spec, cam, rvec, tvec, o);
  const TargetDetection d = DetectTarget(image, spec);
  ASSERT_TRUE(d.quality.usable) << d.quality.reason;
  EXPECT_EQ(int(d.image_points.size()), spec.PointCount());
  EXPECT_EQ(d.image_size, cam.image_size);
  EXPECT_GT(d.quality.edge_width_px == -1 ? 1.0 : d.quality.edge_width_px, 0.0);
  const double err = DetectionError(d, spec, cam, rvec, tvec);
  EXPECT_LT(err, 0.1) << TargetTypeName(type);
}

INSTANTIATE_TEST_SUITE_P(AllTargets, DetectsSynthetic,
                         ::testing::Values(TargetType::kChessboard, TargetType::kCircles, TargetType::kAsymmetricCircles,
                                           TargetType::kTwoPlaneCircles, TargetType::kCharuco),
                         [](const auto& info) {
                           std::string n = TargetTypeName(info.param);
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

TEST(CircleCentres, EllipseFitAndMomentsBeatTheBlobDetector) {
  const TargetSpec spec = TargetSpec::TwoPlaneReference();
  const SyntheticCamera cam = Camera(0.5);
  const cv::Vec3d rvec(0.12, -0.2, 0.05);
  cv::Vec3d tvec;
  Pose(spec, rvec, tvec);
  SyntheticImageOptions o;
  o.noise_sigma = 2.0;
  o.blur_sigma_px = 1.0;
  const cv::Mat image = RenderTargetImage(spec, cam, rvec, tvec, o);
  double err[3];
  int k = 0;
  for (const char* method : {"ellipse", "moments", "blob"}) {
    DetectionOptions opt;
    opt.circle_centre = method;
    const TargetDetection d = DetectTarget(image, spec, opt);
    ASSERT_TRUE(d.quality.usable) << d.quality.reason;
    err[k++] = DetectionError(d, spec, cam, rvec, tvec);
  }
  EXPECT_LT(err[0], 0.06);
  EXPECT_LT(err[1], 0.06);
  EXPECT_LT(err[0], err[2]);
}

TEST(TwoPlaneTarget, ReadingIsTheSameWhateverWayUpTheCameraIs) {
  // Rolling the camera by 180 deg would swap planes and reverse columns if the ordering followed
  // image position blindly; the twin rule keeps id 0 towards the image's left, so the two
  // readings differ exactly by the twin map.
  const TargetSpec spec = TargetSpec::TwoPlaneReference();
  const SyntheticCamera cam = Camera(0.4);
  cv::Vec3d tvec, tvec_rolled;
  const cv::Vec3d rvec(0.1, -0.1, 0.0);
  Pose(spec, rvec, tvec);
  cv::Matx33d R, roll;
  cv::Rodrigues(rvec, R);
  cv::Rodrigues(cv::Vec3d(0, 0, CV_PI), roll);
  cv::Vec3d rvec_rolled;
  cv::Rodrigues(roll * R, rvec_rolled);
  tvec_rolled = roll * tvec;
  const TargetDetection a = DetectTarget(RenderTargetImage(spec, cam, rvec, tvec), spec);
  const TargetDetection b = DetectTarget(RenderTargetImage(spec, cam, rvec_rolled, tvec_rolled), spec);
  ASSERT_TRUE(a.quality.usable && b.quality.usable);
  EXPECT_LT(a.image_points[0].x, a.image_points[8].x);
  EXPECT_LT(b.image_points[0].x, b.image_points[8].x);
  // Both readings are geometrically valid: each pose reprojects within a fraction of a pixel.
  for (const TargetDetection* d : {&a, &b}) {
    cv::Vec3d rv, tv;
    cv::solvePnP(d->object_points, d->image_points, cam.K, cam.D, rv, tv);
    std::vector<cv::Point2f> back;
    cv::projectPoints(d->object_points, rv, tv, cam.K, cam.D, back);
    EXPECT_LT(cv::norm(back, d->image_points, cv::NORM_L2) / std::sqrt(double(back.size())), 0.3);
  }
}

TEST(ViewQuality, BlurredOverExposedAndMissingViewsSayWhy) {
  const TargetSpec spec = SpecFor(TargetType::kCircles);
  const SyntheticCamera cam = Camera(0.4);
  const cv::Vec3d rvec(0.2, -0.1, 0);
  cv::Vec3d tvec;
  Pose(spec, rvec, tvec);
  SyntheticImageOptions blurred;
  blurred.blur_sigma_px = 6;
  const TargetDetection b = DetectTarget(RenderTargetImage(spec, cam, rvec, tvec, blurred), spec);
  EXPECT_FALSE(b.quality.usable);
  EXPECT_NE(b.quality.reason.find("blurred"), std::string::npos) << b.quality.reason;

  // Clipped white paper (the simulated rig at its default exposure): the circles are intact, the
  // view is good.
  SyntheticImageOptions bright;
  bright.paper_grey = 255;
  bright.ink_grey = 90;
  const cv::Mat bright_image = RenderTargetImage(spec, cam, rvec, tvec, bright);
  const TargetDetection o = DetectTarget(bright_image, spec);
  EXPECT_TRUE(o.quality.usable) << o.quality.reason;
  EXPECT_LT(o.quality.overexposed_fraction, 0.05);
  // ... but on the whole target's outline most pixels are clipped, which the old test rejected.
  EXPECT_GT(calib_internal::SaturatedFraction(ToGrey8(bright_image), o.image_points, 1.1, 250), 0.5);

  // Light bleeding into the circles: rejected, naming the circles.
  cv::Mat bled = ToGrey8(bright_image).clone();
  const double pitch_px = cv::norm(o.image_points[1] - o.image_points[0]);
  const int circle_px = cvRound(0.5 * spec.diameter / spec.spacing * pitch_px) + 2;
  for (std::size_t i = 0; i < o.image_points.size(); ++i) {
    if (i % 3 != 2) cv::circle(bled, o.image_points[i], circle_px, 255, cv::FILLED);  // two of every three
  }
  TargetDetection washed = o;
  calib_internal::JudgeQuality(bled, spec, DetectionOptions{}, washed);
  EXPECT_FALSE(washed.quality.usable);
  EXPECT_GT(washed.quality.overexposed_fraction, 0.5);
  EXPECT_NE(washed.quality.reason.find("dark circles"), std::string::npos) << washed.quality.reason;

  const cv::Mat blank(cam.image_size, CV_8U, cv::Scalar(128));
  const TargetDetection n = DetectTarget(blank, spec);
  EXPECT_FALSE(n.quality.usable);
  EXPECT_NE(n.quality.reason.find("not found"), std::string::npos) << n.quality.reason;

  const TargetDetection good = DetectTarget(RenderTargetImage(spec, cam, rvec, tvec), spec);
  EXPECT_TRUE(good.quality.usable) << good.quality.reason;
  EXPECT_LT(good.quality.edge_width_px, 3.0);
}

namespace {

std::string RunCommand(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fqa_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

}  // namespace

TEST(TargetPdf, A4ChessboardParsesWithTheRulerNoteAndExactMediaBox) {
  TargetSpec spec = SpecFor(TargetType::kChessboard);
  spec.spacing = 20;  // 200 x 140 mm with border: fits A4 portrait
  const std::string path = TempPath("chess.pdf");
  WriteTargetPdf(path, spec, PaperSize::kA4);
  const std::string bytes = ReadFileBytes(path);
  // A4 is 210 x 297 mm = 595.2756 x 841.8898 pt, written to 1/1000 pt.
  EXPECT_NE(bytes.find("/MediaBox [0 0 595.276 841.89]"), std::string::npos);
  const std::string text = RunCommand("pdftotext -layout '" + path + "' - 2>&1");
  EXPECT_NE(text.find("PRINT AT 100 %"), std::string::npos) << text;
  EXPECT_NE(text.find("NO FIT-TO-PAGE"), std::string::npos) << text;
  EXPECT_NE(text.find("150 mm"), std::string::npos) << text;
  const std::string info = RunCommand("pdfinfo '" + path + "' 2>&1");
  EXPECT_NE(info.find("595.276 x 841.89 pts (A4)"), std::string::npos) << info;
  EXPECT_TRUE(std::regex_search(info, std::regex(R"(Pages:\s+1\n)"))) << info;
  std::filesystem::remove(path);
}

TEST(TargetPdf, SquaresAreDrawnAtExactPhysicalSize) {
  TargetSpec spec = SpecFor(TargetType::kChessboard);
  spec.spacing = 20;
  const std::string pdf = TargetPdf(spec, PaperSize::kA4);
  // Every dark square is a closed path whose consecutive corners are 20 mm = 56.693 pt apart.
  const std::regex move(R"(([0-9.]+) ([0-9.]+) m\n([0-9.]+) ([0-9.]+) l\n)");
  int squares = 0;
  for (auto it = std::sregex_iterator(pdf.begin(), pdf.end(), move); it != std::sregex_iterator(); ++it) {
    const double dx = std::stod((*it)[3]) - std::stod((*it)[1]), dy = std::stod((*it)[4]) - std::stod((*it)[2]);
    EXPECT_NEAR(std::hypot(dx, dy), 20 * 72 / 25.4, 0.002);
    ++squares;
  }
  EXPECT_EQ(squares, 35);  // 10 x 7 squares, half of them dark
}

TEST(TargetPdf, TwoPlaneTargetPrintsTwoSheetsOnLetterAndRefusesWhatDoesNotFit) {
  const std::string path = TempPath("twoplane.pdf");
  WriteTargetPdf(path, TargetSpec::TwoPlaneReference(), PaperSize::kLetter);
  const std::string info = RunCommand("pdfinfo '" + path + "' 2>&1");
  EXPECT_NE(info.find("612 x 792"), std::string::npos) << info;
  EXPECT_TRUE(std::regex_search(info, std::regex(R"(Pages:\s+2\n)"))) << info;
  const std::string text = RunCommand("pdftotext '" + path + "' - 2>&1");
  EXPECT_NE(text.find("fold line"), std::string::npos) << text;
  std::filesystem::remove(path);
  TargetSpec huge = SpecFor(TargetType::kChessboard);
  huge.spacing = 40;
  EXPECT_THROW(TargetPdf(huge, PaperSize::kA4), Error);
  TargetSpec charuco = SpecFor(TargetType::kCharuco);
  charuco.spacing = 15;
  EXPECT_NE(TargetPdf(charuco, PaperSize::kA4).find("%%EOF"), std::string::npos);
}

}  // namespace fabricqa
