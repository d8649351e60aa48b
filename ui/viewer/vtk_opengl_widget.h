#pragma once
// A QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow. VTK's own Qt widget is built for
// Qt 5 on Debian (DEVELOPERS.md), so this is our adapter: VTK renders into its own framebuffer
// inside the widget's context and paintGL blits the result into the widget's default
// framebuffer; Qt input events are translated for a vtkRenderWindowInteractor.
#include <QImage>
#include <QOpenGLWidget>
#include <QSurfaceFormat>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

namespace fabricqa::ui {

class VtkOpenGLWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkOpenGLWidget(QWidget* parent = nullptr);
  ~VtkOpenGLWidget() override;

  // What VTK's OpenGL2 backend needs (3.2 core, 24-bit depth, 8-bit stencil, no multisampling).
  // Set it with QSurfaceFormat::setDefaultFormat before the QApplication exists.
  static QSurfaceFormat defaultSurfaceFormat();

  vtkGenericOpenGLRenderWindow* renderWindow() const { return render_window_; }
  vtkGenericRenderWindowInteractor* interactor() const { return interactor_; }

  // Renders the scene at size (device pixels) into an image without changing the widget.
  // Null when the widget could not paint (hidden, not exposed).
  QImage renderToImage(const QSize& size);
  // Renders in paintGL, coalescing several requests into one frame. Every VTK render runs
  // there: outside paintGL VTK's framebuffers render black on Mesa's GLX (VTK 9.1).
  void scheduleRender();
  bool isGlInitialized() const { return gl_initialized_; }

  // Size of the render window in device pixels (widget size x devicePixelRatio).
  QSize deviceSize() const;
  // Widget (logical) coordinates -> VTK display coordinates (device pixels, origin bottom left).
  QPoint toDisplay(const QPointF& widget_pos) const;

 signals:
  // After every completed VTK render of this window.
  void frameRendered();

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;

  bool event(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;

 private slots:
  void onContextAboutToBeDestroyed();

 private:
  void onRenderWindowEvent(vtkObject* caller, unsigned long event_id, void* call_data);
  void updateSizeAndDpi();
  void setEventInformation(const QPointF& pos, Qt::KeyboardModifiers modifiers, int repeat = 0);
  void releaseGraphics();
  void onInteractorRender(vtkObject* caller, unsigned long event_id, void* call_data);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> render_window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  bool gl_initialized_ = false;
  bool render_pending_ = true;  // the next paintGL must render, not only blit
  bool in_paint_ = false;

};

}  // namespace fabricqa::ui
