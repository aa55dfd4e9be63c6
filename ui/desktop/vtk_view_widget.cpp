#include "ui/desktop/vtk_view_widget.hpp"

#include <QDebug>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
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

#include "ui/desktop/live_budget.hpp"

namespace shellsph::desktop {

namespace {

// The widget's context and surface, for VTK's callbacks below.
struct GlTarget {
  QOpenGLContext* context = nullptr;
  QOffscreenSurface* surface = nullptr;
};

// VTK asks for its context many times during a render: make the widget's context current only
// when it is not (a makeCurrent would also rebind the default framebuffer behind VTK's state
// cache: seen GL_FRAMEBUFFER_UNSUPPORTED and a black view with QOpenGLWidget).
void on_make_current(vtkObject*, unsigned long, void* client, void*) {
  auto* d = static_cast<GlTarget*>(client);
  if (d->context && QOpenGLContext::currentContext() != d->context)
    d->context->makeCurrent(d->surface);
}

void on_is_current(vtkObject*, unsigned long, void* client, void* call) {
  auto* d = static_cast<GlTarget*>(client);
  *static_cast<bool*>(call) =
      d->context != nullptr && QOpenGLContext::currentContext() == d->context;
}

void on_interactor_render(vtkObject*, unsigned long, void* client, void*) {
  static_cast<VtkViewWidget*>(client)->requestRender();
}

}  // namespace

struct VtkViewWidget::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCallbackCommand> make_current, is_current, interactor_render;
  GlTarget gl;
  bool initialized = false;
};

VtkViewWidget::VtkViewWidget(QWidget* parent, bool interactive) : QWidget(parent), impl_(new Impl) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);  // the image covers the widget: no background first
  auto& w = *impl_->window;
  w.SetMultiSamples(0);  // VTK's default 8x MSAA makes llvmpipe 3-5x slower
  w.AddRenderer(impl_->renderer);
  impl_->make_current->SetCallback(on_make_current);
  impl_->make_current->SetClientData(&impl_->gl);
  impl_->is_current->SetCallback(on_is_current);
  impl_->is_current->SetClientData(&impl_->gl);
  w.AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->make_current);
  w.AddObserver(vtkCommand::WindowIsCurrentEvent, impl_->is_current);

  impl_->renderer->SetBackground(0.32, 0.34, 0.43);
  impl_->renderer->SetBackground2(0.82, 0.85, 0.90);
  impl_->renderer->GradientBackgroundOn();
  impl_->interactor->SetRenderWindow(impl_->window);
  impl_->interactor->EnableRenderOff();  // renders happen in paintEvent / snapshot only
  impl_->interactor_render->SetCallback(on_interactor_render);
  impl_->interactor_render->SetClientData(this);
  impl_->interactor->AddObserver(vtkCommand::RenderEvent, impl_->interactor_render);
  if (interactive) {
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    impl_->interactor->SetInteractorStyle(style);
  }
}

VtkViewWidget::~VtkViewWidget() {
  if (context_ && context_->makeCurrent(surface_.get())) {
    if (impl_->initialized) impl_->window->Finalize();  // VTK's GL objects, with their context
    fbo_.reset();
    context_->doneCurrent();
  }
  impl_->gl = {};
  delete impl_;
  fbo_.reset();
  context_.reset();
  surface_.reset();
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
  dirty_ = true;
  update();
}

bool VtkViewWidget::initializeGL() {
  if (impl_->initialized) return true;
  if (gl_failed_) return false;
  // The default surface format (OpenGL 3.2 core, no multisampling: surface_format.cpp).
  surface_ = std::make_unique<QOffscreenSurface>();
  surface_->setFormat(QSurfaceFormat::defaultFormat());
  surface_->create();
  context_ = std::make_unique<QOpenGLContext>();
  context_->setFormat(QSurfaceFormat::defaultFormat());
  if (!surface_->isValid() || !context_->create() || !context_->makeCurrent(surface_.get())) {
    qWarning("3D view: no OpenGL context for an off-screen surface; the view stays empty");
    gl_failed_ = true;
    return false;
  }
  impl_->gl = {context_.get(), surface_.get()};
  auto& w = *impl_->window;
  w.SetOwnContext(false);
  w.SetFrameBlitModeToNoBlit();
  w.SetMapped(1);
  w.SetIsDirect(1);
  w.SetSupportsOpenGL(1);
  w.OpenGLInit();
  impl_->initialized = true;
  return true;
}

void VtkViewWidget::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  // VTK may resize its framebuffers at once: with this view's context, not another's.
  if (impl_->initialized) context_->makeCurrent(surface_.get());
  const double dpr = devicePixelRatioF();
  impl_->window->SetSize(int(width() * dpr), int(height() * dpr));
  impl_->interactor->SetSize(int(width() * dpr), int(height() * dpr));
  impl_->interactor->InvokeEvent(vtkCommand::ConfigureEvent, nullptr);
  dirty_ = true;
}

void VtkViewWidget::renderNow() {
  // The first render's CPU (context, shaders) is measured; the split reads /proc: once only.
  const double cpu0 = render_count_ == 0 ? sample_cpu_split().display : 0.0;
  if (!initializeGL()) return;
  if (!context_->makeCurrent(surface_.get())) return;
  const double dpr = devicePixelRatioF();
  const int pw = std::max(1, int(width() * dpr)), ph = std::max(1, int(height() * dpr));
  auto& w = *impl_->window;
  w.SetSize(pw, ph);
  if (!fbo_ || fbo_->size() != QSize(pw, ph)) {
    fbo_.reset();
    fbo_ = std::make_unique<QOpenGLFramebufferObject>(QSize(pw, ph));  // RGBA8, no depth
  }
  vtkOpenGLState* state = w.GetState();
  state->Reset();
  state->Push();
  w.SetReadyForRendering(true);
  w.Render();
  w.SetReadyForRendering(false);
  state->Pop();
  // VTK renders into its own framebuffers (NoBlit); copy its display buffer into ours (the
  // solver's progress signals or another view may have made another context current).
  context_->makeCurrent(surface_.get());
  QOpenGLFunctions* f = context_->functions();
  state->Reset();
  state->PushDrawFramebufferBinding();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_->handle());
  w.BlitDisplayFramebuffer(0, 0, 0, pw, ph, 0, 0, pw, ph, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopDrawFramebufferBinding();
  f->glBindFramebuffer(GL_FRAMEBUFFER, fbo_->handle());
  // VTK leaves the background alpha at 0: make the image opaque.
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  image_ = fbo_->toImage().convertToFormat(QImage::Format_RGB32);
  image_.setDevicePixelRatio(dpr);
  f->glBindFramebuffer(GL_FRAMEBUFFER, 0);
  state->Reset();
  dirty_ = false;
  if (render_count_++ == 0) first_render_cpu_ = sample_cpu_split().display - cpu0;
  emit rendered();
}

void VtkViewWidget::paintEvent(QPaintEvent*) {
  const double dpr = devicePixelRatioF();
  if (dirty_ || image_.size() != QSize(int(width() * dpr), int(height() * dpr))) renderNow();
  QPainter p(this);
  if (image_.isNull())
    p.fillRect(rect(), QColor(82, 87, 110));
  else
    p.drawImage(QPoint(0, 0), image_);
}

QImage VtkViewWidget::snapshot() {
  renderNow();
  return image_;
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
  impl_->renderer->GetActiveCamera()->SetWindowCenter(0, 0);
  if (after_reset_) after_reset_();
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
  QWidget::leaveEvent(e);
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
