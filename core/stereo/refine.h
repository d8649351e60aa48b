#pragma once
// Phase 2 (METHOD.md §3): minimizes E = Q + S over the B-spline control vertices by gradient
// descent with momentum. Q pulls good matches to the peak of their Gaussian correlation model,
// S is the local-coherence smoothness term.
#include <opencv2/core/mat.hpp>

namespace fabricqa {
class CancellationToken;
}

namespace fabricqa::stereo {

// Per-pixel Gaussian model of the correlation around its peak:
// rho(d) = rho0 * exp(-(d - mu)^2 * inv_k). rho0 == 0 marks a pixel outside the good matches M.
struct PeakModel {
  cv::Mat mu, inv_k, rho0;  // CV_32F
};

struct RefineParams {
  double lambda0 = 10.0;
  double beta = 0.02;
  double alpha = 0.9;
  int iterations = 15;
};

// Updates `control` (CV_32F) in place.
void RefineControlVertices(cv::Mat& control, const PeakModel& model, const RefineParams& params,
                           const CancellationToken* cancel);

}  // namespace fabricqa::stereo
