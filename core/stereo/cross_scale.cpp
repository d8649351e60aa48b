#include "core/stereo/cross_scale.h"

#include <Eigen/Dense>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace fabricqa::stereo {

std::vector<float> CrossScaleWeights(int coarse_scales, double lambda) {
  CV_Assert(coarse_scales >= 0 && lambda >= 0.0);
  const int n = coarse_scales + 1;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i + 1 < n; ++i) {
    a(i, i) += lambda;
    a(i + 1, i + 1) += lambda;
    a(i, i + 1) -= lambda;
    a(i + 1, i) -= lambda;
  }
  // Row 0 of the inverse = the solution of a^T x = e_0 (a is symmetric).
  const Eigen::VectorXd row = a.ldlt().solve(Eigen::VectorXd::Unit(n, 0));
  std::vector<float> w(n);
  for (int i = 0; i < n; ++i) w[i] = static_cast<float>(row(i));
  return w;
}

CrossScaleGuidedFilter::CrossScaleGuidedFilter(const cv::Mat& guide, int radius_px, double eps,
                                               int coarse_scales, double lambda)
    : weights_(CrossScaleWeights(coarse_scales, lambda)) {
  cv::Mat g = guide;
  for (int s = 0; s <= coarse_scales; ++s) {
    if (s > 0) {
      // Halved with rounding up, so that a scale never loses the last row or column.
      cv::Mat half;
      cv::resize(g, half, cv::Size((g.cols + 1) / 2, (g.rows + 1) / 2), 0, 0, cv::INTER_AREA);
      g = half;
    }
    sizes_.push_back(g.size());
    filters_.push_back(cv::ximgproc::createGuidedFilter(g, radius_px, eps));
  }
  down_.resize(filters_.size());
  filtered_.resize(filters_.size());
}

void CrossScaleGuidedFilter::Filter(const cv::Mat& similarity, cv::Mat& out, cv::Mat* finest) {
  CV_Assert(similarity.type() == CV_32F && similarity.size() == sizes_[0]);
  const int n = static_cast<int>(filters_.size());
  if (n == 1) {
    filters_[0]->filter(similarity, out);
    if (finest) *finest = out;
    return;
  }
  down_[0] = similarity;
  for (int s = 1; s < n; ++s) cv::resize(down_[s - 1], down_[s], sizes_[s], 0, 0, cv::INTER_AREA);
  for (int s = 0; s < n; ++s) filters_[s]->filter(down_[s], filtered_[s]);
  // Coarsest to finest, each weighted sum brought up one scale: one full-size upsampling per
  // call instead of one per scale.
  cv::Mat acc = filtered_[n - 1] * weights_[n - 1], up;
  for (int s = n - 2; s >= 0; --s) {
    cv::resize(acc, up, sizes_[s], 0, 0, cv::INTER_LINEAR);
    cv::scaleAdd(filtered_[s], weights_[s], up, acc);
  }
  out = acc;
  if (finest) *finest = filtered_[0];
}

}  // namespace fabricqa::stereo
