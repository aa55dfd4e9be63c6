// The rows of the case schema (case_schema.hpp), in file order.
#include "core/schema/case_schema.hpp"

#include <algorithm>
#include <exception>
#include <limits>
#include <type_traits>

#include "core/geometry/mesh_source.hpp"
#include "core/geometry/shape.hpp"
#include "core/validate/validate_case.hpp"

namespace shellsph::schema {

namespace {

// ---- values of members ------------------------------------------------------------------

template <class T>
constexpr Kind kind_of() {
  if constexpr (std::is_same_v<T, double>)
    return Kind::Number;
  else if constexpr (std::is_same_v<T, bool>)
    return Kind::Bool;
  else if constexpr (std::is_integral_v<T>)
    return Kind::Integer;
  else if constexpr (std::is_enum_v<T>)
    return Kind::Choice;
  else if constexpr (std::is_same_v<T, std::string>)
    return Kind::Text;
  else if constexpr (std::is_same_v<T, Vec3>)
    return Kind::Vector3;
  else if constexpr (std::is_same_v<T, std::array<double, 2>>)
    return Kind::Pair;
  else if constexpr (std::is_same_v<T, std::vector<double>>)
    return Kind::NumberList;
  else
    return Kind::TextList;
}

template <class T>
Value to_value(const T& v) {
  if constexpr (std::is_same_v<T, bool>)
    return v;
  else if constexpr (std::is_integral_v<T>)
    return static_cast<long long>(v);
  else if constexpr (std::is_enum_v<T>)
    return std::string(to_string(v));
  else
    return v;
}

template <class T>
bool from_value(const Value& value, T& out) {
  if constexpr (std::is_same_v<T, double>) {
    if (const auto* d = std::get_if<double>(&value)) return out = *d, true;
    if (const auto* i = std::get_if<long long>(&value)) return out = double(*i), true;
    return false;
  } else if constexpr (std::is_same_v<T, bool>) {
    if (const auto* b = std::get_if<bool>(&value)) return out = *b, true;
    return false;
  } else if constexpr (std::is_integral_v<T>) {
    long long v = 0;
    if (const auto* i = std::get_if<long long>(&value))
      v = *i;
    else if (const auto* d = std::get_if<double>(&value);
             d && *d == std::floor(*d) && std::abs(*d) < 9e18)
      v = static_cast<long long>(*d);
    else
      return false;
    if (v < static_cast<long long>(std::numeric_limits<T>::min()) ||
        static_cast<unsigned long long>(std::max(v, 0LL)) > std::numeric_limits<T>::max())
      return false;
    return out = static_cast<T>(v), true;
  } else if constexpr (std::is_enum_v<T>) {
    const auto* s = std::get_if<std::string>(&value);
    return s && lookup_name(*s, out);
  } else {
    if (const auto* v = std::get_if<T>(&value)) return out = *v, true;
    return false;
  }
}

template <class E>
std::vector<Choice> choices_of() {
  std::vector<Choice> out;
  for (const auto& r : NameTable<E>::rows) out.push_back({r.name, r.label});
  return out;
}

// ---- sections: the struct a row's member lives in ---------------------------------------

template <class S>
using At = S& (*)(Case&, std::size_t);

Case& root(Case& c, std::size_t) {
  return c;
}
GeometrySpec& geometry(Case& c, std::size_t) {
  return c.geometry;
}
MaterialSpec& material(Case& c, std::size_t) {
  return c.material;
}
DiscretisationSpec& discretisation(Case& c, std::size_t) {
  return c.discretisation;
}
SupportSpec& support(Case& c, std::size_t i) {
  return c.supports[i];
}
LoadSpec& load(Case& c, std::size_t i) {
  return c.loads[i];
}
AnalysisSpec& analysis(Case& c, std::size_t) {
  return c.analysis;
}
OutputSpec& outputs(Case& c, std::size_t) {
  return c.outputs;
}
ProbeSpec& probe(Case& c, std::size_t i) {
  return c.outputs.probes[i];
}
LineSpec& line(Case& c, std::size_t i) {
  return c.outputs.lines[i];
}
ReferenceValue& reference(Case& c, std::size_t i) {
  return c.references[i];
}
ReferenceCurve& curve(Case& c, std::size_t i) {
  return c.reference_curves[i];
}

using Applies = std::function<bool(const Case&, std::size_t)>;

// A row under construction: fluent setters for the optional parts.
struct Row {
  Field f;
  Row& unit(const char* u) { return f.unit = u, *this; }
  Row& label(const char* l) { return f.label = l, *this; }
  Row& tip(const char* t) { return f.tooltip = t, *this; }
  Row& range(const Range& r) { return f.range = r, *this; }
  Row& roles(unsigned r) { return f.roles |= r, *this; }
  Row& when(Applies a, const char* text) {
    return f.applies = std::move(a), f.applies_text = text, *this;
  }
  Row& study(const char* values) { return f.roles |= kStudyPreset, f.study_values = values, *this; }
};

template <class S, class T>
Row field(const char* section, const char* key, At<S> at, T S::*member) {
  Row r;
  r.f.section = section, r.f.key = key, r.f.kind = kind_of<T>();
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    r.f.int_min = static_cast<long long>(std::numeric_limits<T>::min());
    r.f.int_max = static_cast<long long>(std::min<unsigned long long>(
        std::numeric_limits<T>::max(), std::numeric_limits<long long>::max()));
  }
  if constexpr (std::is_enum_v<T>) r.f.choices = choices_of<T>();
  r.f.get = [at, member](const Case& c, std::size_t i) {
    return to_value(at(const_cast<Case&>(c), i).*member);
  };
  r.f.set = [at, member](Case& c, std::size_t i, const Value& v) {
    return from_value(v, at(c, i).*member);
  };
  return r;
}

Row object(const char* section, const char* key, const char* label) {
  Row r;
  r.f.section = section, r.f.key = key, r.f.kind = Kind::Object, r.f.label = label;
  return r;
}

template <class S, class T>
Row list(const char* section, const char* key, At<S> at, std::vector<T> S::*member,
         const char* label) {
  Row r;
  r.f.section = section, r.f.key = key, r.f.kind = Kind::List, r.f.label = label;
  r.f.size = [at, member](const Case& c) { return (at(const_cast<Case&>(c), 0).*member).size(); };
  r.f.resize = [at, member](Case& c, std::size_t n) { (at(c, 0).*member).resize(n); };
  return r;
}

// ---- where fields apply -------------------------------------------------------------------

bool is_dynamic(const Case& c) {
  return c.analysis.type == AnalysisType::Dynamic;
}
bool is_static(const Case& c) {
  return c.analysis.type == AnalysisType::Static;
}
bool is_implicit(const Case& c) {
  return is_static(c) && c.analysis.static_method == StaticMethod::Implicit;
}
bool explicit_steps(const Case& c) {
  return !is_implicit(c);
}

const Applies kDynamic = [](const Case& c, std::size_t) { return is_dynamic(c); };
const Applies kStatic = [](const Case& c, std::size_t) { return is_static(c); };
const Applies kExplicit = [](const Case& c, std::size_t) { return explicit_steps(c); };
const Applies kStaticExplicit = [](const Case& c, std::size_t) {
  return is_static(c) && explicit_steps(c);
};

bool is_mesh(const Case& c) {
  return !geometry::shape_of(c.geometry.type).parametric();
}
bool is_parametric(const Case& c) {
  return !is_mesh(c);
}
// Gmsh meshes the file to the spacing: CAD, .geo scripts, remeshing.
bool meshed_to_spacing(const Case& c) {
  return is_mesh(c) && geometry::meshed_by_gmsh(c.geometry);
}
const Applies kMesh = [](const Case& c, std::size_t) { return is_mesh(c); };
const Applies kParametric = [](const Case& c, std::size_t) { return is_parametric(c); };

std::string shape_names_reading(const std::string& key) {
  std::string s;
  for (const geometry::Shape* shape : geometry::all_shapes())
    if (shape->parameter(key)) s += (s.empty() ? "" : ", ") + std::string(to_string(shape->type()));
  return s;
}

std::vector<Field> build() {
  std::vector<Row> rows;
  auto add = [&rows](Row r) { rows.push_back(std::move(r)); };

  add(field("", "schema", root, &Case::schema)
          .label("Schema version")
          .tip("Version of the case format; older versions are migrated on reading"));
  add(field("", "name", root, &Case::name)
          .label("Name")
          .tip("Names output files and plots: letters, digits, _ . -")
          .roles(kIdentifier));
  add(field("", "description", root, &Case::description)
          .label("Description")
          .tip("Free text")
          .when([](const Case& c, std::size_t) { return !c.description.empty(); },
                "when not empty"));

  // geometry: the common fields, then every shape's parameters (shapes/*.cpp).
  add(object("", "geometry", "Geometry"));
  add(field("geometry", "type", geometry, &GeometrySpec::type)
          .label("Shape")
          .tip("The shape of the mid-surface"));
  {
    Row r = field("geometry", "portion", geometry, &GeometrySpec::portion)
                .label("Portion modelled")
                .tip(
                    "The part of a symmetric shape that is modelled (symmetry supports on the cut "
                    "edges)")
                .when(
                    [](const Case& c, std::size_t) {
                      return geometry::shape_of(c.geometry.type).portions().size() > 1 ||
                             c.geometry.portion != Portion::Full;
                    },
                    "shapes with symmetric portions");
    add(r);
  }
  add(field("geometry", "thickness", geometry, &GeometrySpec::thickness)
          .unit("m")
          .label("Thickness")
          .tip("Shell thickness; at most half the smallest dimension of the modelled surface")
          .range(above(0)));
  for (const geometry::Shape* shape : geometry::all_shapes())
    for (const geometry::ShapeParam& p : shape->parameters()) {
      if (std::any_of(rows.begin(), rows.end(),
                      [&](const Row& r) { return r.f.section == "geometry" && r.f.key == p.key; }))
        continue;
      const std::string key = p.key;
      Row r = field("geometry", p.key, geometry, p.member)
                  .unit(p.unit)
                  .label(p.label)
                  .tip(p.tooltip)
                  .range(p.range);
      r.f.shape_parameter = true;
      r.f.applies = [key](const Case& c, std::size_t) {
        return geometry::shape_of(c.geometry.type).parameter(key) != nullptr;
      };
      r.f.applies_text = shape_names_reading(key);
      add(r);
    }
  // The one geometry field that is not a shape's double parameter (shapes/annulus.cpp).
  add(field("geometry", "slit", geometry, &GeometrySpec::slit)
          .label("Radial slit")
          .tip("Cut the full annulus open along the positive x axis; its two faces are the "
               "edges slit_start (azimuth 0) and slit_end (azimuth 360)")
          .when([](const Case& c, std::size_t) { return c.geometry.type == GeometryType::Annulus; },
                "annulus"));
  // The meridian of a surface of revolution (shapes/revolution.cpp): two lists, one point each.
  const Applies revolution = [](const Case& c, std::size_t) {
    return c.geometry.type == GeometryType::Revolution;
  };
  add(field("geometry", "meridian_r", geometry, &GeometrySpec::meridian_r)
          .unit("m")
          .label("Meridian radii")
          .tip("Distance from the z axis of each meridian point (0 at the first or last point: a "
               "pole); the meridian is the smooth curve (cubic spline) through the points")
          .when(revolution, "revolution"));
  add(field("geometry", "meridian_z", geometry, &GeometrySpec::meridian_z)
          .unit("m")
          .label("Meridian heights")
          .tip("Height z of each meridian point, one per radius; the normal points to the right "
               "of the meridian's direction (outward when listed from bottom to top)")
          .when(revolution, "revolution"));

  // A surface read from a file (geometry type mesh); its feature angle is a shape parameter above.
  add(field("geometry", "mesh_file", geometry, &GeometrySpec::mesh_file)
          .label("Surface file")
          .tip("Triangulated mid-surface (.stl, .obj, Gmsh .msh) or CAD (.step, .iges, .brep) or "
               "Gmsh script (.geo) meshed to the spacing; a relative path starts at the case "
               "file's folder")
          .roles(kSurfacePath)
          .when(kMesh, "geometry type mesh"));
  add(field("geometry", "mesh_unit", geometry, &GeometrySpec::mesh_unit)
          .label("Unit of the file")
          .tip("Length unit of the file's coordinates (files carry none)")
          .when(kMesh, "geometry type mesh"));
  add(field("geometry", "closed", geometry, &GeometrySpec::closed)
          .label("Closed surface")
          .tip("The surface has no boundary (a sphere, a closed tube): any open edge is an error")
          .when(kMesh, "geometry type mesh"));
  add(field("geometry", "remesh", geometry, &GeometrySpec::remesh)
          .label("Remesh to the spacing")
          .tip("Remesh a surface mesh to discretisation.spacing through Gmsh (CAD and .geo are "
               "always meshed to it)")
          .when(kMesh, "geometry type mesh"));

  add(object("", "material", "Material"));
  add(field("material", "youngs_modulus", material, &MaterialSpec::youngs_modulus)
          .unit("Pa")
          .label("Young's modulus E")
          .range(above(0)));
  add(field("material", "poisson_ratio", material, &MaterialSpec::poisson_ratio)
          .label("Poisson ratio nu")
          .range(within(-1, false, 0.5, false)));
  add(field("material", "density", material, &MaterialSpec::density)
          .unit("kg/m^3")
          .label("Density")
          .range(above(0)));
  add(field("material", "shear_factor", material, &MaterialSpec::shear_factor)
          .label("Shear correction factor")
          .tip("k of the transverse shear stiffness k G d (5/6 for a homogeneous shell; at most 1: "
               "the factor only corrects for the non-uniform shear across the thickness)")
          .range(within(0, false, 1, true)));

  add(object("", "discretisation", "Discretisation"));
  add(field("discretisation", "spacing", discretisation, &DiscretisationSpec::spacing)
          .unit("m")
          .label("Particle spacing")
          .tip("Target spacing, used where a count is 0; at most half the smallest dimension")
          .range(above(0))
          .roles(kResolution)
          .study("4h,2h,h")
          .when([](const Case& c, std::size_t) { return is_parametric(c) || meshed_to_spacing(c); },
                "parametric shapes; meshes Gmsh meshes to it (CAD, .geo, remesh)"));
  add(field("discretisation", "count_u", discretisation, &DiscretisationSpec::count_u)
          .label("Particles along u")
          .tip("Particles along the first surface direction")
          .range(within(2, true, 5000, true).or_special(0, "from spacing"))
          .roles(kResolution)
          .when(kParametric, "parametric shapes"));
  add(field("discretisation", "count_v", discretisation, &DiscretisationSpec::count_v)
          .label("Particles along v")
          .tip("Particles along the second surface direction")
          .range(within(2, true, 5000, true).or_special(0, "from spacing"))
          .roles(kResolution)
          .when(kParametric, "parametric shapes"));
  add(field("discretisation", "mls_order", discretisation, &DiscretisationSpec::mls_order)
          .label("MLS order")
          .tip("Order of the moving-least-squares basis")
          .range(integers_from_to(1, 4))
          .study("2,3"));
  add(field("discretisation", "support_factor", discretisation, &DiscretisationSpec::support_factor)
          .label("Support radius / spacing")
          .tip("MLS support radius as a multiple of the local spacing")
          .range(within(1, true, 8, true).or_special(0, "default for the order")));
  add(field("discretisation", "stress_points", discretisation, &DiscretisationSpec::stress_points)
          .label("Stress points")
          .tip("Quadrature points: one per cell under-integrates curved shells (imported "
               "surfaces: three per triangle)")
          .when(kParametric, "parametric shapes"));
  add(field("discretisation", "jitter", discretisation, &DiscretisationSpec::jitter)
          .label("Jitter (fraction of spacing)")
          .tip("Random in-surface perturbation of the interior particles")
          .range(within(0, true, 0.45, true))
          .when(kParametric, "parametric shapes"));
  add(field("discretisation", "jitter_seed", discretisation, &DiscretisationSpec::jitter_seed)
          .label("Jitter seed")
          .when([](const Case& c,
                   std::size_t) { return is_parametric(c) && c.discretisation.jitter > 0; },
                "jitter > 0"));
  add(field("discretisation", "shear_stabilization", discretisation,
            &DiscretisationSpec::shear_stabilization)
          .label("Shear stabilisation alpha")
          .tip("Shear stiffness scaled by d^2 / (d^2 + alpha h^2); automatic: 0.05 when "
               "thickness / spacing < 0.1, else 0; 0: plain Mindlin shear")
          .range(within(0, true, 1, true).or_special(-1, "automatic")));

  add(list("", "supports", root, &Case::supports, "Supports"));
  const auto edge_choices = [](const Case& c) {
    std::vector<Choice> out;
    for (const std::string& e : edge_names(c)) out.push_back({e, e});
    return out;
  };
  const Applies general_support = [](const Case& c, std::size_t i) {
    const SupportType t = c.supports[i].type;
    return t == SupportType::Constraint || t == SupportType::SymmetryPlane;
  };
  const Applies on_point = [general_support](const Case& c, std::size_t i) {
    return general_support(c, i) && c.supports[i].on == SupportTarget::Point;
  };
  add(field("supports", "on", support, &SupportSpec::on)
          .label("Acts on")
          .tip("A named edge, or the particle nearest to a point (constraint, symmetry_plane)")
          .when(general_support, "type constraint or symmetry_plane"));
  add(field("supports", "edge", support, &SupportSpec::edge)
          .label("Edge")
          .tip("An edge of the geometry")
          .when(
              [](const Case& c, std::size_t i) { return c.supports[i].on == SupportTarget::Edge; },
              "on edge"));
  rows.back().f.case_choices = edge_choices;
  add(field("supports", "location", support, &SupportSpec::location)
          .unit("m")
          .label("Point")
          .tip("The support acts on the particle nearest to this point")
          .when(on_point, "on point"));
  add(field("supports", "type", support, &SupportSpec::type).label("Condition"));
  const Applies driven = [](const Case& c, std::size_t i) {
    return c.supports[i].type == SupportType::PrescribedVelocity;
  };
  add(field("supports", "velocity", support, &SupportSpec::velocity)
          .unit("m/s")
          .label("Velocity")
          .tip("Prescribed translation velocity, global axes")
          .when(driven, "type prescribed_velocity"));
  add(field("supports", "radial_free", support, &SupportSpec::radial_free)
          .label("Radial direction free")
          .tip("Leave the radial direction (about the global z axis) free")
          .when(driven, "type prescribed_velocity"));
  add(field("supports", "rotation_fixed", support, &SupportSpec::rotation_fixed)
          .label("Rotations fixed")
          .tip("Also fix the rotations of the driven edge")
          .when(driven, "type prescribed_velocity"));
  const Applies constraint = [](const Case& c, std::size_t i) {
    return c.supports[i].type == SupportType::Constraint;
  };
  add(field("supports", "fix", support, &SupportSpec::fix)
          .label("Fixed components")
          .tip("Some of u1 u2 u3 (translations) r1 r2 r3 (rotations) along the axes; the "
               "rotation about the surface normal (edge-local r3) is not a degree of freedom")
          .when(constraint, "type constraint"));
  add(field("supports", "axes", support, &SupportSpec::axes)
          .label("Axes")
          .tip("Global x, y, z; or edge-local: 1 the edge tangent, 2 the in-plane normal to "
               "the edge, 3 the surface normal")
          .when(constraint, "type constraint"));
  add(field("supports", "plane_normal", support, &SupportSpec::plane_normal)
          .label("Plane normal")
          .tip("Normal of the mirror plane, global axes, any length: no displacement along it, "
               "no rotation about an axis in the plane")
          .when([](const Case& c,
                   std::size_t i) { return c.supports[i].type == SupportType::SymmetryPlane; },
                "type symmetry_plane"));

  add(list("", "loads", root, &Case::loads, "Loads"));
  auto load_is = [](std::initializer_list<LoadType> types) {
    const std::vector<LoadType> ts(types);
    return Applies([ts](const Case& c, std::size_t i) {
      return std::find(ts.begin(), ts.end(), c.loads[i].type) != ts.end();
    });
  };
  const Applies pressure = load_is({LoadType::Pressure});
  add(field("loads", "type", load, &LoadSpec::type).label("Load"));
  add(field("loads", "magnitude", load, &LoadSpec::magnitude)
          .unit("Pa | N m/m")
          .label("Magnitude")
          .tip("Pressure (Pa): acts against the surface normal (pushes the side the normal "
               "points to). Edge moment (N m per m of edge): about the edge tangent, positive "
               "turns the surface normal towards the outward edge normal")
          .when(load_is({LoadType::Pressure, LoadType::EdgeMoment}),
                "type pressure or edge_moment"));
  add(field("loads", "follower", load, &LoadSpec::follower)
          .label("Follows the shell")
          .tip("Pressure: along the current normal over the current area; point force: turns "
               "with the particle (nonlinear analysis only)")
          .when(load_is({LoadType::Pressure, LoadType::PointForce}),
                "type pressure or point_force"));
  add(field("loads", "direction", load, &LoadSpec::direction)
          .label("Direction / vector")
          .tip("Gravity: acceleration (m/s^2); point force: force (N); line load: force per "
               "length (N/m) in `axes`; point moment: moment (N m, global, in the tangent "
               "plane); pressure: optional fixed direction (0, 0, 0: the reference normal)")
          .when(
              [](const Case& c, std::size_t i) {
                const LoadSpec& l = c.loads[i];
                if (l.type == LoadType::EdgeMoment) return false;
                return l.type != LoadType::Pressure || (!l.follower && l.area == LoadArea::Whole);
              },
              "gravity, point_force, line_load, point_moment; pressure on the whole surface "
              "not following the normal"));
  add(field("loads", "location", load, &LoadSpec::location)
          .unit("m")
          .label("Location")
          .tip("Applied at the particle nearest to this point")
          .when(load_is({LoadType::PointForce, LoadType::PointMoment}),
                "type point_force or point_moment"));
  const Applies on_edge = load_is({LoadType::LineLoad, LoadType::EdgeMoment});
  add(field("loads", "edge", load, &LoadSpec::edge)
          .label("Edge")
          .tip("The edge the load is spread along (consistent MLS integration)")
          .when(on_edge, "type line_load or edge_moment"));
  rows.back().f.case_choices = edge_choices;
  add(field("loads", "axes", load, &LoadSpec::axes)
          .label("Axes")
          .tip("Components of the line load: global x, y, z; or edge-local: 1 the edge "
               "tangent, 2 the outward in-plane normal, 3 the surface normal")
          .when(load_is({LoadType::LineLoad}), "type line_load"));
  add(field("loads", "area", load, &LoadSpec::area)
          .label("Acts on")
          .tip("The whole surface, a named region (imported meshes: Gmsh physical surface "
               "groups) or the stress points inside a box")
          .when(pressure, "type pressure"));
  add(field("loads", "region", load, &LoadSpec::region)
          .roles(kIdentifier)
          .label("Region")
          .tip("Name of a surface region of the geometry")
          .when(
              [](const Case& c, std::size_t i) {
                return c.loads[i].type == LoadType::Pressure && c.loads[i].area == LoadArea::Region;
              },
              "type pressure, area region"));
  rows.back().f.case_choices = [](const Case& c) {
    std::vector<Choice> out;  // none (a text field) while the geometry cannot be read
    try {
      for (const std::string& r : region_names(c)) out.push_back({r, r});
    } catch (const std::exception&) {
    }
    return out;
  };
  const Applies boxed = [](const Case& c, std::size_t i) {
    return c.loads[i].type == LoadType::Pressure && c.loads[i].area == LoadArea::Box;
  };
  add(field("loads", "box_min", load, &LoadSpec::box_min)
          .unit("m")
          .label("Box from")
          .tip("Lower corner of the box (global axes, reference configuration)")
          .when(boxed, "type pressure, area box"));
  add(field("loads", "box_max", load, &LoadSpec::box_max)
          .unit("m")
          .label("Box to")
          .tip("Upper corner of the box (global axes, reference configuration)")
          .when(boxed, "type pressure, area box"));
  add(field("loads", "time_function", load, &LoadSpec::time_function).label("Time function"));
  add(field("loads", "ramp_time", load, &LoadSpec::ramp_time)
          .unit("s")
          .label("Ramp time")
          .tip("Duration of the linear ramp (pseudo-time in a static analysis)")
          .range(at_least(0))
          .when([](const Case& c,
                   std::size_t i) { return c.loads[i].time_function == TimeFunction::Ramp; },
                "time_function ramp"));
  const Applies tabled = [](const Case& c, std::size_t i) {
    return c.loads[i].time_function == TimeFunction::Table;
  };
  add(field("loads", "table_time", load, &LoadSpec::table_time)
          .unit("s")
          .label("Table times")
          .tip("Times of the table points, strictly increasing, >= 0 (pseudo-time in a static "
               "analysis); the factor is constant before the first and after the last")
          .when(tabled, "time_function table"));
  add(field("loads", "table_factor", load, &LoadSpec::table_factor)
          .label("Table factors")
          .tip("Load factor at each table time (piecewise linear in between)")
          .when(tabled, "time_function table"));

  add(object("", "analysis", "Analysis"));
  add(field("analysis", "type", analysis, &AnalysisSpec::type).label("Analysis"));
  add(field("analysis", "nonlinear", analysis, &AnalysisSpec::nonlinear)
          .label("Geometrically nonlinear")
          .tip("Total Lagrangian; off = small-displacement theory"));
  add(field("analysis", "end_time", analysis, &AnalysisSpec::end_time)
          .unit("s")
          .label("End time")
          .range(above(0))
          .when(kDynamic, "type dynamic"));
  add(field("analysis", "dt_safety", analysis, &AnalysisSpec::dt_safety)
          .label("Time step safety factor")
          .tip("Fraction of the computed stable step (the critical step of the discrete system); "
               "above 1 the explicit scheme is unstable: use dt_override to force a step")
          .range(within(0, false, 1, true))
          .when(kExplicit, "explicit time stepping (dynamic, or static not implicit)")
          .study("0.4,0.8"));
  add(field("analysis", "dt_override", analysis, &AnalysisSpec::dt_override)
          .unit("s")
          .label("Time step override")
          .tip("Forces this step (reported against the stable limit)")
          .range(above(0).or_special(0, "computed"))
          .when(kExplicit, "explicit time stepping"));
  add(field("analysis", "rotary_inertia_scale", analysis, &AnalysisSpec::rotary_inertia_scale)
          .label("Rotary inertia scale")
          .tip("Scales the rotary inertia so the stable step stays membrane-governed; 1 = off")
          .range(at_least(1).or_special(0, "automatic"))
          .when(kExplicit, "explicit time stepping"));
  {
    Row r = field("analysis", "static_method", analysis, &AnalysisSpec::static_method)
                .label("Static method")
                .when(kStatic, "type static");
    std::string all;
    for (const auto& row : NameTable<StaticMethod>::rows)
      if (row.value != StaticMethod::VelocitySmoothing)
        all += (all.empty() ? "" : ",") + std::string(row.name);
    r.study(all.c_str());
    add(r);
  }
  add(field("analysis", "zeta", analysis, &AnalysisSpec::zeta)
          .label("Velocity smoothing zeta")
          .tip("Velocity smoothing coefficient (eq. 38)")
          .range(within(0, true, 1, true))
          .when(
              [](const Case& c, std::size_t) {
                return is_static(c) && c.analysis.static_method == StaticMethod::VelocitySmoothing;
              },
              "static_method velocity_smoothing"));
  add(field("analysis", "tol_residual", analysis, &AnalysisSpec::tol_residual)
          .label("Residual tolerance")
          .tip("|f_ext - f_int| / |f_ext| at convergence")
          .range(within(0, false, 1, false))
          .when(kStatic, "type static"));
  add(field("analysis", "tol_kinetic", analysis, &AnalysisSpec::tol_kinetic)
          .label("Kinetic/strain energy tolerance")
          .tip("Kinetic / strain energy at convergence")
          .range(within(0, false, 1, false))
          .when(kStaticExplicit, "static, not implicit"));
  add(field("analysis", "max_steps", analysis, &AnalysisSpec::max_steps)
          .label("Step limit")
          .range(at_least(1))
          .when(kStatic, "type static"));
  add(field("analysis", "load_steps", analysis, &AnalysisSpec::load_steps)
          .label("Load steps")
          .tip("Load increments of the implicit solution")
          .range(within(1, true, 100000, true))
          .when([](const Case& c, std::size_t) { return is_implicit(c); },
                "static_method implicit"));
  add(field("analysis", "path_following", analysis, &AnalysisSpec::path_following)
          .label("Path following")
          .tip("Load control, or arc length (Crisfield or Riks) through limit points and "
               "snap-through up to the full load")
          .when([](const Case& c, std::size_t) { return is_implicit(c) && c.analysis.nonlinear; },
                "static_method implicit, nonlinear"));
  add(field("analysis", "linear_solver", analysis, &AnalysisSpec::linear_solver)
          .label("Linear solver")
          .tip("Sparse Cholesky (direct), or conjugate gradients with incomplete Cholesky and a "
               "coarse level of particle patches (iterative: a third of the memory; slower on "
               "small models); automatic: direct unless its predicted factor does not fit in "
               "memory")
          .when([](const Case& c, std::size_t) { return is_implicit(c); },
                "static_method implicit"));
  add(field("analysis", "rebuild", analysis, &AnalysisSpec::rebuild)
          .label("Neighbour rebuild")
          .tip("When the neighbour lists and MLS tables are rebuilt"));
  add(field("analysis", "rebuild_interval", analysis, &AnalysisSpec::rebuild_interval)
          .label("Rebuild every (steps)")
          .range(at_least(1))
          .when([](const Case& c,
                   std::size_t) { return c.analysis.rebuild == RebuildTrigger::Interval; },
                "rebuild interval"));
  add(field("analysis", "rebuild_threshold", analysis, &AnalysisSpec::rebuild_threshold)
          .label("Rebuild at max|u| / spacing")
          .range(above(0))
          .when([](const Case& c,
                   std::size_t) { return c.analysis.rebuild == RebuildTrigger::Displacement; },
                "rebuild displacement"));
  add(field("analysis", "energy_tolerance", analysis, &AnalysisSpec::energy_tolerance)
          .label("Energy balance tolerance")
          .tip("|energy balance| / peak energy above which the run is declared unstable")
          .range(within(0, false, 1, true))
          .when(kExplicit, "explicit time stepping"));

  add(object("", "outputs", "Outputs"));
  add(list("outputs", "probes", outputs, &OutputSpec::probes, "Probes"));
  add(field("outputs.probes", "name", probe, &ProbeSpec::name).label("Name").roles(kIdentifier));
  add(field("outputs.probes", "location", probe, &ProbeSpec::location)
          .unit("m")
          .label("Location")
          .tip("Reference configuration; the nearest particle is used"));
  add(list("outputs", "lines", outputs, &OutputSpec::lines, "Lines"));
  add(field("outputs.lines", "name", line, &LineSpec::name).label("Name").roles(kIdentifier));
  add(field("outputs.lines", "from", line, &LineSpec::from)
          .label("From (u, v)")
          .tip("Surface coordinates of the geometry"));
  add(field("outputs.lines", "to", line, &LineSpec::to)
          .label("To (u, v)")
          .tip("Surface coordinates of the geometry"));
  add(field("outputs.lines", "samples", line, &LineSpec::samples)
          .label("Samples")
          .range(within(2, true, 10000, true)));
  add(field("outputs", "reactions", outputs, &OutputSpec::reactions)
          .label("Reaction edges")
          .tip("Edges whose total reaction force is recorded"));
  add(field("outputs", "frame_interval", outputs, &OutputSpec::frame_interval)
          .unit("s")
          .label("Frame interval")
          .range(above(0).or_special(0, "about 50 frames"))
          .when(kDynamic, "type dynamic"));
  add(field("outputs", "frame_every_steps", outputs, &OutputSpec::frame_every_steps)
          .label("Frame every (steps)")
          .range(at_least(1).or_special(0, "about 50 frames"))
          .when(kStatic, "type static"));
  add(field("outputs", "history", outputs, &OutputSpec::history)
          .label("Record probe histories")
          .when(kDynamic, "type dynamic"));

  add(list("", "references", root, &Case::references, "References"));
  add(field("references", "name", reference, &ReferenceValue::name).label("Name"));
  add(field("references", "probe", reference, &ReferenceValue::probe)
          .label("Probe or edge")
          .tip("A probe name, or a reaction edge for fx, fy, fz"));
  add(field("references", "component", reference, &ReferenceValue::component).label("Component"));
  add(field("references", "measure", reference, &ReferenceValue::measure).label("Measure"));
  const Applies windowed = [](const Case& c, std::size_t i) {
    return c.references[i].measure != Measure::Final;
  };
  add(field("references", "window_from", reference, &ReferenceValue::window_from)
          .unit("s")
          .label("Window from")
          .tip("0, 0: the whole run")
          .range(at_least(0))
          .when(windowed, "measure not final"));
  add(field("references", "window_to", reference, &ReferenceValue::window_to)
          .unit("s")
          .label("Window to")
          .range(at_least(0))
          .when(windowed, "measure not final"));
  add(field("references", "expected", reference, &ReferenceValue::expected)
          .label("Expected value")
          .tip("SI units of the component"));
  add(field("references", "tolerance", reference, &ReferenceValue::tolerance)
          .label("Relative tolerance")
          .range(within(0, false, 1, true)));
  add(field("references", "source", reference, &ReferenceValue::source)
          .label("Source")
          .when([](const Case& c, std::size_t i) { return !c.references[i].source.empty(); },
                "when not empty"));

  add(list("", "reference_curves", root, &Case::reference_curves, "Reference curves"));
  add(field("reference_curves", "name", curve, &ReferenceCurve::name).label("Name"));
  add(field("reference_curves", "target", curve, &ReferenceCurve::target)
          .label("Target")
          .tip("history:PROBE, line:NAME or reaction:EDGE"));
  add(field("reference_curves", "component", curve, &ReferenceCurve::component).label("Component"));
  add(field("reference_curves", "x", curve, &ReferenceCurve::x)
          .label("x")
          .tip("Time (s) of a history, arc length (m) of a line"));
  add(field("reference_curves", "y", curve, &ReferenceCurve::y)
          .label("y")
          .tip("SI units of the component"));
  add(field("reference_curves", "source", curve, &ReferenceCurve::source)
          .label("Source")
          .when([](const Case& c, std::size_t i) { return !c.reference_curves[i].source.empty(); },
                "when not empty"));

  std::vector<Field> out;
  for (Row& r : rows) out.push_back(std::move(r.f));
  return out;
}

}  // namespace

