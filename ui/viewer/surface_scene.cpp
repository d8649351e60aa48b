#include "ui/viewer/surface_scene.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCubeAxesActor.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPointData.h>

#include "core/common/error.h"
#include "ui/viewer/overlay_geometry.h"
#include "ui/viewer/surface_mesh.h"

namespace fabricqa::ui {

namespace {

vtkSmartPointer<vtkActor> MakeOverlayActor(double r, double g, double b, double line_width) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(static_cast<float>(line_width));
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  actor->VisibilityOff();
  return actor;
}

void SetActorData(vtkActor* actor, vtkPolyData* data) {
  vtkMapper* mapper = actor->GetMapper();
  static_cast<vtkPolyDataMapper*>(mapper)->SetInputData(data);
}

bool HasGeometry(vtkActor* actor) {
  auto* mapper = static_cast<vtkPolyDataMapper*>(actor->GetMapper());
  vtkPolyData* data = mapper->GetInput();
  return data != nullptr && data->GetNumberOfCells() > 0;
}

}  // namespace

void ViewerOptions::Check() const {
  CheckOption(max_still_triangles >= 2, "max_still_triangles", "at least 2");
  CheckOption(max_interactive_triangles >= 2 && max_interactive_triangles <= max_still_triangles,
              "max_interactive_triangles", "at least 2 and at most max_still_triangles");
  CheckOption(max_tile_triangles >= 2, "max_tile_triangles", "at least 2");
}

SurfaceScene::SurfaceScene(ViewerOptions options)
    : options_(options),
      renderer_(vtkSmartPointer<vtkRenderer>::New()),
      lookup_table_(MakeViridisLookupTable()),
      surface_property_(vtkSmartPointer<vtkProperty>::New()) {
  options_.Check();
  renderer_->SetBackground(0.16, 0.17, 0.20);
  renderer_->SetBackground2(0.32, 0.34, 0.38);
  renderer_->GradientBackgroundOn();

  surface_property_->SetAmbient(0.12);
  surface_property_->SetDiffuse(0.88);
  surface_property_->SetSpecular(0.12);
  surface_property_->SetSpecularPower(20.0);
  surface_property_->SetInterpolationToGouraud();

  interactive_mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
  configureSurfaceMapper(interactive_mapper_);
  interactive_actor_ = vtkSmartPointer<vtkActor>::New();
  interactive_actor_->SetMapper(interactive_mapper_);
  interactive_actor_->SetProperty(surface_property_);
  interactive_actor_->VisibilityOff();
  renderer_->AddActor(interactive_actor_);


  color_bar_ = vtkSmartPointer<vtkScalarBarActor>::New();
  color_bar_->SetLookupTable(lookup_table_);
  color_bar_->SetTitle("height (mm)");
  color_bar_->SetNumberOfLabels(5);
  color_bar_->SetLabelFormat("%.2f");
  color_bar_->SetBarRatio(0.25);
  color_bar_->GetPositionCoordinate()->SetValue(0.90, 0.10);
  color_bar_->SetWidth(0.09);
  color_bar_->SetHeight(0.80);
  color_bar_->UnconstrainedFontSizeOn();
  color_bar_->GetTitleTextProperty()->SetFontSize(13);
  color_bar_->GetLabelTextProperty()->SetFontSize(12);
  color_bar_->VisibilityOff();
  renderer_->AddViewProp(color_bar_);

  axes_ = vtkSmartPointer<vtkCubeAxesActor>::New();
  axes_->SetCamera(renderer_->GetActiveCamera());
  axes_->SetXTitle("x (mm)");
  axes_->SetYTitle("y (mm)");
  axes_->SetZTitle("h (mm)");
  axes_->SetXLabelFormat("%.0f");
  axes_->SetYLabelFormat("%.0f");
  axes_->SetZLabelFormat("%.1f");
  axes_->SetFlyModeToOuterEdges();
  axes_->SetTickLocationToOutside();
  for (int axis = 0; axis < 3; ++axis) {
    axes_->GetTitleTextProperty(axis)->SetColor(0.9, 0.9, 0.9);
    axes_->GetLabelTextProperty(axis)->SetColor(0.9, 0.9, 0.9);
  }
  axes_->PickableOff();
  axes_->VisibilityOff();
  renderer_->AddViewProp(axes_);

  ridges_ = MakeOverlayActor(1.0, 0.25, 0.25, 2.5);
  valleys_ = MakeOverlayActor(0.2, 0.85, 1.0, 2.5);
  pills_ = MakeOverlayActor(1.0, 0.2, 1.0, 2.0);
  boundary_ = MakeOverlayActor(1.0, 1.0, 1.0, 2.0);
  hovered_pill_outline_ = MakeOverlayActor(1.0, 1.0, 1.0, 4.0);
  cross_section_ = MakeOverlayActor(1.0, 0.95, 0.3, 3.0);
  leveling_ = MakeOverlayActor(0.85, 0.85, 0.85, 1.0);
  leveling_->GetProperty()->SetRepresentationToWireframe();
  leveling_->GetProperty()->SetOpacity(0.6);
  reference_plane_ = MakeOverlayActor(1.0, 0.6, 0.2, 1.0);
  reference_plane_->GetProperty()->SetOpacity(0.35);
  reference_plane_->GetProperty()->LightingOn();
  for (vtkActor* actor : {ridges_.Get(), valleys_.Get(), pills_.Get(), boundary_.Get(),
                          hovered_pill_outline_.Get(), cross_section_.Get(), leveling_.Get(),
                          reference_plane_.Get()}) {
    renderer_->AddActor(actor);
  }
  pill_label_ = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  pill_label_->GetTextProperty()->SetFontSize(16);
  pill_label_->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  pill_label_->GetTextProperty()->SetBackgroundColor(0.1, 0.1, 0.1);
  pill_label_->GetTextProperty()->SetBackgroundOpacity(0.7);
  pill_label_->GetTextProperty()->SetJustificationToCentered();
  pill_label_->PickableOff();
  pill_label_->VisibilityOff();
  renderer_->AddViewProp(pill_label_);
}

