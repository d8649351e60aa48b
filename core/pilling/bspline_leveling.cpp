#include "core/pilling/bspline_leveling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/common/error.h"

namespace fabricqa {
namespace {

using RowMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One block mean of the height map: where the fit sees the surface.
struct BlockSample {
  double col = 0, row = 0;  // centroid of the valid pixels, in sample coordinates
  double z = 0;             // mean height of the valid pixels
  double count = 0;         // valid pixels in the block (its weight in the fit)
  CubicBasis bu, bv;
};

double KnotParameter(double x, int samples, int spans) {
  return samples > 1 ? x * spans / (samples - 1) : 0.0;
}

std::vector<BlockSample> BlockMeans(const cv::Mat& height_mm, int block, int spans_u, int spans_v) {
  const int bcols = (height_mm.cols + block - 1) / block;
  const int brows = (height_mm.rows + block - 1) / block;
  std::vector<double> sz(static_cast<std::size_t>(bcols) * brows, 0.0), sc(sz.size(), 0.0),
      sr(sz.size(), 0.0), n(sz.size(), 0.0);
  for (int r = 0; r < height_mm.rows; ++r) {
    const float* p = height_mm.ptr<float>(r);
    const std::size_t base = static_cast<std::size_t>(r / block) * bcols;
    for (int c = 0; c < height_mm.cols; ++c) {
      if (!std::isfinite(p[c])) continue;
      const std::size_t k = base + c / block;
      sz[k] += p[c];
      sc[k] += c;
      sr[k] += r;
      n[k] += 1;
    }
  }
  std::vector<BlockSample> samples;
  samples.reserve(sz.size());
  for (std::size_t k = 0; k < sz.size(); ++k) {
    if (n[k] <= 0) continue;
    BlockSample s;
    s.col = sc[k] / n[k];
    s.row = sr[k] / n[k];
    s.z = sz[k] / n[k];
    s.count = n[k];
    s.bu = EvaluateCubicBasis(KnotParameter(s.col, height_mm.cols, spans_u), spans_u);
    s.bv = EvaluateCubicBasis(KnotParameter(s.row, height_mm.rows, spans_v), spans_v);
    samples.push_back(s);
  }
  return samples;
}

// The 16 basis values of one sample, rational when weights are given (R = B w / sum B w).
void SampleBasis(const BlockSample& s, const cv::Mat& weights, bool rational, double out[16]) {
  double sum = 0;
  for (int b = 0; b < 4; ++b) {
    for (int a = 0; a < 4; ++a) {
      double v = s.bv.value[b] * s.bu.value[a];
      if (rational) v *= weights.at<double>(s.bv.first + b, s.bu.first + a);
      out[b * 4 + a] = v;
      sum += v;
    }
  }
  if (rational && sum > 0) {
    for (int m = 0; m < 16; ++m) out[m] /= sum;
  }
}

double SurfaceAtSample(const BlockSample& s, const cv::Mat& control, const cv::Mat& weights,
                       bool rational) {
  double basis[16];
  SampleBasis(s, weights, rational, basis);
  double v = 0;
  for (int b = 0; b < 4; ++b) {
    for (int a = 0; a < 4; ++a) v += basis[b * 4 + a] * control.at<double>(s.bv.first + b, s.bu.first + a);
  }
  return v;
}

// Second differences along both axes of an nv x nu control net (row-major unknowns).
Eigen::SparseMatrix<double> SecondDifferences(int nu, int nv) {
  std::vector<Eigen::Triplet<double>> t;
  int row = 0;
  for (int j = 0; j < nv; ++j) {
    for (int i = 1; i + 1 < nu; ++i, ++row) {
      t.emplace_back(row, j * nu + i - 1, 1.0);
      t.emplace_back(row, j * nu + i, -2.0);
      t.emplace_back(row, j * nu + i + 1, 1.0);
    }
  }
  for (int j = 1; j + 1 < nv; ++j) {
    for (int i = 0; i < nu; ++i, ++row) {
      t.emplace_back(row, (j - 1) * nu + i, 1.0);
      t.emplace_back(row, j * nu + i, -2.0);
      t.emplace_back(row, (j + 1) * nu + i, 1.0);
    }
  }
  Eigen::SparseMatrix<double> d(std::max(row, 1), nu * nv);
  d.setFromTriplets(t.begin(), t.end());
  return d;
}

// Solves the weighted, regularized normal equations for a linear model whose design row for
// sample k has 16 entries `row_values(k)` at the tensor-product indices of that sample. The
// normal matrix couples only control points within 3 of each other, so it is accumulated as a
// band (7 x 7 neighbours per unknown) and solved as a sparse system.
template <typename RowFn>
Eigen::VectorXd SolveNormalEquations(const std::vector<BlockSample>& samples,
                                     const std::vector<double>& sample_weight, int nu, int nv,
                                     const Eigen::SparseMatrix<double>& regularizer,
                                     double relative_lambda, const Eigen::VectorXd* prior,
                                     RowFn row_values, const std::vector<double>& targets) {
  const int n = nu * nv;
  std::vector<double> band(static_cast<std::size_t>(n) * 49, 0.0);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  double values[16];
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double w = sample_weight[k];
    if (w <= 0) continue;
    const BlockSample& s = samples[k];
    row_values(k, values);
    for (int m = 0; m < 16; ++m) {
      const int idx = (s.bv.first + m / 4) * nu + s.bu.first + m % 4;
      rhs[idx] += w * values[m] * targets[k];
      double* g = &band[static_cast<std::size_t>(idx) * 49];
      for (int q = 0; q < 16; ++q) {
        const int dv = q / 4 - m / 4, du = q % 4 - m % 4;
        g[(dv + 3) * 7 + du + 3] += w * values[m] * values[q];
      }
    }
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(n) * 49);
  double trace = 0;
  for (int idx = 0; idx < n; ++idx) {
    const int j = idx / nu, i = idx % nu;
    const double* g = &band[static_cast<std::size_t>(idx) * 49];
    trace += g[3 * 7 + 3];
    for (int dv = -3; dv <= 3; ++dv) {
      for (int du = -3; du <= 3; ++du) {
        const double v = g[(dv + 3) * 7 + du + 3];
        if (v == 0.0) continue;
        triplets.emplace_back(idx, (j + dv) * nu + i + du, v);
      }
    }
  }
  Eigen::SparseMatrix<double> normal(n, n);
  normal.setFromTriplets(triplets.begin(), triplets.end());
  const double lambda = relative_lambda * std::max(trace / n, 1e-12);
  Eigen::SparseMatrix<double> system = normal + lambda * Eigen::SparseMatrix<double>(regularizer.transpose() * regularizer);
  if (prior) {
    // Ridge towards a prior (the rational weights are pulled towards 1).
    Eigen::SparseMatrix<double> eye(n, n);
    eye.setIdentity();
    system += lambda * eye;
    rhs += lambda * *prior;
  }
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success) {
    ThrowMeasurement("leveling: the B-spline normal equations are singular (too few valid samples "
                     "for the control grid); increase control_spacing_mm");
  }
  Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite()) {
    ThrowMeasurement("leveling: the B-spline fit did not converge; increase control_spacing_mm");
  }
  return x;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

