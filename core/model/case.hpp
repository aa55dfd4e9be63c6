#pragma once
// The complete, plain-data description of one analysis ("a case"). Every input of a run lives
// here; case files (core/io/case_json) are a one-to-one JSON image of these structs.
// Units: SI (m, Pa, kg/m^3, s, N). Angles in case data are in degrees.
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/model/names.hpp"
#include "core/model/vec.hpp"
#include "core/solve/linear_solver.hpp"

namespace shellsph {

namespace geometry {
struct TriangleMesh;  // core/geometry/mesh.hpp
}

enum class GeometryType {
  Plate,
  Cylinder,
  SphericalCap,
  Cone,
  Disc,
  Annulus,
  SphericalZone,
  Tube,
  PlateWithHole,
  Revolution,
  Mesh
};

template <>
struct NameTable<GeometryType> {
  static constexpr NameRow<GeometryType> rows[] = {
      {GeometryType::Plate, "plate", "Plate"},
      {GeometryType::Cylinder, "cylinder", "Cylindrical panel"},
      {GeometryType::SphericalCap, "spherical_cap", "Spherical cap"},
      {GeometryType::Cone, "cone", "Truncated cone"},
      {GeometryType::Disc, "disc", "Circular plate (disc)"},
      {GeometryType::Annulus, "annulus", "Annular plate"},
      {GeometryType::SphericalZone, "spherical_zone", "Spherical zone (cap with a polar hole)"},
      {GeometryType::Tube, "tube", "Closed cylinder (tube)"},
      {GeometryType::PlateWithHole, "plate_with_hole", "Plate with a circular hole"},
      {GeometryType::Revolution, "revolution", "Surface of revolution (meridian points)"},
      {GeometryType::Mesh, "mesh", "Surface mesh or CAD file"}};
};
static_assert(rows_in_order<GeometryType>());

// The length unit of a mesh or CAD file (files carry none; the case states it).
enum class LengthUnit { Metre, Millimetre, Centimetre, Inch, Foot };

template <>
struct NameTable<LengthUnit> {
  static constexpr NameRow<LengthUnit> rows[] = {{LengthUnit::Metre, "m", "Metres (m)"},
                                                 {LengthUnit::Millimetre, "mm", "Millimetres (mm)"},
                                                 {LengthUnit::Centimetre, "cm", "Centimetres (cm)"},
                                                 {LengthUnit::Inch, "in", "Inches (in)"},
                                                 {LengthUnit::Foot, "ft", "Feet (ft)"}};
};
static_assert(rows_in_order<LengthUnit>());

// Metres per file unit, in the order of the rows above.
inline constexpr double kMetresPerUnit[] = {1.0, 1e-3, 1e-2, 0.0254, 0.3048};
static_assert(std::size(kMetresPerUnit) == enum_count<LengthUnit>());
inline double metres_per(LengthUnit u) {
  return kMetresPerUnit[static_cast<std::size_t>(u)];
}

// Which part of a symmetric shape is modelled. Edge names of the generated patch:
//  plate     (x in [-lx/2, lx/2], y in [-ly/2, ly/2], z = 0, normal +z; quarter: x,y in [0, l/2])
//            edges: x_min, x_max, y_min, y_max
//  cylinder  (axis along x, x in [0, L]; phi in [-half_angle, half_angle] from the crown;
//            point (x, R sin phi, R cos phi), normal outward; half: x in [0, L/2];
//            quarter: also phi in [0, half_angle])  edges: x_min, x_max, phi_min, phi_max
//  spherical_cap (apex at (0,0,R) before shifting; polar angle up to half_angle; the cap is
//            shifted so that its base circle lies in z = 0; normal outward; quarter: x,y >= 0)
//            edges: rim (and sym_x, sym_y for quarter: the planes x = 0 and y = 0)
//  cone      (axis z, bottom circle radius rb at z = 0, top circle radius rt at z = H,
//            normal pointing away from the axis) edges: bottom, top. Always full.
//  disc, annulus, spherical_zone, tube, plate_with_hole, revolution: see their files in
//            core/geometry/shapes/.
enum class Portion { Full, Half, Quarter };

template <>
struct NameTable<Portion> {
  static constexpr NameRow<Portion> rows[] = {
      {Portion::Full, "full", "Full"},
      {Portion::Half, "half", "Half (one symmetry plane)"},
      {Portion::Quarter, "quarter", "Quarter (two symmetry planes)"}};
};
static_assert(rows_in_order<Portion>());

struct GeometrySpec {
  GeometryType type = GeometryType::Plate;
  Portion portion = Portion::Full;
  double thickness = 0.01;  // m
  // plate
  double size_x = 1.0, size_y = 1.0;  // m
  // cylinder and spherical cap
  double radius = 1.0;           // m
  double length = 1.0;           // m (cylinder)
  double half_angle_deg = 40.0;  // deg (cylinder: half opening angle; cap: polar half angle)
  // cone
  double bottom_radius = 0.0508, top_radius = 0.0254, height = 0.0254;  // m
  // annulus (its outer radius is `radius`; disc and tube read radius too)
  double inner_radius = 0.5;  // m
  bool slit = false;          // annulus: a radial cut along the positive x axis
  // spherical_zone (with radius and half_angle_deg)
  double hole_angle_deg = 18.0;  // deg, polar angle of the edge of the hole
  // plate_with_hole (with size_x, size_y): a circular hole of radius hole_radius centred at
  // (hole_x, hole_y) from the centre of the plate
  double hole_radius = 0.1, hole_x = 0.0, hole_y = 0.0;  // m
  // revolution: the meridian through the points (meridian_r[k], meridian_z[k]) (m, radius from
  // and height along the z axis), swept about the z axis through sweep_deg
  std::vector<double> meridian_r{0.5, 0.5}, meridian_z{0.0, 1.0};
  double sweep_deg = 360.0;  // deg
  // mesh: a triangulated mid-surface (STL, OBJ, Gmsh .msh) or CAD/.geo meshed by Gmsh
  std::string mesh_file;                     // a relative path starts at `folder`
  LengthUnit mesh_unit = LengthUnit::Metre;  // unit of the file's coordinates
  double feature_angle_deg = 30.0;           // boundary corners sharper than this split edges
  bool closed = false;                       // the surface has no boundary (checked)
  bool remesh = false;  // remesh a surface mesh to discretisation.spacing (Gmsh)

