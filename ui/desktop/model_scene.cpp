#include "ui/desktop/model_scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "ui/scene/annotation_style.hpp"
#include "ui/scene/display_model.hpp"

namespace shellsph::desktop {

namespace {

vtkSmartPointer<vtkActor> point_actor(vtkPolyData* pd, double r, double g, double b, float size) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetPointSize(size);
  actor->GetProperty()->SetLineWidth(size * 0.6f);
  actor->GetProperty()->RenderPointsAsSpheresOn();
  return actor;
}

// A name written beside a point of the model (probes, edge and region names).
vtkSmartPointer<vtkBillboardTextActor3D> name_label(const std::string& text, int size,
                                                    double background_opacity) {
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  label->SetInput(text.c_str());
  label->SetDisplayOffset(10, 10);
  vtkTextProperty* tp = label->GetTextProperty();
  tp->SetFontFamily(VTK_FONT_FILE);
  tp->SetFontFile(SHELLSPH_FONT_FILE);
  tp->SetFontSize(size);
  tp->SetColor(0.1, 0.1, 0.1);
  tp->SetBackgroundColor(1.0, 1.0, 1.0);
  tp->SetBackgroundOpacity(background_opacity);
  return label;
}

}  // namespace

struct ModelScene::Impl {
  vtkRenderer* renderer = nullptr;
  ShellModel model;
  bool has_model = false;
  double size = 1.0;
  std::array<double, 6> bounds{0, 1, 0, 1, 0, 1}, full_bounds{0, 1, 0, 1, 0, 1};
  scene::DisplayModel full;  // the model mirrored about the case's symmetry planes
  bool mirrored = false;     // the result shown has mirrored copies
  // A set of model particles drawn as points (or a polyline), moved with the displayed shape.
  struct Tracked {
    vtkSmartPointer<vtkPolyData> data;
    std::vector<int> particle;
    vtkSmartPointer<vtkActor> actor;
  };
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkActor> surface_actor;
  Tracked particles;
  vtkSmartPointer<vtkActor> stress_points;
  std::vector<Tracked> supports, probes;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> probe_labels;
  std::vector<vtkSmartPointer<vtkTextActor>> legend;  // preview: support legend (bottom left)
  Tracked picks;                                      // points picked with the mouse
  // The selected edge (a polyline) or region (its triangles), its name label, the particle the
  // label is anchored at, and for each triangle the region it belongs to (-1: none).
  Tracked selection;
  vtkSmartPointer<vtkBillboardTextActor3D> selection_label;
  PickedFeature selected;
  int selection_anchor = -1;
  // A region is drawn twice, just off both faces of the surface (the copy on the camera's side
  // shows, the other is hidden): the signed distance of each drawn point along its particle's
  // normal (0 for an edge).
  std::vector<double> selection_lift;
  // Overlays::names: a label per edge and region, at a particle of it.
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> names;
  std::vector<int> name_anchor;
  std::vector<int> triangle_region;
  std::vector<std::string> region_names;
  std::vector<int> pick_particles, pick_copies;
  std::vector<Vec3> displayed;  // positions drawn (reference + warp * u, or reference)
  std::unique_ptr<scene::Scene> result_scene;  // exists while a result frame is shown
  bool result_model_set = false;

  Tracked track(const std::vector<int>& idx, bool line, const double rgb[3], float size_px);
  void move(Tracked& t, const Frame* f, double warp);
  void removePreview();
  void removeSelection();
  void moveSelection();  // to the positions drawn now (`displayed`)
  // The region of the triangle under the pixel: the preview surface's cell, or on a result a
  // triangle of the particle picked on the modelled part; -1 when none.
  int regionAt(int x, int y) const;
};