RowMatrixF BasisMatrix(int samples, int spans) {
  RowMatrixF b = RowMatrixF::Zero(samples, spans + 3);
  for (int x = 0; x < samples; ++x) {
    const CubicBasis basis = EvaluateCubicBasis(KnotParameter(x, samples, spans), spans);
    for (int a = 0; a < 4; ++a) b(x, basis.first + a) = static_cast<float>(basis.value[a]);
  }
  return b;
}

}  // namespace

void LevelingOptions::Check() const {
  CheckOption(control_spacing_mm >= 2.0 && control_spacing_mm <= 1000.0, "control_spacing_mm",
              "in [2, 1000] mm");
  CheckOption(fit_block_mm > 0 && fit_block_mm <= control_spacing_mm / 2, "fit_block_mm",
              "positive and at most half of control_spacing_mm");
  CheckOption(smoothness >= 0 && smoothness <= 100, "smoothness", "in [0, 100]");
  CheckOption(robust_iterations >= 0 && robust_iterations <= 50, "robust_iterations", "in [0, 50]");
  CheckOption(robust_tuning >= 1.0 && robust_tuning <= 20.0, "robust_tuning", "in [1, 20]");
  CheckOption(robust_min_sigma_mm >= 0 && robust_min_sigma_mm <= 1, "robust_min_sigma_mm", "in [0, 1] mm");
  CheckOption(rational_iterations >= 1 && rational_iterations <= 20, "rational_iterations", "in [1, 20]");
}

