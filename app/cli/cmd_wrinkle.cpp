// `fabricqa-cli wrinkle`: wrinkles and the AATCC TM124 grade of a height map (METHOD.md §4).
// `fabricqa-cli wrinkle-model`: refit / inspect / activate the grade model.
#include <filesystem>

#include <opencv2/core.hpp>

#include "app/cli/cli_command.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/log.h"
#include "core/grade/model_registry.h"
#include "core/surface/height_map.h"
#include "core/wrinkle/smoothness_model.h"
#include "core/wrinkle/wrinkle_measure.h"

namespace fabricqa::cli {
namespace {

std::string ActiveModelPath() { return ModelRegistry().ActivePath("tm124"); }

// Through the registry: the model becomes a new versioned file in the user's models folder (or an
// installed one is re-activated); the previously active file stays. Returns the previous path.
std::string ActivateModelFile(const std::string& path) {
  ModelRegistry registry;
  const std::string previous = registry.ActivePath("tm124");
  registry.Adopt("tm124", path, [](const std::string& p) { ReadSmoothnessModel(p); });
  return previous;
}

int RunWrinkle(CliArgs& args) {
  const std::string height_path = args.Required("height");
  const std::string json_path = args.Required("height-json");
  const std::string out = args.Required("out");
  const std::string model_path = args.Optional("model", "");
  WrinkleOptions options;
  OptionSet set("wrinkle");
  options.Describe(set);
  args.Bind(set);
  args.RejectUnknown();
  options.Check();

  // The model first: a bad model file should fail before a long measurement.
  const std::string used_model_path = model_path.empty() ? ActiveModelPath() : model_path;
  const SmoothnessModel model = ReadSmoothnessModel(used_model_path);
  const HeightMap map = ReadHeightMap(height_path, json_path);
  const WrinkleResult result = MeasureWrinkles(map, options, [](double f, const std::string& stage) {
    FQA_LOG_DEBUG << "wrinkle " << static_cast<int>(100 * f) << " % " << stage;
  });
  const SmoothnessGrade grade = GradeSmoothness(model, SmoothnessFeaturesOf(result));

  const std::filesystem::path dir = CreateOutputFolder(out);
  Json full = WrinkleResultJson(result);
  full["grade"] = SmoothnessGradeJson(model, grade);
  full["model_file"] = used_model_path;
  full["input"] = HeightMapInputJson(height_path, json_path, map);
  WriteFileAtomically((dir / "wrinkles.json").string(), full.Dump(2) + "\n");
  WriteFileAtomically((dir / "wrinkle_overlay.json").string(), WrinkleOverlayJson(result).Dump(1) + "\n");
  // The wrinkle map on the analysis grid, for a quick look: ridges white, valleys grey.
  cv::Mat picture = cv::Mat::zeros(result.wrinkle_map.size(), CV_8U);
  picture.setTo(255, result.wrinkle_map == 1);
  picture.setTo(128, result.wrinkle_map == 2);
  WriteImageAtomically((dir / "wrinkle_map.png").string(), picture);

  Json summary = Json::MakeObject();
  Json wrinkle = WrinkleFeaturesJson(result);
  wrinkle["grade"] = SmoothnessGradeJson(model, grade);
  summary["wrinkle"] = wrinkle;
  summary["specimen_area_cm2"] = result.specimen_area_cm2;
  summary["timings_ms"] = TimingsJson(result.timings_ms);
  summary["out"] = out;
  PrintSummary(summary);
  return 0;
}

int RunWrinkleModel(CliArgs& args) {
  const bool fit = args.Flag("fit");
  const bool show = args.Flag("show");
  const bool activate = args.Flag("activate");
  if (fit == show) ThrowUsage("'wrinkle-model' needs exactly one of --fit or --show (see --help)");
  if (show) {
    const std::string path = args.Optional("model", ActiveModelPath());
    args.RejectUnknown();
    const SmoothnessModel model = ReadSmoothnessModel(path);
    Json summary = SmoothnessFitJson(model);
    summary["file"] = path;
    if (activate) summary["kept_previous"] = ActivateModelFile(path);
    summary["active_file"] = ActiveModelPath();
    summary["active"] = activate || std::filesystem::path(path) == std::filesystem::path(ActiveModelPath());
    PrintSummary(summary);
    return 0;
  }
  const std::string csv = args.Required("specimens");
  const std::string out = args.Required("out");
  const std::string features_text = args.Optional("features", "amplitude_mm");
  const std::string name = args.Optional("name", std::filesystem::path(out).stem().string());
  const std::string source = args.Optional("source", csv);
  const std::string notes = args.Optional("notes", "");
  args.RejectUnknown();
  const auto specimens = ReadSmoothnessSpecimensCsv(csv);
  SmoothnessModel model = FitSmoothnessModel(specimens, SplitCommaList(features_text), name, source);
  model.notes = notes;
  model.reproduce = "fabricqa-cli wrinkle-model --fit --specimens " + csv + " --features " + features_text +
                    " --name " + name + " --source '" + source + "'" +
                    (notes.empty() ? std::string() : " --notes '" + notes + "'") + " --out " + out;
  int not_three = 0;
  for (const auto& s : specimens) not_three += s.ratings.size() != 3 ? 1 : 0;
  WriteSmoothnessModel(out, model);
  Json summary = SmoothnessFitJson(model);
  summary["file"] = out;
  if (not_three > 0) {
    summary["warning"] = std::to_string(not_three) +
                         " specimen(s) do not have the three observer ratings TM124 asks for";
  }
  if (activate) {
    summary["kept_previous"] = ActivateModelFile(out);
    summary["active_file"] = ActiveModelPath();
  }
  summary["active"] = activate;
  PrintSummary(summary);
  return 0;
}

std::string WrinkleUsage() {
  WrinkleOptions defaults;
  OptionSet set("wrinkle");
  defaults.Describe(set);
  return "--height H.pfm --height-json H.json --out DIR [--model M.json] [options]\n\n"
         "Finds ridges and valleys in a height map (METHOD.md §4), traces them into wrinkles and grades\n"
         "the specimen on the AATCC TM124 smoothness scale with the active grade model (or --model).\n"
         "Writes DIR/wrinkles.json (features, histograms, every wrinkle as a polyline in height-map\n"
         "pixels and mm, the grade), DIR/wrinkle_overlay.json (polylines [col, row, height_mm] with\n"
         "their type, for the 3D viewer) and DIR/wrinkle_map.png (analysis grid; ridges white, valleys\n"
         "grey). Prints the result.json \"wrinkle\" object (CONTRACTS.md) on stdout.\n\noptions:\n" +
         set.HelpText();
}

}  // namespace

FABRICQA_CLI_COMMAND("wrinkle", "wrinkles and TM124 smoothness grade of a height map", WrinkleUsage(),
                     RunWrinkle);

FABRICQA_CLI_COMMAND(
    "wrinkle-model", "refit, inspect or activate the TM124 smoothness grade model",
    "--fit --specimens CSV --out model.json [--features amplitude_mm,density_mm_per_cm2,sharpness]\n"
    "                    [--name NAME] [--source TEXT] [--notes TEXT] [--activate]\n"
    "       fabricqa-cli wrinkle-model --show [--model M.json] [--activate]\n\n"
    "--fit: least-squares fit of the TM124 rating on the chosen wrinkle features (default\n"
    "amplitude_mm) from a CSV with the header\n"
    "    id,amplitude_mm,sharpness,density_mm_per_cm2,rating_1,rating_2,rating_3\n"
    "(features as `fabricqa-cli wrinkle` measures them; one column per observer, TM124 asks for\n"
    "three; their mean is the specimen's rating; '#' lines are comments). Prints R^2 (combined and per\n"
    "feature) and the leave-one-out error in grade units, writes the model file. The model is NOT\n"
    "used until activated: check the printed error, then run again with --activate (or --show\n"
    "--model model.json --activate). Activation installs it as a new versioned file in the user's\n"
    "data folder (models/smoothness_tm124_v<N>.json, registry.json names the active one); earlier\n"
    "models stay and can be activated again (--show --model FILE --activate).\n"
    "--show: the fit statistics of a model file (default: the active one).\n"
    "The shipped default is reproduced by\n"
    "    fabricqa-cli wrinkle-model --fit --specimens resources/models/thesis_table_5_1.csv \\\n"
    "      --features amplitude_mm --name smoothness_tm124_v1 \\\n"
    "      --source 'METHOD.md Table 5.1 (thesis Table 5.1)' --out resources/models/smoothness_tm124_v1.json",
    RunWrinkleModel);

}  // namespace fabricqa::cli