SurfaceScene::~SurfaceScene() = default;

void SurfaceScene::configureSurfaceMapper(vtkPolyDataMapper* mapper) const {
  mapper->SetLookupTable(lookup_table_);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToMapScalars();
  // Per-vertex colours: texture interpolation wraps values above the range (pill tops) to
  // the bottom colour on VTK 9.1.
  mapper->InterpolateScalarsBeforeMappingOff();
  mapper->UseLookupTableScalarRangeOn();
  mapper->SetScalarVisibility(!textured_);
}

std::int64_t SurfaceScene::stillTriangles() const {
  std::int64_t triangles = 0;
  for (const auto& mapper : still_mappers_) {
    vtkPolyData* mesh = mapper->GetInput();
    triangles += mesh != nullptr ? mesh->GetNumberOfPolys() : 0;
  }
  return triangles;
}

std::vector<vtkActor*> SurfaceScene::allSurfaceActors() const {
  std::vector<vtkActor*> actors{interactive_actor_.Get()};
  for (const auto& actor : still_actors_) actors.push_back(actor.Get());
  for (const auto& actor : band_actors_) actors.push_back(actor.Get());
  return actors;
}

int SurfaceScene::pendingStillTiles() const {
  return static_cast<int>(still_actors_.size()) - revealed_tiles_;
}

bool SurfaceScene::revealNextStillTile() {
  if (revealed_tiles_ >= static_cast<int>(still_actors_.size())) {
    return false;
  }
  ++revealed_tiles_;
  updateSurfaceVisibility();
  return true;
}

void SurfaceScene::revealAllStillTiles() {
  revealed_tiles_ = static_cast<int>(still_actors_.size());
  updateSurfaceVisibility();
}

