#pragma once
// Seeded randomness for the simulator that gives the same numbers on every platform and thread
// count: a splitmix64 generator for scene layout and a hashed value noise for textures (a pure
// function of position and seed, so any pixel can be rendered in any order).
#include <cmath>
#include <cstdint>
#include <limits>

namespace fabricqa::sim {

inline uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class SimRng {
 public:
  explicit SimRng(uint64_t seed) : state_(SplitMix64(seed ^ 0x5DEECE66Dull)) {}
  uint64_t Next() { return state_ = SplitMix64(state_); }
  double Uniform() { return static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  double Normal() {
    // Box-Muller; 1 - u keeps the log argument away from 0.
    const double u = 1.0 - Uniform(), v = Uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }

 private:
  uint64_t state_;
};

// Hash of an integer lattice point to [-1, 1).
inline float LatticeValue(int64_t ix, int64_t iy, uint64_t seed) {
  uint64_t h = seed ^ (static_cast<uint64_t>(ix) * 0x9E3779B97F4A7C15ull) ^
               (static_cast<uint64_t>(iy) * 0xC2B2AE3D27D4EB4Full);
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 32;
  return static_cast<float>(h >> 40) * (2.0f / 16777216.0f) - 1.0f;
}

// Value noise in [-1, 1] with C1 (smoothstep) interpolation, lattice spacing 1.
inline float ValueNoise(double x, double y, uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const float tx = static_cast<float>(x - fx), ty = static_cast<float>(y - fy);
  const float sx = tx * tx * (3.0f - 2.0f * tx), sy = ty * ty * (3.0f - 2.0f * ty);
  const float a = LatticeValue(ix, iy, seed), b = LatticeValue(ix + 1, iy, seed);
  const float c = LatticeValue(ix, iy + 1, seed), d = LatticeValue(ix + 1, iy + 1, seed);
  const float top = a + (b - a) * sx, bottom = c + (d - c) * sx;
  return top + (bottom - top) * sy;
}

// ValueNoise() that remembers the lattice cell it last hashed: the N x N samples of a pixel and
// its neighbours mostly fall into the same cell of each octave, so the four hashes are reused.
// Same values as ValueNoise(); one cache per octave and thread.
struct LatticeCellCache {
  int64_t ix = std::numeric_limits<int64_t>::min(), iy = std::numeric_limits<int64_t>::min();
  uint64_t seed = 0;
  float a = 0, b = 0, c = 0, d = 0;
};

inline float ValueNoise(double x, double y, uint64_t seed, LatticeCellCache& cache) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  if (ix != cache.ix || iy != cache.iy || seed != cache.seed) {
    cache.ix = ix, cache.iy = iy, cache.seed = seed;
    cache.a = LatticeValue(ix, iy, seed), cache.b = LatticeValue(ix + 1, iy, seed);
    cache.c = LatticeValue(ix, iy + 1, seed), cache.d = LatticeValue(ix + 1, iy + 1, seed);
  }
  const float tx = static_cast<float>(x - fx), ty = static_cast<float>(y - fy);
  const float sx = tx * tx * (3.0f - 2.0f * tx), sy = ty * ty * (3.0f - 2.0f * ty);
  const float top = cache.a + (cache.b - cache.a) * sx, bottom = cache.c + (cache.d - cache.c) * sx;
  return top + (bottom - top) * sy;
}

// Weight of a detail of the given wavelength when one sample covers footprint: 1 while the
// detail is resolved (wavelength >= 4 footprints), fading to 0 at 2 footprints (Nyquist).
inline float DetailWeight(double wavelength, double footprint) {
  if (footprint <= 0) return 1.0f;
  const double t = wavelength / footprint;
  if (t >= 4.0) return 1.0f;
  if (t <= 2.0) return 0.0f;
  const float s = static_cast<float>((t - 2.0) * 0.5);
  return s * s * (3.0f - 2.0f * s);
}

// sin to ~6e-8 absolute, several times faster than libm: yarn relief and patterns evaluate it
// tens of millions of times per frame. Height() and the rasterized grid both use it, so the
// truth and the rendered surface stay the same function.
inline double FastSin(double x) {
  constexpr double kTwoPi = 6.283185307179586, kInvTwoPi = 0.15915494309189535, kPi = 3.141592653589793;
  // Round to nearest (even), as std::nearbyint in the default rounding mode, without its
  // library call: adding 1.5 * 2^52 leaves no fraction bits (exact for |x| < 2^51).
  constexpr double kRound = 6755399441055744.0;
  x -= kTwoPi * ((x * kInvTwoPi + kRound) - kRound);  // [-pi, pi]
  if (x > 0.5 * kPi) x = kPi - x;
  else if (x < -0.5 * kPi) x = -kPi - x;       // [-pi/2, pi/2], sin(pi - x) = sin(x)
  const double x2 = x * x;
  return x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800))))));
}
inline double FastCos(double x) { return FastSin(x + 1.5707963267948966); }

inline double SmoothStep(double edge0, double edge1, double x) {
  if (x <= edge0) return 0.0;
  if (x >= edge1) return 1.0;
  const double t = (x - edge0) / (edge1 - edge0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace fabricqa::sim
