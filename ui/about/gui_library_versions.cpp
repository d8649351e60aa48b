#include "ui/about/gui_library_versions.h"

#include <QtGlobal>

#include <vtkVersion.h>

#include "core/common/library_versions.h"

namespace fabricqa::ui {

std::vector<std::pair<QString, QString>> GuiLibraryVersions() {
  std::vector<std::pair<QString, QString>> out;
  const auto core = CoreLibraryVersions();
  // FabricQA itself first, then the GUI's libraries, then the engine's.
  auto it = core.begin();
  if (it != core.end() && it->first == "FabricQA") {
    out.emplace_back(QString::fromStdString(it->first), QString::fromStdString(it->second));
    ++it;
  }
  out.emplace_back(QStringLiteral("Qt"), QString::fromLatin1(qVersion()));
  out.emplace_back(QStringLiteral("VTK"), QString::fromLatin1(vtkVersion::GetVTKVersion()));
  for (; it != core.end(); ++it) {
    out.emplace_back(QString::fromStdString(it->first), QString::fromStdString(it->second));
  }
  return out;
}

}  // namespace fabricqa::ui
