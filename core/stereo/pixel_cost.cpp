#include "core/stereo/pixel_cost.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

// Hosni et al.'s constants (their 7/255 and 2/255 on a 0..1 scale).
constexpr float kColourTruncation = 7.0f;
constexpr float kGradientTruncation = 2.0f;
constexpr float kGradientWeight = 0.89f;
constexpr float kMaxCost =
    (1.0f - kGradientWeight) * kColourTruncation + kGradientWeight * kGradientTruncation;

}  // namespace

PixelCostView PreparePixelCostView(const cv::Mat& input, const cv::Mat& grey) {
  CV_Assert(grey.type() == CV_32F && input.size() == grey.size());
  PixelCostView v;
  v.grey = grey;
  cv::Sobel(grey, v.grad_x, CV_32F, 1, 0, 1, 0.5, 0.0, cv::BORDER_REPLICATE);
  if (input.channels() == 3) {
    const double scale = input.depth() == CV_8U ? 1.0 : input.depth() == CV_16U ? 255.0 / 65535.0 : 1.0;
    input.convertTo(v.colour, CV_32FC3, scale);
  }
  return v;
}

void PixelSimilarityAtShift(const PixelCostView& left, const PixelCostView& right, int d,
                            cv::Mat& similarity) {
  const int w = left.grey.cols, h = left.grey.rows;
  const bool colour = !left.colour.empty() && !right.colour.empty();
  similarity.create(left.grey.size(), CV_32F);
  ParallelRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* gl = left.grad_x.ptr<float>(y);
      const float* gr = right.grad_x.ptr<float>(y);
      const float* il = left.grey.ptr<float>(y);
      const float* ir = right.grey.ptr<float>(y);
      const float* cl = colour ? left.colour.ptr<float>(y) : nullptr;
      const float* cr = colour ? right.colour.ptr<float>(y) : nullptr;
      float* s = similarity.ptr<float>(y);
      for (int x = 0; x < w; ++x) {
        const int xr = std::clamp(x - d, 0, w - 1);
        const float diff =
            colour ? (std::abs(cl[3 * x] - cr[3 * xr]) + std::abs(cl[3 * x + 1] - cr[3 * xr + 1]) +
                      std::abs(cl[3 * x + 2] - cr[3 * xr + 2])) / 3.0f
                   : std::abs(il[x] - ir[xr]);
        const float c = (1.0f - kGradientWeight) * std::min(diff, kColourTruncation) +
                        kGradientWeight * std::min(std::abs(gl[x] - gr[xr]), kGradientTruncation);
        s[x] = 1.0f - c / kMaxCost;
      }
    }
  });
}

float PixelSimilarityAt(const PixelCostView& left, const PixelCostView& right, int x, int y,
                        float d) {
  const int w = left.grey.cols;
  const float xr = static_cast<float>(x) - d;
  if (!(xr >= 0.0f && xr <= static_cast<float>(w - 1))) return 0.0f;
  const int x0 = std::min(static_cast<int>(xr), w - 2);
  const float f = xr - static_cast<float>(x0), g = 1.0f - f;
  float diff;
  if (!left.colour.empty() && !right.colour.empty()) {
    const float* cl = left.colour.ptr<float>(y) + 3 * x;
    const float* cr = right.colour.ptr<float>(y) + 3 * x0;
    diff = (std::abs(cl[0] - (g * cr[0] + f * cr[3])) + std::abs(cl[1] - (g * cr[1] + f * cr[4])) +
            std::abs(cl[2] - (g * cr[2] + f * cr[5]))) / 3.0f;
  } else {
    const float* ir = right.grey.ptr<float>(y);
    diff = std::abs(left.grey.ptr<float>(y)[x] - (g * ir[x0] + f * ir[x0 + 1]));
  }
  const float* gr = right.grad_x.ptr<float>(y);
  const float grad = std::abs(left.grad_x.ptr<float>(y)[x] - (g * gr[x0] + f * gr[x0 + 1]));
  const float c = (1.0f - kGradientWeight) * std::min(diff, kColourTruncation) +
                  kGradientWeight * std::min(grad, kGradientTruncation);
  return 1.0f - c / kMaxCost;
}

}  // namespace fabricqa::stereo
