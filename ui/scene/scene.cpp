#include "ui/scene/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkClipPolyData.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProp3D.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "core/model/errors.hpp"
#include "ui/scene/colour_maps.hpp"
#include "ui/scene/display_model.hpp"
#include "ui/scene/scene_parts.hpp"

namespace shellsph::scene {

double auto_warp_factor(double max_abs_u, double model_size, double fraction) {
  if (!(max_abs_u > 0) || !std::isfinite(max_abs_u) || !(model_size > 0)) return 1.0;
  const double raw = fraction * model_size / max_abs_u;
  if (raw <= 1.0) return 1.0;  // large displacements: true scale, never scaled down
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double nice = decade;
  for (double m : {2.0, 5.0, 10.0})
    if (m * decade <= raw * (1 + 1e-12)) nice = m * decade;
  return std::max(1.0, nice);
}

std::vector<double> zero_tick_labels(double lo, double hi, double min_gap) {
  const double span = hi - lo;
  if (!(lo < 0 && hi > 0) || !std::isfinite(span)) return {lo, hi};
  // Round steps are m x 10^k, m = 1, 2, 5: the one nearest to span / 5 (in ratio), then the
  // next larger ones until the multiples are min_gap apart.
  const double target = span / 5;
  double decade = std::pow(10.0, std::floor(std::log10(target)));
  const double mantissa[3] = {1, 2, 5};
  int m = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(std::log(mantissa[k] * decade / target)) <
        std::abs(std::log(mantissa[m] * decade / target)))
      m = k;
  if (std::abs(std::log(10 * decade / target)) < std::abs(std::log(mantissa[m] * decade / target)))
    m = 0, decade *= 10;
  for (int k = 0; mantissa[m] * decade < min_gap && k < 30; ++k)
    if (++m == 3) m = 0, decade *= 10;
  const double step = mantissa[m] * decade;
  std::vector<double> out{lo};
  for (long k = static_cast<long>(std::ceil(lo / step)); static_cast<double>(k) * step < hi; ++k) {
    const double v = static_cast<double>(k) * step;
    if (v - lo >= min_gap && hi - v >= min_gap) out.push_back(v);
  }
  out.push_back(hi);
  return out;
}

bool has_stability_mode(const RunResult& run) {
  return !run.stability.mode.displacement.empty();
}

std::string stability_mode_label(const StabilityReport& st) {
  std::string verdict = label_of(st.verdict);  // "Near-singular" -> "near-singular"
  for (char& c : verdict) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  char buf[160];
  const double lowest = st.lowest.empty() ? 0.0 : st.lowest.front();
  std::snprintf(buf, sizeof buf, "Stability mode (%s): lowest tangent eigenvalue %.4g N/m",
                verdict.c_str(), lowest);
  return buf;
}

struct Scene::Impl {
  vtkSmartPointer<vtkRenderer> renderer;  // held so that the destructor can always detach
  SceneGeometry geometry;                 // the model (copy 0)
  ShellModel model;                       // for the display model (mirror on/off)
  DisplayModel display;
  bool display_mirrored = false;
  bool display_built = false;
  std::string case_name;
  bool static_analysis = false;
  bool implicit_analysis = false;  // static by Newton: frames are its iterates, no steps
  std::string mode_label;          // stability_mode_label of the mode shown (empty: a frame)
  std::vector<ProbeInfo> probes;
  std::vector<SupportSpec> supports;
  bool has_model = false;
  bool bar_visible = true;
  bool zero_tick = false;             // the bar's labels: zero_tick_labels (scale_texts)
  double bar_lo = 0.0, bar_hi = 0.0;  // its range, display units
  double auto_warp = std::numeric_limits<double>::infinity();  // ratchets down per model
  Projection projection = Projection::Auto;
  SceneState state;
  FieldSelection field;
  std::vector<Vec3> displayed;  // displayed positions of the last show
  std::vector<double> values;   // field values (SI) of the last show, per displayed point
  SectionCurve section;
  std::string value_unit;  // display unit of the last show
  double value_scale = 1.0;

  vtkSmartPointer<vtkActor> surface = vtkSmartPointer<vtkActor>::New();
  vtkSmartPointer<vtkPolyDataMapper> mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  vtkSmartPointer<vtkActor> outline;
  vtkSmartPointer<vtkScalarBarActor> bar = vtkSmartPointer<vtkScalarBarActor>::New();
  vtkSmartPointer<vtkTextActor> bar_title = vtkSmartPointer<vtkTextActor>::New();
  vtkSmartPointer<vtkTextActor> bar_note = vtkSmartPointer<vtkTextActor>::New();
  vtkSmartPointer<vtkTextActor> caption = vtkSmartPointer<vtkTextActor>::New();
  Triad triad;
  std::vector<vtkSmartPointer<vtkProp>> annotations;  // rebuilt per frame
  std::vector<ScaledText> texts;  // caption, bar title, note and the annotations' texts
  unsigned long observer = 0;     // renderer StartEvent -> scale_texts, place_extrema
  // Min/max and probe markers and, for each, the displayed points it may sit on (the mirrored
  // copies of the extremum or of the probe's particle): the marker goes to the one nearest the
  // camera (place_markers).
  std::vector<ExtremumMarker> extrema;
  std::vector<std::vector<int>> extremum_candidates;
  std::vector<ProbeMarker> probe_marks;
  std::vector<std::vector<int>> probe_candidates;

