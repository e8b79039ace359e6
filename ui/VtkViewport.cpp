#include "VtkViewport.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>

namespace voxlab {

void VtkViewport::setDefaultSurfaceFormat() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setRedBufferSize(8);
  fmt.setGreenBufferSize(8);
  fmt.setBlueBufferSize(8);
  fmt.setDepthBufferSize(24);
  fmt.setAlphaBufferSize(8);
  fmt.setStencilBufferSize(0);
  fmt.setSamples(0); // VTK's volume mappers and depth peeling want single-sampled buffers
  QSurfaceFormat::setDefaultFormat(fmt);
}

VtkViewport::VtkViewport(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetMultiSamples(0);
  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);
  // The interactor must not render by itself (it would render outside paintGL, with Qt's
  // framebuffer bound); it asks for a paint instead.
  interactor_->EnableRenderOff();
  interactor_->Enable();
  auto onRender = vtkSmartPointer<vtkCallbackCommand>::New();
  onRender->SetClientData(this);
  onRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<VtkViewport*>(self)->requestRender();
  });
  interactor_->AddObserver(vtkCommand::RenderEvent, onRender);
  auto onEndInteraction = vtkSmartPointer<vtkCallbackCommand>::New();
  onEndInteraction->SetClientData(this);
  onEndInteraction->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    emit static_cast<VtkViewport*>(self)->interactionFinished();
  });
  interactor_->AddObserver(vtkCommand::EndInteractionEvent, onEndInteraction);

  for (unsigned long e : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
                          vtkCommand::WindowFrameEvent}) {
    window_->AddObserver(e, this, &VtkViewport::onWindowEvent);
  }
}

vtkGenericOpenGLRenderWindow* VtkViewport::renderWindow() const { return window_; }
vtkGenericRenderWindowInteractor* VtkViewport::interactor() const { return interactor_; }

VtkViewport::~VtkViewport() {
  // Release VTK's GL objects while our context still exists.
  if (initialized_) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
  window_->RemoveAllObservers();
}

void VtkViewport::onWindowEvent(vtkObject*, unsigned long eventId, void* callData) {
  QOpenGLContext* ctx = context();
  switch (eventId) {
  case vtkCommand::WindowMakeCurrentEvent:
    // Not QOpenGLWidget::makeCurrent(): that also binds Qt's FBO, VTK would then attach its
    // textures to it and every frame would come out black.
    if (ctx) {
      ctx->makeCurrent(ctx->surface());
    }
    break;
  case vtkCommand::WindowIsCurrentEvent:
    *static_cast<bool*>(callData) = ctx && QOpenGLContext::currentContext() == ctx;
    break;
  case vtkCommand::WindowFrameEvent:
    break; // we blit in paintGL ourselves
  default:
    break;
  }
}

void VtkViewport::initializeGL() {
  window_->SetOwnContext(0);
  window_->SetReadyForRendering(true);
  window_->OpenGLInitContext();
  initialized_ = true;
  renderPending_ = true;
}

void VtkViewport::resizeGL(int w, int h) {
  const qreal dpr = devicePixelRatioF();
  const int dw = static_cast<int>(w * dpr + 0.5);
  const int dh = static_cast<int>(h * dpr + 0.5);
  interactor_->UpdateSize(dw, dh);
  window_->SetSize(dw, dh);
  window_->SetDPI(static_cast<int>(72 * dpr));
  renderPending_ = true;
}

void VtkViewport::requestRender() {
  renderPending_ = true;
  update();
}

void VtkViewport::paintGL() {
  if (!initialized_) {
    return;
  }
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL); // Qt leaves GL_LESS
  const bool rendered = renderPending_;
  if (renderPending_) {
    renderPending_ = false;
    QElapsedTimer clock;
    clock.start();
    window_->Render();
    lastRenderMs_ = clock.nsecsElapsed() / 1e6;
  }
  QOpenGLContext* ctx = context();
  ctx->makeCurrent(ctx->surface());
  QOpenGLExtraFunctions* f = ctx->extraFunctions();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buffers[1] = {GL_COLOR_ATTACHMENT0};
  f->glDrawBuffers(1, buffers);
  state->vtkglDisable(GL_SCISSOR_TEST);
  f->glDisable(GL_SCISSOR_TEST);
  const int* size = window_->GetSize();
  window_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, size[0], size[1],
                                  GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // VTK leaves alpha 0 in the background; Qt would then blend the view with whatever is
  // behind the window (and grabs come out transparent), so force alpha to 1.
  GLboolean mask[4];
  f->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  GLfloat clear[4];
  f->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  f->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  state->Pop();
  if (rendered) {
    emit frameRendered();
  }
}

void VtkViewport::forwardMouse(QMouseEvent* event, unsigned long vtkEvent) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = event->position() * dpr;
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                                        (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (event->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0,
                                        event->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  interactor_->SetAltKey((event->modifiers() & Qt::AltModifier) ? 1 : 0);
  interactor_->InvokeEvent(vtkEvent, event);
}

void VtkViewport::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
  case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
  case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
  case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
  default: break;
  }
}

void VtkViewport::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
  case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
  case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
  case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
  default: break;
  }
}

void VtkViewport::mouseDoubleClickEvent(QMouseEvent* event) { mousePressEvent(event); }

void VtkViewport::mouseMoveEvent(QMouseEvent* event) {
  forwardMouse(event, vtkCommand::MouseMoveEvent);
}

void VtkViewport::wheelEvent(QWheelEvent* event) {
  const qreal dpr = devicePixelRatioF();
  const QPointF p = event->position() * dpr;
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                                        (event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (event->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  const int delta = event->angleDelta().y();
  if (delta > 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  } else if (delta < 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  }
  event->accept();
}

void VtkViewport::enterEvent(QEnterEvent* event) {
  interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
}

void VtkViewport::leaveEvent(QEvent* event) {
  interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
}

} // namespace voxlab
