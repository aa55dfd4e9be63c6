#pragma once
// The 3D scene of one frame of a run: the deformed mid-surface as a smooth triangulated surface
// coloured by a field, with a scalar bar, the faint undeformed outline, probe markers and
// support glyphs. VTK only (no Qt): the same scene is shown by the desktop GUI (any
// vtkRenderWindow, e.g. the desktop view's vtkGenericOpenGLRenderWindow) and rendered
// off-screen by the command line (ui/scene/offscreen.hpp).
//
// Ownership: a Scene adds its actors to the vtkRenderer given at construction and removes them
// in its destructor; it keeps a reference to the renderer (so destruction order does not
// matter) but never renders it. Everything passed in is copied. It adds a light kit if the
// renderer has no lights, and an observer that sizes its texts to the window on each render.
// Threading: VTK objects, so create and use a Scene on the GUI/render thread only.
#include <memory>
#include <string>
#include <vector>

#include "core/model/shell_model.hpp"
#include "core/simulation/result.hpp"
#include "ui/scene/fields.hpp"
#include "ui/scene/section.hpp"

class vtkRenderer;

namespace shellsph::scene {

// How displacements are scaled for display: x = X + factor * u.
enum class WarpMode {
  True,    // factor 1
  Auto,    // one factor per run: auto_warp_factor of the largest |u| over the run's frames
  Factor,  // the user's factor
};
struct Warp {
  WarpMode mode = WarpMode::Auto;
  double factor = 1.0;          // WarpMode::Factor only, >= 0
  double auto_fraction = 0.10;  // WarpMode::Auto only, in (0, 1]
};

// The automatic deformation scale: the largest displacement of the run (max_abs_u) is shown as
// about `fraction` of the model size (bounding-box diagonal), rounded down to 1, 2 or 5 x 10^k,
// and never below 1: a run whose largest displacement exceeds fraction x size (10 % by default)
// is shown at true scale (large deformations are never scaled down). 1 when max_abs_u is 0.
double auto_warp_factor(double max_abs_u, double model_size, double fraction = 0.10);

// Labels of a colour bar over [lo, hi] with lo < 0 < hi (a two-signed field on its data range,
// ParaView-like): both ends, and the multiples of a round step (1, 2 or 5 x 10^k, about a
// fifth of the range) between them, 0 among them, where white is. A multiple nearer than
// `min_gap` to an end is left out (its label would touch the end's), and the step grows
// until the multiples are min_gap apart. Ascending.
std::vector<double> zero_tick_labels(double lo, double hi, double min_gap);

enum class RangeMode {
  CurrentFrame,  // min/max of the field in the frame shown
  WholeRun,      // min/max over all frames of the run passed to Scene::show
  User,          // [user_min, user_max]
};
struct ColourRange {
  RangeMode mode = RangeMode::CurrentFrame;
  double user_min = 0.0, user_max = 1.0;  // field units (SI), RangeMode::User only
};

enum class ColourMapChoice {
  Automatic,  // Viridis for non-negative fields, CoolToWarm (data range, white = 0) for signed ones
  Viridis,    // perceptually uniform, dark purple (low) to yellow (high)
  CoolToWarm,  // diverging blue - white - red (Moreland)
};

enum class CameraView { Iso, Top, Bottom, Front, Back, Left, Right };
// Auto: parallel (orthographic) for the six axis views, perspective for iso.
enum class Projection { Auto, Parallel, Perspective };
Projection projection_from_string(const std::string& name);  // auto|parallel|perspective
// "iso", "top", "bottom", "front", "back", "left", "right" ("side" = "right").
CameraView camera_view_from_string(const std::string& name);  // throws InputError
const char* to_string(CameraView view);

// The stability mode of a nonlinear static run (RunResult::stability.mode, issue 18): the
// lowest eigen-mode of the tangent at the final state, normalised to a largest displacement of
// one particle spacing; not one of run.frames. Scene::show(run.stability.mode, o, &run) shows
// it like a frame: the automatic deformation scale is the true scale of the normalised mode,
// the colour range is the mode's own, and the caption names the mode and its eigenvalue.
// kStabilityModeFrame is the frame index that names it (`shellsph render --frame mode`).
constexpr int kStabilityModeFrame = -2;
bool has_stability_mode(const RunResult& run);
// One line, e.g. "Stability mode: lowest tangent eigenvalue -0.1834 N/m (unstable)".
std::string stability_mode_label(const StabilityReport& report);

struct SceneOptions {
  FieldSelection field;  // what colours the surface (ui/scene/fields.hpp)
  Warp warp;
  ColourRange range;
  ColourMapChoice colour_map = ColourMapChoice::Automatic;
  bool show_undeformed = true;  // faint outline (feature edges) of the reference shape
  bool show_probes = true;      // markers + labels; drawn only if the run has probes
  bool show_supports = true;    // glyphs on supported edges; drawn only if the run has supports
  bool show_scalar_bar = true;
  bool show_caption = true;      // case name, frame time and warp factor in the top-left corner
  bool mirror = true;            // reflect about the case's symmetry planes to the full shape
  bool show_triad = true;        // orientation axes (x, y, z) in the bottom-left corner
  bool show_local_axes = false;  // glyphs of the local directions 1 (dark) and 2 (light)
  bool show_extrema = true;      // markers with the values at the field's minimum and maximum
  bool show_principal_directions = true;  // principal fields: lines along direction I
  bool show_particles = false;  // dots at the displayed particles (on every mirrored copy)
  int bands = 0;                // 0: smooth colours; 2..64: that many discrete colour bands
  bool iso_lines = false;       // dark lines at the band edges (10 levels when bands = 0)
  // Presentation only: resultant fields averaged over neighbouring particles (`smooth` passes);
  // the caption says "smoothed for presentation". Never applied to displacements.
  int smooth = 0;
  SectionPlane section;  // clip the displayed (deformed) shape and draw the cut line
  Projection projection = Projection::Auto;  // used by Scene::reset_camera
};

// A value picked on the displayed surface.
struct PickedValue {
  bool hit = false;
  int particle = -1;        // model particle (the mirrored copy's source particle)
  int copy = 0;             // 0 = the modelled part, > 0 a mirrored copy
  Vec3 position{0, 0, 0};   // displayed (deformed, scaled) position
  Vec3 reference{0, 0, 0};  // reference position of that displayed point
  double value = 0.0;       // SI units of the field
  std::string text;         // e.g. "uz = -12.3 mm at (0.25, 0, 0) m, particle 17"
};

// What the scene actually shows after Scene::show (for status bars and tests).
struct SceneState {
  std::string field_label;  // as on the scalar bar, e.g. "Displacement magnitude [mm]"
  double range_min = 0.0, range_max = 0.0;  // colour range used, SI units of the field
  std::string display_unit;                 // unit of the scalar bar labels, e.g. "mm"
  double display_scale = 1.0;               // label value = SI value * display_scale
  double warp_factor = 1.0;                 // display scale applied to displacements
  bool signed_field = false;
  bool zero_field = false;      // identically zero: no colour bar, "0 everywhere" instead
  std::string warp_basis;       // "run" (one factor for all frames), "frame", "user", "true",
                                // "mode" (the stability mode at its normalised amplitude)
  bool stability_mode = false;  // the frame shown is the run's stability mode
  int particle_dots = 0;        // dots drawn (SceneOptions::show_particles)
  int mirror_copies = 1;        // copies drawn (1 = the model only)
  std::vector<std::string> mirror_planes;   // e.g. "x = 0"
  double min_value = 0.0, max_value = 0.0;  // SI, over the displayed surface
  PickedValue min_at, max_at;               // where they are (the modelled part first)
  // Where the min/max markers are drawn: of the copies with the extremum value, the one
  // nearest the camera (updated on every render and camera reset; not hit without markers).
  PickedValue min_marker, max_marker;
  int probe_markers = 0;  // number of probe markers drawn
  // Where each probe marker is drawn: the probe's particle on the copy nearest the camera
  // (updated like min_marker; `copy` > 0 on a mirrored copy).
  std::vector<PickedValue> probe_marker_at;
  int support_glyphs = 0;     // number of supported edges drawn
  int local_axis_glyphs = 0;  // points with local-direction glyphs
  int principal_glyphs = 0;   // points with a principal-direction line
  int iso_line_levels = 0;
  bool smoothed = false;
  bool clipped = false;
  bool parallel_projection = false;  // after reset_camera
};

class Scene {
 public:
  explicit Scene(vtkRenderer* renderer);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Geometry and annotations of a run: reference particles, triangles, edges, probes
  // (run.probes), supports (run.input.supports) and the case name. Call once per model.
  void set_model(const ShellModel& model, const RunResult& run);