  void add(vtkProp* p) { renderer->AddViewProp(p); }
  void clear_annotations() {
    for (auto& p : annotations) renderer->RemoveViewProp(p);
    annotations.clear();
    extrema.clear();
    extremum_candidates.clear();
    probe_marks.clear();
    probe_candidates.clear();
    state.probe_marker_at.clear();
    texts.resize(3);  // keep caption, bar title and note
  }
  void take(AnnotationProps a) {
    for (auto& p : a.props) annotations.push_back(p);
    for (auto& t : a.texts) texts.push_back(t);
  }
  void scale_texts();
  int nearest_to_camera(const std::vector<int>& candidates) const;
  void place_markers();
  void setup_props();
  void ensure_display(bool mirror);
  double warp_factor(const Frame& frame, const Warp& warp, const RunResult* run);
  std::vector<double> values_of(const Frame& f, const SceneOptions& o) const;
  std::pair<double, double> colour_range(const std::vector<double>& v, const SceneOptions& o,
                                         const RunResult* run) const;
  void update_annotations(const Frame& frame, const SceneOptions& o, vtkPolyData* shown);
  void update_caption(const Frame& frame, const SceneOptions& o);
  PickedValue picked(int displayed_index) const;
};

void style_text(vtkTextProperty* p, int size, bool bold) {
  p->SetFontFamily(VTK_FONT_FILE);
  p->SetFontFile(label_font_file());
  p->SetFontSize(size);
  p->SetBold(bold);
  p->SetItalic(false);
  p->SetShadow(false);
  p->SetColor(0.12, 0.12, 0.14);
}

void apply_default_background(vtkRenderer* renderer) {
  renderer->GradientBackgroundOn();
  renderer->SetBackground(0.68, 0.70, 0.74);   // bottom
  renderer->SetBackground2(0.96, 0.96, 0.97);  // top
}

void apply_default_lighting(vtkRenderer* renderer) {
  renderer->AutomaticLightCreationOff();
  renderer->RemoveAllLights();
  auto kit = vtkSmartPointer<vtkLightKit>::New();
  kit->AddLightsToRenderer(renderer);
}

void Scene::Impl::setup_props() {
  mapper->SetScalarModeToUsePointData();
  mapper->InterpolateScalarsBeforeMappingOn();  // crisp colour bands across large triangles
  surface->SetMapper(mapper);
  vtkProperty* p = surface->GetProperty();
  p->SetAmbient(0.15);
  p->SetDiffuse(0.85);
  p->SetSpecular(0.15);
  p->SetSpecularPower(40.0);
  p->SetInterpolationToGouraud();

  // The bar's own title is centred over the bar and gets clipped at the window edge when the
  // title is long: a separate right-aligned text actor carries it instead.
  bar->SetOrientationToVertical();
  bar->SetPosition(0.885, 0.12);
  bar->SetWidth(0.105);
  bar->SetHeight(0.72);
  bar->SetBarRatio(0.3);
  bar->SetMaximumNumberOfColors(256);
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.3g");
  bar->SetTextPositionToSucceedScalarBar();  // labels right of the bar
  bar->UnconstrainedFontSizeOn();
  bar->DrawTickLabelsOn();
  style_text(bar->GetLabelTextProperty(), 14);
  style_text(bar_title->GetTextProperty(), 16, true);
  bar_title->GetTextProperty()->SetJustificationToRight();
  bar_title->GetTextProperty()->SetVerticalJustificationToBottom();
  bar_title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar_title->SetPosition(0.985, 0.905);
  // The sign convention of the field, right under the bar's title.
  style_text(bar_note->GetTextProperty(), 13);
  bar_note->GetTextProperty()->SetJustificationToRight();
  bar_note->GetTextProperty()->SetVerticalJustificationToTop();
  bar_note->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar_note->SetPosition(0.985, 0.897);

  style_text(caption->GetTextProperty(), 15);
  caption->GetTextProperty()->SetLineSpacing(1.25);
  caption->GetTextProperty()->SetVerticalJustificationToTop();
  caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  caption->SetPosition(0.015, 0.975);
  texts = {{caption, 15, -1}, {bar_title, 16, -1}, {bar_note, 13, -1}};
}

namespace {
double text_scale(int width, int height) {
  return std::clamp(std::min(width / 1200.0, height / 800.0), 0.75, 1.5);
}
}  // namespace

double Scene::bar_left(int width, int height) {
  // The bar and its labels take 10.5 % of the width, but at least 95 px at the font scale: on a
  // narrow view (the GUI's, 485 px) labels such as "-91.8" otherwise lose their last digits at
  // the right edge. Its right edge stays at 99 %.
  const double s = text_scale(width, height);
  return 0.99 - (width > 0 ? std::clamp(95.0 * s / width, 0.105, 0.35) : 0.105);
}

