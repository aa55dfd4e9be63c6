#include "ui/desktop/vtk_view_widget.hpp"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>
#include <cmath>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

namespace shellsph::desktop {

struct VtkViewWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCallbackCommand> make_current, is_current, interactor_render;
  bool initialized = false;
};

namespace {

// VTK asks for its context many times during a render. QOpenGLWidget::makeCurrent() would also
// rebind Qt's framebuffer behind VTK's state cache, and VTK then attaches its own render
// buffers to Qt's framebuffer (seen: GL_FRAMEBUFFER_UNSUPPORTED, black view). So only make
// the context current, and only when it is not.
void on_make_current(vtkObject*, unsigned long, void* client, void*) {
  auto* w = static_cast<QOpenGLWidget*>(client);
  QOpenGLContext* ctx = w->context();
  if (ctx && QOpenGLContext::currentContext() != ctx) ctx->makeCurrent(ctx->surface());
}

void on_is_current(vtkObject*, unsigned long, void* client, void* call) {
  auto* w = static_cast<QOpenGLWidget*>(client);
  *static_cast<bool*>(call) =
      w->context() != nullptr && QOpenGLContext::currentContext() == w->context();
}

void on_interactor_render(vtkObject*, unsigned long, void* client, void*) {
  static_cast<VtkViewWidget*>(client)->requestRender();
}

}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent, bool interactive)
    : QOpenGLWidget(parent), impl_(new Impl) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  auto& w = *impl_->window;
  w.SetMultiSamples(0);  // VTK's default 8x MSAA makes llvmpipe 3-5x slower
  w.AddRenderer(impl_->renderer);
  impl_->make_current->SetCallback(on_make_current);
  impl_->make_current->SetClientData(this);
  impl_->is_current->SetCallback(on_is_current);
  impl_->is_current->SetClientData(this);
  w.AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->make_current);
  w.AddObserver(vtkCommand::WindowIsCurrentEvent, impl_->is_current);

  impl_->renderer->SetBackground(0.32, 0.34, 0.43);
  impl_->renderer->SetBackground2(0.82, 0.85, 0.90);
  impl_->renderer->GradientBackgroundOn();
  impl_->interactor->SetRenderWindow(impl_->window);
  impl_->interactor->EnableRenderOff();  // renders happen in paintGL only
  impl_->interactor_render->SetCallback(on_interactor_render);
  impl_->interactor_render->SetClientData(this);
  impl_->interactor->AddObserver(vtkCommand::RenderEvent, impl_->interactor_render);
  if (interactive) {
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    impl_->interactor->SetInteractorStyle(style);
  }
}

VtkViewWidget::~VtkViewWidget() {
  // Disconnect first: the context may be destroyed after this object (docs/rendering.md).
  QObject::disconnect(about_to_destroy_);
  makeCurrent();
  finalizeVtkWindow();
  doneCurrent();
  delete impl_;
}

vtkRenderer* VtkViewWidget::renderer() const {
  return impl_->renderer;
}
vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const {
  return impl_->window;
}
vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const {
  return impl_->interactor;
}

void VtkViewWidget::requestRender() {
  update();
}

void VtkViewWidget::finalizeVtkWindow() {
  if (impl_->initialized) {
    impl_->window->Finalize();
    impl_->initialized = false;
  }
}

void VtkViewWidget::initializeGL() {
  QObject::disconnect(about_to_destroy_);
  // Context recreation (reparenting, docking): release VTK's GL resources with the old context.
  about_to_destroy_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    finalizeVtkWindow();
    doneCurrent();
  });
  auto& w = *impl_->window;
  w.SetOwnContext(false);
  w.SetFrameBlitModeToNoBlit();
  w.SetMapped(1);
  w.SetIsDirect(1);
  w.SetSupportsOpenGL(1);
  w.OpenGLInit();
  const double dpr = devicePixelRatioF();
  w.SetSize(int(width() * dpr), int(height() * dpr));
  impl_->interactor->SetSize(int(width() * dpr), int(height() * dpr));
  impl_->initialized = true;
}

void VtkViewWidget::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  impl_->window->SetSize(int(w * dpr), int(h * dpr));
  impl_->interactor->SetSize(int(w * dpr), int(h * dpr));
  impl_->interactor->InvokeEvent(vtkCommand::ConfigureEvent, nullptr);
}

