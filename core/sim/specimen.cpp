#include "core/sim/specimen.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core/utility.hpp>

#include "core/common/error.h"
#include "core/sim/procedural_noise.h"

namespace fabricqa::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Per texture: relief amplitude (mm) and nominal period (mm). Ranges as in real fabrics: weaves
// ~0.5-1.2 mm repeats with ~0.05-0.1 mm crowns, knits coarser and deeper.
struct TextureParams {
  const char* name;
  double amplitude_mm;
  double period_mm;
};
constexpr TextureParams kTextures[] = {
    {"plain_weave", 0.06, 1.0}, {"twill", 0.08, 1.2}, {"knit", 0.12, 1.6},
    {"denim", 0.10, 1.0},       {"print", 0.05, 0.6}, {"solid_dark", 0.07, 0.9},
};
enum TextureId { kPlain = 0, kTwill, kKnit, kDenim, kPrint, kSolidDark };

double Clamp(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }

double PillBump(double height, double radius, double dx, double dy) {
  const double u = (dx * dx + dy * dy) / (radius * radius);
  if (u >= 1.0) return 0.0;
  const double s = 1.0 - u;
  return height * s * s;
}

}  // namespace

const std::vector<std::string>& TextureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& t : kTextures) n.emplace_back(t.name);
    return n;
  }();
  return names;
}

const char* WrinkleTypeName(WrinkleType type) { return type == WrinkleType::kRidge ? "ridge" : "valley"; }

void SpecimenSpec::Check() const {
  const auto& names = TextureNames();
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  CheckOption(std::find(names.begin(), names.end(), texture) != names.end(), "texture", "one of " + list);
  CheckOption(wrinkle_severity >= 0 && wrinkle_severity <= 1, "wrinkle_severity", "in [0, 1] (0 smooth, 1 very wrinkled)");
  CheckOption(pilling_grade >= 1 && pilling_grade <= 5, "pilling_grade", "in [1, 5] (5 none, 1 very severe)");
  CheckOption(std::abs(pilling_grade * 2 - std::round(pilling_grade * 2)) < 1e-9, "pilling_grade",
              "a whole or half grade (1, 1.5, ..., 5)");
  CheckOption(fuzz_level >= 0 && fuzz_level <= 6, "fuzz_level",
              "0 (fuzz follows the pilling grade) or a fuzzing level 1 (severe) .. 6 (control)");
  CheckOption(std::abs(tilt_deg) <= 30, "tilt_deg", "in [-30, 30] degrees");
  CheckOption(drape_mm >= 0 && drape_mm <= 30, "drape_mm", "in [0, 30] mm");
  CheckOption(size_mm.width >= 20 && size_mm.width <= 400, "width_mm", "in [20, 400] mm");
  CheckOption(size_mm.height >= 20 && size_mm.height <= 400, "height_mm", "in [20, 400] mm");
}

void SpecimenSpec::Describe(OptionSet& set) {
  set.Add("texture", &texture, "fabric texture", TextureNames());
  set.Add("wrinkle_severity", &wrinkle_severity, "wrinkling, 0 smooth (SA-5) .. 1 very wrinkled (SA-1)", 0, 1);
  set.Add("pilling_grade", &pilling_grade, "pilling grade, 5 none .. 1 very severe (half grades)", 1, 5);
  set.Add("fuzz_level", &fuzz_level,
          "fuzzing level F1 (severe) .. F6 (control) as fine fibre tufts; 0 = fuzz follows the pilling grade", 0, 6);
  set.Add("tilt_deg", &tilt_deg, "specimen tilt about its top edge (deg)", -30, 30);
  set.Add("drape_mm", &drape_mm, "peak-to-peak smooth lift of the specimen (mm)", 0, 30);
  set.Add("width_mm", &size_mm.width, "specimen width along x (mm)", 20, 400);
  set.Add("height_mm", &size_mm.height, "specimen height along y (mm)", 20, 400);
  set.Add("yarn_relief", &yarn_relief, "yarn relief (off: a flat printed plate)");
}

// ---- height terms ------------------------------------------------------------------------

bool Specimen::Contains(double x, double y) const {
  return std::abs(x) < 0.5 * spec_.size_mm.width && std::abs(y) < 0.5 * spec_.size_mm.height;
}