void SurfaceScene::updateSurfaceVisibility() {
  const bool has = hasSurface();
  interactive_actor_->SetVisibility(has && interactive_);
  for (int tile = 0; tile < static_cast<int>(still_actors_.size()); ++tile) {
    const bool revealed = tile < revealed_tiles_;
    still_actors_[static_cast<size_t>(tile)]->SetVisibility(has && !interactive_ && revealed);
    if (tile < static_cast<int>(band_actors_.size())) {
      band_actors_[static_cast<size_t>(tile)]->SetVisibility(has && !interactive_ && !revealed);
    }
  }
  // The axes' labels are laid out and drawn again every frame (~3 ms of CPU of a 1024 x 768
  // llvmpipe frame), and their first frame costs more: shown at rest with the whole still
  // mesh only.
  axes_->SetVisibility(has && axes_visible_ && !interactive_ && pendingStillTiles() == 0);
}

PreparedSurface PrepareSurface(HeightMap map, const ViewerOptions& options) {
  options.Check();
  if (map.empty() || map.height_mm.type() != CV_32FC1) {
    ThrowBadInput("3D viewer: the height map is empty or not CV_32FC1 (height.pfm)");
  }
  PreparedSurface prepared;
  prepared.range = ComputeHeightRange(map);
  if (!prepared.range.valid) {
    ThrowBadInput("3D viewer: the height map has no known heights; reconstruct the surface again");
  }
  prepared.colour_range = ComputeHeightQuantiles(map, 0.01, 0.99);
  prepared.still_stride = StrideForTriangleBudget(map, options.max_still_triangles);
  prepared.interactive_stride =
      std::max(prepared.still_stride, StrideForTriangleBudget(map, options.max_interactive_triangles));
  std::vector<cv::Vec2i> tile_rows;
  prepared.still_tiles =
      BuildSurfaceMeshTiles(map, prepared.still_stride, true, options.max_tile_triangles, &tile_rows);
  if (prepared.interactive_stride == prepared.still_stride) {
    prepared.interactive = prepared.still_tiles.size() == 1 ? prepared.still_tiles.front()
                                                            : BuildSurfaceMesh(map, prepared.interactive_stride, true);
  } else {
    prepared.interactive = BuildSurfaceMesh(map, prepared.interactive_stride, true);
    for (const cv::Vec2i& rows : tile_rows) {
      prepared.coarse_bands.push_back(BuildSurfaceMeshRows(map, prepared.interactive_stride, true, rows));
    }
  }
  prepared.map = std::move(map);
  return prepared;
}

void SurfaceScene::setHeightMap(HeightMap map) { setSurface(PrepareSurface(std::move(map), options_)); }

void SurfaceScene::setSurface(PreparedSurface prepared) {
  if (prepared.map.empty() || prepared.still_tiles.empty() || !prepared.interactive) {
    ThrowUsage("3D viewer: setSurface needs the result of PrepareSurface");
  }
  const bool first = map_.empty();
  map_ = std::move(prepared.map);
  range_ = prepared.range;
  still_stride_ = prepared.still_stride;
  interactive_stride_ = prepared.interactive_stride;
  for (const auto& actor : still_actors_) renderer_->RemoveActor(actor);
  for (const auto& actor : band_actors_) renderer_->RemoveActor(actor);
  still_mappers_.clear();
  still_actors_.clear();
  band_actors_.clear();
  auto add_surface_actor = [this](vtkPolyData* mesh, std::vector<vtkSmartPointer<vtkActor>>& actors) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    configureSurfaceMapper(mapper);
    mapper->SetInputData(mesh);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetProperty(surface_property_);
    actor->VisibilityOff();
    renderer_->AddActor(actor);
    actors.push_back(actor);
  };
  for (const vtkSmartPointer<vtkPolyData>& tile : prepared.still_tiles) {
    add_surface_actor(tile, still_actors_);
    still_mappers_.push_back(static_cast<vtkPolyDataMapper*>(still_actors_.back()->GetMapper()));
  }
  for (const vtkSmartPointer<vtkPolyData>& band : prepared.coarse_bands) {
    add_surface_actor(band, band_actors_);
  }
  // Without coarse bands to stand in, the still tiles go on screen together.
  revealed_tiles_ = band_actors_.size() == still_actors_.size() ? 0 : static_cast<int>(still_actors_.size());
  interactive_mapper_->SetInputData(prepared.interactive);
  hovered_pill_ = -1;
  if (prepared.colour_range.valid) {
    setColorRange(prepared.colour_range.min_mm, prepared.colour_range.max_mm);
  }
  setInteractive(interactive_);
  updateWorldBounds();
  rebuildOverlays();
  applyColoring();
  if (first) {
    applyPreset(CameraPreset::kOblique);
  }
}

