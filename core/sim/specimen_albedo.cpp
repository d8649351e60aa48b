// Reflectance of the specimen and the table. The stereo matcher needs real texture at the
// 0.05 mm scale of a full-resolution pixel, so every fabric carries fibre noise down to 0.05 mm
// on top of its yarn pattern; detail finer than the sampling footprint fades to its mean
// instead of aliasing into noise that would differ between the two cameras.
#include <cmath>

#include "core/sim/procedural_noise.h"
#include "core/sim/specimen.h"

namespace fabricqa::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

cv::Vec3f Mix(const cv::Vec3f& a, const cv::Vec3f& b, float t) { return a + (b - a) * t; }

// Every DetailWeight the textures use, for one footprint. The renderer asks for N x N samples
// of one pixel with the same footprint, and neighbouring pixels mostly share it too, so the
// weights are worked out once per footprint (and per yarn period) instead of per sample:
// the same numbers, without ~10 divisions and branches per sample.
struct FootprintWeights {
  double footprint = -1, period = -1;
  float fibre[4];
  float yarn, denim_fine, knit_mottle, denim_fine_slub, dark_mottle, pill_mottle, table_coarse, table_fine;
};

constexpr double kFibreWavelengths[] = {0.4, 0.2, 0.1, 0.05};
constexpr float kFibreWeights[] = {0.35f, 0.3f, 0.2f, 0.15f};

const FootprintWeights& WeightsFor(double footprint, double period, FootprintWeights& w) {
  if (w.footprint == footprint && w.period == period) return w;
  w.footprint = footprint;
  w.period = period;
  for (int o = 0; o < 4; ++o) w.fibre[o] = kFibreWeights[o] * DetailWeight(kFibreWavelengths[o], footprint);
  w.yarn = DetailWeight(0.5 * period, footprint);
  w.denim_fine = DetailWeight(period, footprint);
  w.knit_mottle = DetailWeight(1.5, footprint);
  w.denim_fine_slub = DetailWeight(0.3, footprint);
  w.dark_mottle = DetailWeight(1.5, footprint);
  w.pill_mottle = DetailWeight(0.08, footprint);
  w.table_coarse = DetailWeight(0.6, footprint);
  w.table_fine = DetailWeight(0.15, footprint);
  return w;
}

// Fibre noise: four octaves (0.4 .. 0.05 mm), alternately elongated along u and v like fibres
// lying in warp and weft yarns.
float FibreNoise(double u, double v, const FootprintWeights& weights, uint64_t seed, LatticeCellCache* cells) {
  float n = 0;
  for (int o = 0; o < 4; ++o) {
    const float w = weights.fibre[o];
    if (w == 0) continue;
    const double l = kFibreWavelengths[o];
    n += w * (o % 2 == 0 ? ValueNoise(u / (2.5 * l), v / l, seed + o, cells[o])
                                : ValueNoise(u / l, v / (2.5 * l), seed + o, cells[o]));
  }
  return n;
}

}  // namespace

// Per thread. The library is built with -fPIC, where a thread_local costs a __tls_get_addr
// call per access; initial-exec makes it a plain %fs-relative load (the library is linked into
// executables, never dlopen'ed).
struct AlbedoCaches {
  FootprintWeights fabric_weights, table_weights;
  LatticeCellCache fibre[4], texture[3], table[3];
};

namespace {

[[gnu::tls_model("initial-exec")]] thread_local AlbedoCaches t_albedo_caches;

cv::Vec3f TableAlbedo(double x, double y, double footprint, uint64_t seed, AlbedoCaches& caches) {
  // A matte grey board: faint blotches and a fine grain, enough to see it, too little to
  // compete with the fabric.
  seed ^= 0x7AB1Eull;
  const FootprintWeights& w = WeightsFor(footprint, -1, caches.table_weights);
  LatticeCellCache* cells = caches.table;
  float n = 0.05f * ValueNoise(x / 6.0, y / 6.0, seed, cells[0]);
  n += 0.04f * w.table_coarse * ValueNoise(x / 0.6, y / 0.6, seed + 1, cells[1]);
  n += 0.04f * w.table_fine * ValueNoise(x / 0.15, y / 0.15, seed + 2, cells[2]);
  const float g = 0.30f * (1.0f + n);
  return {g, g, 0.97f * g};
}

}  // namespace

cv::Vec3f TableAlbedo(double x, double y, double footprint, uint64_t seed) {
  return TableAlbedo(x, y, footprint, seed, t_albedo_caches);
}

