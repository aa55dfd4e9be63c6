// validate_case: generic range checks over the schema, the shape's geometry rules, and the
// cross-field rules of a case. Every message names the JSON path, the value given and what is
// allowed; docs/case-format.md (generated from the schema) lists the same ranges.
#include "core/validate/validate_case.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/geometry/generator.hpp"
#include "core/schema/case_schema.hpp"
#include "core/validate/memory_estimate.hpp"
#include "core/validate/rule_checks.hpp"

namespace shellsph {

using namespace rule_checks;

namespace {

// Every numeric field that applies is in its range; every vector component is finite.
void check_fields(const Case& c, const std::string& section_filter) {
  for (const schema::Field& f : schema::fields()) {
    if (f.section != section_filter) continue;
    const std::size_t n = schema::items(c, f.section);
    for (std::size_t i = 0; i < n; ++i) {
      if (f.kind == schema::Kind::Object || f.kind == schema::Kind::List) continue;
      const std::string path = f.path(i);
      if (f.kind == schema::Kind::Vector3) {
        finite3(std::get<Vec3>(f.get(c, i)), path);
        continue;
      }
      if (!f.applies_to(c, i)) continue;
      if (f.roles & schema::kIdentifier) identifier(std::get<std::string>(f.get(c, i)), path);
      if (f.numeric()) check_range(schema::number(f.get(c, i)), f.range_for(c), path, f.unit);
    }
  }
}

std::unique_ptr<geometry::Domain> validate_geometry(const Case& c) {
  const GeometrySpec& g = c.geometry;
  const geometry::Shape& shape = geometry::shape_of(g.type);
  if (!shape.models(g.portion)) {
    std::string allowed;
    for (Portion p : shape.portions())
      allowed += (allowed.empty() ? "" : " or ") + std::string(to_string(p));
    throw InputError("geometry.portion", std::string("'") + to_string(g.portion) +
                                             "' is not allowed for a " + to_string(g.type) +
                                             "; use " + allowed);
  }
  check_fields(c, "geometry");
  shape.check(g);
  auto surface = shape.domain(g, c.discretisation.spacing);
  const double limit = 0.5 * surface->smallest_dimension();
  require(g.thickness <= limit, "geometry.thickness", [&] {
    return num(g.thickness) +
           " m is not allowed; a shell must be thin: at most half the smallest "
           "dimension of the modelled surface (" +
           num(limit) + " m here)";
  });
  return surface;
}

void validate_discretisation(const Case& c, const geometry::Domain& domain) {
  const DiscretisationSpec& d = c.discretisation;
  check_fields(c, "discretisation");
  const std::string p = "discretisation.";
  // The memory guard, before anything is allocated: the particles the grid will have (each
  // direction's count, given or from the spacing; an imported surface: the estimate from its
  // area) and what the run needs for them.
  const auto* parametric = dynamic_cast<const geometry::Surface*>(&domain);
  const geometry::GridCounts n =
      parametric ? geometry::grid_counts(*parametric, d) : geometry::GridCounts{};
  const double particles = parametric ? double(n.nu) * n.nv : domain.particle_estimate(d.spacing);
  const MemoryEstimate memory = estimate_memory(c, particles);
  const double allowed = memory_limit_bytes();
  const bool counted = parametric && (d.count_u > 0 || d.count_v > 0);
  require(memory.total() <= allowed,
          p + (counted ? (d.count_u > 0 ? "count_u" : "count_v") : "spacing"), [&] {
            return "about " + std::to_string(std::llround(particles)) +
                   " particles is not allowed: the run would need " + memory.describe() +
                   ", more than the " + format_bytes(allowed) +
                   " this machine allows (its memory, or SHELLSPH_MEMORY_LIMIT_MB); use a "
                   "coarser spacing or smaller counts (check the units: sizes are in m)";
          });
  if (!parametric) return;  // an imported surface: its particles are its nodes
  const geometry::Surface& S = *parametric;
  // Too coarse for the geometry: the grid needs enough particles along each side for the MLS
  // basis (and 8 around a closed direction).
  auto coarse = [&](int count, int need, double length, bool given, bool closed, const char* key) {
    const std::string path = p + (given ? key : "spacing");
    const double max_spacing = length / (need - (closed ? 0 : 1));
    require(count >= need, path, [&] {
      return (given ? "count " + std::to_string(count) : "spacing " + num(d.spacing) + " m") +
             " is too coarse for the geometry: it gives " + std::to_string(count) +
             " particles along a side of length " + num(length) + " m, at least " +
             std::to_string(need) + " are needed (spacing at most " + num(max_spacing) + " m)";
    });
  };
  coarse(n.nu, n.need_u, S.length_u, d.count_u > 0, S.periodic_u, "count_u");
  coarse(n.nv, n.need_v, S.length_v, d.count_v > 0, false, "count_v");
  const double limit = 0.5 * S.smallest_dimension();
  require(d.spacing <= limit, p + "spacing", [&] {
    return num(d.spacing) +
           " m is not allowed; at most half the smallest dimension of the "
           "modelled surface (" +
           num(limit) + " m here), or there are no interior particles";
  });
}

// General constraints name their components u1 u2 u3 (translations) r1 r2 r3 (rotations).
bool is_component(const std::string& f) {
  return f.size() == 2 && (f[0] == 'u' || f[0] == 'r') && f[1] >= '1' && f[1] <= '3';
}

void require_edge(const Case& c, const std::vector<std::string>& edges, const std::string& edge,
                  const std::string& path) {
  require(std::find(edges.begin(), edges.end(), edge) != edges.end(), path, [&] {
    return "'" + edge + "' is not an edge of this " + to_string(c.geometry.type) + " (" +
           to_string(c.geometry.portion) + "); edges: " + list(edges);
  });
}

void validate_supports(const Case& c, const std::vector<std::string>& edges) {
  check_fields(c, "supports");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < c.supports.size(); ++i) {
    const SupportSpec& s = c.supports[i];
    const std::string p = at("supports", i);
    const bool general = s.type == SupportType::Constraint || s.type == SupportType::SymmetryPlane;
    require(s.on == SupportTarget::Edge || general, p + ".on", [&] {
      return "'point' is not allowed for a '" + std::string(to_string(s.type)) +
             "' support; a point support is of type constraint or symmetry_plane";
    });
    if (s.on == SupportTarget::Edge) {
      require_edge(c, edges, s.edge, p + ".edge");
      require(seen.insert(s.edge).second, p + ".edge",
              [&] { return "'" + s.edge + "' already has a support; give one support per edge"; });
    }
    const bool driven = s.type == SupportType::PrescribedVelocity;
    require(driven || (!s.radial_free && !s.rotation_fixed),
            p + (s.radial_free ? ".radial_free" : ".rotation_fixed"), [&] {
              return "true is not allowed for a '" + std::string(to_string(s.type)) +
                     "' support; only prescribed_velocity uses it";
            });
    require(!driven || c.analysis.type == AnalysisType::Dynamic, p + ".type",
            "'prescribed_velocity' is not allowed in a static analysis; use analysis.type dynamic");
    if (s.type == SupportType::Constraint) {
      require(!s.fix.empty(), p + ".fix",
              "[] is not allowed; list the fixed components among u1, u2, u3, r1, r2, r3");
      for (std::size_t k = 0; k < s.fix.size(); ++k)
        require(is_component(s.fix[k]), at(p + ".fix", k), [&] {
          return "'" + s.fix[k] + "' is not allowed; components: u1, u2, u3, r1, r2, r3 " +
                 "(translations, rotations)";
        });
      require(s.axes == Axes::Global || s.on == SupportTarget::Edge, p + ".axes",
              "'edge_local' is not allowed for a point support (no edge there); use global");
    }
    if (s.type == SupportType::SymmetryPlane)
      require(norm(s.plane_normal) > 0, p + ".plane_normal", [&] {
        return "[0, 0, 0] is not allowed; give the normal of the symmetry plane (any length)";
      });
  }
}

void validate_table(const LoadSpec& l, const std::string& p) {
  const auto& t = l.table_time;
  const auto& f = l.table_factor;
  require(!t.empty(), p + ".table_time",
          "[] is not allowed; a table time function needs at least one (time, factor) point");
  require(t.size() == f.size(), p + ".table_factor", [&] {
    return std::to_string(f.size()) + " values are not allowed for " + std::to_string(t.size()) +
           " times in table_time; give one factor per time";
  });
  for (std::size_t k = 0; k < t.size(); ++k) {
    finite(t[k], at(p + ".table_time", k));
    finite(f[k], at(p + ".table_factor", k));
    require(t[k] >= 0, at(p + ".table_time", k),
            [&] { return num(t[k]) + " is not allowed; times must be >= 0 s"; });
    require(k == 0 || t[k] > t[k - 1], at(p + ".table_time", k), [&] {
      return num(t[k]) + " is not allowed after " + num(t[k - 1]) +
             " s; times must increase strictly";
    });
  }
}

void validate_loads(const Case& c, const std::vector<std::string>& edges,
                    const std::vector<std::string>& regions) {
  check_fields(c, "loads");
  for (std::size_t i = 0; i < c.loads.size(); ++i) {
    const LoadSpec& l = c.loads[i];
    const std::string p = at("loads", i);
    finite(l.magnitude, p + ".magnitude");
    if (l.type == LoadType::Gravity)
      require(norm(l.direction) > 0, p + ".direction",
              "[0, 0, 0] is not allowed for gravity; give the acceleration vector in m/s^2");
    if (l.type == LoadType::PointForce)
      require(norm(l.direction) > 0, p + ".direction",
              "[0, 0, 0] is not allowed for a point_force; give the force vector in N");
    if (l.type == LoadType::LineLoad)
      require(norm(l.direction) > 0, p + ".direction",
              "[0, 0, 0] is not allowed for a line_load; give the force per length in N/m");
    if (l.type == LoadType::PointMoment)
      require(norm(l.direction) > 0, p + ".direction",
              "[0, 0, 0] is not allowed for a point_moment; give the moment vector in N m");
    if (l.type == LoadType::Pressure)
      require(l.magnitude != 0, p + ".magnitude", "0 is not allowed for a pressure; give Pa");
    if (l.type == LoadType::EdgeMoment)
      require(l.magnitude != 0, p + ".magnitude",
              "0 is not allowed for an edge_moment; give N m/m");
    if (l.type == LoadType::LineLoad || l.type == LoadType::EdgeMoment)
      require_edge(c, edges, l.edge, p + ".edge");
    const bool follows = l.type == LoadType::Pressure || l.type == LoadType::PointForce;
    require(!l.follower || follows, p + ".follower", [&] {
      return "true is not allowed for a " + std::string(to_string(l.type)) +
             "; only pressure and point_force follow";
    });
    require(!l.follower || c.analysis.nonlinear, p + ".follower",
            "true is not allowed in a linear analysis (analysis.nonlinear false keeps the "
            "reference normal); set follower false or nonlinear true");
    if (l.type == LoadType::Pressure && l.area == LoadArea::Region)
      require(std::find(regions.begin(), regions.end(), l.region) != regions.end(), p + ".region",
              [&] {
                return "'" + l.region + "' is not a surface region of this " +
                       to_string(c.geometry.type) + "; " +
                       (regions.empty() ? "it has none (regions come from the physical surface "
                                          "groups of an imported mesh): use area box"
                                        : "regions: " + list(regions));
              });
    if (l.type == LoadType::Pressure && l.area == LoadArea::Box)
      for (int k = 0; k < 3; ++k)
        require(l.box_min[k] <= l.box_max[k], p + ".box_max." + std::to_string(k), [&] {
          return num(l.box_max[k]) + " m is not allowed; must be >= box_min (" + num(l.box_min[k]) +
                 " m)";
        });
    if (l.time_function == TimeFunction::Ramp)
      require(l.ramp_time > 0, p + ".ramp_time", [&] {
        return num(l.ramp_time) + " is not allowed; must be > 0 s (a ramp needs a duration)";
      });
    if (l.time_function == TimeFunction::Table) validate_table(l, p);
  }
}

}  // namespace