vtkBillboardTextActor3D* SurfaceScene::pillLabel() const { return pill_label_; }

std::vector<vtkActor*> SurfaceScene::surfaceActors() const {
  std::vector<vtkActor*> actors;
  for (vtkActor* actor : allSurfaceActors()) {
    if (actor->GetVisibility()) actors.push_back(actor);
  }
  return actors;
}

std::int64_t SurfaceScene::interactiveTriangles() const {
  vtkPolyData* mesh = interactive_mapper_->GetInput();
  return mesh != nullptr ? mesh->GetNumberOfPolys() : 0;
}

void SurfaceScene::setTexture(const QImage& image) {
  if (image.isNull()) {
    texture_ = nullptr;
    setTextured(false);
    return;
  }
  // GL_MAX_TEXTURE_SIZE is 16384 on llvmpipe, 8192 on older drivers; 4096 keeps ~0.06 mm per
  // texel on a 254 mm specimen and bounds memory.
  QImage rgb = image.convertToFormat(QImage::Format_RGB888);
  if (rgb.width() > 4096 || rgb.height() > 4096) {
    rgb = rgb.scaled(4096, 4096, Qt::KeepAspectRatio, Qt::SmoothTransformation);
  }
  auto pixels = vtkSmartPointer<vtkImageData>::New();
  pixels->SetDimensions(rgb.width(), rgb.height(), 1);
  pixels->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(pixels->GetScalarPointer());
  // Image row r goes to texture row r: the mesh's t coordinate grows with the map row.
  for (int r = 0; r < rgb.height(); ++r) {
    std::copy_n(rgb.constScanLine(r), 3 * rgb.width(), out + size_t{3} * rgb.width() * r);
  }
  texture_ = vtkSmartPointer<vtkTexture>::New();
  texture_->SetInputData(pixels);
  texture_->InterpolateOn();
  texture_->MipmapOn();
  texture_->SetColorModeToDirectScalars();
  setTextured(true);
}

void SurfaceScene::setTextured(bool textured) {
  textured_ = textured && texture_ != nullptr;
  applyColoring();
}

void SurfaceScene::applyColoring() {
  lookup_table_->SetRange(color_range_[0], color_range_[1]);
  for (vtkActor* actor : allSurfaceActors()) {
    actor->SetTexture(textured_ ? texture_.Get() : nullptr);
    actor->GetMapper()->SetScalarVisibility(!textured_);
  }
  surface_property_->SetColor(1.0, 1.0, 1.0);
  color_bar_->SetVisibility(hasSurface() && color_bar_visible_ && !textured_);
  updateSurfaceVisibility();
}

void SurfaceScene::setColorRange(double min_mm, double max_mm) {
  if (!(max_mm > min_mm)) {
    max_mm = min_mm + 1e-3;
  }
  color_range_ = {min_mm, max_mm};
  applyColoring();
}

void SurfaceScene::autoColorRange() {
  const HeightRange q = ComputeHeightQuantiles(map_, 0.01, 0.99);
  if (q.valid) {
    setColorRange(q.min_mm, q.max_mm);
  }
}

