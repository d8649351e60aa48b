#include "core/grade/svm_classifier.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <random>

#include <libsvm/svm.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fabricqa {
namespace {

// libsvm prints training progress on stdout, which is the CLI's JSON channel.
void Quiet(const char*) {}

// libsvm's probability fit and model I/O use process-global state (rand(), the C locale).
std::mutex& LibsvmMutex() {
  static std::mutex m;
  return m;
}

void EnsureQuiet() {
  static std::once_flag once;
  std::call_once(once, [] { svm_set_print_string_function(&Quiet); });
}

std::vector<svm_node> DenseNodes(const Eigen::VectorXd& z) {
  std::vector<svm_node> nodes(static_cast<std::size_t>(z.size()) + 1);
  for (Eigen::Index k = 0; k < z.size(); ++k) nodes[static_cast<std::size_t>(k)] = {static_cast<int>(k) + 1, z[k]};
  nodes.back() = {-1, 0.0};
  return nodes;
}

svm_parameter MakeParameter(SvmParameters p, bool probability) {
  svm_parameter param{};
  param.svm_type = C_SVC;
  param.kernel_type = RBF;
  param.gamma = p.gamma;
  param.C = p.C;
  param.cache_size = 50;
  param.eps = 1e-3;
  param.shrinking = 1;
  param.probability = probability ? 1 : 0;
  return param;
}

std::string TempModelPath() {
  static std::atomic<int> counter{0};
  return (std::filesystem::temp_directory_path() /
          ("fabricqa-svm-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".txt"))
      .string();
}

}  // namespace

void SvmGridOptions::Check() const {
  CheckOption(log2_c_step > 0 && log2_c_min <= log2_c_max, "svm C grid", "a non-empty log2 range with a positive step");
  CheckOption(log2_gamma_step > 0 && log2_gamma_min <= log2_gamma_max, "svm gamma grid",
              "a non-empty log2 range with a positive step");
  CheckOption(inner_folds >= 2 && inner_folds <= 20, "inner_folds", "in [2, 20]");
}

SvmClassifier::SvmClassifier() = default;
SvmClassifier::~SvmClassifier() {
  if (model_) svm_free_and_destroy_model(&model_);
}
SvmClassifier::SvmClassifier(SvmClassifier&& o) noexcept
    : model_(o.model_), nodes_(std::move(o.nodes_)), parameters_(o.parameters_) {
  o.model_ = nullptr;
}
SvmClassifier& SvmClassifier::operator=(SvmClassifier&& o) noexcept {
  if (this != &o) {
    if (model_) svm_free_and_destroy_model(&model_);
    model_ = o.model_;
    nodes_ = std::move(o.nodes_);
    parameters_ = o.parameters_;
    o.model_ = nullptr;
  }
  return *this;
}

SvmClassifier SvmClassifier::Train(const Eigen::MatrixXd& z, const std::vector<int>& labels,
                                   SvmParameters parameters, bool probability, std::uint32_t seed) {
  EnsureQuiet();
  const auto n = z.rows(), d = z.cols();
  SvmClassifier out;
  out.parameters_ = parameters;
  // Vectors reallocating would dangle libsvm's pointers: size everything first.
  out.nodes_.resize(static_cast<std::size_t>(n * (d + 1)));
  std::vector<svm_node*> rows(static_cast<std::size_t>(n));
  std::vector<double> y(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    svm_node* row = &out.nodes_[static_cast<std::size_t>(i * (d + 1))];
    for (Eigen::Index k = 0; k < d; ++k) row[k] = {static_cast<int>(k) + 1, z(i, k)};
    row[d] = {-1, 0.0};
    rows[static_cast<std::size_t>(i)] = row;
    y[static_cast<std::size_t>(i)] = labels[static_cast<std::size_t>(i)];
  }
  svm_problem problem{};
  problem.l = static_cast<int>(n);
  problem.y = y.data();
  problem.x = rows.data();
  svm_parameter param = MakeParameter(parameters, probability);
  if (const char* err = svm_check_parameter(&problem, &param)) {
    ThrowUsage(std::string("libsvm rejects the training parameters: ") + err);
  }
  if (probability) {
    std::lock_guard<std::mutex> lock(LibsvmMutex());
    std::srand(seed);
    out.model_ = svm_train(&problem, &param);
  } else {
    out.model_ = svm_train(&problem, &param);
  }
  // The model keeps pointers to the SVs in nodes_, but not to problem/y/rows.
  return out;
}

bool SvmClassifier::has_probability() const { return model_ && svm_check_probability_model(model_) != 0; }

int SvmClassifier::Predict(const Eigen::VectorXd& z) const {
  if (!model_) ThrowUsage("the SVM is not trained");
  const std::vector<svm_node> nodes = DenseNodes(z);
  return static_cast<int>(std::lround(svm_predict(model_, nodes.data())));
}

std::vector<double> SvmClassifier::Probabilities(const Eigen::VectorXd& z, int classes) const {
  if (!has_probability()) return {};
  const std::vector<svm_node> nodes = DenseNodes(z);
  const int nr = svm_get_nr_class(model_);
  std::vector<int> model_labels(static_cast<std::size_t>(nr));
  svm_get_labels(model_, model_labels.data());
  std::vector<double> p(static_cast<std::size_t>(nr)), out(static_cast<std::size_t>(classes), 0.0);
  svm_predict_probability(model_, nodes.data(), p.data());
  for (int i = 0; i < nr; ++i) {
    const int label = model_labels[static_cast<std::size_t>(i)];
    if (label >= 0 && label < classes) out[static_cast<std::size_t>(label)] = p[static_cast<std::size_t>(i)];
  }
  return out;
}

int SvmClassifier::support_vectors() const { return model_ ? svm_get_nr_sv(model_) : 0; }

std::string SvmClassifier::ToText() const {
  if (!model_) ThrowUsage("the SVM is not trained");
  const std::string path = TempModelPath();
  int rc = 0;
  {
    std::lock_guard<std::mutex> lock(LibsvmMutex());
    rc = svm_save_model(path.c_str(), model_);
  }
  if (rc != 0) {
    std::filesystem::remove(path);
    ThrowBadInput("cannot write a temporary libsvm model to '" + path + "' (disk full or read-only temp dir?)");
  }
  std::string text = ReadFileBytes(path);
  std::filesystem::remove(path);
  return text;
}

SvmClassifier SvmClassifier::FromText(const std::string& text, SvmParameters parameters) {
  EnsureQuiet();
  if (text.find("svm_type c_svc") == std::string::npos || text.find("kernel_type rbf") == std::string::npos ||
      text.find("\nSV\n") == std::string::npos) {
    ThrowBadInput("the embedded libsvm model is not an RBF C-SVC model");
  }
  const std::string path = TempModelPath();
  WriteFileAtomically(path, text);
  SvmClassifier out;
  out.parameters_ = parameters;
  {
    std::lock_guard<std::mutex> lock(LibsvmMutex());
    out.model_ = svm_load_model(path.c_str());
  }
  std::filesystem::remove(path);
  if (!out.model_) ThrowBadInput("the embedded libsvm model could not be parsed");
  return out;
}

std::vector<int> StratifiedFolds(const std::vector<int>& labels, int classes, int folds, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<int> fold(labels.size(), 0);
  for (int c = 0; c < classes; ++c) {
    std::vector<int> members;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (labels[i] == c) members.push_back(static_cast<int>(i));
    }
    std::shuffle(members.begin(), members.end(), rng);
    const int start = static_cast<int>(rng() % static_cast<std::uint32_t>(folds));
    for (std::size_t k = 0; k < members.size(); ++k) {
      fold[static_cast<std::size_t>(members[k])] = (start + static_cast<int>(k)) % folds;
    }
  }
  return fold;
}

SvmGridSearch SelectSvmParameters(const Eigen::MatrixXd& z, const std::vector<int>& labels, int classes,
                                  const SvmGridOptions& options, std::uint32_t seed) {
  options.Check();
  std::vector<int> per_class(static_cast<std::size_t>(classes), 0);
  for (int l : labels) ++per_class[static_cast<std::size_t>(l)];
  int smallest = *std::min_element(per_class.begin(), per_class.end());
  SvmGridSearch search;
  search.inner_folds = std::min(options.inner_folds, smallest);
  if (search.inner_folds < 2) {
    ThrowBadInput("SVM parameter search: a grade has only " + std::to_string(smallest) +
                  " training specimen(s); at least 2 per grade are needed for the inner cross-validation");
  }
  const std::vector<int> fold = StratifiedFolds(labels, classes, search.inner_folds, seed);
  search.best_accuracy = -1;
  double best_error = 1e300;
  for (double lc = options.log2_c_min; lc <= options.log2_c_max + 1e-9; lc += options.log2_c_step) {
    for (double lg = options.log2_gamma_min; lg <= options.log2_gamma_max + 1e-9; lg += options.log2_gamma_step) {
      SvmGridPoint point;
      point.parameters = {std::pow(2.0, lc), std::pow(2.0, lg)};
      int correct = 0;
      double abs_error = 0;
      for (int f = 0; f < search.inner_folds; ++f) {
        std::vector<int> train_rows, test_rows;
        for (std::size_t i = 0; i < labels.size(); ++i) (fold[i] == f ? test_rows : train_rows).push_back(static_cast<int>(i));
        Eigen::MatrixXd zt(static_cast<Eigen::Index>(train_rows.size()), z.cols());
        std::vector<int> yt;
        for (std::size_t k = 0; k < train_rows.size(); ++k) {
          zt.row(static_cast<Eigen::Index>(k)) = z.row(train_rows[k]);
          yt.push_back(labels[static_cast<std::size_t>(train_rows[k])]);
        }
        const SvmClassifier svm = SvmClassifier::Train(zt, yt, point.parameters, false, seed);
        for (int i : test_rows) {
          const int predicted = svm.Predict(z.row(i).transpose());
          const int truth = labels[static_cast<std::size_t>(i)];
          correct += predicted == truth ? 1 : 0;
          abs_error += std::abs(predicted - truth);
        }
      }
      point.accuracy = correct / static_cast<double>(labels.size());
      point.mean_abs_error = abs_error / static_cast<double>(labels.size());
      search.grid.push_back(point);
      if (point.accuracy > search.best_accuracy + 1e-12 ||
          (std::abs(point.accuracy - search.best_accuracy) <= 1e-12 && point.mean_abs_error < best_error - 1e-12)) {
        search.best_accuracy = point.accuracy;
        best_error = point.mean_abs_error;
        search.best = point.parameters;
      }
    }
  }
  return search;
}

}  // namespace fabricqa
