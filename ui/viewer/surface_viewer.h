#pragma once
// The 3D surface viewer: a height map as a lit, colour-mapped (or photo-textured) mesh with
// wrinkle and pill overlays, picking, a cross-section tool with its profile plot, screenshots,
// mesh export and cameras that can follow another viewer's.
//
// Embedding: create it (after QSurfaceFormat::setDefaultFormat(VtkOpenGLWidget::
// defaultSurfaceFormat()) ran before the QApplication), put it in a layout or dock, then
// setHeightMap(ReadHeightMap(...)), optionally setOverlays(...) and setTexture(photo).
#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include <QPointer>
#include <QWidget>

#include "core/surface/height_map.h"
#include "ui/viewer/overlays.h"
#include "ui/viewer/surface_probe.h"
#include "ui/viewer/surface_scene.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QSlider;
class QTimer;
class QToolBar;
class vtkObject;

namespace fabricqa::ui {

class ProfileChart;
class VtkOpenGLWidget;

class SurfaceViewer : public QWidget {
  Q_OBJECT

 public:
  explicit SurfaceViewer(QWidget* parent = nullptr, ViewerOptions options = {});
  ~SurfaceViewer() override;

  // Throws fabricqa::Error(kBadInput) for an empty or all-unknown map. The first map sets the
  // oblique view; later ones keep the camera (compare runs of the same specimen).
  void setHeightMap(HeightMap map);
  // As setHeightMap, from PrepareSurface's result (built on another thread).
  void setSurface(PreparedSurface surface);
  // Loads a graded specimen's folder (height map, overlays.json, result.json, the surface
  // photo; specimen_folder.h) on a worker thread with a progress bar, then shows it:
  // specimenLoaded or loadFailed follows. A newer call or the viewer's destruction cancels it.
  void openSpecimenFolder(const QString& folder);
  bool isLoading() const { return loader_.joinable() && loading_; }
  void setOverlays(const SurfaceOverlays& overlays);
  // The rectified photo covering the height map's grid; a null image removes it.
  void setTexture(const QImage& photo);
  void setTextured(bool textured);

  void setExaggeration(double factor);
  double exaggeration() const;
  void setColorRange(double min_mm, double max_mm);
  void autoColorRange();
  void setOverlayVisible(OverlayKind kind, bool visible);
  void setColorBarVisible(bool visible);
  void setAxesVisible(bool visible);
  void applyPreset(CameraPreset preset);
  void resetView();
  void setOrthographic(bool orthographic);

  // Cross-section tool: while on, a left drag on the surface draws the section line instead of
  // rotating. showCrossSection does the same from plane coordinates.
  void setCrossSectionMode(bool on);
  bool crossSectionMode() const { return cross_section_mode_; }
  const HeightProfile& showCrossSection(const cv::Point2d& start_uv_mm, const cv::Point2d& end_uv_mm);
  const HeightProfile& crossSection() const { return profile_; }

  // The surface point under a position in view() coordinates (logical pixels).
  std::optional<SurfacePoint> pickAt(const QPointF& view_pos) const;
  // Where a plane point (u, v, h) appears in view() coordinates (logical pixels).
  QPointF viewPosition(const cv::Vec3d& uvh) const;
  const std::optional<SurfacePoint>& lastHover() const { return hover_; }

  // Renders the current view at size (pixels) without changing the widget. The view must
  // be shown (it needs the widget's OpenGL context).
  QImage renderImage(const QSize& size);
  void saveScreenshot(const QString& png_path, const QSize& size);
  // Full-resolution surface as .ply / .stl / .obj (by extension).
  void exportSurface(const QString& path);

  // Camera changes here are mirrored there and back (both directions), e.g. to compare two
  // specimens side by side.
  void linkCamera(SurfaceViewer* other);
  void unlinkCamera(SurfaceViewer* other);
  // The tool bar's "Link views": every viewer of the application with it on follows the others'
  // camera (two specimens opened from the results side by side).
  void setLinkedWithOthers(bool on);
  bool linkedWithOthers() const;

  SurfaceScene& scene() { return *scene_; }
  const SurfaceScene& scene() const { return *scene_; }
  VtkOpenGLWidget* view() const { return view_; }
  ProfileChart* profileChart() const { return chart_; }
  QToolBar* toolBar() const { return tool_bar_; }

  // Schedules a render of the current scene.
  void render();
  // Level of detail by hand (the interactor does this while the camera moves).
  void beginInteraction();
  void endInteraction();

 signals:
  void surfaceHovered(double x_mm, double y_mm, double height_mm);
  void surfaceLeft();
  void profileChanged();
  void cameraChanged();
  void loadProgress(double fraction);
  void specimenLoaded(const QString& folder);
  void loadFailed(const QString& message);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void buildToolBar();
  void syncControls();
  void onCameraModified(vtkObject* caller, unsigned long event_id, void* call_data);
  void onInteractionEvent(vtkObject* caller, unsigned long event_id, void* call_data);
  void copyCameraFrom(const SurfaceViewer& source);
  // Every live viewer, for "Link views" (surface_viewer_link.cpp).
  static QList<QPointer<SurfaceViewer>>& allViewers();
  void updateHover(const QPointF& view_pos);
  void finishCrossSection();
  void askScreenshot();
  void askExport();
  void stopLoader();
  void onFrameRendered();

  std::unique_ptr<SurfaceScene> scene_;
  VtkOpenGLWidget* view_ = nullptr;
  ProfileChart* chart_ = nullptr;
  QToolBar* tool_bar_ = nullptr;
  QLabel* status_ = nullptr;
  QSlider* exaggeration_slider_ = nullptr;
  QLabel* exaggeration_label_ = nullptr;
  QComboBox* coloring_ = nullptr;
  QDoubleSpinBox* range_min_ = nullptr;
  QDoubleSpinBox* range_max_ = nullptr;
  QAction* orthographic_action_ = nullptr;
  QAction* section_action_ = nullptr;
  QAction* link_action_ = nullptr;
  QTimer* still_timer_ = nullptr;
  QTimer* reveal_timer_ = nullptr;
  QProgressBar* load_progress_ = nullptr;
  std::thread loader_;
  std::shared_ptr<std::atomic<bool>> cancel_load_;
  bool loading_ = false;

  bool cross_section_mode_ = false;
  bool section_dragging_ = false;
  cv::Point2d section_start_, section_end_;
  HeightProfile profile_;
  std::optional<SurfacePoint> hover_;
  QList<QPointer<SurfaceViewer>> linked_;
  bool syncing_camera_ = false;
  bool updating_controls_ = false;
};

}  // namespace fabricqa::ui
