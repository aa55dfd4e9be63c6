// Overlays of the result scene: orientation triad, min/max markers, local and principal
// direction glyphs, iso-lines, polylines (section cut) and particle dots.
#include <algorithm>
#include <cmath>
#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "ui/scene/scene.hpp"
#include "ui/scene/scene_parts.hpp"

namespace shellsph::scene {

// ---- unlit lines and points ----------------------------------------------------------------

vtkSmartPointer<vtkActor> flat_actor(vtkPolyData* poly, const std::array<double, 3>& rgb,
                                     double width) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->SetPointSize(static_cast<float>(width));
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

AnnotationProps make_points(const std::vector<Vec3>& pts, const std::array<double, 3>& rgb,
                            double size_px) {
  AnnotationProps out;
  if (pts.empty()) return out;
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (const Vec3& p : pts) {
    const vtkIdType id = points->InsertNextPoint(p.data());
    verts->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(verts);
  auto actor = flat_actor(poly, rgb, size_px);
  actor->GetProperty()->RenderPointsAsSpheresOn();
  out.props.push_back(actor);
  return out;
}

// ---- orientation triad ---------------------------------------------------------------------

int triad_width_px(const int* size) {
  const double s = std::clamp(std::min(size[0] / 1200.0, size[1] / 800.0), 0.5, 1.5);
  return static_cast<int>(120 * s);
}

void add_triad(Triad& t, vtkRenderer* host) {
  vtkRenderWindow* win = host->GetRenderWindow();
  if (!win) return;
  if (!t.renderer) {
    t.renderer = vtkSmartPointer<vtkRenderer>::New();
    t.renderer->InteractiveOff();
    t.renderer->SetLayer(1);
    t.renderer->PreserveDepthBufferOff();  // the triad draws over the corner with its own depth
    t.axes = vtkSmartPointer<vtkAxesActor>::New();
    t.axes->SetShaftTypeToCylinder();
    t.axes->SetCylinderRadius(0.04);
    t.axes->SetConeRadius(0.42);
    t.axes->SetNormalizedTipLength(0.3, 0.3, 0.3);
    t.axes->SetNormalizedShaftLength(0.7, 0.7, 0.7);
    t.axes->SetTotalLength(1, 1, 1);
    for (vtkCaptionActor2D* c : {t.axes->GetXAxisCaptionActor2D(), t.axes->GetYAxisCaptionActor2D(),
                                 t.axes->GetZAxisCaptionActor2D()}) {
      vtkTextProperty* p = c->GetCaptionTextProperty();
      style_text(p, 16, true);
      c->GetTextActor()->SetTextScaleModeToNone();
    }
    t.renderer->AddActor(t.axes);
    apply_default_lighting(t.renderer);
  }
  if (t.host != host || !win->HasRenderer(t.renderer)) {
    if (win->GetNumberOfLayers() < 2) win->SetNumberOfLayers(2);
    win->AddRenderer(t.renderer);
    t.host = host;
  }
}

void remove_triad(Triad& t) {
  if (t.renderer && t.host && t.host->GetRenderWindow())
    t.host->GetRenderWindow()->RemoveRenderer(t.renderer);
  t.host = nullptr;
}

void sync_triad(Triad& t, vtkRenderer* host) {
  if (!t.renderer || t.host != host) return;
  vtkRenderWindow* win = host->GetRenderWindow();
  if (!win || !win->HasRenderer(t.renderer)) return;
  const int* size = win->GetSize();
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  const int px = triad_width_px(size);
  const double* vp = host->GetViewport();
  t.renderer->SetViewport(vp[0], vp[1], std::min(1.0, vp[0] + px / w),
                          std::min(1.0, vp[1] + px / h));
  vtkCamera* src = host->GetActiveCamera();
  vtkCamera* cam = t.renderer->GetActiveCamera();
  double dir[3];
  src->GetDirectionOfProjection(dir);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(-3.2 * dir[0], -3.2 * dir[1], -3.2 * dir[2]);
  const double* up = src->GetViewUp();
  cam->SetViewUp(up[0], up[1], up[2]);
  cam->ParallelProjectionOn();
  cam->SetParallelScale(0.95);
  // Axes from the origin to +1: centre the view on the middle of the triad.
  cam->SetFocalPoint(0.35, 0.35, 0.35);
  cam->SetPosition(0.35 - 3.2 * dir[0], 0.35 - 3.2 * dir[1], 0.35 - 3.2 * dir[2]);
  t.renderer->ResetCameraClippingRange();
}

// ---- min / max markers ---------------------------------------------------------------------

AnnotationProps make_extremum_markers(std::vector<ExtremumMarker>& marks, double size) {
  AnnotationProps out;
  for (ExtremumMarker& m : marks) {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    m.handle.sphere = sphere;
    sphere->SetCenter(m.position[0], m.position[1], m.position[2]);
    sphere->SetRadius(0.008 * size);
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(m.is_max ? 0.98 : 0.15, m.is_max ? 0.98 : 0.15,
                                   m.is_max ? 0.98 : 0.15);
    actor->PickableOff();
    out.props.push_back(actor);

    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(m.label.c_str());
    auto anchor = vtkSmartPointer<vtkCoordinate>::New();
    anchor->SetCoordinateSystemToWorld();
    anchor->SetValue(m.position[0], m.position[1], m.position[2]);
    m.handle.anchor = anchor;
    label->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    // Below right of the maximum, below left of the minimum (probe labels are above right).
    label->GetPositionCoordinate()->SetValue(m.is_max ? 8 : -8, -22);
    label->GetPositionCoordinate()->SetReferenceCoordinate(anchor);
    vtkTextProperty* tp = label->GetTextProperty();
    style_text(tp, 13);
    if (!m.is_max) tp->SetJustificationToRight();
    tp->SetBackgroundColor(1.0, 1.0, 1.0);
    tp->SetBackgroundOpacity(0.8);
    tp->SetFrame(true);
    tp->SetFrameColor(0.3, 0.3, 0.32);
    tp->SetFrameWidth(1);
    out.props.push_back(label);
    out.texts.push_back({label, 13, -1});
  }
  return out;
}

void MarkerHandle::move(const Vec3& x) {
  if (sphere) sphere->SetCenter(x[0], x[1], x[2]);
  if (anchor) anchor->SetValue(x[0], x[1], x[2]);
}

// ---- direction glyphs ----------------------------------------------------------------------

std::vector<int> sample_points(const std::vector<Vec3>& points, double radius) {
  std::vector<int> out;
  // Bucket grid of cell `radius`: each point is checked against its 27 neighbouring cells.
  std::map<std::array<long, 3>, std::vector<int>> grid;
  auto cell = [radius](const Vec3& x) {
    return std::array<long, 3>{std::lround(std::floor(x[0] / radius)),
                               std::lround(std::floor(x[1] / radius)),
                               std::lround(std::floor(x[2] / radius))};
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto c = cell(points[i]);
    bool free = true;
    for (long dx = -1; dx <= 1 && free; ++dx)
      for (long dy = -1; dy <= 1 && free; ++dy)
        for (long dz = -1; dz <= 1 && free; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if (norm(points[j] - points[i]) < radius) free = false;
        }
    if (!free) continue;
    grid[c].push_back(static_cast<int>(i));
    out.push_back(static_cast<int>(i));
  }
  return out;
}

Vec3 rotate(const Vec3& r, const Vec3& v) {
  const double a = norm(r);
  if (a < 1e-14) return v;
  const Vec3 k = (1.0 / a) * r;
  return std::cos(a) * v + std::sin(a) * cross(k, v) + ((1 - std::cos(a)) * dot(k, v)) * k;
}

AnnotationProps make_direction_glyphs(const std::vector<DirectionGlyph>& glyphs, double size,
                                      int legend_row) {
  AnnotationProps out;
  const double len = 0.03 * size, lift = 0.004 * size;
  for (int kind = 0; kind <= 2; ++kind) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    auto add_line = [&](const Vec3& a, const Vec3& b) {
      const vtkIdType ids[2] = {points->InsertNextPoint(a.data()),
                                points->InsertNextPoint(b.data())};
      lines->InsertNextCell(2, ids);
    };
    for (const DirectionGlyph& g : glyphs) {
      if (g.kind != kind) continue;
      const Vec3 d = normalized(g.direction);
      for (double side : {1.0, -1.0}) {  // on both faces of the shell
        const Vec3 base = g.position + (side * lift) * g.normal;
        if (kind == 0) {  // principal direction: a centred line
          add_line(base - (0.5 * len) * d, base + (0.5 * len) * d);
        } else {  // local direction: an arrow from the particle
          const Vec3 tip = base + len * d;
          const Vec3 side_dir = normalized(cross(g.normal, d));
          add_line(base, tip);
          add_line(tip, tip - (0.3 * len) * d + (0.15 * len) * side_dir);
          add_line(tip, tip - (0.3 * len) * d - (0.15 * len) * side_dir);
        }
      }
    }
    if (points->GetNumberOfPoints() == 0) continue;
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(lines);
    const double c = kind == 2 ? 0.97 : 0.08;
    out.props.push_back(flat_actor(poly, {c, c, c}, kind == 0 ? 2.0 : 2.5));
  }
  if (legend_row >= 0) {
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->SetInput("Arrows: local direction 1 (black), 2 (white); n = 1 \u00d7 2");
    style_text(text->GetTextProperty(), 14);
    out.props.push_back(text);
    out.texts.push_back({text, 14, legend_row});
  }
  return out;
}

// ---- iso-lines and polylines ---------------------------------------------------------------

AnnotationProps make_iso_lines(vtkPolyData* surface, double lo, double hi, int levels) {
  AnnotationProps out;
  if (levels < 1 || !(hi > lo)) return out;
  auto contour = vtkSmartPointer<vtkContourFilter>::New();
  contour->SetInputData(surface);
  contour->SetNumberOfContours(levels);
  for (int k = 0; k < levels; ++k) contour->SetValue(k, lo + (hi - lo) * (k + 1) / (levels + 1));
  contour->ComputeScalarsOff();
  contour->Update();
  auto actor = flat_actor(contour->GetOutput(), {0.1, 0.1, 0.12}, 1.5);
  actor->GetMapper()->SetResolveCoincidentTopologyToPolygonOffset();
  out.props.push_back(actor);
  return out;
}

AnnotationProps make_polyline(const std::vector<Vec3>& pts, const std::array<double, 3>& rgb,
                              double width) {
  AnnotationProps out;
  if (pts.size() < 2) return out;
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->InsertNextCell(static_cast<int>(pts.size()));
  for (const Vec3& p : pts) lines->InsertCellPoint(points->InsertNextPoint(p.data()));
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  out.props.push_back(flat_actor(poly, rgb, width));
  return out;
}

}  // namespace shellsph::scene