ModelScene::Impl::Tracked ModelScene::Impl::track(const std::vector<int>& idx, bool line,
                                                  const double rgb[3], float size_px) {
  Tracked t;
  t.data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts, lines;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    pts->InsertNextPoint(model.particles.position[std::size_t(idx[k])].data());
    verts->InsertNextCell(1);
    verts->InsertCellPoint(vtkIdType(k));
  }
  if (line && idx.size() > 1) {
    lines->InsertNextCell(vtkIdType(idx.size()));
    for (std::size_t k = 0; k < idx.size(); ++k) lines->InsertCellPoint(vtkIdType(k));
    t.data->SetLines(lines);
  }
  t.data->SetPoints(pts);
  t.data->SetVerts(verts);
  t.particle = idx;
  t.actor = point_actor(t.data, rgb[0], rgb[1], rgb[2], size_px);
  renderer->AddActor(t.actor);
  return t;
}

void ModelScene::Impl::move(Tracked& t, const Frame* f, double warp) {
  if (!t.data) return;
  vtkPoints* pts = t.data->GetPoints();
  for (std::size_t k = 0; k < t.particle.size(); ++k) {
    const std::size_t p = std::size_t(t.particle[k]);
    Vec3 x = model.particles.position[p];
    if (f && p < f->displacement.size()) x = x + warp * f->displacement[p];
    pts->SetPoint(vtkIdType(k), x.data());
  }
  pts->Modified();
}

void ModelScene::Impl::removeSelection() {
  if (selection.actor) renderer->RemoveActor(selection.actor);
  if (selection_label) renderer->RemoveActor(selection_label);
  selection = {};
  selection_label = nullptr;
  selected = {};
  selection_anchor = -1;
  selection_lift.clear();
}

void ModelScene::Impl::moveSelection() {
  if (!selection.data) return;
  vtkPoints* pts = selection.data->GetPoints();
  for (std::size_t k = 0; k < selection.particle.size(); ++k) {
    const std::size_t p = std::size_t(selection.particle[k]);
    const double lift = k < selection_lift.size() ? selection_lift[k] : 0.0;
    pts->SetPoint(vtkIdType(k), (displayed[p] + lift * model.particles.normal[p]).data());
  }
  pts->Modified();
  if (selection_label && selection_anchor >= 0)
    selection_label->SetPosition(displayed[std::size_t(selection_anchor)].data());
}

int ModelScene::Impl::regionAt(int x, int y) const {
  if (region_names.empty()) return -1;
  if (!result_scene) {
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.0005);
    picker->PickFromListOn();
    picker->AddPickList(surface_actor);
    if (!picker->Pick(x, y, 0, renderer) || picker->GetActor() != surface_actor.GetPointer())
      return -1;
    // The surface's cells are the model's triangles in order (the normals filter keeps them).
    const vtkIdType cell = picker->GetCellId();
    return cell >= 0 && std::size_t(cell) < triangle_region.size()
               ? triangle_region[std::size_t(cell)]
               : -1;
  }
  const scene::PickedValue v = result_scene->pick(x, y);
  if (!v.hit || v.copy != 0 || v.particle < 0) return -1;
  for (std::size_t t = 0; t < model.triangles.size(); ++t)
    for (int corner : model.triangles[t])
      if (corner == v.particle && triangle_region[t] >= 0) return triangle_region[t];
  return -1;
}

void ModelScene::Impl::removePreview() {
  removeSelection();
  renderer->RemoveActor(surface_actor);
  if (particles.actor) renderer->RemoveActor(particles.actor);
  if (stress_points) renderer->RemoveActor(stress_points);
  for (auto& s : supports) renderer->RemoveActor(s.actor);
  for (auto& p : probes) renderer->RemoveActor(p.actor);
  for (auto& l : probe_labels) renderer->RemoveActor(l);
  for (auto& l : legend) renderer->RemoveActor(l);
  for (auto& l : names) renderer->RemoveActor(l);
  names.clear();
  name_anchor.clear();
  if (picks.actor) renderer->RemoveActor(picks.actor);
  picks = {};
  legend.clear();
  particles = {};
  stress_points = nullptr;
  supports.clear();
  probes.clear();
  probe_labels.clear();
}

ModelScene::ModelScene(vtkRenderer* renderer) : impl_(std::make_unique<Impl>()) {
  impl_->renderer = renderer;
  scene::apply_default_background(renderer);
  scene::apply_default_lighting(renderer);  // the preview is lit as the results are
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(impl_->surface);
  normals->SplittingOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->ScalarVisibilityOff();
  impl_->surface_actor->SetMapper(mapper);
  impl_->surface_actor->GetProperty()->SetColor(0.75, 0.78, 0.83);
  impl_->surface_actor->GetProperty()->SetSpecular(0.2);
}