  // Not fields of the file (no schema rows): where relative paths start (the case file's
  // folder), and a surface already in memory (read from a project) with the key it was read as
  // (core/geometry/shapes/mesh.cpp: mesh_key). When the key matches, the file is not read.
  std::string folder;
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  std::string mesh_read_as;
};

struct MaterialSpec {
  double youngs_modulus = 2.0e11;   // Pa
  double poisson_ratio = 0.3;       // -, in (-1, 0.5)
  double density = 7800.0;          // kg/m^3
  double shear_factor = 5.0 / 6.0;  // transverse shear correction factor
};

enum class StressPointLayout { CellCentres, Gauss2x2 };

template <>
struct NameTable<StressPointLayout> {
  static constexpr NameRow<StressPointLayout> rows[] = {
      {StressPointLayout::CellCentres, "cell_centres", "One per cell (cell centres)"},
      {StressPointLayout::Gauss2x2, "gauss_2x2", "2 x 2 Gauss points per cell"}};
};
static_assert(rows_in_order<StressPointLayout>());

struct DiscretisationSpec {
  double spacing = 0.02;        // m, target particle spacing (used when counts are 0)
  int count_u = 0;              // particles along the first surface direction (0: from spacing)
  int count_v = 0;              // particles along the second surface direction (0: from spacing)
  int mls_order = 2;            // 1..4
  double support_factor = 0.0;  // support radius / local spacing; 0 = default for the order
  // 2x2 Gauss points per cell by default: one point per cell (the paper's layout) under-integrates
  // curved shells (spurious soft modes: Scordelis-Lo B 31% too flexible at 17 x 17).
  StressPointLayout stress_points = StressPointLayout::Gauss2x2;
  double jitter = 0.0;  // random in-surface perturbation of interior particles, fraction of spacing
  unsigned jitter_seed = 1;
  // Transverse shear stiffness k G d scaled by d^2 / (d^2 + alpha h^2), h the local spacing
  // (the stabilisation of Lyly, Stenberg & Vihinen against shear locking): thin shells
  // converge at practical spacings; the factor tends to 1 under refinement (consistent).
  // -1 = automatic: alpha = 0.05 when thickness / spacing < 0.1 (where plain Mindlin shear
  // locks), else 0 (the paper's formulation).
  double shear_stabilization = -1;  // alpha: -1 (automatic) or [0, 1]; 0 = plain Mindlin shear
};

enum class SupportType {
  Free,
  Clamped,              // all translations and both rotations fixed
  SimplySupported,      // translations fixed; rotation only about the edge tangent ("hard")
  SimplySupportedSoft,  // translations fixed; rotations free
  Symmetry,             // plane through the edge containing the normal: normal displacement
                        // and the rotations about in-plane axes fixed
  RigidDiaphragm,       // translations in the plane normal to the edge's tangent-normal...
                        // i.e. in the diaphragm plane fixed; axial translation, rotations free
  PrescribedVelocity,   // translation velocity prescribed (constrained directions below)
  Constraint,           // general: the components listed in `fix`, in `axes`
  SymmetryPlane         // mirror plane of any orientation (normal `plane_normal`): displacement
                        // along the normal and rotations about in-plane axes fixed
};

// Axes of the components of a load or constraint: global x, y, z, or edge-local
// 1 = edge tangent (in the edge's particle order), 2 = in-plane normal to the edge (loads:
// outward), 3 = surface normal.
enum class Axes { Global, EdgeLocal };
template <>
struct NameTable<Axes> {
  static constexpr NameRow<Axes> rows[] = {
      {Axes::Global, "global", "Global x, y, z"},
      {Axes::EdgeLocal, "edge_local", "Edge-local (tangent, in-plane normal, surface normal)"}};
};
static_assert(rows_in_order<Axes>());
// What a support acts on: the particles of a named edge, or the particle nearest to a point.
enum class SupportTarget { Edge, Point };
template <>
struct NameTable<SupportTarget> {
  static constexpr NameRow<SupportTarget> rows[] = {
      {SupportTarget::Edge, "edge", "An edge"},
      {SupportTarget::Point, "point", "A point (nearest particle)"}};
};
static_assert(rows_in_order<SupportTarget>());

template <>
struct NameTable<SupportType> {
  static constexpr NameRow<SupportType> rows[] = {
      {SupportType::Free, "free", "Free"},
      {SupportType::Clamped, "clamped", "Clamped"},
      {SupportType::SimplySupported, "simply_supported", "Simply supported (hard)"},
      {SupportType::SimplySupportedSoft, "simply_supported_soft", "Simply supported (soft)"},
      {SupportType::Symmetry, "symmetry", "Symmetry plane"},
      {SupportType::RigidDiaphragm, "rigid_diaphragm", "Rigid diaphragm"},
      {SupportType::PrescribedVelocity, "prescribed_velocity", "Prescribed velocity"},
      {SupportType::Constraint, "constraint", "General constraint (chosen components)"},
      {SupportType::SymmetryPlane, "symmetry_plane", "Symmetry plane (any orientation)"}};
};
static_assert(rows_in_order<SupportType>());

struct SupportSpec {
  std::string edge;
  SupportType type = SupportType::Clamped;
  // PrescribedVelocity only:
  Vec3 velocity{0, 0, 0};       // m/s, global
  bool radial_free = false;     // leave the radial direction (about the global z axis) free
  bool rotation_fixed = false;  // also fix the rotations of the driven edge
  // Point supports (on = point): the particle nearest to `location` (m).
  SupportTarget on = SupportTarget::Edge;
  Vec3 location{0, 0, 0};
  // Constraint: fixed components among u1 u2 u3 (translations) r1 r2 r3 (rotations) along `axes`
  // (edge_local needs an edge; fixing the rotation about the surface normal does nothing: the
  // shell has no drilling rotation).
  std::vector<std::string> fix{};
  Axes axes = Axes::Global;
  // SymmetryPlane: normal of the mirror plane (global, any length > 0).
  Vec3 plane_normal{0, 0, 0};
};

enum class LoadType { Pressure, Gravity, PointForce, LineLoad, EdgeMoment, PointMoment };

template <>
struct NameTable<LoadType> {
  static constexpr NameRow<LoadType> rows[] = {
      {LoadType::Pressure, "pressure", "Pressure"},
      {LoadType::Gravity, "gravity", "Gravity (body force)"},
      {LoadType::PointForce, "point_force", "Point force"},
      {LoadType::LineLoad, "line_load", "Line load along an edge"},
      {LoadType::EdgeMoment, "edge_moment", "Edge moment"},
      {LoadType::PointMoment, "point_moment", "Point moment"}};
};
static_assert(rows_in_order<LoadType>());
enum class TimeFunction { Step, Ramp, Table };

template <>
struct NameTable<TimeFunction> {
  static constexpr NameRow<TimeFunction> rows[] = {
      {TimeFunction::Step, "step", "Step (constant)"},
      {TimeFunction::Ramp, "ramp", "Linear ramp"},
      {TimeFunction::Table, "table", "Table (piecewise linear)"}};
};
static_assert(rows_in_order<TimeFunction>());
// Where a pressure acts: the whole surface, a named surface region, or the stress points inside
// an axis-aligned box (reference configuration).
enum class LoadArea { Whole, Region, Box };
template <>
struct NameTable<LoadArea> {
  static constexpr NameRow<LoadArea> rows[] = {{LoadArea::Whole, "whole", "Whole surface"},
                                               {LoadArea::Region, "region", "Named region"},
                                               {LoadArea::Box, "box", "Box selection"}};
};
static_assert(rows_in_order<LoadArea>());

struct LoadSpec {
  LoadType type = LoadType::Pressure;
  // Pressure: magnitude in Pa, acting against the surface normal (pushes the side the normal
  // points to). follower: along the current normal over the current area; else along the
  // reference normal (or along `direction` if its norm is non-zero) over the reference area.
  double magnitude = 0.0;
  bool follower = false;
  Vec3 direction{0, 0, 0};  // Gravity: acceleration vector m/s^2; PointForce: force N
  Vec3 location{0, 0, 0};   // PointForce: applied at the particle nearest to this point
  TimeFunction time_function = TimeFunction::Step;
  double ramp_time = 0.0;  // s (dynamic) — for static analysis a ramp is in pseudo-time
  // LineLoad: force per length (N/m) `direction` along the edge `edge`, components in `axes`.
  // EdgeMoment: moment per length `magnitude` (N m/m) about the edge tangent along `edge`;
  // positive turns the surface normal towards the outward edge normal.
  // PointMoment: moment vector `direction` (N m, global, in the tangent plane) at the particle
  // nearest to `location`. PointForce with follower: the force turns with that particle.
  std::string edge{};
  Axes axes = Axes::Global;
  // Pressure: where it acts (area = region: the surface region `region`; box: inside
  // [box_min, box_max], m).
  LoadArea area = LoadArea::Whole;
  std::string region{};
  Vec3 box_min{0, 0, 0}, box_max{0, 0, 0};
  // Table: the time factor is piecewise linear through (table_time[k] s, table_factor[k]),
  // constant before the first and after the last point.
  std::vector<double> table_time{}, table_factor{};
};

enum class AnalysisType { Static, Dynamic };

template <>
struct NameTable<AnalysisType> {
  static constexpr NameRow<AnalysisType> rows[] = {
      {AnalysisType::Static, "static", "Static (quasi-static)"},
      {AnalysisType::Dynamic, "dynamic", "Dynamic (explicit)"}};
};
static_assert(rows_in_order<AnalysisType>());
enum class StaticMethod { VelocitySmoothing, KineticDamping, DynamicRelaxation, Implicit };

template <>
struct NameTable<StaticMethod> {
  static constexpr NameRow<StaticMethod> rows[] = {
      {StaticMethod::VelocitySmoothing, "velocity_smoothing", "Velocity smoothing"},
      {StaticMethod::KineticDamping, "kinetic_damping", "Kinetic damping"},
      {StaticMethod::DynamicRelaxation, "dynamic_relaxation", "Dynamic relaxation"},
      {StaticMethod::Implicit, "implicit", "Implicit (Newton)"}};
};
static_assert(rows_in_order<StaticMethod>());
enum class RebuildTrigger { None, Interval, Displacement };

template <>
struct NameTable<RebuildTrigger> {
  static constexpr NameRow<RebuildTrigger> rows[] = {
      {RebuildTrigger::None, "none", "Never"},
      {RebuildTrigger::Interval, "interval", "Every N steps"},
      {RebuildTrigger::Displacement, "displacement", "At a displacement threshold"}};
};
static_assert(rows_in_order<RebuildTrigger>());
// Implicit nonlinear statics: load control (load steps), or arc length through limit points.
enum class PathFollowing { LoadControl, Crisfield, Riks };

template <>
struct NameTable<PathFollowing> {
  static constexpr NameRow<PathFollowing> rows[] = {
      {PathFollowing::LoadControl, "load_control", "Load control (load steps)"},
      {PathFollowing::Crisfield, "crisfield", "Arc length, Crisfield (spherical)"},
      {PathFollowing::Riks, "riks", "Arc length, Riks (normal plane)"}};
};
static_assert(rows_in_order<PathFollowing>());

struct AnalysisSpec {
  AnalysisType type = AnalysisType::Static;
  bool nonlinear = true;              // geometrically nonlinear (total Lagrangian); false = linear
  double end_time = 1.0e-3;           // s (dynamic)
  double dt_safety = 0.8;             // fraction of the computed stable step
  double dt_override = 0.0;           // s; > 0 forces this step (reported against the stable limit)
  double rotary_inertia_scale = 0.0;  // 0 = automatic (only as needed), 1 = off, > 1 = factor
  StaticMethod static_method = StaticMethod::VelocitySmoothing;
  double zeta = 0.5;             // velocity smoothing coefficient (eq. 38)
  double tol_residual = 1.0e-5;  // static: |f_ext - f_int| / |f_ext| at convergence
  double tol_kinetic = 1.0e-8;   // static: kinetic / strain energy at convergence
  long max_steps = 2000000;      // static: step limit
  int load_steps = 1;            // implicit static: load increments
  PathFollowing path_following = PathFollowing::LoadControl;           // implicit nonlinear static
  solve::LinearSolver linear_solver = solve::LinearSolver::Automatic;  // implicit static
  RebuildTrigger rebuild = RebuildTrigger::None;
  long rebuild_interval = 0;       // steps (Interval)
  double rebuild_threshold = 0.0;  // max |u| / spacing since last rebuild (Displacement)
  double energy_tolerance = 0.05;  // |balance| / max energy above which the run is unstable
};

struct ProbeSpec {
  std::string name;
  Vec3 location{0, 0, 0};  // m, reference configuration; the nearest particle is used
};

// A line through the shell in surface coordinates of the geometry (see surface_point in
// core/geometry): plate (x, y) [m]; cylinder (x [m], phi [deg]); spherical_cap (polar [deg],
// azimuth [deg]); cone (slant fraction from the bottom [-], azimuth [deg]).
struct LineSpec {
  std::string name;
  std::array<double, 2> from{0, 0};
  std::array<double, 2> to{0, 0};
  int samples = 21;
};

enum class Component { Ux, Uy, Uz, Umag, Rx, Ry, Rz, Fx, Fy, Fz };

template <>
struct NameTable<Component> {
  static constexpr NameRow<Component> rows[] = {{Component::Ux, "ux", "Displacement x"},
                                                {Component::Uy, "uy", "Displacement y"},
                                                {Component::Uz, "uz", "Displacement z"},
                                                {Component::Umag, "umag", "Displacement magnitude"},
                                                {Component::Rx, "rx", "Rotation x"},
                                                {Component::Ry, "ry", "Rotation y"},
                                                {Component::Rz, "rz", "Rotation z"},
                                                {Component::Fx, "fx", "Reaction force x"},
                                                {Component::Fy, "fy", "Reaction force y"},
                                                {Component::Fz, "fz", "Reaction force z"}};
};
static_assert(rows_in_order<Component>());
enum class Measure { Final, Min, Max, TimeOfMin, TimeOfMax };

template <>
struct NameTable<Measure> {
  static constexpr NameRow<Measure> rows[] = {
      {Measure::Final, "final", "Final value"},
      {Measure::Min, "min", "Minimum"},
      {Measure::Max, "max", "Maximum"},
      {Measure::TimeOfMin, "time_of_min", "Time of the minimum"},
      {Measure::TimeOfMax, "time_of_max", "Time of the maximum"}};
};
static_assert(rows_in_order<Measure>());

// A reference quantity for error reporting: expected value with its relative tolerance.
struct ReferenceValue {
  std::string name;   // e.g. "B vertical"
  std::string probe;  // probe name, or reaction edge name when component is Fx/Fy/Fz
  Component component = Component::Uz;
  Measure measure = Measure::Final;
  double window_from = 0.0, window_to = 0.0;  // s, for Min/Max/TimeOf* (0,0 = whole run)
  double expected = 0.0;
  double tolerance = 0.01;  // relative
  std::string source;       // where the value comes from
};

// A reference curve: history (x = time [s]) of a probe, or profile (x = arc length along the
// line [m]) of a line, y in SI units of the component.
struct ReferenceCurve {
  std::string name;
  std::string target;  // "history:PROBE" or "line:NAME" or "reaction:EDGE"
  Component component = Component::Uz;
  std::vector<double> x, y;
  std::string source;
};

struct OutputSpec {
  std::vector<ProbeSpec> probes;
  std::vector<LineSpec> lines;
  std::vector<std::string> reactions;  // edges whose total reaction force is recorded
  double frame_interval = 0.0;         // s (dynamic); 0 = about 50 frames per run
  long frame_every_steps = 0;          // static: frame every so many steps (0 = about 50 frames)
  bool history = true;                 // record probe histories (dynamic)
};

struct Case {
  int schema = 1;
  std::string name;
  std::string description;
  GeometrySpec geometry;
  MaterialSpec material;
  DiscretisationSpec discretisation;
  std::vector<SupportSpec> supports;
  std::vector<LoadSpec> loads;
  AnalysisSpec analysis;
  OutputSpec outputs;
  std::vector<ReferenceValue> references;
  std::vector<ReferenceCurve> reference_curves;
};

// Names: to_string(e), label_of(e), from_string(path, name, e) and allowed_names<E>() come from
// the NameTable next to each enumeration (core/model/names.hpp).

}  // namespace shellsph
