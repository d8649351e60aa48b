// SurfaceScene's mesh export (PLY with the on-screen colours, STL, OBJ), published atomically.
#include <algorithm>
#include <cctype>

#include <QTemporaryDir>
#include <vtkLookupTable.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "ui/viewer/surface_mesh.h"
#include "ui/viewer/surface_scene.h"

namespace fabricqa::ui {

MeshFormat SurfaceScene::FormatForPath(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  auto ends_with = [&lower](const char* suffix) {
    const std::string s(suffix);
    return lower.size() >= s.size() && lower.compare(lower.size() - s.size(), s.size(), s) == 0;
  };
  if (ends_with(".ply")) return MeshFormat::kPly;
  if (ends_with(".stl")) return MeshFormat::kStl;
  if (ends_with(".obj")) return MeshFormat::kObj;
  ThrowUsage("3D viewer export: '" + path + "' must end in .ply, .stl or .obj");
}

void SurfaceScene::exportMesh(const std::string& path, MeshFormat format) const {
  if (!hasSurface()) {
    ThrowUsage("3D viewer export: no surface is loaded");
  }
  vtkSmartPointer<vtkPolyData> mesh = BuildSurfaceMesh(map_, 1, format == MeshFormat::kObj);
  // VTK's writers write files: write into a private directory, then publish the bytes
  // atomically under the requested name.
  QTemporaryDir scratch;
  if (!scratch.isValid()) {
    ThrowBadInput("3D viewer export: no temporary directory for '" + path + "' (" +
                  scratch.errorString().toStdString() + ")");
  }
  // With the extension: VTK's PLY writer appends ".ply" to names without one.
  const char* extension = format == MeshFormat::kPly ? "mesh.ply" : format == MeshFormat::kStl ? "mesh.stl" : "mesh.obj";
  const std::string temporary = scratch.filePath(extension).toStdString();
  int ok = 0;
  if (format == MeshFormat::kPly) {
    auto writer = vtkSmartPointer<vtkPLYWriter>::New();
    writer->SetInputData(mesh);
    writer->SetFileTypeToBinary();
    // Vertex colours as on screen (height colour map and range).
    writer->SetArrayName("height_mm");
    writer->SetLookupTable(lookup_table_);
    writer->SetColorModeToDefault();
    writer->SetFileName(temporary.c_str());
    ok = writer->Write();
  } else if (format == MeshFormat::kStl) {
    auto writer = vtkSmartPointer<vtkSTLWriter>::New();
    writer->SetInputData(mesh);
    writer->SetFileTypeToBinary();
    writer->SetFileName(temporary.c_str());
    ok = writer->Write();
  } else {
    auto writer = vtkSmartPointer<vtkOBJWriter>::New();
    writer->SetInputData(mesh);
    writer->SetFileName(temporary.c_str());
    ok = writer->Write();
  }
  if (ok != 1) {
    ThrowBadInput("3D viewer export: VTK could not write the mesh for '" + path +
                  "' (temporary disk space?)");
  }
  WriteFileAtomically(path, ReadFileBytes(temporary));
}

}  // namespace fabricqa::ui