void Scene::fit_beside_bar() {
  Impl& d = *impl_;
  vtkCamera* cam = d.renderer->GetActiveCamera();
  cam->SetWindowCenter(0.0, 0.0);
  if (!d.bar_visible || d.state.zero_field || d.displayed.empty()) return;  // no bar drawn
  const int* size = d.renderer->GetSize();
  const int w = std::max(size[0], 1), h = std::max(size[1], 1);
  // Normalised device x of the displayed points (-1 left edge .. 1 right edge), centred view.
  vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(double(w) / h, -1, 1);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto extend = [&](const double* x) {
    const double in[4] = {x[0], x[1], x[2], 1.0};
    double out[4];
    m->MultiplyPoint(in, out);
    if (!(out[3] > 0)) return;  // behind the camera
    lo = std::min(lo, out[0] / out[3]), hi = std::max(hi, out[0] / out[3]);
  };
  for (const Vec3& x : d.displayed) extend(x.data());
  // The 3D annotations reach past the surface (support glyphs, markers): their boxes' corners.
  for (const auto& p : d.annotations) {
    auto* p3 = vtkProp3D::SafeDownCast(p);
    if (!p3 || !p3->GetVisibility()) continue;
    const double* b = p3->GetBounds();
    if (!b || !(b[1] >= b[0])) continue;
    for (int k = 0; k < 8; ++k) {
      const double c[3] = {b[k & 1], b[2 + ((k >> 1) & 1)], b[4 + ((k >> 2) & 1)]};
      extend(c);
    }
  }
  if (!(hi >= lo)) return;
  const double margin = 0.04;  // 2 % of the width
  const double right = 2 * bar_left(w, h) - 1 - margin, left = -1 + margin;
  double shift = 0.07;  // a little to the left, away from the bar
  if (hi - shift > right) shift = hi - right;
  if (lo - shift < left && hi - lo > right - left) {
    // Too wide for the part left of the bar: zoom out (NDC scale about the centre) to fit it.
    const double k = (right - left) / (hi - lo);
    cam->Zoom(k);
    shift = k * hi - right;
  } else if (lo - shift < left) {
    shift = std::max(0.0, lo - left);  // fits: as far left as the left margin allows
  }
  cam->SetWindowCenter(shift, 0.0);
}

void Scene::Impl::scale_texts() {
  const int* size = renderer->GetSize();
  const double s = text_scale(size[0], size[1]);
  // Legend rows start right of the orientation triad.
  const int legend_x = triad.renderer ? static_cast<int>(triad_width_px(size) + 8 * s) : 0;
  for (ScaledText& t : texts) {
    t.actor->GetTextProperty()->SetFontSize(static_cast<int>(std::lround(t.base_size * s)));
    if (t.legend_row >= 0)
      t.actor->SetDisplayPosition(legend_x + static_cast<int>(12 * s),
                                  static_cast<int>((10 + 22 * t.legend_row) * s));
  }
  bar->GetLabelTextProperty()->SetFontSize(static_cast<int>(std::lround(14 * s)));
  const double left = bar_left(size[0], size[1]);
  bar->SetPosition(left, 0.12);
  bar->SetWidth(0.99 - left);
  // A two-signed range: labels at round values with 0 among them, 1.4 label heights apart on
  // the bar (its colours take about 0.9 of its 72 % of the height).
  bar->SetUseCustomLabels(zero_tick);
  if (zero_tick) {
    const double bar_px = 0.9 * 0.72 * (size[1] > 0 ? size[1] : 800);
    const double gap = 1.4 * 14 * s / bar_px * (bar_hi - bar_lo);
    auto labels = vtkSmartPointer<vtkDoubleArray>::New();
    for (double v : zero_tick_labels(bar_lo, bar_hi, gap)) labels->InsertNextValue(v);
    bar->SetCustomLabels(labels);
  }
  // The bar's title and the sign note are right-aligned at 98.5 % of the width: on a narrow
  // view (the GUI's, beside its docks) a long one would run past the left edge, so its font
  // shrinks until it fits 97 % of the width.
  if (renderer->GetVTKWindow())
    for (vtkTextActor* a : {bar_title.Get(), bar_note.Get()}) {
      vtkTextProperty* tp = a->GetTextProperty();
      double wh[2] = {0, 0};
      for (int k = 0; k < 10 && tp->GetFontSize() > 8; ++k) {
        a->GetSize(renderer, wh);
        if (wh[0] <= 0.97 * size[0]) break;
        const int fit = static_cast<int>(tp->GetFontSize() * 0.97 * size[0] / wh[0]);
        tp->SetFontSize(std::max(8, std::min(tp->GetFontSize() - 1, fit)));
      }
    }
  sync_triad(triad, renderer);
}

int Scene::Impl::nearest_to_camera(const std::vector<int>& candidates) const {
  vtkCamera* cam = renderer->GetActiveCamera();
  double eye[3], dop[3];
  cam->GetPosition(eye);
  cam->GetDirectionOfProjection(dop);
  int best = -1;
  double best_depth = 0.0;
  for (int i : candidates) {  // the first wins ties (the modelled part, listed first)
    const Vec3& x = displayed[static_cast<std::size_t>(i)];
    const double depth =
        (x[0] - eye[0]) * dop[0] + (x[1] - eye[1]) * dop[1] + (x[2] - eye[2]) * dop[2];
    if (best < 0 || depth < best_depth - 1e-9 * display.size) best = i, best_depth = depth;
  }
  return best;
}

