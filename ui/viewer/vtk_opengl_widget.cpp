#include "ui/viewer/vtk_opengl_widget.h"

#include <cmath>

#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

namespace fabricqa::ui {

namespace {

constexpr int kUnscaledDpi = 72;  // vtkWindow's default

const char* KeySym(int qt_key) {
  // Only the keys VTK's interactor styles look at by name.
  switch (qt_key) {
    case Qt::Key_Left: return "Left";
    case Qt::Key_Right: return "Right";
    case Qt::Key_Up: return "Up";
    case Qt::Key_Down: return "Down";
    case Qt::Key_Shift: return "Shift_L";
    case Qt::Key_Control: return "Control_L";
    case Qt::Key_Alt: return "Alt_L";
    case Qt::Key_Escape: return "Escape";
    case Qt::Key_Return: return "Return";
    default: return nullptr;
  }
}

}  // namespace

VtkOpenGLWidget::VtkOpenGLWidget(QWidget* parent)
    : QOpenGLWidget(parent),
      render_window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(64, 64);

  // Qt owns the context and the on-screen framebuffer; VTK renders into its own framebuffer
  // and paintGL copies it, so VTK must not blit anywhere by itself.
  render_window_->SetFrameBlitModeToNoBlit();
  render_window_->SetOwnContext(0);
  render_window_->SetMultiSamples(0);
  // Mesa core profiles allow only 1-pixel lines; VTK then draws wide lines with its shader path.
  render_window_->SetForceMaximumHardwareLineWidth(1);
  render_window_->SetReadyForRendering(false);
  render_window_->SetSupportsOpenGL(1);
  render_window_->SetIsDirect(1);
  render_window_->SetSize(std::max(1, width()), std::max(1, height()));

  for (unsigned long event : {static_cast<unsigned long>(vtkCommand::WindowMakeCurrentEvent),
                              static_cast<unsigned long>(vtkCommand::WindowIsCurrentEvent),
                              static_cast<unsigned long>(vtkCommand::WindowFrameEvent),
                              static_cast<unsigned long>(vtkCommand::CursorChangedEvent)}) {
    render_window_->AddObserver(event, this, &VtkOpenGLWidget::onRenderWindowEvent);
  }

  interactor_->SetRenderWindow(render_window_);
  // Interactor styles ask for renders from inside mouse events; turn those into paints.
  interactor_->EnableRenderOff();
  interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkOpenGLWidget::onInteractorRender);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  interactor_->Initialize();
}

VtkOpenGLWidget::~VtkOpenGLWidget() {
  if (gl_initialized_) {
    makeCurrent();
    releaseGraphics();
    doneCurrent();
  }
  render_window_->RemoveAllObservers();
}

QSurfaceFormat VtkOpenGLWidget::defaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  return format;
}

QSize VtkOpenGLWidget::deviceSize() const {
  const double dpr = devicePixelRatioF();
  return QSize(std::max(1, qRound(width() * dpr)), std::max(1, qRound(height() * dpr)));
}

QPoint VtkOpenGLWidget::toDisplay(const QPointF& widget_pos) const {
  const double dpr = devicePixelRatioF();
  const QSize device = deviceSize();
  return QPoint(qRound(widget_pos.x() * dpr), device.height() - qRound(widget_pos.y() * dpr) - 1);
}

void VtkOpenGLWidget::onInteractorRender(vtkObject*, unsigned long, void*) { scheduleRender(); }

QImage VtkOpenGLWidget::renderToImage(const QSize& size) {
  if (!isVisible() || size.isEmpty()) {
    return {};
  }
  // Rendering at another size through VTK's own framebuffer alone gives black frames on
  // VTK 9.1 + Mesa; the widget's regular resize path works, so borrow it for one frame.
  const double dpr = devicePixelRatioF();
  const QSize old_size = this->size(), old_minimum = minimumSize(), old_maximum = maximumSize();
  const QSize logical(static_cast<int>(std::ceil(size.width() / dpr)),
                      static_cast<int>(std::ceil(size.height() / dpr)));
  const bool resized = logical != old_size;
  if (resized) {
    setMinimumSize(1, 1);
    setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
    resize(logical);
  }
  render_pending_ = true;
  QImage image = grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  if (resized) {
    setMinimumSize(old_minimum);
    setMaximumSize(old_maximum);
    resize(old_size);
    scheduleRender();
  }
  if (!image.isNull() && image.size() != size) {
    image = image.copy(QRect(QPoint(0, 0), size));
  }
  return image;
}