void LevelingOptions::Describe(OptionSet& set) {
  set.Add("control_spacing_mm", &control_spacing_mm,
          "leveling B-spline control-point spacing (mm): follows drape/folds, not yarn texture or pills",
          2.0, 1000.0);
  set.Add("fit_block_mm", &fit_block_mm, "block size (mm) of the block means the leveling is fitted to",
          0.01, 500.0);
  set.Add("smoothness", &smoothness, "leveling second-difference penalty relative to the data term", 0.0, 100.0);
  set.Add("robust_iterations", &robust_iterations, "leveling IRLS iterations (down-weight pills)", 0, 50);
  set.Add("robust_tuning", &robust_tuning, "Tukey biweight cut-off in robust sigmas", 1.0, 20.0);
  set.Add("robust_min_sigma_mm", &robust_min_sigma_mm, "floor of the leveling's robust residual scale (mm)", 0.0, 1.0);
  set.Add("rational", &rational, "fit NURBS weights as well (rational leveling surface)");
  set.Add("rational_iterations", &rational_iterations, "weight/control-point alternations when rational", 1, 20);
}

CubicBasis EvaluateCubicBasis(double t, int spans) {
  // Knot vector of a clamped uniform cubic: {0,0,0,0,1,...,spans-1,spans,spans,spans,spans}.
  auto knot = [spans](int k) { return static_cast<double>(std::clamp(k - 3, 0, spans)); };
  t = std::clamp(t, 0.0, static_cast<double>(spans));
  const int span = std::min(static_cast<int>(std::floor(t)), spans - 1) + 3;
  // Cox-de Boor, as in Piegl & Tiller's BasisFuns (The NURBS Book, A2.2).
  double left[4], right[4];
  CubicBasis out;
  out.first = span - 3;
  double* n = out.value;
  n[0] = 1.0;
  for (int j = 1; j <= 3; ++j) {
    left[j] = t - knot(span + 1 - j);
    right[j] = knot(span + j) - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = n[r] / (right[r + 1] + left[j - r]);
      n[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n[j] = saved;
  }
  return out;
}

LevelingSurface FitLevelingSurface(const cv::Mat& height_mm, double spacing_mm,
                                   const LevelingOptions& options) {
  options.Check();
  if (height_mm.empty() || height_mm.type() != CV_32FC1) {
    ThrowBadInput("leveling needs a non-empty float32 height map");
  }
  if (!(spacing_mm > 0)) ThrowBadInput("leveling: the height map's grid spacing must be positive");
  LevelingSurface surface;
  surface.cols = height_mm.cols;
  surface.rows = height_mm.rows;
  const double width_mm = (height_mm.cols - 1) * spacing_mm;
  const double height_extent_mm = (height_mm.rows - 1) * spacing_mm;
  surface.spans_u = std::max(1, static_cast<int>(std::lround(width_mm / options.control_spacing_mm)));
  surface.spans_v = std::max(1, static_cast<int>(std::lround(height_extent_mm / options.control_spacing_mm)));
  surface.control_spacing_u_mm = width_mm / surface.spans_u;
  surface.control_spacing_v_mm = height_extent_mm / surface.spans_v;
  const int nu = surface.spans_u + 3, nv = surface.spans_v + 3;

  const int block = std::max(1, static_cast<int>(std::lround(options.fit_block_mm / spacing_mm)));
  const std::vector<BlockSample> samples = BlockMeans(height_mm, block, surface.spans_u, surface.spans_v);
  surface.fit_samples = static_cast<int>(samples.size());
  if (samples.size() < 16) {
    ThrowMeasurement("leveling: only " + std::to_string(samples.size()) +
                     " valid blocks in the height map; at least 16 are needed (is the map almost all invalid?)");
  }
  std::vector<double> targets(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) targets[k] = samples[k].z;

  surface.control_mm = cv::Mat::zeros(nv, nu, CV_64F);
  surface.weights = cv::Mat::ones(nv, nu, CV_64F);
  const Eigen::SparseMatrix<double> regularizer = SecondDifferences(nu, nv);
  std::vector<double> robust(samples.size(), 1.0), fit_weight(samples.size());
  std::vector<double> residual(samples.size());

  auto solve_control = [&](bool rational) {
    for (std::size_t k = 0; k < samples.size(); ++k) fit_weight[k] = samples[k].count * robust[k];
    const Eigen::VectorXd x = SolveNormalEquations(
        samples, fit_weight, nu, nv, regularizer, options.smoothness, nullptr,
        [&](std::size_t k, double* v) { SampleBasis(samples[k], surface.weights, rational, v); }, targets);
    for (int i = 0; i < nu * nv; ++i) surface.control_mm.at<double>(i / nu, i % nu) = x[i];
  };
  auto update_residuals = [&](bool rational) {
    for (std::size_t k = 0; k < samples.size(); ++k) {
      residual[k] = samples[k].z - SurfaceAtSample(samples[k], surface.control_mm, surface.weights, rational);
    }
  };
  auto reweight = [&]() {
    const double center = Median(residual);
    std::vector<double> dev(residual.size());
    for (std::size_t k = 0; k < residual.size(); ++k) dev[k] = std::abs(residual[k] - center);
    surface.robust_sigma_mm = std::max(1.4826 * Median(dev), options.robust_min_sigma_mm);
    const double cut = options.robust_tuning * surface.robust_sigma_mm;
    for (std::size_t k = 0; k < residual.size(); ++k) {
      const double u = (residual[k] - center) / cut;
      robust[k] = std::abs(u) < 1 ? (1 - u * u) * (1 - u * u) : 0.0;
    }
  };

  solve_control(false);
  update_residuals(false);
  for (int it = 0; it < options.robust_iterations; ++it) {
    reweight();
    solve_control(false);
    update_residuals(false);
  }
  if (options.rational) {
    // Linearized NURBS weight fit: with P fixed, S = N/D = z  <=>  sum B_ij w_ij (P_ij - z) = 0,
    // a linear least-squares problem in w, ridge-regularized towards w = 1 to exclude w = 0.
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(nu * nv);
    const std::vector<double> zeros(samples.size(), 0.0);
    for (int it = 0; it < options.rational_iterations; ++it) {
      for (std::size_t k = 0; k < samples.size(); ++k) fit_weight[k] = samples[k].count * robust[k];
      const Eigen::VectorXd w = SolveNormalEquations(
          samples, fit_weight, nu, nv, regularizer, std::max(options.smoothness, 1e-3), &ones,
          [&](std::size_t k, double* v) {
            const BlockSample& s = samples[k];
            for (int m = 0; m < 16; ++m) {
              const int b = m / 4, a = m % 4;
              v[m] = s.bv.value[b] * s.bu.value[a] *
                     (surface.control_mm.at<double>(s.bv.first + b, s.bu.first + a) - s.z);
            }
          },
          zeros);
      for (int i = 0; i < nu * nv; ++i) surface.weights.at<double>(i / nu, i % nu) = std::clamp(w[i], 0.1, 10.0);
      solve_control(true);
      update_residuals(true);
      reweight();
    }
  }
  double sum_w = 0, sum_r2 = 0, down = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double w = samples[k].count * robust[k];
    sum_w += w;
    sum_r2 += w * residual[k] * residual[k];
    down += robust[k] < 0.5 ? 1 : 0;
  }
  surface.fit_rms_mm = sum_w > 0 ? std::sqrt(sum_r2 / sum_w) : 0.0;
  surface.downweighted_fraction = down / static_cast<double>(samples.size());
  if (!options.rational) surface.weights = cv::Mat::ones(nv, nu, CV_64F);
  return surface;
}

