// Pieces of the scene besides the coloured surface: the reference outline, probe markers and
// support glyphs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkConeSource.h>
#include <vtkCoordinate.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkFeatureEdges.h>
#include <vtkGlyph3D.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "ui/scene/annotation_style.hpp"
#include "ui/scene/scene_parts.hpp"

namespace shellsph::scene {

vtkSmartPointer<vtkPolyData> make_surface(const SceneGeometry& g, const std::vector<Vec3>& u,
                                          double factor) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(g.position.size()));
  for (std::size_t i = 0; i < g.position.size(); ++i) {
    const Vec3 x = u.empty() ? g.position[i] : g.position[i] + factor * u[i];
    points->SetPoint(static_cast<vtkIdType>(i), x.data());
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& t : g.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

vtkSmartPointer<vtkActor> make_outline(const SceneGeometry& g) {
  // Merged first: the seams between mirrored copies are then interior edges, not outline.
  auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
  clean->SetInputData(make_surface(g, {}, 0.0));
  clean->SetTolerance(1e-7);
  auto edges = vtkSmartPointer<vtkFeatureEdges>::New();
  edges->SetInputConnection(clean->GetOutputPort());
  edges->BoundaryEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->NonManifoldEdgesOff();
  edges->ColoringOff();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(edges->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.25, 0.27, 0.30);
  actor->GetProperty()->SetOpacity(0.55);
  actor->GetProperty()->SetLineWidth(1.5);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

AnnotationProps make_probe_markers(std::vector<ProbeMarker>& probes, double model_size) {
  AnnotationProps out;
  auto& props = out.props;
  for (ProbeMarker& p : probes) {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    p.handle.sphere = sphere;
    sphere->SetCenter(p.position[0], p.position[1], p.position[2]);
    sphere->SetRadius(0.014 * model_size);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto marker = vtkSmartPointer<vtkActor>::New();
    marker->SetMapper(mapper);
    marker->GetProperty()->SetColor(kProbeRgb[0], kProbeRgb[1], kProbeRgb[2]);
    marker->GetProperty()->SetSpecular(0.4);
    props.push_back(marker);

    // A 2D overlay anchored at the marker: always readable, never hidden by the surface.
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(p.name.c_str());
    auto anchor = vtkSmartPointer<vtkCoordinate>::New();
    anchor->SetCoordinateSystemToWorld();
    anchor->SetValue(p.position[0], p.position[1], p.position[2]);
    p.handle.anchor = anchor;
    label->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    label->GetPositionCoordinate()->SetValue(9, 9);  // pixels up and right of the marker
    label->GetPositionCoordinate()->SetReferenceCoordinate(anchor);
    vtkTextProperty* tp = label->GetTextProperty();
    style_text(tp, 15, true);
    tp->SetBackgroundColor(1.0, 1.0, 1.0);
    tp->SetBackgroundOpacity(0.75);
    tp->SetFrame(true);
    tp->SetFrameColor(0.95, 0.10, 0.55);
    tp->SetFrameWidth(1);
    props.push_back(label);
    out.texts.push_back({label, 15, -1});
  }
  return out;
}

namespace {

// The shared table (annotation_style.hpp): the preview uses the same colours.
SupportStyle style_of(SupportType t) {
  return support_style(t);
}

// Glyph shape of a support type, sized `s`, pointing along +x (vtkGlyph3D aligns x with the
// orientation vector of each point).
vtkSmartPointer<vtkPolyDataAlgorithm> glyph_source(SupportType t, double s) {
  if (t == SupportType::Clamped) {
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->SetXLength(s), cube->SetYLength(s), cube->SetZLength(s);
    cube->SetCenter(-0.5 * s, 0, 0);  // the block sits behind the surface
    return cube;
  }
  if (t == SupportType::SimplySupported || t == SupportType::SimplySupportedSoft) {
    auto cone = vtkSmartPointer<vtkConeSource>::New();
    cone->SetHeight(1.4 * s), cone->SetRadius(0.6 * s), cone->SetResolution(20);
    cone->SetCenter(-0.7 * s, 0, 0);  // apex touches the surface point
    return cone;
  }
  if (t == SupportType::PrescribedVelocity) {
    auto arrow = vtkSmartPointer<vtkArrowSource>::New();
    arrow->SetTipResolution(16), arrow->SetShaftResolution(12);
    return arrow;  // unit length: scaled below
  }
  auto disc = vtkSmartPointer<vtkRegularPolygonSource>::New();  // symmetry, diaphragm
  disc->SetNormal(1, 0, 0), disc->SetRadius(0.55 * s), disc->SetNumberOfSides(24);
  return disc;
}

// Orientation of the glyph at edge point k: normal for pins and blocks, in-surface normal to the
// edge (normal of the symmetry / diaphragm plane) for discs, velocity for arrows.
Vec3 glyph_direction(const SceneGeometry& g, const SupportSpec& s, const std::vector<int>& ids,
                     std::size_t k) {
  const Vec3 n = g.normal[ids[k]];
  if (s.type == SupportType::PrescribedVelocity) return normalized(s.velocity);
  if (s.type == SupportType::SymmetryPlane) return normalized(s.plane_normal);
  if (s.type != SupportType::Symmetry && s.type != SupportType::RigidDiaphragm) return n;
  const std::size_t a = k > 0 ? k - 1 : k, b = k + 1 < ids.size() ? k + 1 : k;
  const Vec3 tangent = g.position[ids[b]] - g.position[ids[a]];
  return normalized(cross(tangent, n));
}

vtkSmartPointer<vtkActor> edge_glyphs(const SceneGeometry& g, const SupportSpec& s,
                                      const std::vector<int>& ids,
                                      const std::vector<Vec3>& displayed) {
  const double size = 0.025 * g.size;
  // Glyphs at least 2.5 glyph sizes apart along the edge, so that they read as a row of
  // symbols rather than a wall.
  double length = 0.0;
  for (std::size_t k = 1; k < ids.size(); ++k)
    length += norm(g.position[ids[k]] - g.position[ids[k - 1]]);
  const double slots = std::max(2.0, length / (2.5 * size));
  const std::size_t stride =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((ids.size() - 1) / slots)));
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto dirs = vtkSmartPointer<vtkDoubleArray>::New();
  dirs->SetNumberOfComponents(3);
  dirs->SetName("direction");
  for (std::size_t k = 0; k < ids.size(); k += stride) {
    const std::size_t kk = (k + stride >= ids.size()) ? ids.size() - 1 : k;  // keep the end
    points->InsertNextPoint(displayed[ids[kk]].data());
    dirs->InsertNextTuple(glyph_direction(g, s, ids, kk).data());
    if (kk == ids.size() - 1) break;
  }
  auto input = vtkSmartPointer<vtkPolyData>::New();
  input->SetPoints(points);
  input->GetPointData()->SetVectors(dirs);
  auto glyphs = vtkSmartPointer<vtkGlyph3D>::New();
  glyphs->SetInputData(input);
  glyphs->SetSourceConnection(glyph_source(s.type, size)->GetOutputPort());
  glyphs->SetVectorModeToUseVector();
  glyphs->OrientOn();
  glyphs->SetScaleModeToDataScalingOff();
  glyphs->SetScaleFactor(s.type == SupportType::PrescribedVelocity ? 2.5 * size : 1.0);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  const SupportStyle st = style_of(s.type);
  actor->GetProperty()->SetColor(st.rgb[0], st.rgb[1], st.rgb[2]);
  actor->GetProperty()->SetSpecular(0.3);
  return actor;
}

vtkSmartPointer<vtkActor> edge_line(const std::vector<int>& ids, const std::vector<Vec3>& displayed,
                                    const double rgb[3]) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->InsertNextCell(static_cast<int>(ids.size()));
  for (std::size_t k = 0; k < ids.size(); ++k)
    lines->InsertCellPoint(points->InsertNextPoint(displayed[ids[k]].data()));
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetLineWidth(4.0);
  actor->GetProperty()->LightingOff();
  return actor;
}

}  // namespace

