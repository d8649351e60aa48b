#include "core/sim/virtual_rig.h"

#include <cmath>

#include <opencv2/calib3d.hpp>

#include "core/common/error.h"
#include "core/sim/procedural_noise.h"

namespace fabricqa::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

cv::Matx33d RotationY(double a) {
  return {std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)};
}

cv::Matx33d SmallRotation(double rx, double ry, double rz) {
  cv::Mat R;
  cv::Rodrigues(cv::Vec3d(rx, ry, rz), R);
  return cv::Matx33d(R);
}

}  // namespace

int RigSpec::downscale() const { return static_cast<int>(std::lround(1.0 / scale)); }

void RigSpec::Check() const {
  CheckOption(scale > 0 && scale <= 1, "scale", "in (0, 1]: 1 = 3888 x 2592, 0.5, 0.25, ... 1/N");
  const double n = 1.0 / scale;
  const int N = static_cast<int>(std::lround(n));
  CheckOption(std::abs(n - N) < 1e-6 * n && kSensorWidthPx % N == 0 && kSensorHeightPx % N == 0, "scale",
              "1/N with N dividing both 3888 and 2592 (N = 1, 2, 3, 4, 6, 8, 9, 12, 16, 18, 24, 27, ...)");
  CheckOption(baseline_mm >= 20 && baseline_mm <= 500, "baseline_mm", "in [20, 500] mm");
  CheckOption(toe_in_deg >= 0 && toe_in_deg <= 40, "toe_in_deg", "in [0, 40] degrees");
  CheckOption(working_distance_mm >= 100 && working_distance_mm <= 2000, "working_distance_mm", "in [100, 2000] mm");
  CheckOption(focal_mm >= 5 && focal_mm <= 300, "focal_mm", "in [5, 300] mm");
  CheckOption(pixel_um >= 1 && pixel_um <= 20, "pixel_um", "in [1, 20] um");
  CheckOption(gain_difference > -0.5 && gain_difference < 0.5, "gain_difference", "in (-0.5, 0.5)");
  CheckOption(std::abs(white_balance_difference) < 0.3, "white_balance_difference", "in (-0.3, 0.3)");
  CheckOption(vignetting >= 0 && vignetting < 0.9, "vignetting", "in [0, 0.9)");
  CheckOption(noise_sigma >= 0 && noise_sigma <= 50, "noise_sigma", "in [0, 50] grey levels");
  CheckOption(gamma >= 1 && gamma <= 3, "gamma", "in [1, 3]");
  CheckOption(exposure > 0 && exposure <= 10, "exposure", "in (0, 10]");
}

void RigSpec::Describe(OptionSet& set) {
  set.Add("scale", &scale, "image scale: 1 = 3888 x 2592, or 1/N (0.5, 0.25, ...)", 0.0, 1.0);
  set.Add("baseline_mm", &baseline_mm, "distance between the camera centres (mm)", 20, 500);
  set.Add("toe_in_deg", &toe_in_deg, "total convergence of the optical axes (deg)", 0, 40);
  set.Add("working_distance_mm", &working_distance_mm, "camera to table along the optical axis (mm)", 100, 2000);
  set.Add("focal_mm", &focal_mm, "lens focal length (mm)", 5, 300);
  set.Add("pixel_um", &pixel_um, "full-resolution pixel pitch (um)", 1, 20);
  set.Add("distortion", &distortion, "small radial lens distortion, different per camera");
  set.Add("misalignment", &misalignment, "seeded small camera rotations and principal point offsets");
  set.Add("gain_difference", &gain_difference, "right camera gain relative to the left, minus 1", -0.5, 0.5);
  set.Add("white_balance_difference", &white_balance_difference, "right camera red up / blue down by this", -0.3, 0.3);
  set.Add("vignetting", &vignetting, "fraction of light lost in the image corners", 0, 0.9);
  set.Add("noise_sigma", &noise_sigma, "sensor noise, standard deviation in grey levels", 0, 50);
  set.Add("gamma", &gamma, "output gamma encoding (1 = linear)", 1, 3);
  set.Add("exposure", &exposure, "linear exposure scale (1: white under the flash = full scale)", 0.01, 10);
}

cv::Point2d VirtualCamera::Project(const cv::Vec3d& world) const {
  const cv::Vec3d c = ToCamera(world);
  const double x = c[0] / c[2], y = c[1] / c[2];
  const double r2 = x * x + y * y;
  const double k1 = D(0), k2 = D(1), p1 = D(2), p2 = D(3), k3 = D(4);
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  return {K(0, 0) * xd + K(0, 1) * yd + K(0, 2), K(1, 1) * yd + K(1, 2)};
}

