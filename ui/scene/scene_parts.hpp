#pragma once
// Internal pieces of the scene (VTK types allowed here; not installed, not for the GUI).
#include <set>
#include <string>
#include <vector>
#include <vtkSmartPointer.h>

#include "core/simulation/result.hpp"

class vtkActor;
class vtkActor2D;
class vtkAxesActor;
class vtkCoordinate;
class vtkSphereSource;
class vtkRenderer;
class vtkPolyData;
class vtkProp;
class vtkTextActor;
class vtkTextProperty;

namespace shellsph::scene {

// Reference geometry copied from the model (what the scene needs of it).
struct SceneGeometry {
  std::vector<Vec3> position, normal;
  std::vector<std::array<int, 3>> triangles;
  std::map<std::string, std::vector<int>> edges;
  double size = 1.0;  // m, bounding-box diagonal
  double spacing = 0.0;
};

// Points X + factor * u (u may be empty: reference points).
vtkSmartPointer<vtkPolyData> make_surface(const SceneGeometry& g, const std::vector<Vec3>& u,
                                          double factor);

// Boundary edges of the reference surface, light grey, half transparent.
vtkSmartPointer<vtkActor> make_outline(const SceneGeometry& g);

// A text whose font size (and, for legend rows, position) follows the window size: sizes are
// designed for a 1200 x 800 window and scaled by Scene on every render.
struct ScaledText {
  vtkSmartPointer<vtkTextActor> actor;
  int base_size = 14;   // pixels at 1200 x 800
  int legend_row = -1;  // >= 0: row of the bottom-left legend, counted from the bottom
};

struct AnnotationProps {
  std::vector<vtkSmartPointer<vtkProp>> props;  // everything to add to the renderer
  std::vector<ScaledText> texts;                // the texts among them
};

// The movable parts of a marker (make_probe_markers, make_extremum_markers fill them): its
// sphere and its label's world anchor. move() puts both at another displayed point (Scene: the
// mirrored copy nearest the camera, on every render).
struct MarkerHandle {
  vtkSmartPointer<vtkSphereSource> sphere;
  vtkSmartPointer<vtkCoordinate> anchor;
  void move(const Vec3& x);
};

struct ProbeMarker {
  std::string name;
  Vec3 position;        // displayed (deformed) position
  MarkerHandle handle;  // out
};
// Small magenta spheres, each with a framed label beside it (2D overlay).
AnnotationProps make_probe_markers(std::vector<ProbeMarker>& probes, double model_size);

// Glyphs along every supported edge (one style per support type) and a legend in the
// bottom-left corner. `g` and `displayed` hold `copies` mirrored copies of `particles` points
// each (edge ids refer to copy 0); edges in `skip` (symmetry planes inside the mirrored shape)
// are not drawn. `edges_drawn` counts the model edges that got glyphs.
AnnotationProps make_support_glyphs(const SceneGeometry& g,
                                    const std::vector<SupportSpec>& supports,
                                    const std::vector<Vec3>& displayed, int copies, int particles,
                                    const std::set<std::string>& skip, int& edges_drawn);

// Orientation triad: x, y, z axes in a small renderer over the bottom-left corner of the host
// renderer's window, turned like the host's camera (sync_triad, called before each render).
struct Triad {
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkAxesActor> axes;
  vtkRenderer* host = nullptr;
};
void add_triad(Triad& t, vtkRenderer* host);  // no-op until the host is in a render window
void remove_triad(Triad& t);
void sync_triad(Triad& t, vtkRenderer* host);
int triad_width_px(const int* window_size);

// Labelled markers at the minimum and maximum of the field (max: label below right of the
// marker, min: below left, probes: above right, so that the three do not cover each other when
// they are close).
struct ExtremumMarker {
  std::string label;  // "max 12.3 mm"
  Vec3 position;
  bool is_max = true;
  MarkerHandle handle;  // out
};
AnnotationProps make_extremum_markers(std::vector<ExtremumMarker>& marks, double model_size);

// Indices of points at least `radius` apart (greedy, in index order).
std::vector<int> sample_points(const std::vector<Vec3>& points, double radius);
// v turned by the rotation vector r (Rodrigues).
Vec3 rotate(const Vec3& r, const Vec3& v);

struct DirectionGlyph {
  Vec3 position, direction, normal;
  int kind = 0;  // 1: local direction 1 (arrow), 2: local direction 2 (arrow), 0: principal (line)
};
// Arrows for the local directions (1 dark, 2 white; a legend text in bottom-left row
// `legend_row` if >= 0) and lines for principal directions, lifted a little off the surface on
// both sides.
AnnotationProps make_direction_glyphs(const std::vector<DirectionGlyph>& glyphs, double model_size,
                                      int legend_row);

// Dark iso-lines of the point scalars of `surface` at `levels` equally spaced interior values
// of [lo, hi].
AnnotationProps make_iso_lines(vtkPolyData* surface, double lo, double hi, int levels);
// A polyline through `points`.
AnnotationProps make_polyline(const std::vector<Vec3>& points, const std::array<double, 3>& rgb,
                              double width);
// Dots (points drawn as small spheres, `size_px` pixels) at `points`.
AnnotationProps make_points(const std::vector<Vec3>& points, const std::array<double, 3>& rgb,
                            double size_px);
// Unlit, unpickable actor of `poly` in one colour (lines `width` pixels wide, points as big).
vtkSmartPointer<vtkActor> flat_actor(vtkPolyData* poly, const std::array<double, 3>& rgb,
                                     double width);

// Text style shared by all labels: DejaVuSans, dark grey.
void style_text(vtkTextProperty* p, int size, bool bold = false);

}  // namespace shellsph::scene
