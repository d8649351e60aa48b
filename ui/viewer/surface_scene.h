#pragma once
// Everything the 3D viewer draws, as VTK objects on one renderer: the surface at two levels of
// detail, the colour bar, the axes, the overlays, the cross-section line. No widget code here;
// SurfaceViewer puts it on screen and routes input to it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <QImage>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "core/surface/height_map.h"
#include "ui/viewer/overlays.h"
#include "ui/viewer/surface_probe.h"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkCubeAxesActor;
class vtkLookupTable;
class vtkPolyDataMapper;
class vtkProperty;
class vtkScalarBarActor;
class vtkTexture;

namespace fabricqa::ui {

struct ViewerOptions {
  // The still (full-detail) mesh: at most this many triangles. A 1024 px view of a 254 mm
  // specimen shows ~0.25 mm per pixel; 1.2 M triangles give the reference specimen (2500 x 1700
  // samples at 0.1 mm) a 0.3 mm grid, whose upload into llvmpipe keeps the full-detail frame
  // within 2 s of CPU after opening (2 M triangles at 0.2 mm took 2.1-2.8 s, bench/viewer).
  // Measurements (pick, profile) and export always use the full-resolution map.
  std::int64_t max_still_triangles = 1'200'000;
  // The mesh shown while the camera moves. On Mesa's llvmpipe a 1024 x 768 frame costs ~8 ms
  // of CPU plus ~0.3 us per triangle (bench/viewer): 40 k triangles (a 1.5 mm grid on the
  // reference specimen) keep a frame near 20 ms of CPU, under the 33 ms of 30 fps.
  std::int64_t max_interactive_triangles = 40'000;
  // The still mesh goes on screen in bands of at most this many triangles, one per event-loop
  // turn, each replacing its coarse band: its first frame with 0.9 M triangles froze the
  // window for ~0.6 s of GUI-thread CPU (upload and llvmpipe's first draw); ~120 k keep each
  // turn near 1/8 of that.
  std::int64_t max_tile_triangles = 120'000;
  void Check() const;
};

// Everything a height map needs before it can be shown, computed without touching a renderer
// or an OpenGL context, so a loader thread can build the meshes (millions of triangles) while
// the GUI keeps running. Hand it to SurfaceScene::setSurface on the GUI thread.
struct PreparedSurface {
  HeightMap map;
  HeightRange range;
  HeightRange colour_range;  // 1 %..99 % height quantiles
  int still_stride = 1;
  int interactive_stride = 1;
  std::vector<vtkSmartPointer<vtkPolyData>> still_tiles;  // BuildSurfaceMeshTiles
  vtkSmartPointer<vtkPolyData> interactive;
  // The coarse mesh cut at the still tiles' rows (BuildSurfaceMeshRows), one per tile; empty
  // when both levels of detail are the same mesh.
  std::vector<vtkSmartPointer<vtkPolyData>> coarse_bands;
};
// Throws fabricqa::Error(kBadInput) for an empty, non-float or all-unknown map.
PreparedSurface PrepareSurface(HeightMap map, const ViewerOptions& options);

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

  // Builds both meshes; the colour range becomes the 1 %..99 % height quantiles. With two
  // levels of detail the still tiles start hidden behind their coarse bands.
  void setHeightMap(HeightMap map);
  void setSurface(PreparedSurface prepared);
  const HeightMap& heightMap() const { return map_; }
  bool hasSurface() const { return !map_.empty(); }
  const HeightRange& heightRange() const { return range_; }
  int stillStride() const { return still_stride_; }
  int interactiveStride() const { return interactive_stride_; }
  std::int64_t stillTriangles() const;
  std::int64_t interactiveTriangles() const;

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
  // The actor drawing an overlay (hidden while it has no geometry or is switched off), and the
  // hovered pill's label; for tests and embedding code that styles them.
  vtkActor* overlayActor(OverlayKind kind) const;
  vtkBillboardTextActor3D* pillLabel() const;
  // The surface actors shown now: the moving mesh, or the still tiles and coarse bands.
  std::vector<vtkActor*> surfaceActors() const;
  int stillTileCount() const { return static_cast<int>(still_actors_.size()); }

  // Loading without a freeze: drawing a still tile for the first time costs llvmpipe ~60 ms
  // of GUI-thread CPU (buffer upload and first draw), so the tiles go on screen one per
  // event-loop turn (SurfaceViewer), each replacing the coarse band cut at the same rows.
  // At rest, tiles not yet revealed show as their coarse band.
  int pendingStillTiles() const;
  // Shows the next still tile in place of its coarse band (false: all are on screen).
  bool revealNextStillTile();
  void revealAllStillTiles();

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
  void configureSurfaceMapper(vtkPolyDataMapper* mapper) const;
  void updateSurfaceVisibility();
  std::vector<vtkActor*> allSurfaceActors() const;
  void rebuildOverlays();
  void applyColoring();
  void updatePillHighlight();
  double overlayLift() const;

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
  vtkSmartPointer<vtkPolyDataMapper> interactive_mapper_;
  vtkSmartPointer<vtkActor> interactive_actor_;
  std::vector<vtkSmartPointer<vtkPolyDataMapper>> still_mappers_;
  std::vector<vtkSmartPointer<vtkActor>> still_actors_, band_actors_;
  int revealed_tiles_ = 0;  // still_actors_[0, revealed_tiles_) replace their bands
  vtkSmartPointer<vtkScalarBarActor> color_bar_;
  vtkSmartPointer<vtkCubeAxesActor> axes_;
  vtkSmartPointer<vtkActor> ridges_, valleys_, pills_, reference_plane_, leveling_, boundary_;
  vtkSmartPointer<vtkActor> hovered_pill_outline_, cross_section_;
  vtkSmartPointer<vtkBillboardTextActor3D> pill_label_;
};

}  // namespace fabricqa::ui
