// "Link views": the cameras of linked SurfaceViewers turn together (comparing specimens).
#include <QAction>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "ui/viewer/surface_viewer.h"

namespace fabricqa::ui {

QList<QPointer<SurfaceViewer>>& SurfaceViewer::allViewers() {
  static QList<QPointer<SurfaceViewer>> viewers;  // GUI thread only
  return viewers;
}

void SurfaceViewer::linkCamera(SurfaceViewer* other) {
  if (other == nullptr || other == this || linked_.contains(QPointer<SurfaceViewer>(other))) {
    return;
  }
  linked_.append(other);
  other->linked_.append(this);
  connect(other, &QObject::destroyed, this, [this, other] {
    linked_.removeAll(QPointer<SurfaceViewer>(nullptr));
    linked_.removeAll(QPointer<SurfaceViewer>(other));
  });
  other->copyCameraFrom(*this);
}

void SurfaceViewer::setLinkedWithOthers(bool on) {
  if (link_action_->isChecked() != on) {
    link_action_->setChecked(on);  // comes back here through toggled
    return;
  }
  allViewers().removeAll(QPointer<SurfaceViewer>(nullptr));
  for (const QPointer<SurfaceViewer>& other : allViewers()) {
    if (other == this || !other->linkedWithOthers()) {
      continue;
    }
    if (on) {
      // The newcomer takes the camera of the views already linked.
      linkCamera(other);
      copyCameraFrom(*other);
    } else {
      unlinkCamera(other);
    }
  }
  render();
}

bool SurfaceViewer::linkedWithOthers() const { return link_action_->isChecked(); }

void SurfaceViewer::unlinkCamera(SurfaceViewer* other) {
  linked_.removeAll(QPointer<SurfaceViewer>(other));
  if (other != nullptr) {
    other->linked_.removeAll(QPointer<SurfaceViewer>(this));
  }
}

void SurfaceViewer::onCameraModified(vtkObject*, unsigned long, void*) {
  if (syncing_camera_) {
    return;
  }
  syncing_camera_ = true;
  for (const QPointer<SurfaceViewer>& other : linked_) {
    if (other) {
      other->copyCameraFrom(*this);
    }
  }
  syncing_camera_ = false;
  emit cameraChanged();
}

void SurfaceViewer::copyCameraFrom(const SurfaceViewer& source) {
  vtkCamera* from = source.scene_->renderer()->GetActiveCamera();
  vtkCamera* to = scene_->renderer()->GetActiveCamera();
  auto same = [](const double* a, const double* b) {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  };
  // Only the pose and projection: each view keeps its clipping range. Comparing first stops
  // the two observers from pinging each other forever.
  if (same(from->GetPosition(), to->GetPosition()) &&
      same(from->GetFocalPoint(), to->GetFocalPoint()) &&
      same(from->GetViewUp(), to->GetViewUp()) && from->GetViewAngle() == to->GetViewAngle() &&
      from->GetParallelProjection() == to->GetParallelProjection() &&
      from->GetParallelScale() == to->GetParallelScale()) {
    return;
  }
  syncing_camera_ = true;
  to->SetPosition(from->GetPosition());
  to->SetFocalPoint(from->GetFocalPoint());
  to->SetViewUp(from->GetViewUp());
  to->SetViewAngle(from->GetViewAngle());
  to->SetParallelProjection(from->GetParallelProjection());
  to->SetParallelScale(from->GetParallelScale());
  syncing_camera_ = false;
  syncControls();
  render();
}

}  // namespace fabricqa::ui
