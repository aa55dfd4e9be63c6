// validate_case, second part: outputs (probes on the surface, lines inside the surface
// coordinates), references and reference curves (everything they name must exist).
#include <set>

#include "core/schema/case_schema.hpp"
#include "core/validate/rule_checks.hpp"

namespace shellsph::rule_checks {

namespace {

void check_section(const Case& c, const char* section) {
  for (const schema::Field* f : schema::fields_in(section)) {
    if (!f->numeric()) continue;
    const std::size_t n = schema::items(c, section);
    for (std::size_t i = 0; i < n; ++i)
      if (f->applies_to(c, i))
        check_range(schema::number(f->get(c, i)), f->range_for(c), f->path(i), f->unit);
  }
}

std::string vec(const Vec3& v) {
  return "[" + num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]) + "]";
}

void validate_probes(const Case& c, const geometry::Domain& surface) {
  std::set<std::string> seen;
  const double tol = 2 * c.discretisation.spacing + c.geometry.thickness + 1e-6 * surface.size();
  for (std::size_t i = 0; i < c.outputs.probes.size(); ++i) {
    const ProbeSpec& probe = c.outputs.probes[i];
    const std::string p = at("outputs.probes", i);
    identifier(probe.name, p + ".name");
    require(seen.insert(probe.name).second, p + ".name",
            [&] { return "'" + probe.name + "' is used twice"; });
    finite3(probe.location, p + ".location");
    const double d = surface.distance_to(probe.location);
    require(d <= tol, p + ".location", [&] {
      return vec(probe.location) + " m is not allowed; it lies " + num(d) +
             " m from the modelled surface (allowed: within " + num(tol) +
             " m; coordinates are global, see the geometry conventions in docs/case-format.md)";
    });
  }
}

void validate_lines(const Case& c, const geometry::Domain& domain) {
  const auto* parametric = dynamic_cast<const geometry::Surface*>(&domain);
  if (!parametric && !c.outputs.lines.empty())
    throw InputError(at("outputs.lines", 0),
                     "lines are not allowed on a " + std::string(to_string(c.geometry.type)) +
                         " geometry: they run in surface coordinates, which an imported surface "
                         "has not; use probes (global points) or the section plot of the viewer");
  if (!parametric) return;
  const geometry::Surface& surface = *parametric;
  std::set<std::string> seen;
  const std::array<geometry::Interval, 2> r = surface.user_ranges();
  const auto names = geometry::shape_of(c.geometry.type).coordinate_names();
  const std::string coordinates = std::string("(") + names[0] + ", " + names[1] + ")";
  for (std::size_t i = 0; i < c.outputs.lines.size(); ++i) {
    const LineSpec& line = c.outputs.lines[i];
    const std::string p = at("outputs.lines", i);
    identifier(line.name, p + ".name");
    require(seen.insert(line.name).second, p + ".name",
            [&] { return "'" + line.name + "' is used twice"; });
    for (const auto& end : {std::pair{"from", line.from}, std::pair{"to", line.to}}) {
      // Named references, not a structured binding: a lambda below captures them (C++20;
      // clang 14, the fuzz build's compiler, refuses captured bindings).
      const char* key = end.first;
      const auto& point = end.second;
      for (int k = 0; k < 2; ++k) {
        const double eps = 1e-9 * std::max(1.0, std::abs(r[k].hi - r[k].lo));
        require(std::isfinite(point[k]) && point[k] >= r[k].lo - eps && point[k] <= r[k].hi + eps,
                p + "." + key + "." + std::to_string(k), [&] {
                  return num(point[k]) + " is not allowed; must be in [" + num(r[k].lo) + ", " +
                         num(r[k].hi) + "] (surface coordinates " + coordinates + ")";
                });
      }
    }
    require(line.from != line.to, p + ".to", "equals 'from'; a line needs two distinct ends");
  }
}

bool is_force(Component k) {
  return k == Component::Fx || k == Component::Fy || k == Component::Fz;
}

bool contains(const std::vector<std::string>& names, const std::string& n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}

std::vector<std::string> probe_names(const Case& c) {
  std::vector<std::string> names;
  for (const ProbeSpec& p : c.outputs.probes) names.push_back(p.name);
  return names;
}

std::vector<std::string> line_names(const Case& c) {
  std::vector<std::string> names;
  for (const LineSpec& l : c.outputs.lines) names.push_back(l.name);
  return names;
}