void Scene::Impl::place_markers() {
  // A mirrored shape has each extremum and each probe on several copies; the one the modelled
  // part carries can be out of sight (the roof's quarter behind the crest in the iso view). A
  // marker goes to the copy nearest the camera along the view direction, so it sits on what
  // the user sees.
  for (std::size_t k = 0; k < extrema.size(); ++k) {
    const int best = nearest_to_camera(extremum_candidates[k]);
    if (best < 0) continue;
    extrema[k].position = displayed[static_cast<std::size_t>(best)];
    extrema[k].handle.move(extrema[k].position);
    (extrema[k].is_max ? state.max_marker : state.min_marker) = picked(best);
  }
  state.probe_marker_at.resize(probe_marks.size());
  for (std::size_t k = 0; k < probe_marks.size(); ++k) {
    const int best = nearest_to_camera(probe_candidates[k]);
    if (best < 0) continue;
    probe_marks[k].position = displayed[static_cast<std::size_t>(best)];
    probe_marks[k].handle.move(probe_marks[k].position);
    state.probe_marker_at[k] = picked(best);
  }
}

Scene::Scene(vtkRenderer* renderer) : impl_(std::make_unique<Impl>()) {
  require(renderer != nullptr, "scene", "renderer must not be null");
  impl_->renderer = renderer;
  impl_->setup_props();
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetClientData(impl_.get());
  callback->SetCallback([](vtkObject*, unsigned long, void* impl, void*) {
    static_cast<Impl*>(impl)->scale_texts();
    static_cast<Impl*>(impl)->place_markers();
  });
  impl_->observer = renderer->AddObserver(vtkCommand::StartEvent, callback);
  apply_default_lighting(renderer);
}

Scene::~Scene() {
  Impl& d = *impl_;
  d.renderer->RemoveObserver(d.observer);
  d.clear_annotations();
  d.renderer->RemoveViewProp(d.surface);
  d.renderer->RemoveViewProp(d.bar);
  d.renderer->RemoveViewProp(d.bar_title);
  d.renderer->RemoveViewProp(d.bar_note);
  d.renderer->RemoveViewProp(d.caption);
  if (d.outline) d.renderer->RemoveViewProp(d.outline);
  remove_triad(d.triad);
}

void Scene::set_model(const ShellModel& model, const RunResult& run) {
  Impl& d = *impl_;
  const ParticleSet& ps = model.particles;
  require(ps.size() > 0, "model", "has no particles");
  require(!model.triangles.empty(), "model.triangles", "the model has no surface triangulation");
  d.model = model;
  d.geometry =
      SceneGeometry{ps.position, ps.normal, model.triangles, model.edges, 1.0, model.spacing};
  Vec3 lo = ps.position[0], hi = ps.position[0];
  for (const Vec3& x : ps.position)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  d.geometry.size = std::max(norm(hi - lo), 1e-12);
  d.case_name = run.input.name;
  d.static_analysis = run.input.analysis.type == AnalysisType::Static;
  d.implicit_analysis =
      d.static_analysis && run.input.analysis.static_method == StaticMethod::Implicit;
  d.probes = run.probes;
  d.supports = run.input.supports;
  d.display_built = false;
  d.auto_warp = std::numeric_limits<double>::infinity();
  d.has_model = true;
}

void Scene::Impl::ensure_display(bool mirror) {
  if (display_built && display_mirrored == mirror) return;
  display = make_display_model(model, supports, mirror);
  display_mirrored = mirror;
  display_built = true;
  if (outline) renderer->RemoveViewProp(outline);
  SceneGeometry g = geometry;
  g.position = display.position;
  g.normal = display.normal;
  g.triangles = display.triangles;
  outline = make_outline(g);
}

double Scene::Impl::warp_factor(const Frame& frame, const Warp& warp, const RunResult* run) {
  if (state.stability_mode && warp.mode == WarpMode::Auto) {
    // The mode is normalised (largest displacement one spacing): shown as it is, and the run's
    // factor is left alone.
    state.warp_basis = "mode";
    return 1.0;
  }
  switch (warp.mode) {
    case WarpMode::True:
      state.warp_basis = "true";
      return 1.0;
    case WarpMode::Factor:
      require(warp.factor >= 0 && std::isfinite(warp.factor), "warp.factor",
              "must be a finite number >= 0, got " + std::to_string(warp.factor));
      state.warp_basis = "user";
      return warp.factor;
    case WarpMode::Auto:
      break;
  }
  require(warp.auto_fraction > 0 && warp.auto_fraction <= 1, "warp.auto_fraction",
          "must be in (0, 1], got " + std::to_string(warp.auto_fraction));
  double umax = max_displacement({frame});
  if (run) umax = std::max(umax, max_displacement(run->frames));
  state.warp_basis = run ? "run" : "frame";
  // One factor per model: it only ever decreases (a live run growing its displacements gets a
  // few 1-2-5 steps down, never a jump up; playback of a finished run never changes it).
  auto_warp = std::min(auto_warp, auto_warp_factor(umax, display.size, warp.auto_fraction));
  return auto_warp;
}

std::vector<double> Scene::Impl::values_of(const Frame& f, const SceneOptions& o) const {
  std::vector<double> v = displayed_values(display, f, o.field);
  if (o.smooth > 0 && is_resultant(o.field.field))
    v = smooth_values(v, display.triangles, o.smooth);
  return v;
}