void VtkOpenGLWidget::scheduleRender() {
  render_pending_ = true;
  update();
}

void VtkOpenGLWidget::initializeGL() {
  // A context can be replaced when the widget moves to another top-level window (docking):
  // VTK's resources belong to the old one.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
          &VtkOpenGLWidget::onContextAboutToBeDestroyed, Qt::UniqueConnection);
  render_window_->SetReadyForRendering(true);
  render_window_->InitializeFromCurrentContext();
  gl_initialized_ = true;
  updateSizeAndDpi();
  render_pending_ = true;
}

void VtkOpenGLWidget::onContextAboutToBeDestroyed() {
  makeCurrent();
  releaseGraphics();
  doneCurrent();
}

void VtkOpenGLWidget::releaseGraphics() {
  if (!gl_initialized_) {
    return;
  }
  render_window_->ReleaseGraphicsResources(render_window_);
  render_window_->SetReadyForRendering(false);
  gl_initialized_ = false;
}

void VtkOpenGLWidget::resizeGL(int /*width*/, int /*height*/) {
  updateSizeAndDpi();
  render_pending_ = true;
}

void VtkOpenGLWidget::updateSizeAndDpi() {
  const QSize device = deviceSize();
  // UpdateSize resizes the render window too and keeps the interactor's y flip right.
  interactor_->UpdateSize(device.width(), device.height());
  render_window_->SetSize(device.width(), device.height());
  render_window_->SetDPI(qRound(kUnscaledDpi * devicePixelRatioF()));
}

void VtkOpenGLWidget::paintGL() {
  if (!gl_initialized_) {
    return;
  }
  in_paint_ = true;
  const QSize device = deviceSize();
  int* size = render_window_->GetSize();
  if (size[0] != device.width() || size[1] != device.height()) {
    updateSizeAndDpi();
    render_pending_ = true;
  }
  if (render_pending_) {
    render_window_->Render();
    render_pending_ = false;
  }
  in_paint_ = false;
  // A render triggered above may have made another widget's context current (progress
  // callbacks, linked views).
  makeCurrent();

  QOpenGLExtraFunctions* gl = context()->extraFunctions();
  vtkOpenGLFramebufferObject* rendered = render_window_->GetRenderFramebuffer();
  if (gl == nullptr || rendered == nullptr) {
    return;
  }
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl->glDrawBuffers(1, &draw_buffer);
  const GLboolean scissor = gl->glIsEnabled(GL_SCISSOR_TEST);
  if (scissor) {
    render_window_->GetState()->vtkglDisable(GL_SCISSOR_TEST);
    gl->glDisable(GL_SCISSOR_TEST);
  }
  int* source_size = rendered->GetLastSize();
  render_window_->BlitDisplayFramebuffer(0, 0, 0, source_size[0], source_size[1], 0, 0,
                                         device.width(), device.height(), GL_COLOR_BUFFER_BIT,
                                         GL_LINEAR);
  // An alpha below one would let the desktop show through on composited X servers with Mesa.
  GLboolean mask[4];
  gl->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  GLfloat clear[4];
  gl->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl->glViewport(0, 0, device.width(), device.height());
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  gl->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  if (scissor) {
    render_window_->GetState()->vtkglEnable(GL_SCISSOR_TEST);
    gl->glEnable(GL_SCISSOR_TEST);
  }
}

