// `fabricqa-cli pilling`: pills, surface features and the pilling grade of a height map
// (METHOD.md §5). Can append the measured features to a training table.
#include <filesystem>

#include <opencv2/core.hpp>

#include "app/cli/cli_command.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/common/paths.h"
#include "core/common/pfm.h"
#include "core/grade/feature_table.h"
#include "core/grade/grade_model.h"
#include "core/grade/model_registry.h"
#include "core/pilling/measure_pilling.h"
#include "core/surface/height_map.h"

namespace fabricqa::cli {
namespace {

// The lab's activated ASTM model (falls back to the shipped one).
std::string DefaultModelPath() { return ModelRegistry().ActivePath("astm"); }

int RunPilling(CliArgs& args) {
  const std::string height_path = args.Required("height");
  const std::string json_path = args.Required("height-json");
  const std::string out = args.Required("out");
  const std::string model_flag = args.Optional("model", "");
  const bool no_grade = args.Flag("no-grade");
  const std::string fuzzing_flag = args.Optional("fuzzing-model", "");
  const std::string append = args.Optional("append-features", "");
  const std::string specimen = args.Optional("specimen", std::filesystem::path(height_path).stem().string());
  const std::string known_grade = args.Optional("grade", "");
  const std::string texture = args.Optional("texture", "");
  PillingOptions options;
  OptionSet set("pilling");
  options.Describe(set);
  args.Bind(set);
  args.RejectUnknown();
  options.Check();
  if (!append.empty() && known_grade.empty()) {
    ThrowUsage("--append-features needs --grade G (the specimen's visual grade) to make a training row");
  }

  // The model first: a bad model file should fail before the measurement.
  std::shared_ptr<const GradeModel> model;
  const std::string model_path = model_flag.empty() ? DefaultModelPath() : model_flag;
  if (!no_grade) model = std::make_shared<const GradeModel>(GradeModel::Load(model_path));
  // The fuzzing grade: the named model, else the active one when a fuzzing model is installed.
  std::shared_ptr<const GradeModel> fuzzing;
  std::string fuzzing_path = fuzzing_flag;
  if (!no_grade && fuzzing_flag != "none") {
    if (fuzzing_path.empty()) {
      try {
        fuzzing_path = ModelRegistry().ActivePath("fuzz");
      } catch (const Error& e) {
        FQA_LOG_INFO << "no fuzzing grade: " << e.what();
      }
    }
    if (!fuzzing_path.empty()) {
      fuzzing = std::make_shared<const GradeModel>(GradeModel::Load(fuzzing_path));
      if (fuzzing->scale() != GradeScale::kCottonFuzzing) {
        ThrowUsage("--fuzzing-model '" + fuzzing_path + "' is a model of the " + GetScale(fuzzing->scale()).key +
                   " scale; train one with `train-pilling --scale fuzz`");
      }
    }
  }
  const HeightMap map = ReadHeightMap(height_path, json_path);
  const PillingResult result = MeasurePilling(map, options, [](double f, const std::string& stage) {
    FQA_LOG_DEBUG << "pilling " << static_cast<int>(100 * f) << " % " << stage;
  });

  Json pilling = PillingFeaturesJson(result);
  if (model) {
    const GradePrediction p = model->Predict(PillingFeatureVector(result.features, model->feature_names()));
    Json& grade = pilling["grade"];
    grade = Json::MakeObject();
    grade["standard"] = GetScale(model->scale()).standard;
    grade["value"] = p.grade;
    grade["label"] = p.label;
    grade["confidence"] = p.confidence;
    grade["model"] = model_path;
  }
  Json fuzzing_json;
  if (fuzzing) {
    const GradePrediction p = fuzzing->Predict(PillingFeatureVector(result.features, fuzzing->feature_names()));
    fuzzing_json = FuzzingFeaturesJson(result);
    Json& grade = fuzzing_json["grade"];
    grade["standard"] = GetScale(GradeScale::kCottonFuzzing).standard;
    grade["value"] = p.grade;
    grade["label"] = p.label;
    grade["confidence"] = p.confidence;
    grade["model"] = fuzzing_path;
  }
  const std::filesystem::path dir = CreateOutputFolder(out);
  Json full = Json::MakeObject();
  full["pilling"] = pilling;
  if (fuzzing) full["fuzzing"] = fuzzing_json;
  full["pills"] = ClustersJson(result, false);
  full["clusters"] = ClustersJson(result, true);
  full["input"] = HeightMapInputJson(height_path, json_path, map);
  WriteFileAtomically((dir / "pilling.json").string(), full.Dump(2) + "\n");
  WriteFileAtomically((dir / "pilling_overlay.json").string(), PillingOverlayJson(result).Dump(1) + "\n");
  WritePfm((dir / "leveled.pfm").string(), result.leveled_mm);
  WriteImageAtomically((dir / "pill_mask.png").string(), result.cluster_mask);
  if (!append.empty()) {
    AppendFeatureRow(append, PillingFeatureNames(), specimen, known_grade, texture,
                     PillingFeatureVector(result.features, PillingFeatureNames()));
  }

  Json summary = Json::MakeObject();
  summary["pilling"] = pilling;
  if (fuzzing) summary["fuzzing"] = fuzzing_json;
  summary["pills"] = static_cast<int>(full["pills"].size());
  summary["specimen_area_cm2"] = result.analysed_area_cm2;
  summary["timings_ms"] = TimingsJson(result.timings_ms);
  summary["out"] = out;
  if (!append.empty()) summary["appended_to"] = append;
  PrintSummary(summary);
  return 0;
}

std::string PillingUsage() {
  PillingOptions defaults;
  OptionSet set("pilling");
  defaults.Describe(set);
  return "--height H.pfm --height-json H.json --out DIR [--model M.json] [--fuzzing-model F.json|none]\n"
         "       [--no-grade]\n"
         "       [--append-features CSV --grade G [--specimen ID] [--texture NAME]] [options]\n\n"
         "Levels the height map with a robust least-squares B-spline surface, removes the periodic yarn\n"
         "relief, raises the reference plane over the yarn crests, finds the fibre clusters above it\n"
         "(pills and fuzz) and computes the thesis' six features (Rq, Sk, tp, Np, Sa, Ha) and the ISO\n"
         "25178 set (Sq, Ssk, Sku, Sp, Sv, Sz, Smr). Grades with --model or the shipped\n"
         "resources/models/pilling_astm_v1.json; the Cotton Incorporated fuzzing grade F1..F6 with\n"
         "--fuzzing-model or the active fuzzing model (shipped: resources/models/fuzzing_cotton_v1.json;\n"
         "'none': no fuzzing grade). docs/pilling.md gives every formula.\n"
         "Writes DIR/pilling.json (\"pilling\" and \"fuzzing\" objects of result.json, \"pills\" and all\n"
         "\"clusters\" with map_px, center_mm, left_camera_mm, area_mm2, height_mm), DIR/pilling_overlay.json (outlines,\n"
         "reference plane, leveling grid for the viewer), DIR/leveled.pfm and DIR/pill_mask.png.\n"
         "--append-features CSV adds this specimen's features with its known --grade to a training table\n"
         "for `fabricqa-cli train-pilling`.\n\noptions:\n" +
         set.HelpText();
}

}  // namespace

FABRICQA_CLI_COMMAND("pilling", "pills, surface features and pilling grade of a height map", PillingUsage(),
                     RunPilling);

}  // namespace fabricqa::cli
