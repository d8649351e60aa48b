#include "core/grade/projection.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/common/error.h"

namespace fabricqa {
namespace {

Json VectorJson(const Eigen::VectorXd& v) { return Json(std::vector<double>(v.data(), v.data() + v.size())); }

Json MatrixJson(const Eigen::MatrixXd& m) {
  Json rows = Json::MakeArray();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    std::vector<double> row(static_cast<std::size_t>(m.cols()));
    for (Eigen::Index c = 0; c < m.cols(); ++c) row[static_cast<std::size_t>(c)] = m(r, c);
    rows.PushBack(Json(row));
  }
  return rows;
}

Eigen::VectorXd VectorFrom(const Json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].AsDouble();
  return v;
}

Eigen::MatrixXd MatrixFrom(const Json& j) {
  const auto rows = static_cast<Eigen::Index>(j.size());
  const auto cols = rows > 0 ? static_cast<Eigen::Index>(j[0].size()) : 0;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const Json& row = j[static_cast<std::size_t>(r)];
    if (static_cast<Eigen::Index>(row.size()) != cols) ThrowBadInput("matrix rows of different lengths");
    for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = row[static_cast<std::size_t>(c)].AsDouble();
  }
  return m;
}

Eigen::MatrixXd RbfKernel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double gamma) {
  Eigen::MatrixXd k(a.rows(), b.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.rows(); ++j) k(i, j) = std::exp(-gamma * (a.row(i) - b.row(j)).squaredNorm());
  return k;
}

// The k eigenvectors of the largest eigenvalues (Eigen sorts ascending).
template <typename Solver>
void TakeLargest(const Solver& solver, int k, Eigen::MatrixXd& vectors, Eigen::VectorXd& values) {
  const auto n = solver.eigenvalues().size();
  vectors.resize(solver.eigenvectors().rows(), k);
  values.resize(k);
  for (int i = 0; i < k; ++i) {
    vectors.col(i) = solver.eigenvectors().col(n - 1 - i);
    values[i] = solver.eigenvalues()[n - 1 - i];
  }
}

}  // namespace

const char* ProjectionMethodName(ProjectionMethod method) {
  switch (method) {
    case ProjectionMethod::kLda: return "lda";
    case ProjectionMethod::kPca: return "pca";
    case ProjectionMethod::kKernelPca: return "kpca";
  }
  return "lda";
}

ProjectionMethod ParseProjectionMethod(const std::string& name) {
  if (name == "lda") return ProjectionMethod::kLda;
  if (name == "pca") return ProjectionMethod::kPca;
  if (name == "kpca" || name == "kernel-pca") return ProjectionMethod::kKernelPca;
  ThrowUsage("unknown projection '" + name + "': use lda, pca or kpca");
}

void ProjectionOptions::Check() const {
  CheckOption(max_dims >= 1 && max_dims <= 10, "max_dims", "in [1, 10]");
  CheckOption(lda_regularization >= 0 && lda_regularization <= 1, "lda_regularization", "in [0, 1]");
  CheckOption(kpca_gamma >= 0, "kpca_gamma", "non-negative");
}

int Projection::output_dims() const {
  return static_cast<int>(method == ProjectionMethod::kKernelPca ? kpca_alphas.cols() : matrix.cols());
}

Eigen::MatrixXd Projection::Apply(const Eigen::MatrixXd& x) const {
  if (x.cols() != mean.size()) {
    ThrowUsage("projection expects " + std::to_string(mean.size()) + " features, got " + std::to_string(x.cols()));
  }
  Eigen::MatrixXd s = (x.rowwise() - mean.transpose()).array().rowwise() / scale.transpose().array();
  if (method != ProjectionMethod::kKernelPca) return s * matrix;
  Eigen::MatrixXd k = RbfKernel(s, kpca_points, kpca_gamma);
  const Eigen::VectorXd row_mean = k.rowwise().mean();
  k = (k.rowwise() - kpca_column_mean.transpose()).colwise() - row_mean;
  k.array() += kpca_total_mean;
  return k * kpca_alphas;
}

