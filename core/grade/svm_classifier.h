#pragma once
// RBF-kernel C-SVC (libsvm) on the projected features, with C and gamma chosen by stratified
// inner cross-validation on a log2 grid (the libsvm guide's procedure, seeded so that a training
// run is reproducible).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

struct svm_model;
struct svm_node;

namespace fabricqa {

struct SvmParameters {
  double C = 1.0;
  double gamma = 1.0;
};

struct SvmGridOptions {
  double log2_c_min = -3, log2_c_max = 11, log2_c_step = 2;
  double log2_gamma_min = -9, log2_gamma_max = 3, log2_gamma_step = 2;
  int inner_folds = 3;
  void Check() const;
};

struct SvmGridPoint {
  SvmParameters parameters;
  double accuracy = 0;         // inner cross-validated
  double mean_abs_error = 0;   // in class steps
};

struct SvmGridSearch {
  SvmParameters best;
  double best_accuracy = 0;
  int inner_folds = 0;         // folds used (fewer when a class has fewer specimens)
  std::vector<SvmGridPoint> grid;
};

class SvmClassifier {
 public:
  SvmClassifier();
  ~SvmClassifier();
  SvmClassifier(SvmClassifier&&) noexcept;
  SvmClassifier& operator=(SvmClassifier&&) noexcept;
  SvmClassifier(const SvmClassifier&) = delete;
  SvmClassifier& operator=(const SvmClassifier&) = delete;

  // labels: class indices 0..classes-1. probability: also fit libsvm's probability model
  // (internal 5-fold CV, seeded with `seed`).
  static SvmClassifier Train(const Eigen::MatrixXd& z, const std::vector<int>& labels, SvmParameters parameters,
                             bool probability, std::uint32_t seed);
  bool empty() const { return model_ == nullptr; }
  bool has_probability() const;
  SvmParameters parameters() const { return parameters_; }
  int Predict(const Eigen::VectorXd& z) const;
  // Per class index (0..classes-1), empty unless trained with probability.
  std::vector<double> Probabilities(const Eigen::VectorXd& z, int classes) const;
  int support_vectors() const;

  // libsvm's own model text (svm_save_model's format), embedded in our model files.
  std::string ToText() const;
  static SvmClassifier FromText(const std::string& text, SvmParameters parameters);  // throws Error(kBadInput)

 private:
  svm_model* model_ = nullptr;
  std::vector<svm_node> nodes_;  // libsvm's trained model points into the training nodes
  SvmParameters parameters_;
};

// Stratified inner CV over the grid. Ties go to the smaller mean class error, then smaller C.
SvmGridSearch SelectSvmParameters(const Eigen::MatrixXd& z, const std::vector<int>& labels, int classes,
                                  const SvmGridOptions& options, std::uint32_t seed);

// Stratified k-fold assignment: fold index per sample; each class is shuffled (seeded) and dealt
// round-robin from a random starting fold, so folds differ in size by at most one per class.
std::vector<int> StratifiedFolds(const std::vector<int>& labels, int classes, int folds, std::uint32_t seed);

}  // namespace fabricqa
