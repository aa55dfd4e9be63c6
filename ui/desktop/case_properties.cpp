#include "ui/desktop/case_properties.hpp"

#include <QLocale>
#include <QRegularExpression>

#include "core/io/case_json.hpp"

namespace shellsph::desktop {

namespace {

// All values of an enum with `count` members numbered from 0, by their case-file names.
template <class E>
QStringList enum_names(int count) {
  QStringList out;
  for (int i = 0; i < count; ++i) out << QString::fromLatin1(to_string(static_cast<E>(i)));
  return out;
}
template <class E>
E enum_from(const QVariant& v, int count) {
  for (int i = 0; i < count; ++i)
    if (v.toString() == QLatin1String(to_string(static_cast<E>(i)))) return static_cast<E>(i);
  return static_cast<E>(0);
}

// Builders for the common property shapes. `field` maps a Case to the member edited.
template <class F>
Property number(std::string path, QString label, QString unit, F field, QString tip = {}) {
  Property p;
  p.path = std::move(path), p.label = std::move(label), p.unit = std::move(unit);
  p.kind = PropKind::Number, p.tooltip = std::move(tip);
  p.get = [field](const Case& c) { return QVariant(double(field(const_cast<Case&>(c)))); };
  p.set = [field](Case& c, const QVariant& v) { field(c) = v.toDouble(); };
  return p;
}
template <class F>
Property integer(std::string path, QString label, F field, QString tip = {}) {
  Property p;
  p.path = std::move(path), p.label = std::move(label), p.kind = PropKind::Integer;
  p.tooltip = std::move(tip);
  p.get = [field](const Case& c) { return QVariant(qlonglong(field(const_cast<Case&>(c)))); };
  p.set = [field](Case& c, const QVariant& v) {
    using T = std::decay_t<decltype(field(c))>;
    field(c) = static_cast<T>(v.toLongLong());
  };
  return p;
}
template <class E, class F>
Property choice(std::string path, QString label, int count, F field) {
  Property p;
  p.path = std::move(path), p.label = std::move(label), p.kind = PropKind::Choice;
  p.choices = enum_names<E>(count);
  p.get = [field](const Case& c) {
    return QVariant(QString::fromLatin1(to_string(field(const_cast<Case&>(c)))));
  };
  p.set = [field, count](Case& c, const QVariant& v) { field(c) = enum_from<E>(v, count); };
  return p;
}
template <class F>
Property boolean(std::string path, QString label, F field, QString tip = {}) {
  Property p;
  p.path = std::move(path), p.label = std::move(label), p.kind = PropKind::Bool;
  p.tooltip = std::move(tip);
  p.get = [field](const Case& c) { return QVariant(bool(field(const_cast<Case&>(c)))); };
  p.set = [field](Case& c, const QVariant& v) { field(c) = v.toBool(); };
  return p;
}
template <class F>
Property vector(std::string path, QString label, QString unit, F field, QString tip = {}) {
  Property p;
  p.path = std::move(path), p.label = std::move(label), p.unit = std::move(unit);
  p.kind = PropKind::Vector, p.tooltip = std::move(tip);
  p.get = [field](const Case& c) { return QVariant(format_vector(field(const_cast<Case&>(c)))); };
  p.set = [field](Case& c, const QVariant& v) {
    Vec3 x;
    if (parse_vector(v.toString(), &x)) field(c) = x;
  };
  return p;
}
template <class F>
Property text(std::string path, QString label, F field) {
  Property p;
  p.path = std::move(path), p.label = std::move(label), p.kind = PropKind::Text;
  p.get = [field](const Case& c) {
    return QVariant(QString::fromStdString(field(const_cast<Case&>(c))));
  };
  p.set = [field](Case& c, const QVariant& v) { field(c) = v.toString().toStdString(); };
  return p;
}

std::vector<Property> geometry_props(const Case& c) {
  std::vector<Property> p;
  const GeometryType t = c.geometry.type;
  p.push_back(choice<GeometryType>(
      "geometry.type", "Shape", 4, [](Case & k) -> auto& { return k.geometry.type; }));
  if (t != GeometryType::Cone)
    p.push_back(choice<Portion>(
        "geometry.portion", "Portion modelled", 3,
        [](Case & k) -> auto& { return k.geometry.portion; }));
  p.push_back(number(
      "geometry.thickness", "Thickness", "m",
      [](Case & k) -> auto& { return k.geometry.thickness; }));
  if (t == GeometryType::Plate) {
    p.push_back(number(
        "geometry.size_x", "Size x", "m", [](Case & k) -> auto& { return k.geometry.size_x; }));
    p.push_back(number(
        "geometry.size_y", "Size y", "m", [](Case & k) -> auto& { return k.geometry.size_y; }));
  }
  if (t == GeometryType::Cylinder || t == GeometryType::SphericalCap)
    p.push_back(number(
        "geometry.radius", "Radius", "m", [](Case & k) -> auto& { return k.geometry.radius; }));
  if (t == GeometryType::Cylinder)
    p.push_back(number(
        "geometry.length", "Length", "m", [](Case & k) -> auto& { return k.geometry.length; }));
  if (t == GeometryType::Cylinder || t == GeometryType::SphericalCap)
    p.push_back(number(
        "geometry.half_angle_deg", "Half angle", "deg",
        [](Case & k) -> auto& { return k.geometry.half_angle_deg; },
        t == GeometryType::Cylinder ? "Half opening angle from the crown"
                                    : "Polar half angle of the cap"));
  if (t == GeometryType::Cone) {
    p.push_back(number(
        "geometry.bottom_radius", "Bottom radius", "m",
        [](Case & k) -> auto& { return k.geometry.bottom_radius; }));
    p.push_back(number(
        "geometry.top_radius", "Top radius", "m",
        [](Case & k) -> auto& { return k.geometry.top_radius; }));
    p.push_back(number(
        "geometry.height", "Height", "m", [](Case & k) -> auto& { return k.geometry.height; }));
  }
  return p;
}

std::vector<Property> material_props() {
  return {number(
              "material.youngs_modulus", "Young's modulus E", "Pa",
              [](Case & k) -> auto& { return k.material.youngs_modulus; }),
          number(
              "material.poisson_ratio", "Poisson ratio nu", "",
              [](Case & k) -> auto& { return k.material.poisson_ratio; }, "in (-1, 0.5)"),
          number(
              "material.density", "Density", "kg/m^3",
              [](Case & k) -> auto& { return k.material.density; }),
          number(
              "material.shear_factor", "Shear correction factor", "",
              [](Case & k) -> auto& { return k.material.shear_factor; }, "default 5/6")};
}

std::vector<Property> discretisation_props(const Case& c) {
  std::vector<Property> p;
  p.push_back(number(
      "discretisation.spacing", "Particle spacing", "m",
      [](Case & k) -> auto& { return k.discretisation.spacing; },
      "Target spacing, used where a count is 0"));
  p.push_back(integer(
      "discretisation.count_u", "Particles along u",
      [](Case & k) -> auto& { return k.discretisation.count_u; }, "0: from the spacing"));
  p.push_back(integer(
      "discretisation.count_v", "Particles along v",
      [](Case & k) -> auto& { return k.discretisation.count_v; }, "0: from the spacing"));
  p.push_back(integer(
      "discretisation.mls_order", "MLS order",
      [](Case & k) -> auto& { return k.discretisation.mls_order; }, "1..4"));
  p.push_back(number(
      "discretisation.support_factor", "Support radius / spacing", "",
      [](Case & k) -> auto& { return k.discretisation.support_factor; },
      "0: default for the order"));
  p.push_back(choice<StressPointLayout>(
      "discretisation.stress_points", "Stress points", 2,
      [](Case & k) -> auto& { return k.discretisation.stress_points; }));
  p.push_back(number(
      "discretisation.shear_stabilization", "Shear stabilisation alpha", "",
      [](Case & k) -> auto& { return k.discretisation.shear_stabilization; },
      "d^2 / (d^2 + alpha h^2) on the shear stiffness; -1: automatic (thin shells), 0: none"));
  p.push_back(number(
      "discretisation.jitter", "Jitter (fraction of spacing)", "",
      [](Case & k) -> auto& { return k.discretisation.jitter; }));
  if (c.discretisation.jitter > 0)
    p.push_back(integer(
        "discretisation.jitter_seed", "Jitter seed",
        [](Case & k) -> auto& { return k.discretisation.jitter_seed; }));
  return p;
}

std::vector<Property> analysis_props(const Case& c) {
  std::vector<Property> p;
  const auto& a = c.analysis;
  const bool dyn = a.type == AnalysisType::Dynamic;
  p.push_back(choice<AnalysisType>(
      "analysis.type", "Analysis", 2, [](Case & k) -> auto& { return k.analysis.type; }));
  p.push_back(boolean(
      "analysis.nonlinear", "Geometrically nonlinear",
      [](Case & k) -> auto& { return k.analysis.nonlinear; },
      "Total Lagrangian; off = small-displacement theory"));
  if (dyn)
    p.push_back(number(
        "analysis.end_time", "End time", "s",
        [](Case & k) -> auto& { return k.analysis.end_time; }));
  if (!dyn)
    p.push_back(choice<StaticMethod>(
        "analysis.static_method", "Static method", 4,
        [](Case & k) -> auto& { return k.analysis.static_method; }));
  const bool implicit = !dyn && a.static_method == StaticMethod::Implicit;
  if (!implicit) {
    p.push_back(number(
        "analysis.dt_safety", "Time step safety factor", "",
        [](Case & k) -> auto& { return k.analysis.dt_safety; }));
    p.push_back(number(
        "analysis.dt_override", "Time step override", "s",
        [](Case & k) -> auto& { return k.analysis.dt_override; }, "0: computed"));
    p.push_back(number(
        "analysis.rotary_inertia_scale", "Rotary inertia scale", "",
        [](Case & k) -> auto& { return k.analysis.rotary_inertia_scale; },
        "0 = automatic, 1 = off, > 1 = factor"));
  }
  if (!dyn && a.static_method == StaticMethod::VelocitySmoothing)
    p.push_back(number(
        "analysis.zeta", "Velocity smoothing zeta", "",
        [](Case & k) -> auto& { return k.analysis.zeta; }, "eq. 38"));
  if (!dyn) {
    p.push_back(number(
        "analysis.tol_residual", "Residual tolerance", "",
        [](Case & k) -> auto& { return k.analysis.tol_residual; }));
    if (!implicit)
      p.push_back(number(
          "analysis.tol_kinetic", "Kinetic/strain energy tolerance", "",
          [](Case & k) -> auto& { return k.analysis.tol_kinetic; }));
    p.push_back(integer(
        "analysis.max_steps", "Step limit",
        [](Case & k) -> auto& { return k.analysis.max_steps; }));
  }
  if (implicit)
    p.push_back(integer(
        "analysis.load_steps", "Load steps",
        [](Case & k) -> auto& { return k.analysis.load_steps; }));
  p.push_back(choice<RebuildTrigger>(
      "analysis.rebuild", "Neighbour rebuild", 3,
      [](Case & k) -> auto& { return k.analysis.rebuild; }));
  if (a.rebuild == RebuildTrigger::Interval)
    p.push_back(integer(
        "analysis.rebuild_interval", "Rebuild every (steps)",
        [](Case & k) -> auto& { return k.analysis.rebuild_interval; }));
  if (a.rebuild == RebuildTrigger::Displacement)
    p.push_back(number(
        "analysis.rebuild_threshold", "Rebuild at max|u| / spacing", "",
        [](Case & k) -> auto& { return k.analysis.rebuild_threshold; }));
  if (dyn)
    p.push_back(number(
        "analysis.energy_tolerance", "Energy balance tolerance", "",
        [](Case & k) -> auto& { return k.analysis.energy_tolerance; }));
  return p;
}

// List items are addressed as the core names them: "supports.0.type".
std::string idx(const char* list, int i) {
  return std::string(list) + "." + std::to_string(i);
}

std::vector<Property> support_props(const Case& c, int i) {
  std::vector<Property> p;
  const std::string b = idx("supports", i);
  auto S = [i](Case& k) -> SupportSpec& { return k.supports[std::size_t(i)]; };
  Property edge = text(
      b + ".edge", "Edge", [S](Case & k) -> auto& { return S(k).edge; });
  edge.kind = PropKind::Choice;
  edge.choices = edge_name_list(c.geometry);
  p.push_back(edge);
  p.push_back(choice<SupportType>(
      b + ".type", "Condition", 7, [S](Case & k) -> auto& { return S(k).type; }));
  if (c.supports[std::size_t(i)].type == SupportType::PrescribedVelocity) {
    p.push_back(vector(
        b + ".velocity", "Velocity", "m/s", [S](Case & k) -> auto& { return S(k).velocity; }));
    p.push_back(boolean(
        b + ".radial_free",
        "Radial direction free", [S](Case & k) -> auto& { return S(k).radial_free; }));
    p.push_back(boolean(
        b + ".rotation_fixed",
        "Rotations fixed", [S](Case & k) -> auto& { return S(k).rotation_fixed; }));
  }
  return p;
}

std::vector<Property> load_props(const Case& c, int i) {
  std::vector<Property> p;
  const std::string b = idx("loads", i);
  auto L = [i](Case& k) -> LoadSpec& { return k.loads[std::size_t(i)]; };
  const LoadSpec& l = c.loads[std::size_t(i)];
  p.push_back(choice<LoadType>(
      b + ".type", "Load", 3, [L](Case & k) -> auto& { return L(k).type; }));
  if (l.type == LoadType::Pressure) {
    p.push_back(number(
        b + ".magnitude", "Pressure", "Pa", [L](Case & k) -> auto& { return L(k).magnitude; },
        "Acts against the surface normal"));
    p.push_back(boolean(
        b + ".follower", "Follows the normal", [L](Case & k) -> auto& { return L(k).follower; }));
    if (!l.follower)
      p.push_back(vector(
          b + ".direction", "Fixed direction (optional)",
          "", [L](Case & k) -> auto& { return L(k).direction; },
          "0, 0, 0: along the reference normal"));
  }
  if (l.type == LoadType::Gravity)
    p.push_back(vector(
        b + ".direction", "Acceleration",
        "m/s^2", [L](Case & k) -> auto& { return L(k).direction; }));
  if (l.type == LoadType::PointForce) {
    p.push_back(vector(
        b + ".direction", "Force", "N", [L](Case & k) -> auto& { return L(k).direction; }));
    p.push_back(vector(
        b + ".location", "Location", "m", [L](Case & k) -> auto& { return L(k).location; }));
  }
  p.push_back(choice<TimeFunction>(
      b + ".time_function", "Time function",
      2, [L](Case & k) -> auto& { return L(k).time_function; }));
  if (l.time_function == TimeFunction::Ramp)
    p.push_back(number(
        b + ".ramp_time", "Ramp time", "s", [L](Case & k) -> auto& { return L(k).ramp_time; }));
  return p;
}

std::vector<Property> output_props(const Case& c) {
  std::vector<Property> p;
  const bool dyn = c.analysis.type == AnalysisType::Dynamic;
  if (dyn) {
    p.push_back(number(
        "outputs.frame_interval", "Frame interval", "s",
        [](Case & k) -> auto& { return k.outputs.frame_interval; }, "0: about 50 frames per run"));
    p.push_back(boolean(
        "outputs.history", "Record probe histories",
        [](Case & k) -> auto& { return k.outputs.history; }));
  } else {
    p.push_back(integer(
        "outputs.frame_every_steps", "Frame every (steps)",
        [](Case & k) -> auto& { return k.outputs.frame_every_steps; },
        "0: about 50 frames per run"));
  }
  Property r;
  r.path = "outputs.reactions", r.label = "Reaction edges", r.kind = PropKind::Text;
  r.tooltip = "Comma-separated edge names";
  r.get = [](const Case& k) {
    QStringList l;
    for (const auto& e : k.outputs.reactions) l << QString::fromStdString(e);
    return QVariant(l.join(", "));
  };
  r.set = [](Case& k, const QVariant& v) {
    k.outputs.reactions.clear();
    for (const QString& e : v.toString().split(',', Qt::SkipEmptyParts))
      if (!e.trimmed().isEmpty()) k.outputs.reactions.push_back(e.trimmed().toStdString());
  };
  p.push_back(r);
  return p;
}

std::vector<Property> probe_props(int i) {
  const std::string b = idx("outputs.probes", i);
  auto P = [i](Case& k) -> ProbeSpec& { return k.outputs.probes[std::size_t(i)]; };
  return {text(
              b + ".name", "Name", [P](Case & k) -> auto& { return P(k).name; }),
          vector(
              b + ".location", "Location", "m", [P](Case & k) -> auto& { return P(k).location; },
              "Reference configuration; the nearest particle is used")};
}

std::vector<Property> line_props(int i) {
  const std::string b = idx("outputs.lines", i);
  auto L = [i](Case& k) -> LineSpec& { return k.outputs.lines[std::size_t(i)]; };
  auto pair = [](std::string path, QString label, auto field) {
    Property p;
    p.path = std::move(path), p.label = std::move(label), p.kind = PropKind::Vector;
    p.tooltip = "Surface coordinates (u, v) of the geometry";
    p.get = [field](const Case& c) {
      const auto& a = field(const_cast<Case&>(c));
      return QVariant(format_number(a[0]) + ", " + format_number(a[1]));
    };
    p.set = [field](Case& c, const QVariant& v) {
      const QStringList parts =
          v.toString().split(QRegularExpression("[,\\s]+"), Qt::SkipEmptyParts);
      double a = 0, b2 = 0;
      if (parts.size() == 2 && parse_number(parts[0], &a) && parse_number(parts[1], &b2))
        field(c) = {a, b2};
    };
    return p;
  };
  return {text(
              b + ".name", "Name", [L](Case & k) -> auto& { return L(k).name; }),
          pair(
              b + ".from", "From (u, v)", [L](Case & k) -> auto& { return L(k).from; }),
          pair(
              b + ".to", "To (u, v)", [L](Case & k) -> auto& { return L(k).to; }),
          integer(
              b + ".samples", "Samples", [L](Case & k) -> auto& { return L(k).samples; })};
}

}  // namespace

const std::vector<Section>& all_sections() {
  static const std::vector<Section> s = {
      Section::Geometry,       Section::Material, Section::Supports, Section::Loads,
      Section::Discretisation, Section::Analysis, Section::Outputs};
  return s;
}

QString section_name(Section s) {
  switch (s) {
    case Section::Geometry:
      return "Geometry";
    case Section::Material:
      return "Material";
    case Section::Supports:
      return "Supports";
    case Section::Loads:
      return "Loads";
    case Section::Discretisation:
      return "Discretisation";
    case Section::Analysis:
      return "Analysis";
    case Section::Outputs:
      return "Outputs";
  }
  return {};
}

QStringList edge_name_list(const GeometrySpec& g) {
  QStringList out;
  for (const auto& e : shellsph::edge_names(g)) out << QString::fromStdString(e);
  return out;
}

std::vector<Property> properties_for(const Case& c, const NodeRef& n) {
  const auto in = [](int i, std::size_t size) { return i >= 0 && std::size_t(i) < size; };
  switch (n.kind) {
    case NodeKind::Support:
      return in(n.index, c.supports.size()) ? support_props(c, n.index) : std::vector<Property>{};
    case NodeKind::Load:
      return in(n.index, c.loads.size()) ? load_props(c, n.index) : std::vector<Property>{};
    case NodeKind::Probe:
      return in(n.index, c.outputs.probes.size()) ? probe_props(n.index) : std::vector<Property>{};
    case NodeKind::Line:
      return in(n.index, c.outputs.lines.size()) ? line_props(n.index) : std::vector<Property>{};
    case NodeKind::Section:
      break;
  }
  switch (n.section) {
    case Section::Geometry:
      return geometry_props(c);
    case Section::Material:
      return material_props();
    case Section::Discretisation:
      return discretisation_props(c);
    case Section::Analysis:
      return analysis_props(c);
    case Section::Outputs:
      return output_props(c);
    case Section::Supports:
    case Section::Loads:
      return {};
  }
  return {};
}

Property find_property(const Case& c, const std::string& path) {
  std::vector<NodeRef> nodes;
  for (Section s : all_sections()) nodes.push_back({s, NodeKind::Section, -1});
  for (int i = 0; i < int(c.supports.size()); ++i)
    nodes.push_back({Section::Supports, NodeKind::Support, i});
  for (int i = 0; i < int(c.loads.size()); ++i)
    nodes.push_back({Section::Loads, NodeKind::Load, i});
  for (int i = 0; i < int(c.outputs.probes.size()); ++i)
    nodes.push_back({Section::Outputs, NodeKind::Probe, i});
  for (int i = 0; i < int(c.outputs.lines.size()); ++i)
    nodes.push_back({Section::Outputs, NodeKind::Line, i});
  for (const auto& n : nodes)
    for (auto& p : properties_for(c, n))
      if (p.path == path) return p;
  return {};
}

bool parse_number(const QString& text, double* out) {
  bool ok = false;
  const double v = QLocale::c().toDouble(text.trimmed(), &ok);
  if (ok && std::isfinite(v)) *out = v;
  return ok && std::isfinite(v);
}

bool parse_vector(const QString& text, Vec3* out) {
  const QStringList parts = text.split(QRegularExpression("[,;\\s]+"), Qt::SkipEmptyParts);
  if (parts.size() != 3) return false;
  Vec3 v;
  for (int k = 0; k < 3; ++k)
    if (!parse_number(parts[k], &v[std::size_t(k)])) return false;
  *out = v;
  return true;
}

QString format_number(double v) {
  return QLocale::c().toString(v, 'g', 10);
}
QString format_vector(const Vec3& v) {
  return format_number(v[0]) + ", " + format_number(v[1]) + ", " + format_number(v[2]);
}

QString node_label(const Case& c, const NodeRef& n) {
  const std::size_t i = std::size_t(n.index);
  switch (n.kind) {
    case NodeKind::Section:
      return section_name(n.section);
    case NodeKind::Support:
      return QString("%1: %2").arg(QString::fromStdString(c.supports[i].edge),
                                   to_string(c.supports[i].type));
    case NodeKind::Load: {
      const LoadSpec& l = c.loads[i];
      if (l.type == LoadType::Pressure)
        return QString("pressure %1 Pa").arg(format_number(l.magnitude));
      if (l.type == LoadType::Gravity)
        return QString("gravity (%1) m/s^2").arg(format_vector(l.direction));
      return QString("point force (%1) N").arg(format_vector(l.direction));
    }
    case NodeKind::Probe:
      return "Probe " + QString::fromStdString(c.outputs.probes[i].name);
    case NodeKind::Line:
      return "Line " + QString::fromStdString(c.outputs.lines[i].name);
  }
  return {};
}

}  // namespace shellsph::desktop