ModelScene::~ModelScene() {
  impl_->result_scene.reset();
  impl_->removePreview();
}

bool ModelScene::hasModel() const {
  return impl_->has_model;
}
double ModelScene::modelSize() const {
  return impl_->size;
}
std::array<double, 6> ModelScene::bounds(bool mirrored) const {
  return mirrored ? impl_->full_bounds : impl_->bounds;
}
bool ModelScene::showsMirrored() const {
  return impl_->mirrored;
}
scene::SectionCurve ModelScene::sectionCurve() const {
  return impl_->result_scene ? impl_->result_scene->section() : scene::SectionCurve{};
}

void ModelScene::clearModel() {
  impl_->result_scene.reset();
  impl_->removePreview();
  impl_->has_model = false;
}

void ModelScene::setModel(const ShellModel& model, const Case& c) {
  auto& I = *impl_;
  clearModel();
  I.model = model;
  I.has_model = true;
  I.result_model_set = false;
  const auto& X = model.particles.position;
  vtkNew<vtkPoints> pts;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& x : X) {
    pts->InsertNextPoint(x.data());
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  }
  I.size = X.empty() ? 1.0 : std::max(norm(hi - lo), 1e-12);
  const double pad = 0.05 * I.size;
  for (int k = 0; k < 3; ++k) I.bounds[2 * k] = lo[k] - pad, I.bounds[2 * k + 1] = hi[k] + pad;
  // The full shape the result scene draws when it mirrors (same padding as the model's).
  I.full = scene::make_display_model(model, c.supports, true);
  I.full_bounds = I.bounds;
  for (const auto& x : I.full.position)
    for (int k = 0; k < 3; ++k) {
      I.full_bounds[2 * k] = std::min(I.full_bounds[2 * k], x[k] - pad);
      I.full_bounds[2 * k + 1] = std::max(I.full_bounds[2 * k + 1], x[k] + pad);
    }
  I.mirrored = false;
  vtkNew<vtkCellArray> tris;
  for (const auto& t : model.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    tris->InsertNextCell(3, ids);
  }
  I.region_names.clear();
  I.triangle_region.assign(model.triangles.size(), -1);
  for (const auto& [name, tris] : model.regions) {
    for (int t : tris)
      if (t >= 0 && std::size_t(t) < model.triangles.size())
        I.triangle_region[std::size_t(t)] = int(I.region_names.size());
    I.region_names.push_back(name);
  }
  I.surface->Initialize();
  I.surface->SetPoints(pts);
  I.surface->SetPolys(tris);
  I.surface->Modified();

  std::vector<int> all(X.size());
  for (std::size_t i = 0; i < X.size(); ++i) all[i] = int(i);
  const double particle_rgb[3] = {0.12, 0.12, 0.16};
  I.particles = I.track(all, false, particle_rgb, 4.0f);
  // Stress points carry no displacement: always shown in the reference configuration.
  auto sp_data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> sp;
  vtkNew<vtkCellArray> verts;
  for (const auto& x : model.stress_points.position) {
    verts->InsertNextCell(1);
    verts->InsertCellPoint(sp->InsertNextPoint(x.data()));
  }
  sp_data->SetPoints(sp);
  sp_data->SetVerts(verts);
  I.stress_points = point_actor(sp_data, 0.1, 0.55, 0.85, 2.5f);  // distinct from supports
  I.renderer->AddActor(I.stress_points);

  // Supports in the colours of the result scene (one table), with the same legend rows.
  std::map<std::string, std::pair<SupportType, std::string>> legend;  // name -> type, edges
  for (const auto& s : c.supports) {
    if (s.type == SupportType::Free) continue;
    const scene::SupportStyle st = scene::support_style(s.type);
    std::string where = s.edge;
    if (s.on == SupportTarget::Point) {  // the particle nearest to the point (as the core)
      int best = 0;
      for (std::size_t i = 1; i < X.size(); ++i)
        if (norm(X[i] - s.location) < norm(X[best] - s.location)) best = int(i);
      I.supports.push_back(I.track({best}, false, st.rgb, 12.0f));
      where = "point";
    } else {
      auto it = model.edges.find(s.edge);
      if (it == model.edges.end()) continue;
      I.supports.push_back(I.track(it->second, true, st.rgb, 8.0f));
    }
    auto& row = legend[st.name];
    row.first = s.type;
    row.second += (row.second.empty() ? "" : ", ") + where;
  }
  int row = 0;
  for (auto it = legend.rbegin(); it != legend.rend(); ++it, ++row) {
    const scene::SupportStyle st = scene::support_style(it->second.first);
    auto text = vtkSmartPointer<vtkTextActor>::New();
    text->SetInput(("\u25a0 " + it->first + ": " + it->second.second).c_str());
    vtkTextProperty* tp = text->GetTextProperty();
    tp->SetFontFamily(VTK_FONT_FILE);
    tp->SetFontFile(SHELLSPH_FONT_FILE);
    tp->SetFontSize(15);
    tp->SetColor(st.rgb[0] * 0.8, st.rgb[1] * 0.8, st.rgb[2] * 0.8);
    text->SetDisplayPosition(12, 12 + 22 * row);
    I.renderer->AddActor2D(text);
    I.legend.push_back(text);
  }
  I.displayed = X;
  for (const auto& p : c.outputs.probes) {
    int best = 0;
    double dmin = 1e300;
    for (std::size_t i = 0; i < X.size(); ++i)
      if (const double d = norm(X[i] - p.location); d < dmin) dmin = d, best = int(i);
    I.probes.push_back(I.track({best}, false, scene::kProbeRgb, 14.0f));
    auto label = name_label(p.name, 16, 0.8);
    I.renderer->AddActor(label);
    I.probe_labels.push_back(label);
  }
  // Names of the edges (at their middle particle) and regions (at the particle of the region
  // nearest to the mean of its triangles' corners), hidden until Overlays::names.
  const auto add_name = [&](const std::string& name, int anchor) {
    auto label = name_label(name, 13, 0.65);
    const Vec3& at = X[std::size_t(anchor)];
    label->SetPosition(at[0], at[1], at[2]);
    label->SetVisibility(false);
    I.renderer->AddActor(label);
    I.names.push_back(label);
    I.name_anchor.push_back(anchor);
  };
  for (const auto& [name, list] : model.edges)
    if (!list.empty()) add_name(name, list[list.size() / 2]);
  for (const auto& [name, tris] : model.regions) {
    if (tris.empty()) continue;
    Vec3 centre{0, 0, 0};
    for (int t : tris)
      for (int p : model.triangles[std::size_t(t)]) centre = centre + X[std::size_t(p)];
    centre = (1.0 / (3.0 * double(tris.size()))) * centre;
    int best = model.triangles[std::size_t(tris[0])][0];
    for (int t : tris)
      for (int p : model.triangles[std::size_t(t)])
        if (norm(X[std::size_t(p)] - centre) < norm(X[std::size_t(best)] - centre)) best = p;
    add_name(name, best);
  }
}