cv::Mat LevelingSurface::Evaluate() const {
  if (empty()) return {};
  const RowMatrixF bu = BasisMatrix(cols, spans_u);
  const RowMatrixF bv = BasisMatrix(rows, spans_v);
  RowMatrixF control(control_mm.rows, control_mm.cols), w(control_mm.rows, control_mm.cols);
  bool rational = false;
  for (int j = 0; j < control_mm.rows; ++j) {
    for (int i = 0; i < control_mm.cols; ++i) {
      w(j, i) = static_cast<float>(weights.at<double>(j, i));
      control(j, i) = static_cast<float>(control_mm.at<double>(j, i));
      rational = rational || weights.at<double>(j, i) != 1.0;
    }
  }
  cv::Mat out(rows, cols, CV_32F);
  Eigen::Map<RowMatrixF> result(out.ptr<float>(), rows, cols);
  if (!rational) {
    const RowMatrixF t = control * bu.transpose();  // nv x cols
    result.noalias() = bv * t;
  } else {
    const RowMatrixF wp = control.cwiseProduct(w);
    const RowMatrixF numerator = bv * (wp * bu.transpose());
    const RowMatrixF denominator = bv * (w * bu.transpose());
    result = numerator.cwiseQuotient(denominator);
  }
  return out;
}

double LevelingSurface::At(double col, double row) const {
  if (empty()) return std::numeric_limits<double>::quiet_NaN();
  const CubicBasis bu = EvaluateCubicBasis(KnotParameter(col, cols, spans_u), spans_u);
  const CubicBasis bv = EvaluateCubicBasis(KnotParameter(row, rows, spans_v), spans_v);
  double num = 0, den = 0;
  for (int b = 0; b < 4; ++b) {
    for (int a = 0; a < 4; ++a) {
      const double w = weights.at<double>(bv.first + b, bu.first + a) * bv.value[b] * bu.value[a];
      num += w * control_mm.at<double>(bv.first + b, bu.first + a);
      den += w;
    }
  }
  return den > 0 ? num / den : num;
}

}  // namespace fabricqa