AnnotationProps make_support_glyphs(const SceneGeometry& g,
                                    const std::vector<SupportSpec>& supports,
                                    const std::vector<Vec3>& displayed, int copies, int particles,
                                    const std::set<std::string>& skip, int& edges_drawn) {
  AnnotationProps out;
  auto& props = out.props;
  std::map<std::string, std::string> legend;  // style name -> edges, in name order
  edges_drawn = 0;
  for (const SupportSpec& s : supports) {
    auto it = g.edges.find(s.edge);
    if (s.type == SupportType::Free || it == g.edges.end() || it->second.empty()) continue;
    if (skip.count(s.edge)) continue;
    const SupportStyle st = style_of(s.type);
    for (int k = 0; k < copies; ++k) {
      std::vector<int> ids = it->second;
      for (int& id : ids) id += k * particles;
      props.push_back(edge_line(ids, displayed, st.rgb));
      props.push_back(edge_glyphs(g, s, ids, displayed));
    }
    std::string& names = legend[st.name];
    names += (names.empty() ? "" : ", ") + s.edge;
    ++edges_drawn;
  }
  int row = 0;
  for (auto it = legend.rbegin(); it != legend.rend(); ++it, ++row) {
    SupportType type = SupportType::Free;
    for (const SupportSpec& s : supports)
      if (style_of(s.type).name == it->first) type = s.type;
    const SupportStyle st = style_of(type);
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->SetInput(("\u25a0 " + it->first + ": " + it->second).c_str());
    style_text(text->GetTextProperty(), 14);
    text->GetTextProperty()->SetColor(st.rgb[0] * 0.8, st.rgb[1] * 0.8, st.rgb[2] * 0.8);
    props.push_back(text);
    out.texts.push_back({text, 14, row});
  }
  return out;
}

}  // namespace shellsph::scene
