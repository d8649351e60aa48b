#pragma once
// Cross-scale cost aggregation (Zhang et al., "Cross-Scale Cost Aggregation for Stereo
// Matching", CVPR 2014), for the cost-filter option (MatchOptions::cost_filter_scales): each
// disparity's similarity is filtered by the same edge-aware guided filter at the full
// resolution and at `coarse_scales` coarser scales (the similarity and the guide halved per
// scale, the same radius, so the support doubles), and the scales are blended with the weights
// of Zhang et al.'s closed form, which ties every scale to its neighbours with the strength
// `lambda`.
// Why: the guided filter's support ends `radius` pixels away. Inside a region of little texture
// wider than that (Tsukuba's dark shelves and table front), the filtered similarity is flat and
// noisy, and the filter makes the noise coherent, so whole patches of 20-80 px win off by half a
// pixel to a pixel. A coarser scale carries the textured surroundings into such a region; where
// there is texture, the full-resolution term is the sharpest peak and decides.
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

namespace fabricqa::stereo {

// The blend weights of the scales, finest first: the first row of (I + lambda L)^-1, L the
// Laplacian of the chain of coarse_scales + 1 scales (Zhang et al., eq. 13). They sum to 1;
// lambda 0 gives all the weight to the finest scale.
std::vector<float> CrossScaleWeights(int coarse_scales, double lambda);

class CrossScaleGuidedFilter {
 public:
  // guide: CV_32F or CV_32FC3 on a 0..255 scale; radius_px / eps as cv::ximgproc's guided filter.
  CrossScaleGuidedFilter(const cv::Mat& guide, int radius_px, double eps, int coarse_scales,
                         double lambda);

  // similarity: CV_32F of the guide's size. finest (optional): the full-resolution term alone,
  // valid until the next call. Reuses its buffers: one instance per thread.
  void Filter(const cv::Mat& similarity, cv::Mat& out, cv::Mat* finest = nullptr);
  int coarse_scales() const { return static_cast<int>(filters_.size()) - 1; }

 private:
  std::vector<cv::Ptr<cv::ximgproc::GuidedFilter>> filters_;  // finest first
  std::vector<cv::Size> sizes_;
  std::vector<float> weights_;
  std::vector<cv::Mat> down_, filtered_;
};

}  // namespace fabricqa::stereo
