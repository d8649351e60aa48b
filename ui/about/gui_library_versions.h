#pragma once
// Every library version the About box lists: Qt and VTK (queried at run time from the libraries
// this process loaded) followed by the engine's (CoreLibraryVersions()).
#include <QString>

#include <utility>
#include <vector>

namespace fabricqa::ui {

std::vector<std::pair<QString, QString>> GuiLibraryVersions();

}  // namespace fabricqa::ui