void VtkViewWidget::paintGL() {
  if (!impl_->initialized) initializeGL();
  auto& w = *impl_->window;
  vtkOpenGLState* state = w.GetState();
  state->Reset();
  state->Push();
  w.SetReadyForRendering(true);
  w.Render();
  w.SetReadyForRendering(false);
  state->Pop();
  // VTK renders into its own framebuffers (NoBlit); copy its display buffer into the widget's
  // framebuffer explicitly (the solver's progress signals may have made another context current).
  makeCurrent();
  QOpenGLFunctions* f = context()->functions();
  const double dpr = devicePixelRatioF();
  const int pw = int(width() * dpr), ph = int(height() * dpr);
  state->Reset();
  state->PushDrawFramebufferBinding();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  w.BlitDisplayFramebuffer(0, 0, 0, pw, ph, 0, 0, pw, ph, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopDrawFramebufferBinding();
  f->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
  // VTK leaves the background alpha at 0: make the widget's image opaque.
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->Reset();
  ++render_count_;
  emit rendered();
}

QImage VtkViewWidget::snapshot() {
  return grabFramebuffer();
}

void VtkViewWidget::setFitBounds(const std::array<double, 6>& bounds) {
  fit_bounds_ = bounds;
}

void VtkViewWidget::resetCamera() {
  if (fit_bounds_) {
    std::array<double, 6> b = *fit_bounds_;
    impl_->renderer->ResetCamera(b.data());
  } else {
    impl_->renderer->ResetCamera();
  }
  impl_->renderer->ResetCameraClippingRange();
  requestRender();
}

void VtkViewWidget::setStandardView(StandardView view) {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  double dir[3] = {1, -1, 1}, up[3] = {0, 0, 1};  // direction from focal point to camera
  switch (view) {
    case StandardView::Iso:
      break;
    case StandardView::Top:
      dir[0] = 0, dir[1] = 0, dir[2] = 1, up[1] = 1, up[2] = 0;
      break;
    case StandardView::Bottom:
      dir[0] = 0, dir[1] = 0, dir[2] = -1, up[1] = 1, up[2] = 0;
      break;
    case StandardView::Front:
      dir[0] = 0, dir[1] = -1, dir[2] = 0;
      break;
    case StandardView::Back:
      dir[0] = 0, dir[1] = 1, dir[2] = 0;
      break;
    case StandardView::Left:
      dir[0] = -1, dir[1] = 0, dir[2] = 0;
      break;
    case StandardView::Right:
      dir[0] = 1, dir[1] = 0, dir[2] = 0;
      break;
  }
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(dir);
  cam->SetViewUp(up);
  if (projection_ == Projection::Auto) setParallel(view != StandardView::Iso);
  resetCamera();  // also fits the parallel scale
}

bool VtkViewWidget::isParallel() const {
  return impl_->renderer->GetActiveCamera()->GetParallelProjection() != 0;
}

void VtkViewWidget::setParallel(bool on) {
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  if (bool(cam->GetParallelProjection()) == on) return;
  // The same picture size either way: parallel scale = distance * tan(view angle / 2).
  if (on)
    cam->SetParallelScale(cam->GetDistance() *
                          std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle() / 2)));
  cam->SetParallelProjection(on);
  impl_->renderer->ResetCameraClippingRange();
}

void VtkViewWidget::setProjection(Projection p) {
  projection_ = p;
  if (p != Projection::Auto) setParallel(p == Projection::Parallel);
  requestRender();
}

void VtkViewWidget::forwardMouse(QMouseEvent* e, unsigned long vtk_event) {
  const double dpr = devicePixelRatioF();
  const QPointF p = e->position();
  auto* it = impl_->interactor.Get();
  it->SetEventInformationFlipY(int(p.x() * dpr), int(p.y() * dpr),
                               (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                               (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, 0,
                               e->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  it->InvokeEvent(vtk_event, e);
}

QPoint VtkViewWidget::displayPixel(const QPointF& p) const {
  const double dpr = devicePixelRatioF();
  return {int(p.x() * dpr), int((height() - 1 - p.y()) * dpr)};
}

void VtkViewWidget::leaveEvent(QEvent* e) {
  emit leftView();
  QOpenGLWidget::leaveEvent(e);
}

void VtkViewWidget::mousePressEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton:
      press_pos_ = e->position().toPoint();
      left_down_ = true;
      dragged_ = false;
      forwardMouse(e, vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::MiddleButton:
      forwardMouse(e, vtkCommand::MiddleButtonPressEvent);
      break;
    case Qt::RightButton:
      right_press_pos_ = e->position().toPoint();
      right_down_ = true;
      right_dragged_ = false;
      forwardMouse(e, vtkCommand::RightButtonPressEvent);
      break;
    default:
      break;
  }
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* e) {
  switch (e->button()) {
    case Qt::LeftButton:
      forwardMouse(e, vtkCommand::LeftButtonReleaseEvent);
      if (left_down_ && !dragged_) emit clicked(displayPixel(e->position()), e->modifiers());
      left_down_ = false;
      break;
    case Qt::MiddleButton:
      forwardMouse(e, vtkCommand::MiddleButtonReleaseEvent);
      break;
    case Qt::RightButton:
      forwardMouse(e, vtkCommand::RightButtonReleaseEvent);
      if (right_down_ && !right_dragged_)
        emit contextClicked(displayPixel(e->position()), e->globalPosition().toPoint());
      right_down_ = false;
      break;
    default:
      break;
  }
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* e) {
  if (left_down_ && (e->position().toPoint() - press_pos_).manhattanLength() > 3) dragged_ = true;
  if (right_down_ && (e->position().toPoint() - right_press_pos_).manhattanLength() > 3)
    right_dragged_ = true;
  if (e->buttons() == Qt::NoButton) emit hovered(displayPixel(e->position()));
  forwardMouse(e, vtkCommand::MouseMoveEvent);
}

void VtkViewWidget::wheelEvent(QWheelEvent* e) {
  const double dpr = devicePixelRatioF();
  auto* it = impl_->interactor.Get();
  const QPointF p = e->position();
  it->SetEventInformationFlipY(int(p.x() * dpr), int(p.y() * dpr),
                               (e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                               (e->modifiers() & Qt::ShiftModifier) ? 1 : 0);
  if (e->angleDelta().y() > 0)
    it->InvokeEvent(vtkCommand::MouseWheelForwardEvent, e);
  else if (e->angleDelta().y() < 0)
    it->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, e);
}

}  // namespace shellsph::desktop
