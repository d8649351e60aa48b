// SurfaceScene's camera: the presets, the projection, picking and projecting points.
#include <cmath>

#include <vtkCamera.h>
#include <vtkCubeAxesActor.h>
#include <vtkRenderer.h>

#include "ui/viewer/surface_scene.h"

namespace fabricqa::ui {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

void SurfaceScene::applyPreset(CameraPreset preset) {
  if (!hasSurface()) {
    return;
  }
  double bounds[6];
  axes_->GetBounds(bounds);
  const double centre[3] = {0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                            0.5 * (bounds[4] + bounds[5])};
  double direction[3] = {0.0, 0.0, 1.0};
  double up[3] = {0.0, 1.0, 0.0};
  switch (preset) {
    case CameraPreset::kTop:
      break;
    case CameraPreset::kOblique: {
      const double elevation = 45.0 * kPi / 180.0, azimuth = 25.0 * kPi / 180.0;
      direction[0] = std::cos(elevation) * std::sin(azimuth);
      direction[1] = -std::cos(elevation) * std::cos(azimuth);
      direction[2] = std::sin(elevation);
      up[0] = 0.0, up[1] = 0.0, up[2] = 1.0;
      break;
    }
    case CameraPreset::kSide:
      direction[0] = 0.0, direction[1] = -1.0, direction[2] = 0.0;
      up[0] = 0.0, up[1] = 0.0, up[2] = 1.0;
      break;
  }
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + direction[0], centre[1] + direction[1], centre[2] + direction[2]);
  camera->SetViewUp(up);
  camera->OrthogonalizeViewUp();
  renderer_->ResetCamera(bounds);
  renderer_->ResetCameraClippingRange();
}

void SurfaceScene::setOrthographic(bool orthographic) {
  vtkCamera* camera = renderer_->GetActiveCamera();
  if (static_cast<bool>(camera->GetParallelProjection()) == orthographic) {
    return;
  }
  camera->SetParallelProjection(orthographic);
  if (orthographic) {
    // Keep the focal plane's apparent size: the perspective frustum's half height there.
    const double distance = camera->GetDistance();
    camera->SetParallelScale(distance * std::tan(0.5 * camera->GetViewAngle() * kPi / 180.0));
  }
  renderer_->ResetCameraClippingRange();
}

bool SurfaceScene::orthographic() const {
  return renderer_->GetActiveCamera()->GetParallelProjection() != 0;
}

std::optional<SurfacePoint> SurfaceScene::pick(double display_x, double display_y) const {
  if (!hasSurface()) {
    return std::nullopt;
  }
  double world[2][4];
  for (int end = 0; end < 2; ++end) {
    renderer_->SetDisplayPoint(display_x, display_y, end == 0 ? 0.0 : 1.0);
    renderer_->DisplayToWorld();
    renderer_->GetWorldPoint(world[end]);
    if (world[end][3] != 0.0) {
      for (int k = 0; k < 3; ++k) {
        world[end][k] /= world[end][3];
      }
    }
  }
  // World (x, y, z) -> plane (u, v, h): v = -y, h = z / exaggeration.
  const cv::Vec3d near_uvh(world[0][0], -world[0][1], world[0][2] / exaggeration_);
  const cv::Vec3d far_uvh(world[1][0], -world[1][1], world[1][2] / exaggeration_);
  return IntersectRay(map_, range_, near_uvh, far_uvh - near_uvh);
}

cv::Point2d SurfaceScene::toDisplay(const cv::Vec3d& uvh) const {
  renderer_->SetWorldPoint(uvh[0], -uvh[1], uvh[2] * exaggeration_, 1.0);
  renderer_->WorldToDisplay();
  double display[3];
  renderer_->GetDisplayPoint(display);
  return {display[0], display[1]};
}

}  // namespace fabricqa::ui