std::vector<std::string> edge_names(const Case& c) {
  return geometry::make_domain(c.geometry, c.discretisation.spacing)->edge_names();
}

std::vector<std::string> region_names(const Case& c) {
  return geometry::make_domain(c.geometry, c.discretisation.spacing)->region_names();
}

void validate_case(const Case& c) {
  require(c.schema == kCaseSchema, "schema", [&] {
    return std::to_string(c.schema) + " is not allowed; this ShellSPH writes schema " +
           std::to_string(kCaseSchema);
  });
  check_fields(c, "");
  const auto surface = validate_geometry(c);
  check_fields(c, "material");
  validate_discretisation(c, *surface);
  const std::vector<std::string> edges = surface->edge_names();
  validate_supports(c, edges);
  validate_loads(c, edges, surface->region_names());
  check_fields(c, "analysis");
  // Arc length passes limit points on an indefinite tangent, where conjugate gradients break
  // down: its path needs the factor (automatic still falls back to CG for a factor that does
  // not fit; such a run then stops at the limit point with Newton's failure, not a result).
  const AnalysisSpec& a = c.analysis;
  require(a.linear_solver != solve::LinearSolver::Iterative || !a.nonlinear ||
              a.static_method != StaticMethod::Implicit ||
              a.path_following == PathFollowing::LoadControl,
          "analysis.linear_solver", [&] {
            return std::string(
                       "'iterative' is not allowed with arc length "
                       "(analysis.path_following ") +
                   to_string(a.path_following) +
                   "): past a limit point the tangent is indefinite and conjugate gradients "
                   "break down; use direct or automatic";
          });
  validate_outputs(c, *surface);
  validate_references(c);
}

}  // namespace shellsph