std::pair<double, double> Scene::Impl::colour_range(const std::vector<double>& v,
                                                    const SceneOptions& o,
                                                    const RunResult* run) const {
  if (o.range.mode == RangeMode::User) {
    require(o.range.user_min < o.range.user_max, "range", "user minimum must be below the maximum");
    return {o.range.user_min, o.range.user_max};
  }
  std::pair<double, double> r = value_range(v);
  if (o.range.mode == RangeMode::WholeRun && run)
    for (const Frame& f : run->frames) {
      const auto fr = value_range(values_of(f, o));
      r = {std::min(r.first, fr.first), std::max(r.second, fr.second)};
    }
  const double scale = std::max(std::abs(r.first), std::abs(r.second));
  for (double* x : {&r.first, &r.second})  // round-off "zeros" (1e-14 Pa) would label as such
    if (std::abs(*x) < 1e-9 * scale) *x = 0.0;
  const bool diverging = o.colour_map == ColourMapChoice::CoolToWarm ||
                         (o.colour_map == ColourMapChoice::Automatic && state.signed_field);
  // Signed fields with both signs: the data range [min, max], as ParaView and PrePoMax show it;
  // white stays at zero (the lookup table takes the part of the map the range covers). One-signed
  // fields keep their own side only ([min, 0] or [0, max]) and the matching half of the map.
  if (diverging && r.second <= 0 && r.first < 0) {
    r.second = 0;
  } else if (diverging && r.first >= 0 && r.second > 0) {
    r.first = 0;
  }
  if (r.second - r.first <= 1e-12 * std::max(std::abs(r.second), std::abs(r.first))) {
    const double dd = r.second != 0 ? 0.01 * std::abs(r.second) : 1.0;  // constant field
    r = {r.first - dd, r.second + dd};
  }
  return r;
}

void Scene::show(const Frame& frame, const SceneOptions& o, const RunResult* run) {
  Impl& d = *impl_;
  require(d.has_model, "scene", "set_model must be called before show");
  const std::size_t n = d.geometry.position.size();
  require(frame.displacement.size() == n, "frame.displacement",
          "has " + std::to_string(frame.displacement.size()) + " entries, the model has " +
              std::to_string(n) + " particles");
  require(o.bands == 0 || (o.bands >= 2 && o.bands <= 64), "bands",
          "must be 0 (smooth) or 2..64, got " + std::to_string(o.bands));
  require(o.smooth >= 0 && o.smooth <= 50, "smooth",
          "must be 0..50 passes, got " + std::to_string(o.smooth));
  const FieldInfo info = field_info(o.field);
  {
    const std::vector<double> base = field_values(frame, o.field, d.model.particles.thickness);
    require(base.size() == n, "frame", "field '" + info.key + "' has the wrong size");
  }
  if (d.display_built && d.display_mirrored != o.mirror)  // another shape: another factor
    d.auto_warp = std::numeric_limits<double>::infinity();
  d.ensure_display(o.mirror);
  d.field = o.field;
  d.projection = o.projection;

  d.state = SceneState{};
  d.state.stability_mode = run && &frame == &run->stability.mode;
  d.mode_label = d.state.stability_mode ? stability_mode_label(run->stability) : std::string();
  // The run's frames say nothing about the mode's amplitude or range.
  const RunResult* frames_of = d.state.stability_mode ? nullptr : run;
  d.state.signed_field = info.is_signed;
  d.state.warp_factor = d.warp_factor(frame, o.warp, frames_of);
  d.state.mirror_copies = static_cast<int>(d.display.copies.size());
  for (const SymmetryPlane& p : d.display.planes) d.state.mirror_planes.push_back(p.description);
  d.values = d.values_of(frame, o);
  d.state.smoothed = o.smooth > 0 && is_resultant(o.field.field);
  const auto vr = value_range(d.values);
  d.state.min_value = vr.first;
  d.state.max_value = vr.second;
  bool zero = true;
  for (double v : d.values) zero = zero && (!std::isfinite(v) || v == 0.0);
  d.state.zero_field = zero && o.range.mode != RangeMode::User;
  const auto range = d.colour_range(d.values, o, frames_of);
  d.state.range_min = range.first;
  d.state.range_max = range.second;
  const DisplayUnit du =
      display_unit(info.unit, std::max(std::abs(range.first), std::abs(range.second)));
  d.state.display_unit = du.unit;
  d.state.display_scale = du.scale;
  d.state.field_label = info.label + " [" + du.unit + "]";
  d.value_unit = du.unit;
  d.value_scale = du.scale;

  const std::vector<Vec3> u = displayed_displacements(d.display, frame);
  const std::size_t nd = d.display.position.size();
  d.displayed.resize(nd);
  for (std::size_t i = 0; i < nd; ++i)
    d.displayed[i] = d.display.position[i] + d.state.warp_factor * u[i];

  SceneGeometry shown = d.geometry;
  shown.position = d.display.position;
  shown.normal = d.display.normal;
  shown.triangles = d.display.triangles;
  auto poly = make_surface(shown, u, d.state.warp_factor);
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetName(info.key.c_str());
  scalars->SetNumberOfValues(static_cast<vtkIdType>(nd));
  for (std::size_t i = 0; i < nd; ++i)  // display units, so that the bar labels read well
    scalars->SetValue(static_cast<vtkIdType>(i),
                      std::isfinite(d.values[i]) ? d.values[i] * du.scale : NAN);
  poly->GetPointData()->SetScalars(scalars);
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(poly);
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOff();
  normals->SplittingOff();
  normals->ConsistencyOff();  // the triangles are already oriented (CCW from the normal)
  normals->Update();
  vtkSmartPointer<vtkPolyData> surface_data = normals->GetOutput();
  d.section = {};
  if (o.section.enabled) {
    require(norm(o.section.normal) > 0, "section.normal", "must not be zero");
    d.section = section_curve(d.display.position, d.display.triangles, d.values, o.section);
    if (o.section.clip) {
      // Clip the displayed (deformed) shape: keep the side opposite to the plane's normal.
      auto plane = vtkSmartPointer<vtkPlane>::New();
      plane->SetOrigin(o.section.origin[0], o.section.origin[1], o.section.origin[2]);
      plane->SetNormal(-o.section.normal[0], -o.section.normal[1], -o.section.normal[2]);
      auto clip = vtkSmartPointer<vtkClipPolyData>::New();
      clip->SetInputData(surface_data);
      clip->SetClipFunction(plane);
      clip->Update();
      surface_data = clip->GetOutput();
      d.state.clipped = true;
    }
  }

  const bool diverging = o.colour_map == ColourMapChoice::CoolToWarm ||
                         (o.colour_map == ColourMapChoice::Automatic && info.is_signed);
  const double lo = range.first * du.scale, hi = range.second * du.scale;
  const int entries = o.bands > 0 ? o.bands : 256;
  vtkSmartPointer<vtkLookupTable> lut;
  if (diverging) {  // the part of the diverging map this range covers (white = zero)
    const double a = std::max(std::abs(lo), std::abs(hi));
    const bool user = o.range.mode == RangeMode::User;
    lut = make_cool_to_warm(entries, user ? 0.0 : 0.5 + 0.5 * lo / a,
                            user ? 1.0 : 0.5 + 0.5 * hi / a);
  } else {
    lut = make_viridis(entries);
  }
  lut->SetTableRange(lo, hi);
  d.mapper->SetInputData(surface_data);
  d.mapper->SetLookupTable(lut);
  d.mapper->SetScalarRange(lo, hi);
  d.mapper->SetScalarVisibility(!d.state.zero_field);
  d.surface->GetProperty()->SetColor(0.80, 0.82, 0.86);  // zero field: neutral grey
  d.bar->SetLookupTable(lut);
  d.bar->SetMaximumNumberOfColors(entries);
  d.bar->SetNumberOfLabels(o.bands > 0 && o.bands <= 10 ? o.bands + 1 : 5);
  // Bands keep their edges as labels; a continuous two-signed bar gets a 0 (scale_texts).
  d.zero_tick = o.bands <= 0 && lo < 0 && hi > 0;
  d.bar_lo = lo, d.bar_hi = hi;
  d.bar_title->SetInput(d.state.zero_field ? (info.label + ": 0 everywhere").c_str()
                                           : d.state.field_label.c_str());

  d.add(d.surface);
  d.bar_visible = o.show_scalar_bar;
  if (o.show_scalar_bar && !d.state.zero_field)
    d.add(d.bar);
  else
    d.renderer->RemoveViewProp(d.bar);
  if (o.show_scalar_bar) {
    d.add(d.bar_title);
    d.bar_note->SetInput(info.sign_note.c_str());
    if (!info.sign_note.empty())
      d.add(d.bar_note);
    else
      d.renderer->RemoveViewProp(d.bar_note);
  } else {
    d.renderer->RemoveViewProp(d.bar_title);
    d.renderer->RemoveViewProp(d.bar_note);
  }
  if (o.show_undeformed)
    d.add(d.outline);
  else
    d.renderer->RemoveViewProp(d.outline);
  if (o.show_triad)
    add_triad(d.triad, d.renderer);
  else
    remove_triad(d.triad);

  d.update_annotations(frame, o, surface_data);
  d.update_caption(frame, o);
}

