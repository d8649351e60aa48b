#pragma once
// log and exp for the per-pixel peak fits and the descent, as inline polynomials: libm's logf /
// expf are calls, so every loop around them ran one pixel at a time (the Gaussian peak fit took
// ~15 % of a full-resolution match in libm alone). These vectorize in the FQA_HOT_LOOP clones.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace fabricqa::stereo {

// exp(x) for x in [-80, 80] to ~3e-7 relative (moderate x): 2^(x log2 e) split into the nearest
// integer and a fraction in [-1/2, 1/2], a degree-6 Taylor polynomial for the fraction (arguments
// outside are clamped).
inline float FastExp(float x) {
  x = x < -80.0f ? -80.0f : (x > 80.0f ? 80.0f : x);
  const float t = x * 1.4426950408889634f;
  const float fi = std::floor(t + 0.5f);
  const float f = t - fi;
  const float p =
      1.0f + f * (0.69314718f + f * (0.24022651f + f * (0.05550411f + f * (0.00961813f +
                                                                             f * (0.00133336f + f * 0.00015404f)))));
  const std::int32_t bits = (static_cast<std::int32_t>(fi) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof(scale));
  return p * scale;
}

// Natural log of a positive, finite, normal x to ~1e-7 absolute: x = m 2^e with m in
// [sqrt(1/2), sqrt(2)), log m = 2 atanh(s), s = (m - 1) / (m + 1), |s| < 0.172, odd series to s^9.
inline float FastLog(float x) {
  std::int32_t bits;
  std::memcpy(&bits, &x, sizeof(bits));
  // Exponent relative to sqrt(1/2) (0x3f3504f3), so the mantissa lands in [sqrt(1/2), sqrt(2)).
  const std::int32_t shifted = bits - 0x3f3504f3;
  const std::int32_t e = shifted >> 23;
  const std::int32_t mbits = bits - (e << 23);
  float m;
  std::memcpy(&m, &mbits, sizeof(m));
  const float s = (m - 1.0f) / (m + 1.0f);
  const float s2 = s * s;
  const float series =
      s * (2.0f + s2 * (0.6666666667f + s2 * (0.4f + s2 * (0.2857142857f + s2 * 0.2222222222f))));
  return static_cast<float>(e) * 0.69314718056f + series;
}

}  // namespace fabricqa::stereo