std::string Field::pattern() const {
  return section.empty() ? key : section + "." + key;
}

std::string Field::path(std::size_t item) const {
  if (section.empty()) return key;
  return is_list(section) ? section + "." + std::to_string(item) + "." + key : section + "." + key;
}

std::string Field::child_section() const {
  return pattern();
}

bool Field::applies_to(const Case& c, std::size_t item) const {
  return !applies || applies(c, item);
}

std::string Field::label_for(const Case& c) const {
  if (shape_parameter)
    if (const auto* p = geometry::shape_of(c.geometry.type).parameter(key)) return p->label;
  return label;
}

std::string Field::tooltip_for(const Case& c) const {
  if (shape_parameter)
    if (const auto* p = geometry::shape_of(c.geometry.type).parameter(key)) return p->tooltip;
  return tooltip;
}

Range Field::range_for(const Case& c) const {
  if (shape_parameter)
    if (const auto* p = geometry::shape_of(c.geometry.type).parameter(key)) return p->range;
  return range;
}

std::vector<Choice> Field::choices_for(const Case& c) const {
  if (case_choices) return case_choices(c);
  if (section == "geometry" && key == "portion") {
    std::vector<Choice> out;
    for (Portion p : geometry::shape_of(c.geometry.type).portions())
      out.push_back({to_string(p), label_of(p)});
    return out;
  }
  return choices;
}