void Scene::Impl::update_annotations(const Frame& frame, const SceneOptions& o,
                                     vtkPolyData* shown) {
  clear_annotations();
  const int np = display.particles;
  if (o.show_probes && !probes.empty()) {
    std::vector<ProbeMarker> markers;
    for (const ProbeInfo& p : probes) {
      if (p.particle < 0 || p.particle >= np) continue;
      markers.push_back({p.name, displayed[p.particle], {}});
      std::vector<int> at;  // the probe's particle on every copy (the modelled part first)
      for (std::size_t k = 0; k < display.copies.size(); ++k)
        at.push_back(static_cast<int>(k) * np + p.particle);
      probe_candidates.push_back(std::move(at));
    }
    take(make_probe_markers(markers, geometry.size));
    state.probe_markers = static_cast<int>(markers.size());
    probe_marks = std::move(markers);
  }
  if (o.show_supports && !supports.empty()) {
    std::set<std::string> mirrored_edges;  // symmetry edges inside the full shape: not drawn
    for (const SymmetryPlane& p : display.planes) mirrored_edges.insert(p.edge);
    SceneGeometry g = geometry;
    g.position = display.position;
    g.normal = display.normal;
    int drawn = 0;
    take(make_support_glyphs(g, supports, displayed, static_cast<int>(display.copies.size()), np,
                             mirrored_edges, drawn));
    state.support_glyphs = drawn;
  }
  // Minimum and maximum over the displayed surface (the modelled part wins ties).
  int imin = -1, imax = -1;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    if (imin < 0 || values[i] < values[imin]) imin = static_cast<int>(i);
    if (imax < 0 || values[i] > values[imax]) imax = static_cast<int>(i);
  }
  if (imin >= 0) state.min_at = picked(imin), state.max_at = picked(imax);
  if (o.show_extrema && imin >= 0 && !state.zero_field) {
    std::vector<ExtremumMarker> marks;
    char buf[96];
    const double big = std::max(std::abs(values[imin]), std::abs(values[imax]));
    auto shown = [&](double v) {  // round-off zeros (1e-32 mm) read as 0
      return std::abs(v) < 1e-9 * big ? 0.0 : v * value_scale;
    };
    // A zero end of a one-signed field (a clamped edge of a sagging plate) says nothing.
    // The displayed points that carry the extremum value (its mirrored copies).
    auto copies_of = [&](int e) {
      std::vector<int> at;
      for (std::size_t i = 0; i < values.size(); ++i)
        if (std::abs(values[i] - values[e]) <= 1e-12 * big) at.push_back(static_cast<int>(i));
      return at;
    };
    if (shown(values[imax]) != 0.0 || shown(values[imin]) == 0.0) {
      std::snprintf(buf, sizeof buf, "max %.3g %s", shown(values[imax]), value_unit.c_str());
      marks.push_back({buf, displayed[imax], true, {}});
      extremum_candidates.push_back(copies_of(imax));
    }
    if (values[imin] != values[imax] && shown(values[imin]) != 0.0) {
      std::snprintf(buf, sizeof buf, "min %.3g %s", shown(values[imin]), value_unit.c_str());
      marks.push_back({buf, displayed[imin], false, {}});
      extremum_candidates.push_back(copies_of(imin));
    }
    take(make_extremum_markers(marks, display.size));
    extrema = std::move(marks);
  }
  place_markers();
  // Local directions and principal directions: glyphs at sample points of the displayed shape,
  // turned with the displayed rotation (warp factor x rotation vector).
  const bool principal = is_principal(o.field.field) && o.show_principal_directions;
  if (o.show_local_axes || principal) {
    // Both at once: arrows and principal lines at alternate sample points (at the same point
    // the arrows, dark and longer, would cover the lines), twice as many points for as many of
    // each.
    const bool both = o.show_local_axes && principal;
    const std::vector<int> sample =
        sample_points(displayed, display.size / (both ? 14.0 * std::sqrt(2.0) : 14.0));
    const std::vector<Vec3> rot = displayed_rotations(display, frame);
    std::vector<double> angle;
    if (principal) {
      const std::vector<double> base = principal_angles(frame, o.field, model.particles.thickness);
      for (std::size_t k = 0; k < display.copies.size(); ++k)
        for (double a : base) angle.push_back(display.copies[k].s1 * display.copies[k].s2 * a);
    }
    std::vector<DirectionGlyph> dirs;
    for (std::size_t k = 0; k < sample.size(); ++k) {
      const int i = sample[k];
      const Vec3 r = state.warp_factor * rot[i];
      const Vec3 t1 = rotate(r, display.tangent1[i]), t2 = rotate(r, display.tangent2[i]);
      const Vec3 nn = rotate(r, display.normal[i]);
      if (o.show_local_axes && (!both || k % 2 == 1)) {
        dirs.push_back({displayed[i], t1, nn, 1}), dirs.push_back({displayed[i], t2, nn, 2});
        ++state.local_axis_glyphs;
      }
      if (principal && (!both || k % 2 == 0)) {
        const double a = angle[i];
        dirs.push_back({displayed[i], std::cos(a) * t1 + std::sin(a) * t2, nn, 0});
        ++state.principal_glyphs;
      }
    }
    int rows = 0;  // the legend row above the support legend
    for (const ScaledText& t : texts) rows += t.legend_row >= 0;
    take(make_direction_glyphs(dirs, display.size, o.show_local_axes ? rows : -1));
  }
  if ((o.iso_lines || o.bands > 0) && !state.zero_field && o.iso_lines) {
    const int levels = o.bands > 0 ? o.bands - 1 : 9;  // interior band edges
    take(make_iso_lines(shown, state.range_min * value_scale, state.range_max * value_scale,
                        levels));
    state.iso_line_levels = levels;
  }
  if (o.show_particles) {
    // On every copy; a clipped view keeps the dots on the side it keeps (as vtkClipPolyData).
    std::vector<Vec3> dots;
    for (const Vec3& x : displayed)
      if (!state.clipped || dot(x - o.section.origin, o.section.normal) <= 1e-9 * display.size)
        dots.push_back(x);
    take(make_points(dots, {0.12, 0.12, 0.16}, 4.0));
    state.particle_dots = static_cast<int>(dots.size());
  }
  if (o.section.enabled && section.points.size() > 1) {
    // The cut line on the displayed (deformed) shape: the section of the displayed points.
    SectionPlane p = o.section;
    const SectionCurve cut = section_curve(displayed, display.triangles, values, p);
    take(make_polyline(cut.points, {0.05, 0.05, 0.05}, 3.0));
  }
  for (auto& p : annotations) add(p);
}