double Specimen::EdgeTaper(double x, double y) const {
  const double ix = 0.5 * spec_.size_mm.width - std::abs(x), iy = 0.5 * spec_.size_mm.height - std::abs(y);
  if (ix <= 0 || iy <= 0) return 0.0;
  return SmoothStep(0, kEdgeZoneMm, ix) * SmoothStep(0, kEdgeZoneMm, iy);
}

double Specimen::BaseHeight(double x, double y) const {
  double drape = drape_offset_mm_;
  for (const DrapeWave& w : drape_) drape += w.amplitude * std::cos(w.kx * x + w.ky * y + w.phase);
  const double half_h = 0.5 * spec_.size_mm.height;
  const double tilt = tilt_slope_ >= 0 ? (y + half_h) * tilt_slope_ : (y - half_h) * tilt_slope_;
  return kThicknessMm + lift_mm_ + drape + tilt;
}

double Specimen::Relief(double u, double v) const {
  const double k = 2 * kPi / relief_period_mm_;
  double r = 0;
  switch (texture_) {
    case kTwill:
      r = 0.7 * FastSin(k * (u + v)) + 0.3 * FastSin(k * u) * FastSin(k * v);
      break;
    case kDenim:
      r = 0.75 * FastSin(k * (u + 0.5 * v)) + 0.25 * FastSin(2 * k * u) * FastSin(2 * k * v);
      break;
    case kKnit: {
      const double wale = relief_period_mm_, course = 0.75 * relief_period_mm_;
      const double vv = v + 0.35 * course * FastCos(2 * kPi * u / wale);
      const double c = FastCos(2 * kPi * vv / course);
      r = 0.6 * FastCos(4 * kPi * u / wale) * 0.5 * (1 + c) + 0.4 * FastSin(2 * kPi * vv / course);
      break;
    }
    default:  // plain weave, print, solid dark: over-under checker of round yarns
      r = 0.7 * FastSin(k * u) * FastSin(k * v) + 0.15 * (FastCos(2 * k * u) + FastCos(2 * k * v));
      break;
  }
  return relief_amplitude_mm_ * r;
}

double Specimen::ReliefHeight(double x, double y) const {
  if (!spec_.yarn_relief) return 0.0;
  const double px = x - texture_shift_mm_.x, py = y - texture_shift_mm_.y;
  return Relief(texture_cos_ * px + texture_sin_ * py, -texture_sin_ * px + texture_cos_ * py);
}

double Specimen::WrinkleTerm(const TruthWrinkle& w, double x, double y) const {
  const double dx = x - w.arc_center_mm.x, dy = y - w.arc_center_mm.y;
  const double d = std::sqrt(dx * dx + dy * dy) - w.arc_radius_mm;
  if (std::abs(d) >= 0.5 * w.width_mm) return 0.0;
  const double dtheta = std::remainder(std::atan2(dy, dx) - w.arc_mid_rad, 2 * kPi);
  if (std::abs(dtheta) >= w.arc_half_rad) return 0.0;
  const double half_length = w.arc_radius_mm * w.arc_half_rad;
  const double from_end = half_length - w.arc_radius_mm * std::abs(dtheta);
  const double taper = SmoothStep(0, 0.5 * half_length, from_end);
  const double profile = std::pow(std::cos(kPi * d / w.width_mm), w.profile_exponent);
  return (w.type == WrinkleType::kRidge ? 1.0 : -1.0) * w.amplitude_mm * profile * taper;
}

double Specimen::SingleWrinkleHeight(std::size_t index, double x, double y) const {
  return WrinkleTerm(wrinkles_.at(index), x, y);
}

double Specimen::WrinkleHeight(double x, double y) const {
  double h = 0;
  for (const TruthWrinkle& w : wrinkles_) h += WrinkleTerm(w, x, y);
  return h;
}

const std::vector<int>* Specimen::PillCell(double x, double y) const {
  if (pill_cells_.empty()) return nullptr;
  const int cx = static_cast<int>(std::floor((x + 0.5 * spec_.size_mm.width) / kCellMm));
  const int cy = static_cast<int>(std::floor((y + 0.5 * spec_.size_mm.height) / kCellMm));
  if (cx < 0 || cy < 0 || cx >= cells_x_ || cy >= cells_y_) return nullptr;
  return &pill_cells_[static_cast<std::size_t>(cy) * cells_x_ + cx];
}