void validate_reference_value(const Case& c, const ReferenceValue& r, const std::string& p) {
  require(!r.name.empty(), p + ".name", "'' is not allowed; give the quantity a name");
  if (is_force(r.component))
    require(contains(c.outputs.reactions, r.probe), p + ".probe", [&] {
      return "'" + r.probe +
             "' is not a recorded reaction edge; outputs.reactions: " + list(c.outputs.reactions);
    });
  else
    require(contains(probe_names(c), r.probe), p + ".probe", [&] {
      return "'" + r.probe + "' is not a probe; outputs.probes: " + list(probe_names(c));
    });
  const bool timed = r.measure == Measure::TimeOfMin || r.measure == Measure::TimeOfMax;
  require(!timed || c.analysis.type == AnalysisType::Dynamic, p + ".measure", [&] {
    return std::string("'") + to_string(r.measure) + "' is not allowed in a static analysis";
  });
  if (r.measure != Measure::Final)
    require(r.window_to >= r.window_from, p + ".window_to", [&] {
      return num(r.window_to) + " is not allowed; must be >= window_from (" + num(r.window_from) +
             " s)";
    });
  finite(r.expected, p + ".expected");
  require(r.expected != 0, p + ".expected", "0 is not allowed; the error is relative to it");
}

void validate_curve(const Case& c, const ReferenceCurve& r, const std::string& p) {
  require(!r.name.empty(), p + ".name", "'' is not allowed; give the curve a name");
  const std::size_t colon = r.target.find(':');
  const std::string kind = r.target.substr(0, colon);
  const std::string name = colon == std::string::npos ? "" : r.target.substr(colon + 1);
  const bool force = is_force(r.component);
  if (kind == "history") {
    require(contains(probe_names(c), name), p + ".target",
            [&] { return "'" + r.target + "' names no probe; probes: " + list(probe_names(c)); });
    require(!force, p + ".component", [&] {
      return std::string("'") + to_string(r.component) + "' is not a probe quantity";
    });
  } else if (kind == "line") {
    require(contains(line_names(c), name), p + ".target",
            [&] { return "'" + r.target + "' names no line; lines: " + list(line_names(c)); });
    const bool displacement = r.component == Component::Ux || r.component == Component::Uy ||
                              r.component == Component::Uz || r.component == Component::Umag;
    require(displacement, p + ".component", [&] {
      return std::string("'") + to_string(r.component) +
             "' is not allowed for a line; use ux, uy, uz or umag";
    });
  } else if (kind == "reaction") {
    require(contains(c.outputs.reactions, name), p + ".target", [&] {
      return "'" + r.target +
             "' names no recorded reaction; outputs.reactions: " + list(c.outputs.reactions);
    });
    require(force, p + ".component", [&] {
      return std::string("'") + to_string(r.component) +
             "' is not allowed for a reaction; use fx, fy or fz";
    });
  } else {
    throw InputError(
        p + ".target",
        "'" + r.target + "' is not allowed; use history:PROBE, line:NAME or reaction:EDGE");
  }
  require(r.x.size() == r.y.size(), p + ".y", [&] {
    return std::to_string(r.y.size()) + " values is not allowed; x has " +
           std::to_string(r.x.size());
  });
  require(r.x.size() >= 2, p + ".x",
          [&] { return std::to_string(r.x.size()) + " points is not allowed; at least 2"; });
  for (std::size_t k = 0; k < r.x.size(); ++k) {
    finite(r.x[k], at(p + ".x", k));
    finite(r.y[k], at(p + ".y", k));
    require(k == 0 || r.x[k] > r.x[k - 1], at(p + ".x", k), [&] {
      return num(r.x[k]) + " is not allowed; x must increase strictly (previous " +
             num(r.x[k - 1]) + ")";
    });
  }
}

}  // namespace

void validate_outputs(const Case& c, const geometry::Domain& surface) {
  const std::vector<std::string> edges = surface.edge_names();
  check_section(c, "outputs");
  check_section(c, "outputs.probes");
  check_section(c, "outputs.lines");
  validate_probes(c, surface);
  validate_lines(c, surface);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < c.outputs.reactions.size(); ++i) {
    const std::string& e = c.outputs.reactions[i];
    const std::string p = at("outputs.reactions", i);
    require(contains(edges, e), p,
            [&] { return "'" + e + "' is not an edge of this geometry; edges: " + list(edges); });
    require(seen.insert(e).second, p, [&] { return "'" + e + "' is listed twice"; });
  }
  if (c.analysis.type == AnalysisType::Dynamic)
    require(c.outputs.frame_interval <= c.analysis.end_time, "outputs.frame_interval", [&] {
      return num(c.outputs.frame_interval) + " s is not allowed; at most analysis.end_time (" +
             num(c.analysis.end_time) + " s)";
    });
}

void validate_references(const Case& c) {
  check_section(c, "references");
  for (std::size_t i = 0; i < c.references.size(); ++i)
    validate_reference_value(c, c.references[i], at("references", i));
  for (std::size_t i = 0; i < c.reference_curves.size(); ++i)
    validate_curve(c, c.reference_curves[i], at("reference_curves", i));
}

}  // namespace shellsph::rule_checks
