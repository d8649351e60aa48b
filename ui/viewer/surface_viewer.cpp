#include "ui/viewer/surface_viewer.h"

#include <cmath>

#include <QAction>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QMouseEvent>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSplitter>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyle.h>
#include <vtkRenderer.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "ui/viewer/overlay_geometry.h"
#include "ui/viewer/profile_chart.h"
#include "ui/viewer/specimen_folder.h"
#include "ui/viewer/vtk_opengl_widget.h"

namespace fabricqa::ui {

namespace {

// Thrown through LoadSpecimenFolder by its progress callback when a load is abandoned.
struct LoadCancelled {};

}  // namespace

SurfaceViewer::SurfaceViewer(QWidget* parent, ViewerOptions options)
    : QWidget(parent), scene_(std::make_unique<SurfaceScene>(options)) {
  allViewers().removeAll(QPointer<SurfaceViewer>(nullptr));
  allViewers().append(this);
  view_ = new VtkOpenGLWidget(this);
  view_->renderWindow()->AddRenderer(scene_->renderer());
  view_->installEventFilter(this);
  chart_ = new ProfileChart(this);
  chart_->hide();
  status_ = new QLabel(this);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  still_timer_ = new QTimer(this);
  still_timer_->setSingleShot(true);
  // Wheel zooms end an interaction per notch: wait a moment before the full mesh returns.
  still_timer_->setInterval(200);
  connect(still_timer_, &QTimer::timeout, this, [this] {
    scene_->setInteractive(false);
    view_->scheduleRender();
    for (const QPointer<SurfaceViewer>& other : linked_) {
      if (other && other->scene_->interactive()) {
        other->scene_->setInteractive(false);
        other->render();
      }
    }
  });

  // One still tile per event-loop turn: input and other widgets get their turn in between.
  reveal_timer_ = new QTimer(this);
  reveal_timer_->setSingleShot(true);
  reveal_timer_->setInterval(0);
  connect(reveal_timer_, &QTimer::timeout, this, [this] {
    // While the camera moves the coarse mesh is on screen: the next tile waits for rest.
    if (!scene_->interactive() && scene_->revealNextStillTile()) {
      view_->scheduleRender();
    }
  });
  connect(view_, &VtkOpenGLWidget::frameRendered, this, [this] { onFrameRendered(); });

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(view_);
  splitter->addWidget(chart_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  buildToolBar();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(tool_bar_);
  layout->addWidget(splitter, 1);
  load_progress_ = new QProgressBar(this);
  load_progress_->setRange(0, 100);
  load_progress_->setTextVisible(true);
  load_progress_->hide();
  auto* status_row = new QHBoxLayout;
  status_row->addWidget(status_, 1);
  status_row->addWidget(load_progress_);
  layout->addLayout(status_row);

  vtkInteractorStyle* style =
      vtkInteractorStyle::SafeDownCast(view_->interactor()->GetInteractorStyle());
  style->AddObserver(vtkCommand::StartInteractionEvent, this, &SurfaceViewer::onInteractionEvent);
  style->AddObserver(vtkCommand::EndInteractionEvent, this, &SurfaceViewer::onInteractionEvent);
  scene_->renderer()->GetActiveCamera()->AddObserver(vtkCommand::ModifiedEvent, this,
                                                     &SurfaceViewer::onCameraModified);
  syncControls();
}

SurfaceViewer::~SurfaceViewer() {
  stopLoader();
  for (const QPointer<SurfaceViewer>& other : linked_) {
    if (other) {
      other->linked_.removeAll(QPointer<SurfaceViewer>(this));
    }
  }
  scene_->renderer()->GetActiveCamera()->RemoveObservers(vtkCommand::ModifiedEvent);
}

void SurfaceViewer::render() {
  scene_->renderer()->ResetCameraClippingRange();
  view_->scheduleRender();
}

void SurfaceViewer::setHeightMap(HeightMap map) { setSurface(PrepareSurface(std::move(map), scene_->options())); }

void SurfaceViewer::stopLoader() {
  if (cancel_load_) {
    cancel_load_->store(true);
  }
  if (loader_.joinable()) {
    loader_.join();
  }
  loading_ = false;
}

void SurfaceViewer::openSpecimenFolder(const QString& folder) {
  stopLoader();
  cancel_load_ = std::make_shared<std::atomic<bool>>(false);
  loading_ = true;
  load_progress_->setValue(0);
  load_progress_->setFormat(tr("Loading %p%"));
  load_progress_->show();
  status_->setText(tr("Loading %1 ...").arg(folder));
  // The worker posts to this object only: the destructor joins it first (stopLoader), so the
  // pointer outlives every post, and posted calls still queued then die with the object.
  loader_ = std::thread([this, folder, cancel = cancel_load_, options = scene_->options()] {
    const auto progress = [this, cancel](double fraction, const std::string&) {
      if (cancel->load()) throw LoadCancelled{};
      QMetaObject::invokeMethod(this, [this, fraction] {
        load_progress_->setValue(static_cast<int>(std::lround(100.0 * fraction)));
        emit loadProgress(fraction);
      }, Qt::QueuedConnection);
    };
    try {
      auto loaded = std::make_shared<LoadedSpecimen>(LoadSpecimenFolder(folder.toStdString(), options, progress));
      if (cancel->load()) return;
      QMetaObject::invokeMethod(this, [this, folder, loaded, cancel] {
        if (cancel->load()) return;
        loading_ = false;
        load_progress_->hide();
        try {
          setSurface(std::move(loaded->surface));
          setOverlays(loaded->overlays);
          if (!loaded->texture.isNull()) {
            setTexture(loaded->texture);
          }
        } catch (const std::exception& e) {
          status_->setText(QString::fromUtf8(e.what()));
          emit loadFailed(QString::fromUtf8(e.what()));
          return;
        }
        if (!loaded->missing.empty()) {
          QStringList missing;
          for (const std::string& m : loaded->missing) missing << QString::fromStdString(m);
          status_->setText(status_->text() + QStringLiteral("  ") + tr("(not in the folder: %1)").arg(missing.join(QStringLiteral(", "))));
        }
        emit specimenLoaded(folder);
      }, Qt::QueuedConnection);
    } catch (const LoadCancelled&) {
    } catch (const std::exception& e) {
      const QString message = QString::fromUtf8(e.what());
      QMetaObject::invokeMethod(this, [this, message, cancel] {
        if (cancel->load()) return;
        loading_ = false;
        load_progress_->hide();
        status_->setText(message);
        emit loadFailed(message);
      }, Qt::QueuedConnection);
    }
  });
}

void SurfaceViewer::setSurface(PreparedSurface surface) {
  scene_->setSurface(std::move(surface));
  profile_ = {};
  chart_->clearProfile();
  scene_->clearCrossSection();
  if (scene_->exaggeration() == 1.0) {
    // Fabric relief is a few mm over 250 mm: start where it is visible (about 1/10 of the width).
    const double width = scene_->heightMap().cols() * scene_->heightMap().spacing_mm;
    const double relief = std::max(scene_->heightRange().max_mm - scene_->heightRange().min_mm, 1e-3);
    scene_->setExaggeration(std::clamp(0.08 * width / relief, 1.0, 100.0));
    scene_->applyPreset(CameraPreset::kOblique);
  }
  status_->setText(tr("%1 x %2 samples at %3 mm; shown every %4 (still), %5 (moving)")
                       .arg(scene_->heightMap().cols())
                       .arg(scene_->heightMap().rows())
                       .arg(scene_->heightMap().spacing_mm, 0, 'f', 3)
                       .arg(scene_->stillStride())
                       .arg(scene_->interactiveStride()));
  // Level of detail on loading too: the coarse mesh (in bands) reaches the screen at once;
  // the still one, whose first frame costs llvmpipe ~0.6 s of GUI-thread CPU for the
  // reference size, replaces it tile by tile, one per frame (onFrameRendered).
  syncControls();
  render();
}

void SurfaceViewer::setOverlays(const SurfaceOverlays& overlays) {
  scene_->setOverlays(overlays);
  render();
}

void SurfaceViewer::setTexture(const QImage& photo) {
  scene_->setTexture(photo);
  syncControls();
  render();
}

void SurfaceViewer::setTextured(bool textured) {
  scene_->setTextured(textured);
  syncControls();
  render();
}

void SurfaceViewer::setExaggeration(double factor) {
  scene_->setExaggeration(factor);
  if (!profile_.empty()) {
    scene_->setCrossSection(profile_.start_uv_mm, profile_.end_uv_mm);
  }
  syncControls();
  render();
}

double SurfaceViewer::exaggeration() const { return scene_->exaggeration(); }

void SurfaceViewer::setColorRange(double min_mm, double max_mm) {
  scene_->setColorRange(min_mm, max_mm);
  syncControls();
  render();
}

void SurfaceViewer::autoColorRange() {
  scene_->autoColorRange();
  syncControls();
  render();
}

void SurfaceViewer::setOverlayVisible(OverlayKind kind, bool visible) {
  scene_->setOverlayVisible(kind, visible);
  render();
}

void SurfaceViewer::setColorBarVisible(bool visible) {
  scene_->setColorBarVisible(visible);
  render();
}

void SurfaceViewer::setAxesVisible(bool visible) {
  scene_->setAxesVisible(visible);
  render();
}

void SurfaceViewer::applyPreset(CameraPreset preset) {
  scene_->applyPreset(preset);
  render();
}

void SurfaceViewer::resetView() {
  scene_->setOrthographic(false);
  scene_->applyPreset(CameraPreset::kOblique);
  syncControls();
  render();
}

void SurfaceViewer::setOrthographic(bool orthographic) {
  scene_->setOrthographic(orthographic);
  syncControls();
  render();
}

void SurfaceViewer::onFrameRendered() {
  // Runs inside paintGL, where a render request would be dropped: the next tile waits for
  // the next event-loop turn.
  if (scene_->pendingStillTiles() > 0 && !scene_->interactive()) {
    reveal_timer_->start();
  }
}

void SurfaceViewer::beginInteraction() {
  still_timer_->stop();
  if (!scene_->interactive()) {
    scene_->setInteractive(true);
  }
  for (const QPointer<SurfaceViewer>& other : linked_) {
    if (other) {
      other->still_timer_->stop();
      other->scene_->setInteractive(true);
    }
  }
}

void SurfaceViewer::endInteraction() { still_timer_->start(); }

void SurfaceViewer::onInteractionEvent(vtkObject*, unsigned long event_id, void*) {
  if (event_id == vtkCommand::StartInteractionEvent) {
    beginInteraction();
  } else {
    endInteraction();
  }
}

void SurfaceViewer::setCrossSectionMode(bool on) {
  cross_section_mode_ = on;
  section_dragging_ = false;
  view_->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
  if (on) {
    chart_->show();
  }
  syncControls();
}

const HeightProfile& SurfaceViewer::showCrossSection(const cv::Point2d& start_uv_mm,
                                                     const cv::Point2d& end_uv_mm) {
  profile_ = SampleProfile(scene_->heightMap(), start_uv_mm, end_uv_mm);
  scene_->setCrossSection(start_uv_mm, end_uv_mm);
  chart_->setProfile(profile_);
  chart_->show();
  render();
  emit profileChanged();
  return profile_;
}

std::optional<SurfacePoint> SurfaceViewer::pickAt(const QPointF& view_pos) const {
  const QPoint display = view_->toDisplay(view_pos);
  return scene_->pick(display.x(), display.y());
}

QPointF SurfaceViewer::viewPosition(const cv::Vec3d& uvh) const {
  const cv::Point2d display = scene_->toDisplay(uvh);
  const double dpr = view_->devicePixelRatioF();
  const QSize device = view_->deviceSize();
  return QPointF(display.x / dpr, (device.height() - 1 - display.y) / dpr);
}

void SurfaceViewer::updateHover(const QPointF& view_pos) {
  hover_ = pickAt(view_pos);
  if (!hover_) {
    status_->setText(tr("Point the surface to read x, y and height"));
    emit surfaceLeft();
  } else {
    status_->setText(tr("x %1 mm   y %2 mm   height %3 mm")
                         .arg(hover_->uv_mm.x, 0, 'f', 2)
                         .arg(hover_->uv_mm.y, 0, 'f', 2)
                         .arg(hover_->height_mm, 0, 'f', 3));
    emit surfaceHovered(hover_->uv_mm.x, hover_->uv_mm.y, hover_->height_mm);
  }
  const int pill = (hover_ && scene_->overlayVisible(OverlayKind::kPills))
                       ? PillAt(scene_->overlays().pills, hover_->pixel)
                       : -1;
  if (pill != scene_->hoveredPill()) {
    scene_->setHoveredPill(pill);
    render();
  }
}

bool SurfaceViewer::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_) {
    return QWidget::eventFilter(watched, event);
  }
  switch (event->type()) {
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (section_dragging_) {
        if (const auto hit = pickAt(mouse->position())) {
          section_end_ = hit->uv_mm;
          scene_->setCrossSection(section_start_, section_end_);
          view_->scheduleRender();
        }
        return true;
      }
      if (mouse->buttons() == Qt::NoButton) {
        updateHover(mouse->position());
      }
      break;
    }
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (cross_section_mode_ && mouse->button() == Qt::LeftButton) {
        if (const auto hit = pickAt(mouse->position())) {
          section_start_ = section_end_ = hit->uv_mm;
          section_dragging_ = true;
          scene_->setInteractive(true);
        }
        return true;
      }
      break;
    }
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (section_dragging_ && mouse->button() == Qt::LeftButton) {
        if (const auto hit = pickAt(mouse->position())) {
          section_end_ = hit->uv_mm;
        }
        section_dragging_ = false;
        finishCrossSection();
        return true;
      }
      break;
    }
    case QEvent::Leave:
      if (hover_) {
        hover_.reset();
        emit surfaceLeft();
      }
      break;
    default:
      break;
  }
  return QWidget::eventFilter(watched, event);
}

