// `fabricqa-cli train-pilling`: a pilling / fuzzing grade model from graded specimens.
// `fabricqa-cli evaluate-pilling`: the thesis' repeated cross-validation of such a model.
#include <limits>
#include <optional>

#include "app/cli/cli_command.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/grade/cross_validation.h"
#include "core/grade/feature_table.h"
#include "core/grade/grade_model.h"

namespace fabricqa::cli {
namespace {

std::uint32_t ParseSeed(const std::string& text) {
  // The shared strict parser: std::stoul would take "-1" and wrap it to 4294967295.
  const std::optional<long> v = ParseWholeNumber(text);
  if (!v || *v < 0 || *v > static_cast<long>(std::numeric_limits<std::uint32_t>::max())) {
    ThrowUsage("--seed must be a non-negative integer, got '" + text + "'");
  }
  return static_cast<std::uint32_t>(*v);
}

int ParseCount(const std::string& flag, const std::string& text) {
  const std::optional<long> v = ParseWholeNumber(text);
  if (!v || *v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max()) {
    ThrowUsage("--" + flag + " must be an integer, got '" + text + "'");
  }
  return static_cast<int>(*v);
}

// The flags both commands share.
struct TrainingFlags {
  FeatureTable table;
  GradeTrainOptions train;
  CrossValidationOptions cv;
  std::string features_text;
};

TrainingFlags ReadTrainingFlags(CliArgs& args, const std::string& projection_default) {
  TrainingFlags f;
  const std::string csv = args.Required("features");
  f.train.scale = ParseGradeScale(args.Optional("scale", "astm"));
  f.train.whole_grades_only = args.Flag("whole-grades");
  const std::string projection = args.Optional("projection", projection_default);
  if (projection != "all") f.train.projection.method = ParseProjectionMethod(projection);
  f.train.seed = ParseSeed(args.Optional("seed", "1"));
  f.cv.seed = f.train.seed;
  f.cv.folds = ParseCount("folds", args.Optional("folds", "3"));
  f.cv.repeats = ParseCount("repeats", args.Optional("repeats", "10"));
  f.features_text = args.Optional("use-features", "");
  std::string defaults;
  for (const auto& n : DefaultModelFeatures(f.train.scale)) defaults += (defaults.empty() ? "" : ",") + n;
  if (f.features_text.empty()) f.features_text = defaults;
  f.table = ReadFeatureTable(csv).Select(SplitCommaList(f.features_text));
  f.cv.Check();
  f.train.Check();
  return f;
}

int RunTrain(CliArgs& args) {
  const std::string out = args.Required("out");
  const bool no_cv = args.Flag("no-cv");
  const std::string command_line = args.Optional("provenance-command", "");
  TrainingFlags f = ReadTrainingFlags(args, "lda");
  args.RejectUnknown();
  GradeModel model = GradeModel::Train(f.table, f.train);
  std::string reproduce = "fabricqa-cli train-pilling --features " + f.table.source + " --out " + out + " --scale " +
                          GetScale(f.train.scale).key + " --projection " +
                          ProjectionMethodName(f.train.projection.method) + " --use-features " + f.features_text +
                          " --seed " + std::to_string(f.train.seed) + (f.train.whole_grades_only ? " --whole-grades" : "");
  model.provenance()["command"] = command_line.empty() ? reproduce : command_line;
  Json summary = Json::MakeObject();
  if (!no_cv) {
    const CrossValidationReport report = EvaluateRepeatedCrossValidation(
        f.table, f.train, f.cv, [](double p, const std::string& stage) {
          FQA_LOG_DEBUG << "cross-validation " << static_cast<int>(100 * p) << " % " << stage;
        });
    model.cross_validation() = report.ToJson();
    summary["cross_validation"] = report.ToJson();
    summary["table"] = report.TableText();
  }
  model.Save(out);
  summary["model"] = out;
  summary["scale"] = GetScale(model.scale()).key;
  summary["classes"] = static_cast<int>(model.classes().size());
  summary["features"] = model.feature_names();
  summary["projection"] = ProjectionMethodName(model.projection().method);
  summary["svm_C"] = model.svm_parameters().C;
  summary["svm_gamma"] = model.svm_parameters().gamma;
  summary["inner_cv_accuracy"] = model.grid_search().best_accuracy;
  summary["specimens"] = static_cast<int>(f.table.size());
  PrintSummary(summary);
  return 0;
}

int RunEvaluate(CliArgs& args) {
  const std::string table_out = args.Optional("table-out", "");
  const bool all = args.Optional("projection", "lda") == "all";
  TrainingFlags f = ReadTrainingFlags(args, "lda");
  args.RejectUnknown();
  std::vector<ProjectionMethod> methods = {f.train.projection.method};
  if (all) methods = {ProjectionMethod::kLda, ProjectionMethod::kPca, ProjectionMethod::kKernelPca};
  Json summary = Json::MakeObject();
  Json reports = Json::MakeArray();
  std::string tables;
  for (ProjectionMethod m : methods) {
    GradeTrainOptions train = f.train;
    train.projection.method = m;
    const CrossValidationReport r = EvaluateRepeatedCrossValidation(f.table, train, f.cv);
    Json j = r.ToJson();
    j["projection"] = ProjectionMethodName(m);
    reports.PushBack(j);
    tables += r.TableText() + "\n";
  }
  summary["features_file"] = f.table.source;
  summary["features"] = f.table.feature_names;
  summary["reports"] = reports;
  summary["tables"] = tables;
  if (!table_out.empty()) {
    WriteFileAtomically(table_out, tables);
    summary["table_file"] = table_out;
  }
  PrintSummary(summary);
  return 0;
}

const char* kSharedFlags =
    "  --features CSV         graded specimens: header specimen,grade,texture,<features...> (texture\n"
    "                         optional; grades \"4.5\", \"4-5\", \"F3\"), e.g. from `pilling --append-features`\n"
    "  --scale astm|fuzz      ASTM D3512 / D4970 / ISO 12945 pilling 5..1 in half grades (default), or\n"
    "                         Cotton Incorporated fuzzing F1..F6\n"
    "  --whole-grades         ASTM scale with whole grades 5, 4, 3, 2, 1 only\n"
    "  --use-features a,b,..  feature columns to use (default astm: Rq_mm,Sk,tp,pills_per_cm2,Sa_percent,\n"
    "                         pill_mean_height_mm; fuzz: fuzz_coverage_percent,fuzz_per_cm2,\n"
    "                         fuzz_mean_height_mm,fuzz_p90_height_mm,pills_per_cm2,pill_mean_height_mm)\n"
    "  --seed N               seeds the fold splits and libsvm (default 1): same inputs, same model\n"
    "  --folds K --repeats R  repeated stratified K-fold cross-validation (default 3 and 10, the thesis')\n";

}  // namespace

FABRICQA_CLI_COMMAND(
    "train-pilling", "train a pilling / fuzzing grade model from graded specimens",
    std::string("--features CSV --out model.json [--scale astm|fuzz] [--projection lda|pca|kpca] [--no-cv]\n"
                "       [--whole-grades] [--use-features a,b,...] [--seed N] [--folds K] [--repeats R]\n\n"
                "Standardizes the features, projects them with LDA to at most 3 dimensions (or PCA / kernel\n"
                "PCA), picks the RBF SVM's C and gamma by stratified inner cross-validation on a log2 grid and\n"
                "trains libsvm's C-SVC with probability estimates. Unless --no-cv, the model is also evaluated\n"
                "by repeated cross-validation (see evaluate-pilling) and the result is stored in the model.\n"
                "Every grade of the scale needs specimens, at least as many as folds. The model file (JSON,\n"
                "format version 1) holds scale, classes, feature names, scaling, projection, the libsvm model,\n"
                "the provenance (including the command that reproduces it) and the CV results.\n"
                "The shipped resources/models/pilling_astm_v1.json is reproduced by\n"
                "    fabricqa-bench-pilling --features-out resources/models/pilling_astm_v1_features.csv\n"
                "    fabricqa-cli train-pilling --features resources/models/pilling_astm_v1_features.csv \\\n"
                "      --out resources/models/pilling_astm_v1.json --scale astm\n"
                "and resources/models/fuzzing_cotton_v1.json (Cotton Incorporated F1..F6) by\n"
                "    fabricqa-bench-pilling --scale fuzz --features-out resources/models/fuzzing_cotton_v1_features.csv\n"
                "    fabricqa-cli train-pilling --features resources/models/fuzzing_cotton_v1_features.csv \\\n"
                "      --out resources/models/fuzzing_cotton_v1.json --scale fuzz\n\n"
                "options:\n") +
        kSharedFlags + "  --out model.json       the model file (written atomically)\n",
    RunTrain);

FABRICQA_CLI_COMMAND(
    "evaluate-pilling", "repeated cross-validation of the pilling grade classifier (Table 5.2)",
    std::string("--features CSV [--projection lda|pca|kpca|all] [--scale astm|fuzz] [--folds 3] [--repeats 10]\n"
                "       [--seed N] [--use-features a,b,...] [--whole-grades] [--table-out T.md]\n\n"
                "The thesis' evaluation: K-fold cross-validation repeated R times with seeded, stratified random\n"
                "splits; every fold trains a complete model (projection, SVM parameter search, SVM) on the other\n"
                "folds. Prints, per class, FP / FN / TP / TN summed over the repetitions (Table 5.2 layout), the\n"
                "overall accuracy with its spread over repetitions, the share within half a grade and within one\n"
                "grade, the confusion matrix and the specimens that were misclassified.\n\noptions:\n") +
        kSharedFlags + "  --table-out T.md       also write the tables as markdown\n",
    RunEvaluate);

}  // namespace fabricqa::cli