cv::Vec3f Specimen::FabricAlbedo(double u, double v, double footprint, AlbedoCaches& caches) const {
  const double period = relief_period_mm_;
  const FootprintWeights& w = WeightsFor(footprint, period, caches.fabric_weights);
  LatticeCellCache* cells = caches.texture;  // the texture's own noises (at most three)
  const float yarn_weight = w.yarn;
  // Yarn crowns catch more light than the interstices: brightness follows the relief's main
  // term (the full relief costs three more sines per sample for no visible difference).
  const double k = 2 * kPi / period;
  float crown = 0;
  if (yarn_weight > 0) {
    switch (texture_) {
      case 1: crown = static_cast<float>(FastSin(k * (u + v))); break;
      case 2: crown = static_cast<float>(FastCos(4 * kPi * u / period) * FastCos(2 * kPi * v / (0.75 * period))); break;
      case 3: crown = static_cast<float>(FastSin(k * (u + 0.5 * v))); break;
      default: crown = static_cast<float>(FastSin(k * u) * FastSin(k * v)); break;
    }
    crown *= yarn_weight;
  }
  const float fibre = FibreNoise(u, v, w, albedo_seed_, caches.fibre);
  cv::Vec3f base;
  float crown_contrast = 0.12f, fibre_contrast = 0.15f;
  switch (texture_) {
    case 1:  // twill: khaki
      base = {0.52f, 0.45f, 0.30f};
      break;
    case 2:  // knit: heather grey, strongly mottled
      base = {0.45f, 0.46f, 0.50f};
      fibre_contrast = 0.25f;
      base *= 1.0f + 0.12f * w.knit_mottle * ValueNoise(u / 1.5, v / 0.6, albedo_seed_ + 11, cells[0]);
      break;
    case 3: {  // denim: indigo warp floats over white weft on the twill diagonal, slubby warp
      const cv::Vec3f warp(0.06f, 0.12f, 0.30f), weft(0.70f, 0.70f, 0.66f);
      const double m = 0.5 + 0.5 * FastSin(k * (u + 0.5 * v));
      const float fine = w.denim_fine;
      // Mostly indigo; the white weft peeks through irregularly, so the twill lines are not a
      // clean grating (which would make stereo matching ambiguous along them).
      const float irregular = 0.25f * ValueNoise(u / 0.8, v / 0.8, albedo_seed_ + 22, cells[0]);
      const float warp_fraction =
          static_cast<float>(SmoothStep(0.0, 0.5, m + irregular)) * fine + 0.8f * (1 - fine);
      base = Mix(weft, warp, warp_fraction);
      base *= 1.0f + 0.2f * ValueNoise(u / 0.6, v / 8.0, albedo_seed_ + 21, cells[1]) +
              0.1f * w.denim_fine_slub * ValueNoise(u / 0.3, v / 3.0, albedo_seed_ + 23, cells[2]);
      fibre_contrast = 0.25f;
      break;
    }
    case 4: {  // print: multi-colour motifs on an off-white ground
      base = {0.82f, 0.80f, 0.75f};
      const float edge = static_cast<float>(0.03 + 0.02 * footprint);  // field units per edge
      const float m = ValueNoise(u / 9.0, v / 9.0, albedo_seed_ + 31, cells[0]) +
                      0.5f * ValueNoise(u / 4.5, v / 4.5, albedo_seed_ + 32, cells[1]);
      const float spots = ValueNoise(u / 2.2, v / 2.2, albedo_seed_ + 33, cells[2]);
      base = Mix(base, {0.70f, 0.12f, 0.10f}, static_cast<float>(SmoothStep(0.35 - edge, 0.35 + edge, m)));
      base = Mix(base, {0.08f, 0.10f, 0.35f}, static_cast<float>(SmoothStep(0.35 - edge, 0.35 + edge, -m)));
      base = Mix(base, {0.85f, 0.70f, 0.10f}, static_cast<float>(SmoothStep(0.55 - edge, 0.55 + edge, spots)));
      crown_contrast = 0.08f;
      break;
    }
    case 5:  // solid dark: little light, but yarns and fibres still show
      base = {0.055f, 0.05f, 0.06f};
      crown_contrast = 0.35f;
      fibre_contrast = 0.45f;
      base *= 1.0f + 0.15f * w.dark_mottle * ValueNoise(u / 1.5, v / 1.5, albedo_seed_ + 41, cells[0]);
      break;
    default:  // plain weave: white cotton
      base = {0.78f, 0.76f, 0.72f};
      break;
  }
  return base * ((1.0f + crown_contrast * crown) * (1.0f + fibre_contrast * fibre));
}

cv::Vec3f Specimen::Albedo(double x, double y, double footprint) const {
  AlbedoCaches& caches = t_albedo_caches;
  if (!Contains(x, y)) return TableAlbedo(x, y, footprint, albedo_seed_, caches);
  const double px = x - texture_shift_mm_.x, py = y - texture_shift_mm_.y;
  const double u = texture_cos_ * px + texture_sin_ * py, v = -texture_sin_ * px + texture_cos_ * py;
  cv::Vec3f a = FabricAlbedo(u, v, footprint, caches);
  if (const std::vector<int>* cell = PillCell(x, y)) {
    // Pills are tangles of loose fibre: their own tone and a fine mottle.
    for (int i : *cell) {
      const TruthPill& p = pills_[i];
      const double r2 = (x - p.center_mm.x) * (x - p.center_mm.x) + (y - p.center_mm.y) * (y - p.center_mm.y);
      if (r2 >= p.radius_mm * p.radius_mm) continue;
      const float inside = static_cast<float>(SmoothStep(0, 0.4, 1.0 - std::sqrt(r2) / p.radius_mm));
      const float mottle = 0.2f * WeightsFor(footprint, relief_period_mm_, caches.fabric_weights).pill_mottle *
                           ValueNoise(x / 0.08, y / 0.08, albedo_seed_ + 100 + static_cast<uint64_t>(i));
      a *= 1.0f + inside * (static_cast<float>(pill_tone_[i]) - 1.0f + mottle);
    }
  }
  if (!fuzz_.empty()) {
    // Fuzz scatters light: a faint whitish haze where the fibres stand up.
    const float haze = static_cast<float>(std::min(1.0, FuzzHeight(x, y) / 0.12));
    if (haze > 0) a = Mix(a, cv::Vec3f(0.8f, 0.8f, 0.8f), 0.15f * haze);
  }
  for (int c = 0; c < 3; ++c) a[c] = std::min(1.0f, std::max(0.0f, a[c]));
  return a;
}

}  // namespace fabricqa::sim
