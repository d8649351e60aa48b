#pragma once
// The matcher's innermost loops: AVX2 + FMA where the CPU has them (chosen at load time), plain
// SSE2 elsewhere. Release builds target the x86-64 baseline, which leaves half of each vector unit
// unused (and floor() unvectorized) in the window sums and the descent.
// "arch=x86-64-v3" dispatches on the CPU's features; "arch=haswell" (used before) dispatches on
// the CPU model, so it ran the SSE2 clone on every CPU that is not exactly a Haswell.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define FQA_HOT_LOOP __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define FQA_HOT_LOOP
#endif

namespace fabricqa::stereo {

// The border rule of cv::BORDER_REFLECT_101, which the image-wide box filters use.
inline int Reflect101(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) {
    if (i < 0) i = -i;
    if (i >= n) i = 2 * n - 2 - i;
  }
  return i;
}

// Window sums along a row (window 2r + 1, cv::BORDER_REFLECT_101 ends) of `raw` (w values) into
// `out`; pad holds w + 2r floats of scratch.
void RowBoxSum(const float* raw, int w, int r, float* pad, float* out);

// out[x] = sum over the k rows of rows[t][offset + x], x < w.
void SumRows(const float* const* rows, int k, size_t offset, int w, float* out);

}  // namespace fabricqa::stereo