const std::vector<int>* Specimen::FuzzCell(double x, double y) const {
  if (fuzz_cells_.empty()) return nullptr;
  const int cx = static_cast<int>(std::floor((x + 0.5 * spec_.size_mm.width) / kCellMm));
  const int cy = static_cast<int>(std::floor((y + 0.5 * spec_.size_mm.height) / kCellMm));
  if (cx < 0 || cy < 0 || cx >= cells_x_ || cy >= cells_y_) return nullptr;
  return &fuzz_cells_[static_cast<std::size_t>(cy) * cells_x_ + cx];
}

double Specimen::PillHeight(double x, double y) const {
  const std::vector<int>* cell = PillCell(x, y);
  if (!cell) return 0.0;
  double h = 0;
  for (int i : *cell) {
    const TruthPill& p = pills_[i];
    h += PillBump(p.height_mm, p.radius_mm, x - p.center_mm.x, y - p.center_mm.y);
  }
  return h;
}

double Specimen::FuzzHeight(double x, double y) const {
  const std::vector<int>* cell = FuzzCell(x, y);
  if (!cell) return 0.0;
  double h = 0;
  for (int i : *cell) {
    const TruthFuzz& f = fuzz_[i];
    h += PillBump(f.height_mm, f.radius_mm, x - f.center_mm.x, y - f.center_mm.y);
  }
  return h;
}

double Specimen::Height(double x, double y) const {
  const double taper = EdgeTaper(x, y);
  if (taper <= 0) return 0.0;
  // Same order of summation as RasterizeHeight.
  double h = BaseHeight(x, y) + ReliefHeight(x, y);
  for (const TruthWrinkle& w : wrinkles_) h += WrinkleTerm(w, x, y);
  h += PillHeight(x, y);
  h += FuzzHeight(x, y);
  return taper * h;
}

