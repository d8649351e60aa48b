#pragma once
// Ray casting renderer of the simulated rig. For every pixel the (distorted) pixel ray is
// intersected with the scene, the reflectance is averaged over N x N supersamples of the pixel
// (on the tangent plane of the hit for height fields, exactly for analytic targets), shaded by
// a flash above the rig (Lambert, inverse square) plus ambient light, then the sensor: per
// camera gain and white balance, vignetting, Gaussian noise, gamma, 8-bit.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/option_set.h"
#include "core/sim/scene.h"
#include "core/sim/virtual_rig.h"

namespace fabricqa::sim {

struct RenderOptions {
  int supersampling = 2;         // N x N reflectance samples per pixel for specimens
  int target_supersampling = 4;  // N x N exact samples per pixel for calibration targets
  double ambient = 0.1;          // share of light that is not the flash
  bool sensor_noise = true;      // off: clean images (noise_sigma of the rig ignored)

  void Check() const;
  void Describe(OptionSet& set);
};

using RenderProgress = std::function<void(double fraction, const std::string& stage)>;

struct RenderedView {
  cv::Mat image;  // CV_8UC3, OpenCV BGR order (cv::imwrite writes RGB files)
  cv::Mat xyz;    // left camera only: CV_32FC3, surface point of each pixel centre's ray in the
                  // left camera frame (mm); NaN where the ray does not hit the specimen / target
  double render_ms = 0;
};

struct RenderedPair {
  RenderedView left, right;
};

class Renderer {
 public:
  explicit Renderer(const VirtualRig& rig, RenderOptions options = {});

  const VirtualRig& rig() const { return rig_; }
  const RenderOptions& options() const { return options_; }

  // Both cameras. noise_seed picks the sensor noise (same seed, same images).
  RenderedPair RenderPair(const Scene& scene, uint64_t noise_seed, const RenderProgress& progress = {}) const;
  // Linear radiance reaching camera `index` (0 left, 1 right) after gain, white balance and
  // vignetting, CV_32FC3 (R, G, B), 1 = full scale. xyz_left (optional) gets the truth XYZ in
  // the LEFT camera frame of what this camera's pixels see.
  cv::Mat RenderRadiance(const Scene& scene, int index, cv::Mat* xyz_left = nullptr,
                         const RenderProgress& progress = {}) const;
  // Noise, gamma and 8-bit quantization: cheap, so a static scene can stream live frames by
  // rendering its radiance once and applying the sensor per frame.
  cv::Mat ApplySensor(const cv::Mat& radiance, int index, uint64_t noise_seed) const;

 private:
  const cv::Mat& CornerRays(int index) const;  // undistorted normalized coords of pixel corners
  VirtualRig rig_;
  RenderOptions options_;
  cv::Mat corner_rays_[2];  // CV_32FC2, (rows + 1) x (cols + 1)
  std::vector<float> encode_lut_;  // linear [0, 1] -> gamma-encoded grey level, 65536 steps
};

}  // namespace fabricqa::sim