void ModelScene::showPreview(const Overlays& o) {
  auto& I = *impl_;
  if (!I.has_model) return;
  I.result_scene.reset();  // removes the result's actors
  I.mirrored = false;
  I.renderer->AddActor(I.surface_actor);
  I.surface_actor->SetVisibility(o.surface);
  I.move(I.particles, nullptr, 0);
  I.particles.actor->SetVisibility(o.particles);
  I.stress_points->SetVisibility(o.stress_points);
  for (auto& s : I.supports) s.actor->SetVisibility(o.supports);
  for (auto& l : I.legend) l->SetVisibility(o.supports);
  I.displayed = I.model.particles.position;
  I.move(I.picks, nullptr, 0);
  I.moveSelection();
  for (std::size_t k = 0; k < I.probes.size(); ++k) {
    I.move(I.probes[k], nullptr, 0);
    I.probes[k].actor->SetVisibility(o.probes);
    I.probe_labels[k]->SetPosition(I.probes[k].data->GetPoint(0));
    I.probe_labels[k]->SetVisibility(o.probes);
  }
  for (std::size_t k = 0; k < I.names.size(); ++k) {
    I.names[k]->SetPosition(I.displayed[std::size_t(I.name_anchor[k])].data());
    I.names[k]->SetVisibility(o.names);
  }
}