cv::Mat Specimen::RasterizeHeight(cv::Point2d origin, double spacing, cv::Size grid) const {
  CheckOption(spacing > 0 && grid.width > 0 && grid.height > 0, "height grid", "a positive spacing and size");
  cv::Mat sum(grid, CV_64FC1, cv::Scalar(0));
  auto col_of = [&](double x) { return (x - origin.x) / spacing; };
  auto row_of = [&](double y) { return (y - origin.y) / spacing; };
  const double half_w = 0.5 * spec_.size_mm.width, half_h = 0.5 * spec_.size_mm.height;
  // Only samples inside the specimen get terms; the rest stay table (0).
  const int c0 = std::max(0, static_cast<int>(std::ceil(col_of(-half_w))));
  const int c1 = std::min(grid.width - 1, static_cast<int>(std::floor(col_of(half_w))));
  const int r0 = std::max(0, static_cast<int>(std::ceil(row_of(-half_h))));
  const int r1 = std::min(grid.height - 1, static_cast<int>(std::floor(row_of(half_h))));
  if (c0 > c1 || r0 > r1) return cv::Mat(grid, CV_32FC1, cv::Scalar(0));

  cv::parallel_for_(cv::Range(r0, r1 + 1), [&](const cv::Range& rows) {
    for (int r = rows.start; r < rows.end; ++r) {
      double* out = sum.ptr<double>(r);
      const double y = origin.y + r * spacing;
      for (int c = c0; c <= c1; ++c) {
        const double x = origin.x + c * spacing;
        out[c] = BaseHeight(x, y) + ReliefHeight(x, y);
      }
    }
  });

  for (const TruthWrinkle& w : wrinkles_) {
    double min_y = 1e300, max_y = -1e300;
    for (const auto& p : w.polyline_mm) min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    const int wr0 = std::max(r0, static_cast<int>(std::floor(row_of(min_y - w.width_mm))));
    const int wr1 = std::min(r1, static_cast<int>(std::ceil(row_of(max_y + w.width_mm))));
    if (wr0 > wr1) continue;
    const double outer = w.arc_radius_mm + 0.5 * w.width_mm;
    const double inner = std::max(0.0, w.arc_radius_mm - 0.5 * w.width_mm);
    cv::parallel_for_(cv::Range(wr0, wr1 + 1), [&](const cv::Range& rows) {
      for (int r = rows.start; r < rows.end; ++r) {
        const double y = origin.y + r * spacing;
        const double dy = y - w.arc_center_mm.y;
        if (std::abs(dy) >= outer) continue;
        const double xo = std::sqrt(outer * outer - dy * dy);
        const double xi = std::abs(dy) < inner ? std::sqrt(inner * inner - dy * dy) : 0.0;
        double* out = sum.ptr<double>(r);
        // The annulus crosses this row in up to two intervals; the arc term is zero elsewhere.
        const int la = static_cast<int>(std::floor(col_of(w.arc_center_mm.x - xo)));
        const int lb = static_cast<int>(std::ceil(col_of(w.arc_center_mm.x - xi)));
        const int ra = static_cast<int>(std::floor(col_of(w.arc_center_mm.x + xi)));
        const int rb = static_cast<int>(std::ceil(col_of(w.arc_center_mm.x + xo)));
        auto add = [&](int a, int b) {
          for (int c = std::max(a, c0); c <= std::min(b, c1); ++c) out[c] += WrinkleTerm(w, origin.x + c * spacing, y);
        };
        if (lb >= ra) {
          add(la, rb);
        } else {
          add(la, lb);
          add(ra, rb);
        }
      }
    });
  }

  auto add_bumps = [&](auto const& items) {
    for (const auto& p : items) {
      const int br0 = std::max(r0, static_cast<int>(std::floor(row_of(p.center_mm.y - p.radius_mm))));
      const int br1 = std::min(r1, static_cast<int>(std::ceil(row_of(p.center_mm.y + p.radius_mm))));
      const int bc0 = std::max(c0, static_cast<int>(std::floor(col_of(p.center_mm.x - p.radius_mm))));
      const int bc1 = std::min(c1, static_cast<int>(std::ceil(col_of(p.center_mm.x + p.radius_mm))));
      for (int r = br0; r <= br1; ++r) {
        double* out = sum.ptr<double>(r);
        const double y = origin.y + r * spacing;
        for (int c = bc0; c <= bc1; ++c) {
          out[c] += PillBump(p.height_mm, p.radius_mm, origin.x + c * spacing - p.center_mm.x, y - p.center_mm.y);
        }
      }
    }
  };
  add_bumps(pills_);
  add_bumps(fuzz_);

  cv::Mat out(grid, CV_32FC1, cv::Scalar(0));
  cv::parallel_for_(cv::Range(r0, r1 + 1), [&](const cv::Range& rows) {
    for (int r = rows.start; r < rows.end; ++r) {
      const double* s = sum.ptr<double>(r);
      float* o = out.ptr<float>(r);
      const double y = origin.y + r * spacing;
      for (int c = c0; c <= c1; ++c) o[c] = static_cast<float>(EdgeTaper(origin.x + c * spacing, y) * s[c]);
    }
  });
  return out;
}

// ---- generation --------------------------------------------------------------------------