  // Shows `frame` (sizes must match the model; throws InputError otherwise). `run` supplies
  // all frames for RangeMode::WholeRun (ignored otherwise; may be null: current frame used).
  void show(const Frame& frame, const SceneOptions& options, const RunResult* run = nullptr);

  // Points the renderer's camera at the model from `view` and fits it to the visible props
  // (call after show). Parallel or perspective per SceneOptions::projection of the last show.
  void reset_camera(CameraView view);
  // Keeps the displayed shape clear of the scalar bar, for the renderer's current size: after a
  // fit of the whole view, the view is shifted left (7 % of its half-width, more if the shape
  // would reach within 2 % of the width of the bar's left edge) and, if the shape is too wide
  // for the part left of the bar, zoomed out until it fits there. No-op without the bar.
  // reset_camera calls it; the GUI after each of its camera resets.
  void fit_beside_bar();
  // The left edge of the scalar bar (with its labels) for a view `width` pixels wide, as a
  // fraction of the width.
  static double bar_left(int width, int height);

  const SceneState& state() const;

  // The field value at display pixel (x, y) (VTK display coordinates, origin bottom-left):
  // the displayed particle nearest to the picked surface point. hit = false off the surface.
  // Needs a renderer in a render window that has been rendered.
  PickedValue pick(int display_x, int display_y) const;
  // The field value at the displayed particle nearest to `world` (displayed coordinates).
  PickedValue value_at(const Vec3& world) const;

  // The section curve of the last show (SceneOptions::section), on the displayed reference
  // surface, with the field values; empty without a section.
  SectionCurve section() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Background used by the scene: light grey vertical gradient (ParaView/F3D-like).
void apply_default_background(vtkRenderer* renderer);
// Lighting used by the scene (and the desktop preview, so both look the same): replaces the
// renderer's lights by a light kit (key, fill, back and head lights) and turns VTK's automatic
// headlight off. Scene's constructor calls it.
void apply_default_lighting(vtkRenderer* renderer);

}  // namespace shellsph::scene
