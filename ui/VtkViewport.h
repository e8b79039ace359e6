#pragma once
// A QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow (Debian's VTK Qt module is built
// for Qt 5, so VoxLab bridges Qt 6 itself; see ../shared/notes/platform-facts.md). VTK renders
// into its own framebuffers inside paintGL and the result is blitted into Qt's framebuffer.
// Mouse and wheel events go to a vtkGenericRenderWindowInteractor with a trackball style.
#include <QOpenGLWidget>

#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace voxlab {

class VtkViewport : public QOpenGLWidget {
  Q_OBJECT
public:
  explicit VtkViewport(QWidget* parent = nullptr);
  ~VtkViewport() override;

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  // Asks for a VTK render at the next paint (coalesces several requests into one frame).
  void requestRender();
  // How long the last paint's VTK render call held this (the UI) thread, in ms.
  double lastRenderMs() const { return lastRenderMs_; }
  // Request the OpenGL 3.2 core format VTK needs; call before the QApplication exists.
  static void setDefaultSurfaceFormat();

signals:
  void frameRendered(); // after each VTK render shown on screen
  void interactionFinished();

protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  void onWindowEvent(vtkObject* caller, unsigned long eventId, void* callData);
  void forwardMouse(QMouseEvent* event, unsigned long vtkEvent);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  bool renderPending_ = true;
  bool initialized_ = false;
  double lastRenderMs_ = 0.0;
};

} // namespace voxlab