PickedValue Scene::Impl::picked(int i) const {
  PickedValue v;
  if (i < 0 || i >= static_cast<int>(displayed.size())) return v;
  v.hit = true;
  v.particle = display.source(i);
  v.copy = display.copy_of(i);
  v.position = displayed[i];
  v.reference = display.position[i];
  v.value = values[i];
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s = %.4g %s at (%.4g, %.4g, %.4g) m, particle %d%s",
                field_info(field).key.c_str(), v.value * value_scale, value_unit.c_str(),
                v.reference[0], v.reference[1], v.reference[2], v.particle,
                v.copy > 0 ? " (mirrored)" : "");
  v.text = buf;
  return v;
}

PickedValue Scene::value_at(const Vec3& world) const {
  const Impl& d = *impl_;
  int best = -1;
  double dmin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < d.displayed.size(); ++i)
    if (const double dist = norm(d.displayed[i] - world); dist < dmin)
      dmin = dist, best = static_cast<int>(i);
  return d.picked(best);
}

PickedValue Scene::pick(int x, int y) const {
  const Impl& d = *impl_;
  if (d.displayed.empty()) return {};
  auto picker = vtkSmartPointer<vtkCellPicker>::New();
  picker->SetTolerance(0.002);
  picker->PickFromListOn();
  picker->AddPickList(d.surface);
  if (!picker->Pick(x, y, 0, d.renderer)) return {};
  double p[3];
  picker->GetPickPosition(p);
  return value_at({p[0], p[1], p[2]});
}