Specimen GenerateSpecimen(const SpecimenSpec& spec) {
  spec.Check();
  Specimen s;
  s.spec_ = spec;
  const auto& names = TextureNames();
  s.texture_ = static_cast<int>(std::find(names.begin(), names.end(), spec.texture) - names.begin());
  s.relief_amplitude_mm_ = kTextures[s.texture_].amplitude_mm;
  s.relief_period_mm_ = kTextures[s.texture_].period_mm;
  // The relief's crest: its maximum over four periods each way (every texture repeats within
  // that), sampled at 1/100 of a period (the maximum is then off by < 0.1 % of the amplitude).
  if (spec.yarn_relief) {
    const double step = s.relief_period_mm_ / 100;
    double crest = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < 400; ++j)
      for (int i = 0; i < 400; ++i) crest = std::max(crest, s.Relief(i * step, j * step));
    s.relief_crest_mm_ = crest;
  }

  SimRng rng(spec.seed);
  // The weave is never exactly aligned with the specimen edges (nor the camera rows).
  s.texture_angle_rad_ = rng.Uniform(-3, 3) * kPi / 180;
  s.texture_cos_ = std::cos(s.texture_angle_rad_);
  s.texture_sin_ = std::sin(s.texture_angle_rad_);
  s.texture_shift_mm_ = {rng.Uniform(0, 10), rng.Uniform(0, 10)};
  s.albedo_seed_ = rng.Next();

  const double W = spec.size_mm.width, H = spec.size_mm.height;
  const double area_factor = (W * H) / (254.0 * 170.0);

  // Wrinkles: count and amplitude rise with severity; SA-1-like at 1 (~30 wrinkles per
  // 254 x 170 mm, ~1.2 mm mean amplitude), none at 0.
  SimRng wrinkle_rng(SplitMix64(spec.seed ^ 0xA5A5A5A5ull));
  const double sev = spec.wrinkle_severity;
  if (sev > 0) {
    const int count = std::max(1, static_cast<int>(std::lround((3 + 27 * sev) * area_factor)));
    const double dominant = wrinkle_rng.Uniform(0, kPi);
    for (int i = 0; i < count; ++i) {
      TruthWrinkle w;
      w.amplitude_mm = Clamp(1.2 * std::pow(sev, 0.8) * std::exp(0.25 * wrinkle_rng.Normal()), 0.05, 1.6);
      w.length_mm = Clamp(wrinkle_rng.Uniform(30, 110) * (0.7 + 0.5 * sev), 15, 0.8 * std::max(W, H));
      w.width_mm = Clamp(3 + 3.5 * w.amplitude_mm + wrinkle_rng.Uniform(0, 3), 2.5, 14);
      w.profile_exponent = 2 + 4 * sev * wrinkle_rng.Uniform();
      w.type = wrinkle_rng.Uniform() < 0.55 ? WrinkleType::kRidge : WrinkleType::kValley;
      const double dir = wrinkle_rng.Uniform() < 0.6 ? dominant + 0.35 * wrinkle_rng.Normal()
                                                     : wrinkle_rng.Uniform(0, kPi);
      double bend = wrinkle_rng.Uniform(-0.6, 0.6);
      if (std::abs(bend) < 0.05) bend = bend < 0 ? -0.05 : 0.05;
      const double margin = 8;
      const cv::Point2d mid(wrinkle_rng.Uniform(-0.5 * W + margin, 0.5 * W - margin),
                            wrinkle_rng.Uniform(-0.5 * H + margin, 0.5 * H - margin));
      w.arc_radius_mm = w.length_mm / std::abs(bend);
      w.arc_half_rad = 0.5 * std::abs(bend);
      const cv::Point2d normal = cv::Point2d(-std::sin(dir), std::cos(dir)) * (bend > 0 ? 1.0 : -1.0);
      w.arc_center_mm = mid + normal * w.arc_radius_mm;
      w.arc_mid_rad = std::atan2(mid.y - w.arc_center_mm.y, mid.x - w.arc_center_mm.x);
      const int n = std::max(2, static_cast<int>(std::ceil(w.length_mm)) + 1);
      for (int k = 0; k < n; ++k) {
        const double t = w.arc_mid_rad - w.arc_half_rad + 2 * w.arc_half_rad * k / (n - 1);
        w.polyline_mm.emplace_back(w.arc_center_mm.x + w.arc_radius_mm * std::cos(t),
                                   w.arc_center_mm.y + w.arc_radius_mm * std::sin(t));
      }
      s.wrinkles_.push_back(std::move(w));
    }
  }
  // A wrinkled specimen rests on its valleys: lift it so that no valley reaches the table.
  for (const TruthWrinkle& w : s.wrinkles_)
    if (w.type == WrinkleType::kValley) s.lift_mm_ = std::max(s.lift_mm_, w.amplitude_mm);

  // Pills: none at grade 5; count and size rise as the grade falls (grade 1: ~260 pills per
  // 254 x 170 mm, ~3.2 mm across). Placed without overlap so each truth pill is one bump.
  SimRng pill_rng(SplitMix64(spec.seed ^ 0x5EED5EEDull));
  const double severity = (5.0 - spec.pilling_grade) / 4.0;
  if (severity > 0) {
    const int count = static_cast<int>(std::lround(260 * std::pow(severity, 1.6) * area_factor));
    const double mean_diameter = 0.8 + 2.4 * severity;
    const double edge = Specimen::kEdgeZoneMm + 1.0;
    for (int i = 0; i < count; ++i) {
      for (int attempt = 0; attempt < 60; ++attempt) {
        TruthPill p;
        const double diameter = Clamp(mean_diameter * std::exp(0.35 * pill_rng.Normal()), 0.5, 4.0);
        p.radius_mm = 0.5 * diameter;
        p.height_mm = Clamp((0.25 + 0.3 * diameter) * pill_rng.Uniform(0.85, 1.15), 0.3, 1.5);
        p.center_mm = {pill_rng.Uniform(-0.5 * W + edge + p.radius_mm, 0.5 * W - edge - p.radius_mm),
                       pill_rng.Uniform(-0.5 * H + edge + p.radius_mm, 0.5 * H - edge - p.radius_mm)};
        const double tone = pill_rng.Uniform(0.85, 1.2);
        bool free = true;
        for (const TruthPill& q : s.pills_) {
          if (cv::norm(q.center_mm - p.center_mm) < p.radius_mm + q.radius_mm + 0.2) {
            free = false;
            break;
          }
        }
        if (!free) continue;
        const double a = s.relief_amplitude_mm_;
        p.area_mm2 = kPi * p.radius_mm * p.radius_mm * (1.0 - std::sqrt(a / p.height_mm));
        p.height_above_reference_mm = p.height_mm - a;
        p.area_above_crest_mm2 = s.relief_crest_mm_ < p.height_mm
                                     ? kPi * p.radius_mm * p.radius_mm * (1.0 - std::sqrt(std::max(0.0, s.relief_crest_mm_) / p.height_mm))
                                     : 0.0;
        s.pills_.push_back(p);
        s.pill_tone_.push_back(tone);
        break;
      }
    }
    // Fuzz: wide, low fibre haze that grows as pilling gets worse (unless fuzz_level sets it).
    const int fuzz_count = spec.fuzz_level > 0 ? 0 : static_cast<int>(std::lround((2 + 18 * severity) * area_factor));
    for (int i = 0; i < fuzz_count; ++i) {
      TruthFuzz f;
      f.radius_mm = pill_rng.Uniform(3, 10);
      f.height_mm = pill_rng.Uniform(0.03, 0.08) * (0.5 + severity);
      f.center_mm = {pill_rng.Uniform(-0.5 * W + f.radius_mm, 0.5 * W - f.radius_mm),
                     pill_rng.Uniform(-0.5 * H + f.radius_mm, 0.5 * H - f.radius_mm)};
      s.fuzz_.push_back(f);
    }
  }

  // Fuzzing level: raised fibre ends as fine, low tufts (0.3-1.2 mm radius, 0.06-0.16 mm high,
  // a little higher at worse levels), scattered independently so they may overlap into hazy
  // patches. Their footprint coverage rises from 0 (F6, control) to ~30 % (F1); the count is
  // coverage x area / mean tuft footprint. A separate stream keeps pills and wrinkles unchanged.
  if (spec.fuzz_level > 0) {
    static constexpr double kCoverage[7] = {0, 0.30, 0.21, 0.14, 0.08, 0.035, 0};
    const double coverage = kCoverage[spec.fuzz_level];
    const double worse = (6.0 - spec.fuzz_level) / 5.0;  // 0 control .. 1 F1
    SimRng fuzz_rng(SplitMix64(spec.seed ^ 0xF022F022ull));
    const double mean_footprint = kPi * (0.75 * 0.75 + 0.45 * 0.45 / 3.0);  // E[pi r^2], r ~ U(0.3, 1.2)
    const int tufts = static_cast<int>(std::lround(coverage * W * H / mean_footprint));
    for (int i = 0; i < tufts; ++i) {
      TruthFuzz f;
      f.radius_mm = fuzz_rng.Uniform(0.3, 1.2);
      f.height_mm = fuzz_rng.Uniform(0.06, 0.12) * (1.0 + 0.35 * worse);
      f.center_mm = {fuzz_rng.Uniform(-0.5 * W + f.radius_mm, 0.5 * W - f.radius_mm),
                     fuzz_rng.Uniform(-0.5 * H + f.radius_mm, 0.5 * H - f.radius_mm)};
      s.fuzz_.push_back(f);
    }
  }

  // Drape: three long waves (120-400 mm), scaled so that the lift spans [0, drape_mm].
  SimRng drape_rng(SplitMix64(spec.seed ^ 0xD4A9Eull));
  if (spec.drape_mm > 0) {
    double total = 0;
    for (int i = 0; i < 3; ++i) {
      const double wavelength = drape_rng.Uniform(120, 400), angle = drape_rng.Uniform(0, 2 * kPi);
      const double k = 2 * kPi / wavelength;
      Specimen::DrapeWave w{k * std::cos(angle), k * std::sin(angle), drape_rng.Uniform(0, 2 * kPi),
                            drape_rng.Uniform(0.5, 1.0)};
      total += w.amplitude;
      s.drape_.push_back(w);
    }
    for (auto& w : s.drape_) w.amplitude *= 0.5 * spec.drape_mm / total;
    s.drape_offset_mm_ = 0.5 * spec.drape_mm;
  }
  s.tilt_slope_ = std::tan(spec.tilt_deg * kPi / 180);

  // Cell index for point queries of pills and fuzz.
  s.cells_x_ = static_cast<int>(std::ceil(W / Specimen::kCellMm));
  s.cells_y_ = static_cast<int>(std::ceil(H / Specimen::kCellMm));
  auto index = [&](auto const& items, std::vector<std::vector<int>>& cells) {
    if (items.empty()) return;
    cells.assign(static_cast<std::size_t>(s.cells_x_) * s.cells_y_, {});
    for (int i = 0; i < static_cast<int>(items.size()); ++i) {
      const auto& p = items[i];
      const int x0 = std::max(0, static_cast<int>(std::floor((p.center_mm.x - p.radius_mm + 0.5 * W) / Specimen::kCellMm)));
      const int x1 = std::min(s.cells_x_ - 1, static_cast<int>(std::floor((p.center_mm.x + p.radius_mm + 0.5 * W) / Specimen::kCellMm)));
      const int y0 = std::max(0, static_cast<int>(std::floor((p.center_mm.y - p.radius_mm + 0.5 * H) / Specimen::kCellMm)));
      const int y1 = std::min(s.cells_y_ - 1, static_cast<int>(std::floor((p.center_mm.y + p.radius_mm + 0.5 * H) / Specimen::kCellMm)));
      for (int cy = y0; cy <= y1; ++cy)
        for (int cx = x0; cx <= x1; ++cx) cells[static_cast<std::size_t>(cy) * s.cells_x_ + cx].push_back(i);
    }
  };
  index(s.pills_, s.pill_cells_);
  index(s.fuzz_, s.fuzz_cells_);
  // Each pill's top with the fuzz under it: the fuzz slope shifts the summit off the pill's centre
  // by at most a few hundredths of a millimetre, so a grid over the inner half of the radius
  // finds it.
  for (TruthPill& p : s.pills_) {
    p.top_above_base_mm = p.height_mm;
    if (s.fuzz_.empty()) continue;
    constexpr int kSteps = 10;
    const double step = 0.5 * p.radius_mm / kSteps;
    for (int j = -kSteps; j <= kSteps; ++j) {
      for (int i = -kSteps; i <= kSteps; ++i) {
        const double dx = i * step, dy = j * step;
        p.top_above_base_mm = std::max(p.top_above_base_mm, PillBump(p.height_mm, p.radius_mm, dx, dy) +
                                                                s.FuzzHeight(p.center_mm.x + dx, p.center_mm.y + dy));
      }
    }
  }
  return s;
}