void SurfaceScene::setColorBarVisible(bool visible) {
  color_bar_visible_ = visible;
  applyColoring();
}

void SurfaceScene::setAxesVisible(bool visible) {
  axes_visible_ = visible;
  applyColoring();
}

void SurfaceScene::setExaggeration(double factor) {
  exaggeration_ = std::clamp(factor, 0.01, 1000.0);
  updateWorldBounds();
  updatePillHighlight();
}

void SurfaceScene::updateWorldBounds() {
  std::vector<vtkActor*> all = allSurfaceActors();
  for (vtkActor* actor : {ridges_.Get(), valleys_.Get(), pills_.Get(), boundary_.Get(),
                          hovered_pill_outline_.Get(), cross_section_.Get(), leveling_.Get(),
                          reference_plane_.Get()}) {
    all.push_back(actor);
  }
  for (vtkActor* actor : all) {
    actor->SetScale(1.0, 1.0, exaggeration_);
  }
  if (!hasSurface()) {
    return;
  }
  const double u0 = map_.origin_mm.x, u1 = map_.PlanePoint(map_.cols() - 1, 0).x;
  const double v0 = map_.origin_mm.y, v1 = map_.PlanePoint(0, map_.rows() - 1).y;
  double z0 = range_.min_mm * exaggeration_, z1 = range_.max_mm * exaggeration_;
  if (z1 - z0 < 1e-6) {
    z1 = z0 + 1e-3;
  }
  axes_->SetBounds(u0, u1, -v1, -v0, z0, z1);
  axes_->SetXAxisRange(u0, u1);
  // World y = -v: label the axis with v, which runs down the photo.
  axes_->SetYAxisRange(v1, v0);
  axes_->SetZAxisRange(range_.min_mm, std::max(range_.max_mm, range_.min_mm + 1e-3));
  axes_->SetYTitle("y (mm)");
}

void SurfaceScene::setInteractive(bool interactive) {
  interactive_ = interactive;
  updateSurfaceVisibility();
}

double SurfaceScene::overlayLift() const {
  // Enough to clear the surface's facets at the still stride, small against the relief.
  const double relief = std::max(range_.max_mm - range_.min_mm, 0.05);
  return 0.01 * relief + 0.002 * still_stride_ * map_.spacing_mm * 10.0;
}

vtkActor* SurfaceScene::overlayActor(OverlayKind kind) const {
  switch (kind) {
    case OverlayKind::kRidges: return ridges_;
    case OverlayKind::kValleys: return valleys_;
    case OverlayKind::kPills: return pills_;
    case OverlayKind::kReferencePlane: return reference_plane_;
    case OverlayKind::kLeveling: return leveling_;
    case OverlayKind::kBoundary: return boundary_;
  }
  return nullptr;
}

void SurfaceScene::setOverlays(const SurfaceOverlays& overlays) {
  overlays_ = overlays;
  hovered_pill_ = -1;
  rebuildOverlays();
}

