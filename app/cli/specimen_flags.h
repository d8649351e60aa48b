#pragma once
// The specimen form's fields as command-line flags, shared by the commands that store results.
#include "app/cli/cli_command.h"
#include "core/store/records.h"

namespace fabricqa::cli {

inline SpecimenRecord SpecimenFromFlags(CliArgs& args, const std::string& default_code) {
  SpecimenRecord s;
  s.code = args.Optional("specimen-id", default_code);
  s.lot = args.Optional("lot", "");
  s.description = args.Optional("description", "");
  s.fibre_content = args.Optional("fibre-content", "");
  s.construction = args.Optional("construction", "");
  s.colour = args.Optional("colour", "");
  s.test_method = args.Optional("method", "AATCC TM124");
  s.cycles = args.Optional("cycles", "");
  s.operator_name = args.Optional("operator", "");
  return s;
}

inline constexpr const char* kSpecimenFlagsHelp =
    "Specimen: --specimen-id ID --lot L --description D --fibre-content F --construction C --colour C\n"
    "          --method \"AATCC TM124\"|\"ASTM D3512\"|\"ASTM D4970\"|\"ISO 12945\" --cycles N --operator NAME";

}  // namespace fabricqa::cli
