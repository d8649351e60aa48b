#include "core/stereo/warp.h"

#include <algorithm>
#include <cmath>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <opencv2/core.hpp>

#include "core/stereo/hot_loop.h"
#include "core/stereo/ncc.h"

namespace fabricqa::stereo {
namespace {

inline void CubicWeights(float t, float* w) {
  const float t2 = t * t, t3 = t2 * t;
  w[0] = 0.5f * (-t3 + 2.0f * t2 - t);
  w[1] = 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f);
  w[2] = 0.5f * (-3.0f * t3 + 4.0f * t2 + t);
  w[3] = 0.5f * (t3 - t2);
}

}  // namespace

// Branch-free per pixel (clamped indices instead of border tests) so the AVX2 clone vectorizes
// it with gathers. A pixel whose vertical offset is 0 gets the row weights (0, 1, 0, 0): the
// horizontal filter exactly.
FQA_HOT_LOOP void WarpRowKernel(const float* base, size_t stride, int w, int h, const float* d,
                                const float* v, int y, float* o, int x_begin) {
  const float x_hi = static_cast<float>(w + 1), y_hi = static_cast<float>(h - 1);
  for (int x = x_begin; x < w; ++x) {
    const float xs = std::clamp(static_cast<float>(x) - d[x], -2.0f, x_hi);
    const float fx = std::floor(xs);
    float wx[4];
    CubicWeights(xs - fx, wx);
    const int i0 = static_cast<int>(fx);
    int col[4];
    for (int k = 0; k < 4; ++k) col[k] = std::clamp(i0 - 1 + k, 0, w - 1);
    if (!v) {
      const float* row = base + stride * static_cast<size_t>(y);
      o[x] = wx[0] * row[col[0]] + wx[1] * row[col[1]] + wx[2] * row[col[2]] + wx[3] * row[col[3]];
      continue;
    }
    const float ys = std::clamp(static_cast<float>(y) + v[x], 0.0f, y_hi);
    const float fy = std::floor(ys);
    float wy[4];
    CubicWeights(ys - fy, wy);
    const int j0 = static_cast<int>(fy);
    float s = 0.0f;
    for (int k = 0; k < 4; ++k) {
      const float* row = base + stride * static_cast<size_t>(std::clamp(j0 - 1 + k, 0, h - 1));
      s += wy[k] * (wx[0] * row[col[0]] + wx[1] * row[col[1]] + wx[2] * row[col[2]] +
                    wx[3] * row[col[3]]);
    }
    o[x] = s;
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
#define FQA_AVX2 __attribute__((target("avx2,fma"), always_inline)) inline

// CubicWeights for 8 fractions.
FQA_AVX2 void CubicWeights8(__m256 t, __m256* wt) {
  const __m256 half = _mm256_set1_ps(0.5f), two = _mm256_set1_ps(2.0f);
  const __m256 three = _mm256_set1_ps(3.0f), four = _mm256_set1_ps(4.0f);
  const __m256 five = _mm256_set1_ps(5.0f);
  const __m256 t2 = _mm256_mul_ps(t, t), t3 = _mm256_mul_ps(t2, t);
  // 0.5 (-t3 + 2 t2 - t), 0.5 (3 t3 - 5 t2 + 2), 0.5 (-3 t3 + 4 t2 + t), 0.5 (t3 - t2)
  wt[0] = _mm256_mul_ps(half, _mm256_sub_ps(_mm256_add_ps(_mm256_sub_ps(_mm256_setzero_ps(), t3),
                                                          _mm256_mul_ps(two, t2)), t));
  wt[1] = _mm256_mul_ps(half, _mm256_add_ps(_mm256_sub_ps(_mm256_mul_ps(three, t3),
                                                          _mm256_mul_ps(five, t2)), two));
  wt[2] = _mm256_mul_ps(half, _mm256_add_ps(_mm256_add_ps(_mm256_sub_ps(_mm256_setzero_ps(),
                                                                        _mm256_mul_ps(three, t3)),
                                                          _mm256_mul_ps(four, t2)), t));
  wt[3] = _mm256_mul_ps(half, _mm256_sub_ps(t3, t2));
}

// The 4-tap horizontal filter of one source row (offset of its first float) for 8 pixels.
FQA_AVX2 __m256 RowTaps8(const float* base, __m256i row_offset, const __m256i* cols,
                         const __m256* wx) {
  __m256 s = _mm256_mul_ps(wx[0], _mm256_i32gather_ps(base, _mm256_add_epi32(row_offset, cols[0]), 4));
  for (int k = 1; k < 4; ++k) {
    s = _mm256_add_ps(s, _mm256_mul_ps(wx[k], _mm256_i32gather_ps(base, _mm256_add_epi32(row_offset, cols[k]), 4)));
  }
  return s;
}

// The 4 taps of one source row for 8 pixels without gathers (AVX2 gathers cost ~2.5x this on
// the reference machine's CPU, and were a fifth of a full-size match). The resampling follows a
// smooth estimate, so 8 neighbouring pixels read columns within 16 of the first one's: two
// loads, and each tap is picked from them by permutes (lanes with idx < 8 from lo, the rest
// from hi; vpermps reads only the low 3 bits). Same values, same arithmetic as RowTaps8.
FQA_AVX2 __m256 RowTapsPermuted8(const float* p, const __m256i* idx, const __m256* from_hi,
                                 const __m256* wx) {
  const __m256 lo = _mm256_loadu_ps(p), hi = _mm256_loadu_ps(p + 8);
  __m256 t[4];
  for (int k = 0; k < 4; ++k) {
    t[k] = _mm256_blendv_ps(_mm256_permutevar8x32_ps(lo, idx[k]),
                            _mm256_permutevar8x32_ps(hi, idx[k]), from_hi[k]);
  }
  __m256 s = _mm256_mul_ps(wx[0], t[0]);
  for (int k = 1; k < 4; ++k) s = _mm256_add_ps(s, _mm256_mul_ps(wx[k], t[k]));
  return s;
}

// ... and where the 8 pixels read 8 consecutive columns (most of a slanted plane), plain loads.
FQA_AVX2 __m256 RowTapsConsecutive8(const float* p, const __m256* wx) {
  __m256 s = _mm256_mul_ps(wx[0], _mm256_loadu_ps(p));
  for (int k = 1; k < 4; ++k) s = _mm256_add_ps(s, _mm256_mul_ps(wx[k], _mm256_loadu_ps(p + k)));
  return s;
}

enum class TapMode { kGather, kPermuted, kConsecutive };

// One source row's taps by the cheapest way the group allows (p: the row's float at column b).
FQA_AVX2 __m256 RowTapsAny8(TapMode mode, const float* base, int row_offset, const float* p,
                            const __m256i* cols, const __m256i* idx, const __m256* from_hi,
                            const __m256* wx) {
  if (mode == TapMode::kConsecutive) return RowTapsConsecutive8(p, wx);
  if (mode == TapMode::kPermuted) return RowTapsPermuted8(p, idx, from_hi, wx);
  return RowTaps8(base, _mm256_set1_epi32(row_offset), cols, wx);
}

// The same in AVX2, 8 pixels at a time (GCC does not emit gathers for generic tuning, so the
// kernel above stays scalar). Same arithmetic order as WarpRowKernel; returns the number of
// pixels done (a multiple of 8). Groups of 8 whose source columns lie within 16 of each other
// and inside the row, and (with `v`) whose source rows are one, take loads and permutes;
// the others (borders, steps of the estimate) gathers.
__attribute__((target("avx2,fma"))) int WarpRowAvx2(const float* base, size_t stride, int w,
                                                    int h, const float* d, const float* v, int y,
                                                    float* o) {
  if (stride * static_cast<size_t>(h) >= (1u << 31)) return 0;  // 32-bit gather offsets
  const __m256 x_lo = _mm256_set1_ps(-2.0f), x_hi = _mm256_set1_ps(static_cast<float>(w + 1));
  const __m256 y_lo = _mm256_setzero_ps(), y_hi = _mm256_set1_ps(static_cast<float>(h - 1));
  const __m256i zero = _mm256_setzero_si256(), col_max = _mm256_set1_epi32(w - 1);
  const __m256i row_max = _mm256_set1_epi32(h - 1), one = _mm256_set1_epi32(1);
  const __m256i stride_v = _mm256_set1_epi32(static_cast<int>(stride));
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i span_max = _mm256_set1_epi32(12), seven = _mm256_set1_epi32(7);
  const __m256 yv = _mm256_set1_ps(static_cast<float>(y));
  __m256 xf = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 eight = _mm256_set1_ps(8.0f);
  int x = 0;
  for (; x + 8 <= w; x += 8, xf = _mm256_add_ps(xf, eight)) {
    const __m256 xs = _mm256_min_ps(_mm256_max_ps(_mm256_sub_ps(xf, _mm256_loadu_ps(d + x)), x_lo), x_hi);
    const __m256 fx = _mm256_floor_ps(xs);
    __m256 wx[4];
    CubicWeights8(_mm256_sub_ps(xs, fx), wx);
    const __m256i first = _mm256_sub_epi32(_mm256_cvttps_epi32(fx), one);
    // Offsets of each pixel's first tap from lane 0's, which must lie in [0, 12] (its 4 taps
    // within the 16 loaded), with all 16 columns inside the row (no clamping).
    const int b = _mm256_cvtsi256_si32(first);
    const __m256i off = _mm256_sub_epi32(first, _mm256_set1_epi32(b));
    const bool packed = b >= 0 && b + 16 <= w &&
                        _mm256_movemask_epi8(_mm256_or_si256(_mm256_cmpgt_epi32(zero, off),
                                                             _mm256_cmpgt_epi32(off, span_max))) == 0;
    const bool consecutive = packed && _mm256_movemask_epi8(_mm256_cmpeq_epi32(off, lanes)) == -1;
    __m256i cols[4], idx[4];
    __m256 from_hi[4];
    if (!packed) {
      __m256i col = first;
      for (int k = 0; k < 4; ++k) {
        cols[k] = _mm256_min_epi32(_mm256_max_epi32(col, zero), col_max);
        col = _mm256_add_epi32(col, one);
      }
    } else if (!consecutive) {
      for (int k = 0; k < 4; ++k) {
        idx[k] = _mm256_add_epi32(off, _mm256_set1_epi32(k));
        from_hi[k] = _mm256_castsi256_ps(_mm256_cmpgt_epi32(idx[k], seven));
      }
    }
    const TapMode mode = consecutive ? TapMode::kConsecutive
                                     : (packed ? TapMode::kPermuted : TapMode::kGather);
    if (!v) {
      _mm256_storeu_ps(o + x, RowTapsAny8(mode, base, static_cast<int>(stride) * y,
                                          base + stride * static_cast<size_t>(y) + b, cols, idx,
                                          from_hi, wx));
      continue;
    }
    const __m256 ys = _mm256_min_ps(_mm256_max_ps(_mm256_add_ps(yv, _mm256_loadu_ps(v + x)), y_lo), y_hi);
    const __m256 fy = _mm256_floor_ps(ys);
    __m256 wy[4];
    CubicWeights8(_mm256_sub_ps(ys, fy), wy);
    __m256i row = _mm256_sub_epi32(_mm256_cvttps_epi32(fy), one);
    __m256 s = _mm256_setzero_ps();
    const int row0 = _mm256_cvtsi256_si32(row);
    const bool one_row =
        packed && _mm256_movemask_epi8(_mm256_cmpeq_epi32(row, _mm256_set1_epi32(row0))) == -1;
    if (one_row) {
      for (int k = 0; k < 4; ++k) {
        const int r = std::clamp(row0 + k, 0, h - 1);
        s = _mm256_add_ps(s, _mm256_mul_ps(wy[k], RowTapsAny8(mode, base, 0,
                                                              base + stride * static_cast<size_t>(r) + b,
                                                              cols, idx, from_hi, wx)));
      }
    } else {
      if (packed) {  // rows differ between the lanes: gathers after all
        __m256i col = first;
        for (int k = 0; k < 4; ++k) {
          cols[k] = _mm256_min_epi32(_mm256_max_epi32(col, zero), col_max);
          col = _mm256_add_epi32(col, one);
        }
      }
      for (int k = 0; k < 4; ++k) {
        const __m256i r = _mm256_min_epi32(_mm256_max_epi32(row, zero), row_max);
        s = _mm256_add_ps(s, _mm256_mul_ps(wy[k], RowTaps8(base, _mm256_mullo_epi32(r, stride_v), cols, wx)));
        row = _mm256_add_epi32(row, one);
      }
    }
    _mm256_storeu_ps(o + x, s);
  }
  return x;
}
#endif

void WarpRightRow(const cv::Mat& right, const float* d, const cv::Mat& vertical, int y, float* o) {
  CV_Assert(right.type() == CV_32F);
  const float* v = vertical.empty() ? nullptr : vertical.ptr<float>(y);
  const float* base = right.ptr<float>(0);
  int done = 0;
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2) done = WarpRowAvx2(base, right.step1(), right.cols, right.rows, d, v, y, o);
#endif
  if (done < right.cols) {
    // The tail (and CPUs without AVX2): the kernel on the remaining columns, which needs
    // the column index offset by `done`.
    WarpRowKernel(base, right.step1(), right.cols, right.rows, d, v, y, o, done);
  }
}

void WarpRight(const cv::Mat& right, const cv::Mat& disparity, const cv::Mat& vertical,
               cv::Mat& out) {
  CV_Assert(right.type() == CV_32F && disparity.type() == CV_32F &&
            disparity.size() == right.size());
  out.create(right.size(), CV_32F);
  ParallelRows(right.rows, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) WarpRightRow(right, disparity.ptr<float>(y), vertical, y, out.ptr<float>(y));
  });
}

}  // namespace fabricqa::stereo