const std::vector<Field>& fields() {
  static const std::vector<Field> all = build();
  return all;
}

std::vector<const Field*> fields_in(const std::string& section) {
  std::vector<const Field*> out;
  for (const Field& f : fields())
    if (f.section == section) out.push_back(&f);
  return out;
}

bool is_list(const std::string& section) {
  for (const Field& f : fields())
    if (f.kind == Kind::List && f.pattern() == section) return true;
  return false;
}

std::size_t items(const Case& c, const std::string& section) {
  for (const Field& f : fields())
    if (f.kind == Kind::List && f.pattern() == section) return f.size(c);
  return 1;
}

Located locate(const std::string& path) {
  for (const Field& f : fields()) {
    if (f.kind == Kind::Object || f.kind == Kind::List) continue;
    if (!is_list(f.section)) {
      if (path == f.pattern()) return {&f, 0};
      continue;
    }
    const std::string head = f.section + ".", tail = "." + f.key;
    if (path.size() <= head.size() + tail.size() || path.compare(0, head.size(), head) != 0 ||
        path.compare(path.size() - tail.size(), tail.size(), tail) != 0)
      continue;
    const std::string index = path.substr(head.size(), path.size() - head.size() - tail.size());
    if (index.empty() || index.size() > 8 || !std::all_of(index.begin(), index.end(), ::isdigit))
      continue;
    return {&f, std::stoul(index)};
  }
  return {};
}

double number(const Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<long long>(&v)) return double(*i);
  return NAN;
}

}  // namespace shellsph::schema