Projection FitProjection(const Eigen::MatrixXd& x, const std::vector<int>& labels, int classes,
                         const ProjectionOptions& options) {
  options.Check();
  const auto n = x.rows(), d = x.cols();
  if (n < 2 || d < 1) ThrowUsage("a projection needs at least 2 samples and 1 feature");
  Projection p;
  p.method = options.method;
  p.mean = x.colwise().mean().transpose();
  p.scale.resize(d);
  for (Eigen::Index j = 0; j < d; ++j) {
    const double sd = std::sqrt((x.col(j).array() - p.mean[j]).square().sum() / static_cast<double>(n - 1));
    p.scale[j] = sd > 1e-12 ? sd : 1.0;  // a constant feature stays 0 instead of dividing by 0
  }
  const Eigen::MatrixXd s = (x.rowwise() - p.mean.transpose()).array().rowwise() / p.scale.transpose().array();

  if (options.method == ProjectionMethod::kLda) {
    const int k = std::max(1, std::min({classes - 1, options.max_dims, static_cast<int>(d)}));
    Eigen::MatrixXd sw = Eigen::MatrixXd::Zero(d, d), sb = Eigen::MatrixXd::Zero(d, d);
    for (int c = 0; c < classes; ++c) {
      Eigen::VectorXd mc = Eigen::VectorXd::Zero(d);
      int nc = 0;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (labels[static_cast<std::size_t>(i)] == c) {
          mc += s.row(i).transpose();
          ++nc;
        }
      }
      if (nc == 0) continue;
      mc /= nc;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (labels[static_cast<std::size_t>(i)] != c) continue;
        const Eigen::VectorXd dev = s.row(i).transpose() - mc;
        sw += dev * dev.transpose();
      }
      sb += nc * mc * mc.transpose();  // the standardized overall mean is 0
    }
    // Within-class covariance rather than scatter: projected classes then have unit spread,
    // which keeps the SVM's gamma grid meaningful whatever the number of specimens.
    sw /= static_cast<double>(std::max<Eigen::Index>(1, n - classes));
    sb /= static_cast<double>(n);
    sw += options.lda_regularization * std::max(sw.trace() / static_cast<double>(d), 1e-12) *
          Eigen::MatrixXd::Identity(d, d);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(sb, sw);
    if (solver.info() != Eigen::Success) ThrowMeasurement("LDA: the generalized eigenproblem did not converge");
    TakeLargest(solver, k, p.matrix, p.eigenvalues);
  } else if (options.method == ProjectionMethod::kPca) {
    const int k = std::max(1, std::min(options.max_dims, static_cast<int>(d)));
    const Eigen::MatrixXd cov = s.transpose() * s / static_cast<double>(n - 1);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(cov);
    TakeLargest(solver, k, p.matrix, p.eigenvalues);
  } else {
    const int k = std::max(1, std::min(options.max_dims, static_cast<int>(n - 1)));
    p.kpca_gamma = options.kpca_gamma > 0 ? options.kpca_gamma : 1.0 / static_cast<double>(d);
    p.kpca_points = s;
    const Eigen::MatrixXd kernel = RbfKernel(s, s, p.kpca_gamma);
    p.kpca_column_mean = kernel.colwise().mean().transpose();
    p.kpca_total_mean = kernel.mean();
    Eigen::MatrixXd centred = (kernel.rowwise() - p.kpca_column_mean.transpose()).colwise() - p.kpca_column_mean;
    centred.array() += p.kpca_total_mean;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(centred);
    Eigen::MatrixXd vectors;
    TakeLargest(solver, k, vectors, p.eigenvalues);
    p.kpca_alphas.resize(n, k);
    for (int i = 0; i < k; ++i) {
      // Unit-length principal axes in feature space: alpha = v / sqrt(lambda).
      p.kpca_alphas.col(i) = vectors.col(i) / std::sqrt(std::max(p.eigenvalues[i], 1e-12));
    }
  }
  return p;
}

Json Projection::ToJson() const {
  Json j = Json::MakeObject();
  j["method"] = ProjectionMethodName(method);
  j["feature_mean"] = VectorJson(mean);
  j["feature_scale"] = VectorJson(scale);
  j["eigenvalues"] = VectorJson(eigenvalues);
  if (method == ProjectionMethod::kKernelPca) {
    j["kernel_gamma"] = kpca_gamma;
    j["points"] = MatrixJson(kpca_points);
    j["alphas"] = MatrixJson(kpca_alphas);
    j["kernel_column_mean"] = VectorJson(kpca_column_mean);
    j["kernel_total_mean"] = kpca_total_mean;
  } else {
    j["matrix"] = MatrixJson(matrix);
  }
  return j;
}

Projection Projection::FromJson(const Json& j) {
  Projection p;
  p.method = ParseProjectionMethod(j.At("method").AsString());
  p.mean = VectorFrom(j.At("feature_mean"));
  p.scale = VectorFrom(j.At("feature_scale"));
  if (p.scale.size() != p.mean.size() || p.mean.size() == 0) ThrowBadInput("feature_mean / feature_scale sizes differ");
  if ((p.scale.array() <= 0).any()) ThrowBadInput("feature_scale must be positive");
  if (j.Contains("eigenvalues")) p.eigenvalues = VectorFrom(j.At("eigenvalues"));
  if (p.method == ProjectionMethod::kKernelPca) {
    p.kpca_gamma = j.At("kernel_gamma").AsDouble();
    p.kpca_points = MatrixFrom(j.At("points"));
    p.kpca_alphas = MatrixFrom(j.At("alphas"));
    p.kpca_column_mean = VectorFrom(j.At("kernel_column_mean"));
    p.kpca_total_mean = j.At("kernel_total_mean").AsDouble();
    if (p.kpca_points.cols() != p.mean.size() || p.kpca_alphas.rows() != p.kpca_points.rows() ||
        p.kpca_column_mean.size() != p.kpca_points.rows()) {
      ThrowBadInput("kernel PCA arrays have inconsistent sizes");
    }
  } else {
    p.matrix = MatrixFrom(j.At("matrix"));
    if (p.matrix.rows() != p.mean.size() || p.matrix.cols() < 1) ThrowBadInput("projection matrix has the wrong size");
  }
  return p;
}

}  // namespace fabricqa
