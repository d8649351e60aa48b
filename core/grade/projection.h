#pragma once
// Feature extraction before the SVM (thesis §5.2.2): features are standardized, then projected to
// at most 3 dimensions by LDA (the default: the most class separation), PCA or kernel PCA (the
// thesis' comparisons).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/json.h"

namespace fabricqa {

enum class ProjectionMethod { kLda, kPca, kKernelPca };
const char* ProjectionMethodName(ProjectionMethod method);   // "lda" | "pca" | "kpca"
ProjectionMethod ParseProjectionMethod(const std::string& name);  // throws Error(kUsage)

struct ProjectionOptions {
  ProjectionMethod method = ProjectionMethod::kLda;
  int max_dims = 3;
  // Within-class scatter += lda_regularization * trace / d * I: keeps the generalized eigenproblem
  // definite with few specimens or collinear features.
  double lda_regularization = 1e-3;
  double kpca_gamma = 0;  // RBF kernel width on standardized features; 0 = 1 / features
  void Check() const;
};

struct Projection {
  ProjectionMethod method = ProjectionMethod::kLda;
  Eigen::VectorXd mean, scale;   // standardization: (x - mean) / scale
  Eigen::MatrixXd matrix;        // LDA / PCA: d x k, z = matrix^T x_std
  // Kernel PCA: the standardized training points, coefficients (n x k), kernel centring terms.
  Eigen::MatrixXd kpca_points, kpca_alphas;
  Eigen::VectorXd kpca_column_mean;
  double kpca_total_mean = 0, kpca_gamma = 0;
  Eigen::VectorXd eigenvalues;   // of the chosen directions, for the report

  int input_dims() const { return static_cast<int>(mean.size()); }
  int output_dims() const;
  Eigen::MatrixXd Apply(const Eigen::MatrixXd& x) const;  // rows = samples

  Json ToJson() const;
  static Projection FromJson(const Json& j);  // throws Error(kBadInput)
};

// x: samples in rows; labels: class index 0..classes-1 for each row.
Projection FitProjection(const Eigen::MatrixXd& x, const std::vector<int>& labels, int classes,
                         const ProjectionOptions& options);

}  // namespace fabricqa