void ModelScene::fitBesideBar() {
  if (impl_->result_scene)
    impl_->result_scene->fit_beside_bar();
  else
    impl_->renderer->GetActiveCamera()->SetWindowCenter(0, 0);
}

scene::SceneState ModelScene::showFrame(const Frame& frame, const RunResult& run,
                                        scene::SceneOptions options, const Overlays& o) {
  auto& I = *impl_;
  if (!I.has_model) return {};
  if (!I.result_scene) {
    I.result_scene = std::make_unique<scene::Scene>(I.renderer);
    I.result_model_set = false;
  }
  if (!I.result_model_set) {
    I.result_scene->set_model(I.model, run);
    I.result_model_set = true;
  }
  options.show_probes = o.probes;
  options.show_supports = o.supports;
  options.show_undeformed = o.undeformed_outline;
  options.show_particles = o.particles;  // the result scene draws them, on every copy
  I.result_scene->show(frame, options, &run);
  const scene::SceneState state = I.result_scene->state();
  I.mirrored = state.mirror_copies > 1;
  // The result scene draws the surface, supports and probes; the point overlays stay ours.
  I.surface_actor->SetVisibility(false);
  for (auto& s : I.supports) s.actor->SetVisibility(false);
  for (auto& p : I.probes) p.actor->SetVisibility(false);
  for (auto& l : I.probe_labels) l->SetVisibility(false);
  for (auto& l : I.legend) l->SetVisibility(false);  // the result scene has its own legend
  for (auto& l : I.names) l->SetVisibility(false);   // names: on the preview
  I.particles.actor->SetVisibility(false);
  I.move(I.picks, &frame, state.warp_factor);
  I.displayed = I.model.particles.position;
  for (std::size_t i = 0; i < I.displayed.size() && i < frame.displacement.size(); ++i)
    I.displayed[i] = I.displayed[i] + state.warp_factor * frame.displacement[i];
  I.moveSelection();
  I.stress_points->SetVisibility(o.stress_points);
  return state;
}

void ModelScene::setPicks(const std::vector<int>& particles, const std::vector<int>& copies) {
  auto& I = *impl_;
  if (!I.has_model) return;
  if (I.picks.actor) I.renderer->RemoveActor(I.picks.actor);
  I.picks = {};
  I.pick_particles.clear();
  I.pick_copies.clear();
  for (std::size_t k = 0; k < particles.size(); ++k)
    if (const int p = particles[k]; p >= 0 && std::size_t(p) < I.model.particles.size()) {
      I.pick_particles.push_back(p);
      I.pick_copies.push_back(k < copies.size() ? copies[k] : 0);
    }
  if (I.pick_particles.empty()) return;
  I.picks = I.track(I.pick_particles, false, scene::kPickRgb, 13.0f);
  for (std::size_t k = 0; k < I.pick_particles.size(); ++k) {
    // On a mirrored copy: the copy's map of the displayed point (R (X + w u) + c, the copy's
    // displacement being R u); on the modelled part, or when no copies are shown, the point.
    Vec3 x = I.displayed[std::size_t(I.pick_particles[k])];
    const int copy = I.pick_copies[k];
    if (I.mirrored && copy > 0 && std::size_t(copy) < I.full.copies.size())
      x = I.full.copies[std::size_t(copy)].apply(x);
    I.picks.data->GetPoints()->SetPoint(vtkIdType(k), x.data());
  }
  I.picks.data->GetPoints()->Modified();
}