void SurfaceScene::rebuildOverlays() {
  if (!hasSurface()) {
    return;
  }
  const double lift = overlayLift();
  std::vector<PixelPolyline> ridges, valleys, pills, boundary;
  for (const WrinkleLine& line : overlays_.wrinkle_lines) {
    (line.type == WrinkleLineType::kRidge ? ridges : valleys).push_back({line.points_px, false});
  }
  for (const PillOverlay& pill : overlays_.pills) {
    pills.push_back({pill.outline_px, true});
  }
  if (!overlays_.boundary_px.empty()) {
    boundary.push_back({overlays_.boundary_px, true});
  }
  SetActorData(ridges_, BuildDrapedLines(map_, ridges, lift));
  SetActorData(valleys_, BuildDrapedLines(map_, valleys, lift));
  SetActorData(pills_, BuildDrapedLines(map_, pills, lift));
  SetActorData(boundary_, BuildDrapedLines(map_, boundary, lift));
  if (!overlays_.leveling.empty()) {
    SetActorData(leveling_, BuildLevelingMesh(map_, overlays_.leveling, 0.0));
  } else {
    SetActorData(leveling_, vtkSmartPointer<vtkPolyData>::New());
  }
  if (overlays_.reference_plane) {
    const ReferencePlane& plane = *overlays_.reference_plane;
    SetActorData(reference_plane_,
                 plane.above_leveling && !overlays_.leveling.empty()
                     ? BuildLevelingMesh(map_, overlays_.leveling, plane.height_mm)
                     : BuildFlatPlane(map_, plane.height_mm));
  } else {
    SetActorData(reference_plane_, vtkSmartPointer<vtkPolyData>::New());
  }
  for (OverlayKind kind : {OverlayKind::kRidges, OverlayKind::kValleys, OverlayKind::kPills,
                           OverlayKind::kReferencePlane, OverlayKind::kLeveling,
                           OverlayKind::kBoundary}) {
    vtkActor* actor = overlayActor(kind);
    actor->SetVisibility(overlay_visible_[static_cast<size_t>(kind)] && HasGeometry(actor));
  }
  updatePillHighlight();
}

void SurfaceScene::setOverlayVisible(OverlayKind kind, bool visible) {
  overlay_visible_[static_cast<size_t>(kind)] = visible;
  vtkActor* actor = overlayActor(kind);
  actor->SetVisibility(visible && HasGeometry(actor));
  if (kind == OverlayKind::kPills) {
    updatePillHighlight();
  }
}

bool SurfaceScene::overlayVisible(OverlayKind kind) const {
  return overlay_visible_[static_cast<size_t>(kind)];
}

void SurfaceScene::setHoveredPill(int index) {
  hovered_pill_ = (index >= 0 && index < static_cast<int>(overlays_.pills.size())) ? index : -1;
  updatePillHighlight();
}

void SurfaceScene::updatePillHighlight() {
  const bool show = hovered_pill_ >= 0 && hasSurface() && overlayVisible(OverlayKind::kPills);
  hovered_pill_outline_->SetVisibility(show);
  pill_label_->SetVisibility(show);
  if (!show) {
    return;
  }
  const PillOverlay& pill = overlays_.pills[static_cast<size_t>(hovered_pill_)];
  const double lift = overlayLift();
  SetActorData(hovered_pill_outline_, BuildDrapedLines(map_, {{pill.outline_px, true}}, 2 * lift));
  double h = SampleHeight(map_, pill.centre_px.x, pill.centre_px.y);
  if (!std::isfinite(h)) {
    h = range_.max_mm;
  }
  const double above = 0.15 * std::max(range_.max_mm - range_.min_mm, 0.1);
  pill_label_->SetPosition(WorldX(map_, pill.centre_px.x), WorldY(map_, pill.centre_px.y),
                           (h + above) * exaggeration_);
  char text[64];
  std::snprintf(text, sizeof text, "pill %d: %.2f mm", pill.id, pill.height_mm);
  pill_label_->SetInput(text);
}

void SurfaceScene::setCrossSection(const cv::Point2d& start_uv_mm, const cv::Point2d& end_uv_mm) {
  if (!hasSurface()) {
    return;
  }
  auto to_pixel = [this](const cv::Point2d& uv) {
    return cv::Point2f(static_cast<float>((uv.x - map_.origin_mm.x) / map_.spacing_mm),
                       static_cast<float>((uv.y - map_.origin_mm.y) / map_.spacing_mm));
  };
  SetActorData(cross_section_, BuildDrapedLines(map_, {{{to_pixel(start_uv_mm), to_pixel(end_uv_mm)}, false}},
                                                2 * overlayLift()));
  cross_section_->VisibilityOn();
}

void SurfaceScene::clearCrossSection() { cross_section_->VisibilityOff(); }

}  // namespace fabricqa::ui
