#pragma once
#include <string>
#include <utility>
#include <vector>

namespace fabricqa {

// The versions of the libraries this binary actually runs with (runtime queries where the library
// offers one, so a mismatched shared library shows up here), in display order.
std::vector<std::pair<std::string, std::string>> CoreLibraryVersions();

}  // namespace fabricqa
