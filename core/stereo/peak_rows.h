#pragma once
// The per-pixel peak fits of the band search and the fractional re-fit as
// row kernels: written inside the matcher's row lambdas, with branches around FitGaussian,
// they ran one pixel at a time (no AVX2 clone; ~15 % of a full-size match). Here they are
// branch-free selects in FQA_HOT_LOOP functions, 8 pixels at a time, with the same arithmetic.
#include <cstdint>

namespace fabricqa::stereo {

// MatchBand's fit of one row: where the band's winner s (of -band..band) is a good match, the
// Gaussian through (rho_before, best_rho, rho_after), scaled by the resampling's slope, gives the
// model and the estimate; elsewhere the upsampled estimate stays (mu 0, inv_k 1, rho0 0).
// du: the upsampled estimate the right image was resampled along.
void BandFitRow(const int* best_shift, const float* best_rho, const float* rho_before,
                const float* rho_after, const float* left_std, const std::uint8_t* lr_ok,
                const float* du, int w, int band, float sigma_t, float rho_t, std::uint8_t* good,
                float* init, float* mu, float* inv_k, float* rho0);

// RefitModel's fit of one row: at good matches where one of the NCC samples at d - step, d,
// d + step exceeds rho_t, the Gaussian through them (offset up to a whole step) replaces the
// model and the estimate; other good-match failures get rho0 0; pixels with only[x] != 0 (only
// may be null) and the rest are left as they are.
void RefitRow(const float* rho_minus, const float* rho_centre, const float* rho_plus,
              const float* d, const std::uint8_t* good, const int* only, int w, float step,
              float rho_t, float* mu, float* inv_k, float* rho0, float* init);

}  // namespace fabricqa::stereo
