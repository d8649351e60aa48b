// `fabricqa-cli info`: versions of the linked libraries and where the program keeps its data, so
// a lab can attach one JSON object to a support request.
#include "app/cli/cli_command.h"
#include "core/common/library_versions.h"
#include "core/common/paths.h"

namespace fabricqa::cli {
namespace {

int RunInfo(CliArgs& args) {
  args.RejectUnknown();
  Json summary = Json::MakeObject();
  Json& libs = summary["libraries"];
  libs = Json::MakeObject();
  for (const auto& [name, version] : CoreLibraryVersions()) libs[name] = version;
  summary["data_dir"] = UserDataDir();
  summary["config_dir"] = UserConfigDir();
  summary["log_file"] = DefaultLogPath();
  summary["resources_dir"] = ResourcesDir();
  PrintSummary(summary);
  return 0;
}

}  // namespace

FABRICQA_CLI_COMMAND("info", "versions of the linked libraries and the data locations",
                     "\n\nPrints a JSON object with library versions and data folders.", RunInfo);

}  // namespace fabricqa::cli