cv::Point2d VirtualCamera::Undistort(cv::Point2d target) const {
  const double k1 = D(0), k2 = D(1), p1 = D(2), p2 = D(3), k3 = D(4);
  double x = target.x, y = target.y;
  for (int it = 0; it < 20; ++it) {
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dradial = k1 + r2 * (2 * k2 + 3 * k3 * r2);  // d radial / d r2
    const double fx = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x) - target.x;
    const double fy = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y - target.y;
    const double a = radial + 2 * x * x * dradial + 2 * p1 * y + 6 * p2 * x;
    const double b = 2 * x * y * dradial + 2 * p1 * x + 2 * p2 * y;
    const double c = 2 * x * y * dradial + 2 * p1 * x + 2 * p2 * y;
    const double d = radial + 2 * y * y * dradial + 6 * p1 * y + 2 * p2 * x;
    const double det = a * d - b * c;
    const double dx = (d * fx - b * fy) / det, dy = (a * fy - c * fx) / det;
    x -= dx;
    y -= dy;
    if (std::abs(dx) + std::abs(dy) < 1e-12) break;  // ~5e-9 px
  }
  return {x, y};
}

cv::Vec3d VirtualCamera::PixelRayWorld(double u, double v) const {
  const double yd = (v - K(1, 2)) / K(1, 1);
  const double xd = (u - K(0, 2) - K(0, 1) * yd) / K(0, 0);
  const cv::Point2d n = Undistort({xd, yd});
  const cv::Vec3d d = R.t() * cv::Vec3d(n.x, n.y, 1.0);
  return d / cv::norm(d);
}

VirtualRig::VirtualRig(const RigSpec& spec) : spec_(spec) {
  spec.Check();
  SimRng rng(SplitMix64(spec.seed ^ 0xCA3E7Aull));
  const int N = spec.downscale();
  const cv::Size full(kSensorWidthPx, kSensorHeightPx);
  const double f_px = spec.focal_mm / (spec.pixel_um * 1e-3);
  const double half_toe = 0.5 * spec.toe_in_deg * kPi / 180;
  const double height = spec.working_distance_mm * std::cos(half_toe);
  const double jitter = spec.misalignment ? 1.0 : 0.0;

  for (int i = 0; i < 2; ++i) {
    VirtualCamera& cam = i == 0 ? left_ : right_;
    cam.name = i == 0 ? "left" : "right";
    const double side = i == 0 ? -1.0 : 1.0;
    // Full-resolution intrinsics, then the exact down-scale (StereoCalibration::ForImageSize).
    cv::Matx33d K(f_px * (1 + 0.002 * jitter * rng.Uniform(-1, 1)), 0, 0.5 * (full.width - 1) + 15 * jitter * rng.Uniform(-1, 1),
                  0, 0, 0.5 * (full.height - 1) + 15 * jitter * rng.Uniform(-1, 1), 0, 0, 1);
    K(1, 1) = K(0, 0);
    const double s = 1.0 / N;
    K(0, 0) *= s;
    K(1, 1) *= s;
    K(0, 2) = (K(0, 2) + 0.5) * s - 0.5;
    K(1, 2) = (K(1, 2) + 0.5) * s - 0.5;
    cam.K = K;
    cam.image_size = {full.width / N, full.height / N};
    if (spec.distortion) {
      // Typical of a 28 mm lens on APS-C: ~10-20 px barrel at the full-resolution corners.
      cam.D = {-0.035 * (1 + 0.2 * rng.Uniform(-1, 1)), 0.02 * (1 + 0.2 * rng.Uniform(-1, 1)), 0, 0, 0};
    }
    // Camera -> world: toe-in about the y axis towards the rig centre, then small mounting
    // errors in the camera frame.
    const double jr = 0.3 * kPi / 180 * jitter;
    const cv::Matx33d cam_to_world =
        RotationY(-side * half_toe) * SmallRotation(jr * rng.Uniform(-1, 1), jr * rng.Uniform(-1, 1), jr * rng.Uniform(-1, 1));
    const cv::Vec3d centre(side * 0.5 * spec.baseline_mm, 0, -height);
    cam.R = cam_to_world.t();
    cam.t = -(cam.R * centre);
  }
  const double g = 1 + spec.gain_difference, wb = spec.white_balance_difference;
  right_.gain_rgb = {g * (1 + wb), g, g * (1 - wb)};
  // One external flash for both cameras, above the rig and a little behind it.
  flash_world_ = {0, -60, -(height + 40)};
}

double VirtualRig::pixel_footprint_mm() const {
  return spec_.working_distance_mm / left_.K(0, 0);
}

StereoCalibration VirtualRig::Calibration() const {
  StereoCalibration c;
  c.image_size = image_size();
  c.K1 = left_.K;
  c.D1 = left_.D;
  c.K2 = right_.K;
  c.D2 = right_.D;
  c.R = right_.R * left_.R.t();
  c.T = right_.t - c.R * left_.t;
  c.rms = 0;
  c.meta.source = "simulated rig";
  c.meta.model = spec_.distortion ? "k1_k2" : "pinhole";
  c.meta.target = "exact (virtual rig geometry)";
  c.meta.left_serial = "SIM-LEFT-" + std::to_string(spec_.seed);
  c.meta.right_serial = "SIM-RIGHT-" + std::to_string(spec_.seed);
  c.meta.id = "simulated-rig-" + std::to_string(spec_.seed);
  return c;
}

}  // namespace fabricqa::sim
