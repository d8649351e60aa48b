#pragma once
// Everything the 3D viewer draws, as VTK objects on one renderer: the surface at two levels of
// detail, the colour bar, the axes, the overlays, the cross-section line. No widget code here;
// SurfaceViewer puts it on screen and routes input to it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <QImage>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "core/surface/height_map.h"
#include "ui/viewer/overlays.h"
#include "ui/viewer/surface_probe.h"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkCubeAxesActor;
class vtkLookupTable;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkProperty;
class vtkScalarBarActor;
class vtkTexture;

namespace fabricqa::ui {

struct ViewerOptions {
  // The still (full-detail) mesh: at most this many triangles. 2 x 2500 x 1700 source cells
  // would need ~500 MB of VTK and driver memory and render at a few frames per second on a
  // software rasterizer, while a viewport shows ~1000 pixels across; measurements (pick,
  // profile) always use the full-resolution map.
  std::int64_t max_still_triangles = 2'500'000;
  // The mesh shown while the camera moves. Mesa's llvmpipe shades vertices on one thread at
  // ~0.1 us per triangle: 80 k triangles (a 1.1 mm grid on the reference specimen) leave time
  // for the fragments of a 1024 x 768 view within 33 ms.
  std::int64_t max_interactive_triangles = 80'000;
  void Check() const;
};

enum class CameraPreset { kTop, kOblique, kSide };
enum class MeshFormat { kPly, kStl, kObj };

class SurfaceScene {
 public:
  explicit SurfaceScene(ViewerOptions options = {});
  ~SurfaceScene();
  SurfaceScene(const SurfaceScene&) = delete;
  SurfaceScene& operator=(const SurfaceScene&) = delete;

  vtkRenderer* renderer() const { return renderer_; }
  const ViewerOptions& options() const { return options_; }

  // Builds both meshes; the colour range becomes the 1 %..99 % height quantiles.
  void setHeightMap(HeightMap map);
  const HeightMap& heightMap() const { return map_; }
  bool hasSurface() const { return !map_.empty(); }
  const HeightRange& heightRange() const { return range_; }
  int stillStride() const { return still_stride_; }
  int interactiveStride() const { return interactive_stride_; }
  std::int64_t stillTriangles() const;

  // A photo covering exactly the height map's grid (any resolution with the same aspect).
  void setTexture(const QImage& image);
  bool hasTexture() const { return texture_ != nullptr; }
  void setTextured(bool textured);  // false: colour by height
  bool textured() const { return textured_; }

  void setColorRange(double min_mm, double max_mm);
  void autoColorRange();
  std::array<double, 2> colorRange() const { return color_range_; }
  void setColorBarVisible(bool visible);
  void setAxesVisible(bool visible);

  void setExaggeration(double factor);
  double exaggeration() const { return exaggeration_; }

  void setOverlays(const SurfaceOverlays& overlays);
  const SurfaceOverlays& overlays() const { return overlays_; }
  void setOverlayVisible(OverlayKind kind, bool visible);
  bool overlayVisible(OverlayKind kind) const;
  // -1: none. Shows that pill's outline highlighted with its height label.
  void setHoveredPill(int index);
  int hoveredPill() const { return hovered_pill_; }

  void setCrossSection(const cv::Point2d& start_uv_mm, const cv::Point2d& end_uv_mm);
  void clearCrossSection();

  // Level of detail: the coarse mesh while the camera moves.
  void setInteractive(bool interactive);
  bool interactive() const { return interactive_; }

  void applyPreset(CameraPreset preset);
  void setOrthographic(bool orthographic);
  bool orthographic() const;

  // The surface point under a display position (device pixels, origin bottom left).
  std::optional<SurfacePoint> pick(double display_x, double display_y) const;
  // Where a plane point (u, v, h) appears on the display (device pixels, origin bottom left).
  cv::Point2d toDisplay(const cv::Vec3d& uvh) const;

  // The full-resolution surface in the viewer's world frame (x, y, z) = (u, -v, h), mm.
  void exportMesh(const std::string& path, MeshFormat format) const;
  static MeshFormat FormatForPath(const std::string& path);

 private:
  void updateWorldBounds();
  void rebuildOverlays();
  void applyColoring();
  void updatePillHighlight();
  double overlayLift() const;
  vtkActor* overlayActor(OverlayKind kind) const;

  ViewerOptions options_;
  HeightMap map_;
  HeightRange range_;
  std::array<double, 2> color_range_{0.0, 1.0};
  double exaggeration_ = 1.0;
  bool interactive_ = false;
  bool textured_ = false;
  bool color_bar_visible_ = true;
  bool axes_visible_ = true;
  int still_stride_ = 1;
  int interactive_stride_ = 1;
  int hovered_pill_ = -1;
  SurfaceOverlays overlays_;
  std::array<bool, 6> overlay_visible_{true, true, true, true, true, true};

  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkLookupTable> lookup_table_;
  vtkSmartPointer<vtkProperty> surface_property_;
  vtkSmartPointer<vtkTexture> texture_;
  vtkSmartPointer<vtkPolyDataMapper> still_mapper_, interactive_mapper_;
  vtkSmartPointer<vtkActor> still_actor_, interactive_actor_;
  vtkSmartPointer<vtkScalarBarActor> color_bar_;
  vtkSmartPointer<vtkCubeAxesActor> axes_;
  vtkSmartPointer<vtkActor> ridges_, valleys_, pills_, reference_plane_, leveling_, boundary_;
  vtkSmartPointer<vtkActor> hovered_pill_outline_, cross_section_;
  vtkSmartPointer<vtkBillboardTextActor3D> pill_label_;
};

}  // namespace fabricqa::ui