void SurfaceViewer::finishCrossSection() {
  scene_->setInteractive(false);
  if (cv::norm(section_end_ - section_start_) < scene_->heightMap().spacing_mm) {
    scene_->clearCrossSection();
    render();
    return;
  }
  showCrossSection(section_start_, section_end_);
}

QImage SurfaceViewer::renderImage(const QSize& size) {
  if (!view_->isGlInitialized() || !view_->isVisible()) {
    ThrowUsage("3D viewer: show the viewer before taking a screenshot (it needs its OpenGL context)");
  }
  const QSize target(std::clamp(size.width(), 16, 16384), std::clamp(size.height(), 16, 16384));
  // Pictures for reports show the full-detail mesh, even right after loading.
  if (scene_->interactive()) {
    still_timer_->stop();
    scene_->setInteractive(false);
  }
  scene_->revealAllStillTiles();
  scene_->renderer()->ResetCameraClippingRange();
  QImage image = view_->renderToImage(target);
  if (image.isNull()) {
    throw Error(ErrorKind::kInternal, "3D viewer: the screenshot was not rendered (is the window exposed?)");
  }
  return image;
}

void SurfaceViewer::saveScreenshot(const QString& png_path, const QSize& size) {
  const QImage image = renderImage(size).convertToFormat(QImage::Format_RGB888);
  cv::Mat rgb(image.height(), image.width(), CV_8UC3, const_cast<uchar*>(image.constBits()),
              static_cast<size_t>(image.bytesPerLine()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WriteImageAtomically(png_path.toStdString(), bgr);
}

void SurfaceViewer::exportSurface(const QString& path) {
  const std::string file = path.toStdString();
  scene_->exportMesh(file, SurfaceScene::FormatForPath(file));
}

void SurfaceViewer::askScreenshot() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), QString(),
                                                    tr("PNG image (*.png)"));
  if (path.isEmpty()) {
    return;
  }
  const QSize current = view_->deviceSize();
  const QStringList sizes = {QStringLiteral("%1 x %2").arg(current.width()).arg(current.height()),
                             "1920 x 1080", "2560 x 1440", "3840 x 2160", "2480 x 3508"};
  bool ok = false;
  const QString choice = QInputDialog::getItem(this, tr("Screenshot size"),
                                               tr("Width x height in pixels:"), sizes, 1, true, &ok);
  const QRegularExpressionMatch match =
      QRegularExpression(QStringLiteral("^\\s*(\\d+)\\s*[xX*]\\s*(\\d+)\\s*$")).match(choice);
  if (!ok || !match.hasMatch()) {
    return;
  }
  try {
    saveScreenshot(path, QSize(match.captured(1).toInt(), match.captured(2).toInt()));
  } catch (const std::exception& error) {
    QMessageBox::warning(this, tr("Screenshot"), QString::fromStdString(error.what()));
  }
}

void SurfaceViewer::askExport() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export surface"), QString(),
      tr("PLY mesh (*.ply);;STL mesh (*.stl);;Wavefront OBJ (*.obj)"));
  if (path.isEmpty()) {
    return;
  }
  try {
    exportSurface(path);
  } catch (const std::exception& error) {
    QMessageBox::warning(this, tr("Export surface"), QString::fromStdString(error.what()));
  }
}

}  // namespace fabricqa::ui
