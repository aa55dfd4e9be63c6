#pragma once
// A widget hosting a VTK render window (Debian's VTK Qt module is built for Qt5, so the bridge
// is ours; docs/rendering.md lists each detail and why it is needed).
// The widget owns a vtkGenericOpenGLRenderWindow, a trackball-camera interactor and one
// renderer; callers add props to renderer() and call requestRender(). VTK renders into a
// framebuffer of the widget's own OpenGL context on an off-screen surface; the widget paints
// the image read back from it. So the window holds no QOpenGLWidget and stays a raster window:
// repainting a status line or a log line updates that rectangle only, instead of Qt
// recomposing the whole window with every GL view through OpenGL (50-85 ms of llvmpipe at
// 1500 x 950 for each repaint). GUI thread only.
#include <QImage>
#include <QWidget>
#include <array>
#include <functional>
#include <memory>
#include <optional>

#include "ui/scene/scene.hpp"

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderer;
class vtkObject;
class QOpenGLContext;
class QOffscreenSurface;
class QOpenGLFramebufferObject;

namespace shellsph::desktop {

enum class StandardView { Iso, Top, Bottom, Front, Back, Left, Right };
// Camera projection: the rendering layer's choice (scene::Projection): Auto = parallel for the
// six axis views (a top view of a roof is a rectangle, as in PrePoMax), perspective for the
// iso view; or always one of them.
using Projection = scene::Projection;

class VtkViewWidget : public QWidget {
  Q_OBJECT
 public:
  // interactive: trackball camera (rotate, pan with middle/shift, zoom with wheel/right).
  // Charts (vtkContextView) pass false and set up their own interactor style.
  explicit VtkViewWidget(QWidget* parent = nullptr, bool interactive = true);
  ~VtkViewWidget() override;

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  // Schedules a VTK render and a repaint (coalesced by Qt; only when the widget is shown).
  void requestRender();
  // Bounds the camera fits on reset (xmin, xmax, ymin, ymax, zmin, zmax); unset: all props.
  // Labels and other annotations make VTK's own bounds unreliable, so the scene sets these.
  void setFitBounds(const std::array<double, 6>& bounds);
  void resetCamera();
  // Called after each camera fit (resetCamera, setStandardView), with the window centre back
  // at the middle: the scene's own framing (a result keeps clear of its scalar bar).
  void setAfterCameraReset(std::function<void()> f) { after_reset_ = std::move(f); }
  void setStandardView(StandardView view);
  // Applies at once to the current camera (Auto: keeps what the last standard view set).
  void setProjection(Projection p);
  Projection projection() const { return projection_; }
  bool isParallel() const;
  // Renders now and returns the image of the view (opaque).
  QImage snapshot();
  // Number of VTK renders performed (for tests and frame-rate measurements).
  long renderCount() const { return render_count_; }
  // Display CPU [s] (this thread + llvmpipe's, live_budget.hpp) of the view's first render:
  // creating its GL context, compiling the scene's shaders; negative before it. What a view's
  // first render costs on this machine (the live-view budget's estimate of a run's first frame).
  double firstRenderCpu() const { return first_render_cpu_; }

 signals:
  void rendered();
  // The mouse rests over the view with no button pressed, at `pixel` (VTK display coordinates,
  // origin bottom left, device pixels); leftView when it leaves.
  void hovered(QPoint pixel);
  void leftView();
  // A left click without a drag (a drag rotates the camera), at `pixel` as above.
  void clicked(QPoint pixel, Qt::KeyboardModifiers modifiers);
  // A right click without a drag (a right drag zooms), at `pixel` as above; `global` is the
  // screen position (where a context menu opens).
  void contextClicked(QPoint pixel, QPoint global);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void leaveEvent(QEvent* e) override;

 private:
  bool initializeGL();  // the context, its surface and the VTK window; false if unavailable
  void renderNow();     // VTK renders, the image is read back into image_
  void forwardMouse(QMouseEvent* e, unsigned long vtk_event);
  struct Impl;
  Impl* impl_;
  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<QOpenGLFramebufferObject> fbo_;
  QImage image_;       // the last render, device pixels
  bool dirty_ = true;  // the scene changed since image_ was rendered
  bool gl_failed_ = false;
  long render_count_ = 0;
  double first_render_cpu_ = -1;
  QPoint press_pos_;
  bool left_down_ = false, dragged_ = false;
  QPoint right_press_pos_;
  bool right_down_ = false, right_dragged_ = false;
  QPoint displayPixel(const QPointF& p) const;
  std::optional<std::array<double, 6>> fit_bounds_;
  std::function<void()> after_reset_;
  Projection projection_ = Projection::Auto;
  void setParallel(bool on);
};

}  // namespace shellsph::desktop