SectionCurve Scene::section() const {
  return impl_->section;
}

void Scene::Impl::update_caption(const Frame& frame, const SceneOptions& o) {
  if (!o.show_caption) {
    renderer->RemoveViewProp(caption);
    return;
  }
  char line[200];
  std::string text = case_name.empty() ? std::string() : case_name + "\n";
  if (state.stability_mode)
    text += mode_label + "\nMode shape, largest displacement one particle spacing\n";
  else if (implicit_analysis)  // the frames are Newton's iterates
    std::snprintf(line, sizeof line, "Static, Newton iteration %ld\n", frame.step);
  else if (static_analysis)  // the time of a quasi-static iteration is a pseudo-time: say so
    std::snprintf(line, sizeof line, "Static, iteration step %ld\n", frame.step);
  else
    std::snprintf(line, sizeof line, "t = %.4g s   (step %ld)\n", frame.time, frame.step);
  text += line;
  if (state.warp_factor == 1.0)
    text += "Deformation: true scale";
  else {
    std::snprintf(line, sizeof line, "Deformation scale: %g \u00d7", state.warp_factor);
    text += line;
  }
  if (!state.mirror_planes.empty()) {
    text += "\nMirrored about ";
    for (std::size_t k = 0; k < state.mirror_planes.size(); ++k)
      text += (k ? ", " : "") + state.mirror_planes[k];
  }
  if (state.smoothed) text += "\nSmoothed for presentation (not the computed values)";
  if (state.clipped) text += "\nClipped at " + describe(o.section);
  caption->SetInput(text.c_str());
  add(caption);
}

void Scene::reset_camera(CameraView view) {
  Impl& d = *impl_;
  vtkCamera* cam = d.renderer->GetActiveCamera();
  // Direction from the focal point to the camera, and the view-up vector.
  Vec3 dir{1, -1, 0.8}, up{0, 0, 1};
  switch (view) {
    case CameraView::Iso:
      break;
    case CameraView::Top:
      dir = {0, 0, 1}, up = {0, 1, 0};
      break;
    case CameraView::Bottom:
      dir = {0, 0, -1}, up = {0, 1, 0};
      break;
    case CameraView::Front:
      dir = {0, -1, 0};
      break;
    case CameraView::Back:
      dir = {0, 1, 0};
      break;
    case CameraView::Left:
      dir = {-1, 0, 0};
      break;
    case CameraView::Right:
      dir = {1, 0, 0};
      break;
  }
  const bool parallel = d.projection == Projection::Parallel ||
                        (d.projection == Projection::Auto && view != CameraView::Iso);
  cam->SetFocalPoint(0, 0, 0);
  cam->SetPosition(dir[0], dir[1], dir[2]);
  cam->SetViewUp(up[0], up[1], up[2]);
  cam->SetParallelProjection(parallel);
  cam->SetViewAngle(30.0);
  d.renderer->ResetCamera();
  // A parallel fit is tighter than a perspective one (it frames the bounding sphere exactly).
  cam->Zoom(parallel ? 0.92 : 1.1);
  fit_beside_bar();  // the model left of the scalar bar
  d.renderer->ResetCameraClippingRange();
  d.state.parallel_projection = parallel;
  d.place_markers();
}

const SceneState& Scene::state() const {
  return impl_->state;
}

Projection projection_from_string(const std::string& name) {
  if (name == "auto") return Projection::Auto;
  if (name == "parallel") return Projection::Parallel;
  if (name == "perspective") return Projection::Perspective;
  throw InputError("--projection",
                   "unknown projection '" + name + "'; allowed: auto, parallel, perspective");
}

CameraView camera_view_from_string(const std::string& name) {
  static const std::pair<const char*, CameraView> kViews[] = {
      {"iso", CameraView::Iso},     {"top", CameraView::Top},   {"bottom", CameraView::Bottom},
      {"front", CameraView::Front}, {"back", CameraView::Back}, {"left", CameraView::Left},
      {"right", CameraView::Right}, {"side", CameraView::Right}};
  for (const auto& [key, view] : kViews)
    if (name == key) return view;
  throw InputError("--camera", "unknown camera '" + name +
                                   "'; allowed: iso, top, bottom, front, back, left, right, side");
}

const char* to_string(CameraView v) {
  switch (v) {
    case CameraView::Top:
      return "top";
    case CameraView::Bottom:
      return "bottom";
    case CameraView::Front:
      return "front";
    case CameraView::Back:
      return "back";
    case CameraView::Left:
      return "left";
    case CameraView::Right:
      return "right";
    case CameraView::Iso:
      break;
  }
  return "iso";
}

}  // namespace shellsph::scene