void VtkOpenGLWidget::onRenderWindowEvent(vtkObject* /*caller*/, unsigned long event_id,
                                          void* call_data) {
  switch (event_id) {
    case vtkCommand::WindowMakeCurrentEvent:
      if (context() != nullptr) {
        makeCurrent();
      }
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      const QOpenGLContext* current = QOpenGLContext::currentContext();
      *static_cast<bool*>(call_data) = current != nullptr && current == context();
      break;
    }
    case vtkCommand::WindowFrameEvent:
      // A render finished: if it ran outside paintGL (interactor, renderNow), the new image
      // still has to reach the screen through paintGL's blit.
      render_pending_ = false;
      if (!in_paint_) {
        update();
      }
      emit frameRendered();
      break;
    case vtkCommand::CursorChangedEvent: {
      const int shape = *static_cast<int*>(call_data);
      switch (shape) {
        case VTK_CURSOR_CROSSHAIR: setCursor(Qt::CrossCursor); break;
        case VTK_CURSOR_HAND: setCursor(Qt::PointingHandCursor); break;
        case VTK_CURSOR_SIZEALL: setCursor(Qt::SizeAllCursor); break;
        default: unsetCursor(); break;
      }
      break;
    }
    default:
      break;
  }
}

void VtkOpenGLWidget::setEventInformation(const QPointF& pos, Qt::KeyboardModifiers modifiers,
                                          int repeat) {
  const double dpr = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(qRound(pos.x() * dpr), qRound(pos.y() * dpr),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

bool VtkOpenGLWidget::event(QEvent* event) {
  switch (event->type()) {
    case QEvent::Enter:
      interactor_->InvokeEvent(vtkCommand::EnterEvent);
      break;
    case QEvent::Leave:
      interactor_->InvokeEvent(vtkCommand::LeaveEvent);
      break;
    case QEvent::ScreenChangeInternal:
      updateSizeAndDpi();
      scheduleRender();
      break;
    default:
      break;
  }
  return QOpenGLWidget::event(event);
}

namespace {
unsigned long PressEventFor(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton: return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton: return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton: return vtkCommand::RightButtonPressEvent;
    default: return vtkCommand::NoEvent;
  }
}
unsigned long ReleaseEventFor(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton: return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton: return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton: return vtkCommand::RightButtonReleaseEvent;
    default: return vtkCommand::NoEvent;
  }
}
}  // namespace

void VtkOpenGLWidget::mousePressEvent(QMouseEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  if (const unsigned long id = PressEventFor(event->button()); id != vtkCommand::NoEvent) {
    interactor_->InvokeEvent(id);
  }
  event->accept();
}

void VtkOpenGLWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  setEventInformation(event->position(), event->modifiers(), 1);
  if (const unsigned long id = PressEventFor(event->button()); id != vtkCommand::NoEvent) {
    interactor_->InvokeEvent(id);
  }
  event->accept();
}

void VtkOpenGLWidget::mouseMoveEvent(QMouseEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
  event->accept();
}

void VtkOpenGLWidget::mouseReleaseEvent(QMouseEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  if (const unsigned long id = ReleaseEventFor(event->button()); id != vtkCommand::NoEvent) {
    interactor_->InvokeEvent(id);
  }
  event->accept();
}

void VtkOpenGLWidget::wheelEvent(QWheelEvent* event) {
  setEventInformation(event->position(), event->modifiers());
  const QPoint delta = event->angleDelta();
  if (delta.y() > 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  } else if (delta.y() < 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  } else if (delta.x() > 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelLeftEvent);
  } else if (delta.x() < 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelRightEvent);
  }
  event->accept();
}

// Key presses go to the interactor without the CharEvent: VTK's default character bindings
// ('w' wireframe for every actor, 'e'/'q' exit, '3' stereo) would fight the viewer's own
// controls.
void VtkOpenGLWidget::keyPressEvent(QKeyEvent* event) {
  const QByteArray text = event->text().toLatin1();
  interactor_->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (event->modifiers() & Qt::ShiftModifier) ? 1 : 0,
                                      text.isEmpty() ? 0 : text.at(0),
                                      event->isAutoRepeat() ? 1 : 0, KeySym(event->key()));
  interactor_->InvokeEvent(vtkCommand::KeyPressEvent);
  QOpenGLWidget::keyPressEvent(event);
}

void VtkOpenGLWidget::keyReleaseEvent(QKeyEvent* event) {
  const QByteArray text = event->text().toLatin1();
  interactor_->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (event->modifiers() & Qt::ShiftModifier) ? 1 : 0,
                                      text.isEmpty() ? 0 : text.at(0),
                                      event->isAutoRepeat() ? 1 : 0, KeySym(event->key()));
  interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent);
  QOpenGLWidget::keyReleaseEvent(event);
}

}  // namespace fabricqa::ui