scene::PickedValue ModelScene::pick(int x, int y) const {
  auto& I = *impl_;
  scene::PickedValue none;
  if (!I.has_model || I.displayed.empty()) return none;
  if (I.result_scene) return I.result_scene->pick(x, y);
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.002);
  if (!picker->Pick(x, y, 0, I.renderer) || !picker->GetProp3D()) return none;
  double w[3];
  picker->GetPickPosition(w);
  const Vec3 at{w[0], w[1], w[2]};
  // The nearest particle as drawn; nothing when the hit is far from the surface (e.g. a glyph
  // off the model).
  int best = -1;
  double dmin = 1e300;
  for (std::size_t i = 0; i < I.displayed.size(); ++i)
    if (const double d = norm(I.displayed[i] - at); d < dmin) dmin = d, best = int(i);
  const double limit = std::max(2.0 * I.model.spacing, 0.02 * I.size);
  if (best < 0 || dmin > limit) return none;
  scene::PickedValue v;
  v.hit = true;
  v.particle = best;
  v.position = I.displayed[std::size_t(best)];
  v.reference = I.model.particles.position[std::size_t(best)];
  return v;
}

namespace {

// Distance from (px, py) to the screen segment a-b [px].
double segment_distance(double px, double py, const std::array<double, 2>& a,
                        const std::array<double, 2>& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  double s = len2 > 0 ? ((px - a[0]) * dx + (py - a[1]) * dy) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(px - (a[0] + s * dx), py - (a[1] + s * dy));
}

}  // namespace

PickedFeature ModelScene::featureAt(int x, int y, double tolerance_px) const {
  auto& I = *impl_;
  if (!I.has_model || I.displayed.empty()) return {};
  // Each edge particle once through the camera to display coordinates.
  std::map<int, std::array<double, 2>> screen;
  const auto project = [&](int p) {
    auto it = screen.find(p);
    if (it != screen.end()) return it->second;
    const Vec3& w = I.displayed[std::size_t(p)];
    I.renderer->SetWorldPoint(w[0], w[1], w[2], 1.0);
    I.renderer->WorldToDisplay();
    double d[3];
    I.renderer->GetDisplayPoint(d);
    return screen[p] = {d[0], d[1]};
  };
  PickedFeature best;
  best.distance_px = 1e300;
  for (const auto& [name, idx] : I.model.edges) {
    if (idx.empty()) continue;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      if (idx[k] < 0 || std::size_t(idx[k]) >= I.displayed.size()) continue;
      const auto a = project(idx[k]);
      const auto b = k + 1 < idx.size() ? project(idx[k + 1]) : a;
      if (const double d = segment_distance(x, y, a, b); d < best.distance_px) {
        best.kind = PickedFeature::Kind::Edge;
        best.name = name;
        best.distance_px = d;
      }
    }
  }
  if (best.kind == PickedFeature::Kind::Edge && best.distance_px <= tolerance_px) return best;
  if (const int r = I.regionAt(x, y); r >= 0) {
    PickedFeature f;
    f.kind = PickedFeature::Kind::Region;
    f.name = I.region_names[std::size_t(r)];
    return f;
  }
  return {};
}