HeightMap SampleHeightMap(const Specimen& specimen, double spacing_mm) {
  return SampleHeightMap(specimen, spacing_mm, cv::Matx33d::eye(), cv::Vec3d(0, 0, 0));
}

HeightMap SampleHeightMap(const Specimen& specimen, double spacing_mm, const cv::Matx33d& world_to_left_R,
                          const cv::Vec3d& world_to_left_t) {
  CheckOption(spacing_mm >= 0.01 && spacing_mm <= 10, "spacing_mm", "in [0.01, 10] mm");
  const cv::Size2d size = specimen.spec().size_mm;
  const cv::Size grid(std::max(1, static_cast<int>(std::floor(size.width / spacing_mm))),
                      std::max(1, static_cast<int>(std::floor(size.height / spacing_mm))));
  HeightMap map;
  map.spacing_mm = spacing_mm;
  // Centred on the specimen, samples half a spacing inside its edges.
  map.origin_mm = {-0.5 * (grid.width - 1) * spacing_mm, -0.5 * (grid.height - 1) * spacing_mm};
  map.height_mm = specimen.RasterizeHeight(map.origin_mm, spacing_mm, grid);
  map.plane_to_left_R = world_to_left_R;
  map.plane_to_left_t = world_to_left_t;
  return map;
}

}  // namespace fabricqa::sim