void ModelScene::setSelection(const PickedFeature& f) {
  auto& I = *impl_;
  I.removeSelection();
  if (!I.has_model || f.kind == PickedFeature::Kind::None) return;
  std::vector<int> particles;  // drawn points (model particles)
  vtkNew<vtkCellArray> cells;
  if (f.kind == PickedFeature::Kind::Edge) {
    const auto it = I.model.edges.find(f.name);
    if (it == I.model.edges.end() || it->second.empty()) return;
    particles = it->second;
    cells->InsertNextCell(vtkIdType(particles.size()));
    for (std::size_t k = 0; k < particles.size(); ++k) cells->InsertCellPoint(vtkIdType(k));
    I.selection_anchor = particles[particles.size() / 2];
  } else {
    const auto it = I.model.regions.find(f.name);
    if (it == I.model.regions.end() || it->second.empty()) return;
    std::map<int, vtkIdType> local;  // model particle -> point of the drawn triangles
    Vec3 centre{0, 0, 0};
    for (int t : it->second) {
      vtkIdType ids[3];
      for (int k = 0; k < 3; ++k) {
        const int p = I.model.triangles[std::size_t(t)][std::size_t(k)];
        auto [at, added] = local.emplace(p, vtkIdType(particles.size()));
        if (added) particles.push_back(p), centre = centre + I.displayed[std::size_t(p)];
        ids[k] = at->second;
      }
      cells->InsertNextCell(3, ids);
    }
    // The second copy, off the other face: points n .. 2n - 1.
    const std::size_t n = particles.size(), triangles = it->second.size();
    const double lift = 2e-3 * I.size;
    I.selection_lift.assign(n, lift);
    I.selection_lift.resize(2 * n, -lift);
    for (std::size_t k = 0; k < n; ++k) particles.push_back(particles[k]);
    for (std::size_t t = 0; t < triangles; ++t) {
      vtkIdType npts = 0;
      const vtkIdType* ids = nullptr;
      cells->GetCellAtId(vtkIdType(t), npts, ids);
      const vtkIdType copy[3] = {ids[0] + vtkIdType(n), ids[1] + vtkIdType(n),
                                 ids[2] + vtkIdType(n)};
      cells->InsertNextCell(3, copy);
    }
    // The label at the region's particle nearest to the mean of its particles.
    centre = (1.0 / double(n)) * centre;
    double dmin = 1e300;
    for (int p : particles)
      if (const double d = norm(I.displayed[std::size_t(p)] - centre); d < dmin)
        dmin = d, I.selection_anchor = p;
  }
  Impl::Tracked& t = I.selection;
  t.data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetNumberOfPoints(vtkIdType(particles.size()));
  t.data->SetPoints(pts);
  if (f.kind == PickedFeature::Kind::Edge)
    t.data->SetLines(cells);
  else
    t.data->SetPolys(cells);
  t.particle = particles;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(t.data);
  mapper->ScalarVisibilityOff();
  t.actor = vtkSmartPointer<vtkActor>::New();
  t.actor->SetMapper(mapper);
  vtkProperty* prop = t.actor->GetProperty();
  prop->SetColor(scene::kSelectionRgb[0], scene::kSelectionRgb[1], scene::kSelectionRgb[2]);
  prop->SetLineWidth(7.0f);
  prop->RenderLinesAsTubesOn();
  if (f.kind == PickedFeature::Kind::Region) prop->SetOpacity(0.6);
  I.renderer->AddActor(t.actor);
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  label->SetInput(f.name.c_str());
  label->SetDisplayOffset(12, 12);
  vtkTextProperty* tp = label->GetTextProperty();
  tp->SetFontFamily(VTK_FONT_FILE);
  tp->SetFontFile(SHELLSPH_FONT_FILE);
  tp->SetFontSize(18);
  tp->BoldOn();
  tp->SetColor(0.05, 0.2, 0.0);
  tp->SetBackgroundColor(scene::kSelectionRgb[0], scene::kSelectionRgb[1], scene::kSelectionRgb[2]);
  tp->SetBackgroundOpacity(0.9);
  I.renderer->AddActor(label);
  I.selection_label = label;
  I.selected = f;
  I.moveSelection();
}

std::vector<std::string> ModelScene::nameLabels() const {
  std::vector<std::string> out;
  for (const auto& l : impl_->names) out.push_back(l->GetInput());
  return out;
}

bool ModelScene::namesShown() const {
  const auto& n = impl_->names;
  return !n.empty() && !impl_->result_scene && n.front()->GetVisibility();
}

PickedFeature ModelScene::selection() const {
  return impl_->selected;
}

std::string ModelScene::selectionLabel() const {
  return impl_->selection_label ? std::string(impl_->selection_label->GetInput()) : std::string();
}

Vec3 ModelScene::selectionAnchor() const {
  const auto& I = *impl_;
  return I.selection_anchor >= 0 ? I.displayed[std::size_t(I.selection_anchor)] : Vec3{0, 0, 0};
}

int ModelScene::pickParticle(int x, int y) const {
  const scene::PickedValue v = pick(x, y);
  return v.hit ? v.particle : -1;
}

Vec3 ModelScene::displayedPosition(int particle) const {
  const auto& I = *impl_;
  if (particle < 0 || std::size_t(particle) >= I.displayed.size()) return {0, 0, 0};
  return I.displayed[std::size_t(particle)];
}

}  // namespace shellsph::desktop
