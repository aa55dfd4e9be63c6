#pragma once
// The field lists of the case structs, in struct order: the single source of the JSON keys.
// Reading and writing (case_json.cpp) both walk these lists, so the file format cannot drift
// from the structs. visit(v, s) calls v(key, s.field) for every field of s.
#include "core/model/case.hpp"

namespace shellsph::case_fields {

template <class V>
void visit(V& v, GeometrySpec& g) {
  v("type", g.type);
  v("portion", g.portion);
  v("thickness", g.thickness);
  v("size_x", g.size_x);
  v("size_y", g.size_y);
  v("radius", g.radius);
  v("length", g.length);
  v("half_angle_deg", g.half_angle_deg);
  v("bottom_radius", g.bottom_radius);
  v("top_radius", g.top_radius);
  v("height", g.height);
}

template <class V>
void visit(V& v, MaterialSpec& m) {
  v("youngs_modulus", m.youngs_modulus);
  v("poisson_ratio", m.poisson_ratio);
  v("density", m.density);
  v("shear_factor", m.shear_factor);
}

template <class V>
void visit(V& v, DiscretisationSpec& d) {
  v("spacing", d.spacing);
  v("count_u", d.count_u);
  v("count_v", d.count_v);
  v("mls_order", d.mls_order);
  v("support_factor", d.support_factor);
  v("stress_points", d.stress_points);
  v("jitter", d.jitter);
  v("jitter_seed", d.jitter_seed);
  v("shear_stabilization", d.shear_stabilization);
}

template <class V>
void visit(V& v, SupportSpec& s) {
  v("edge", s.edge);
  v("type", s.type);
  v("velocity", s.velocity);
  v("radial_free", s.radial_free);
  v("rotation_fixed", s.rotation_fixed);
}

template <class V>
void visit(V& v, LoadSpec& l) {
  v("type", l.type);
  v("magnitude", l.magnitude);
  v("follower", l.follower);
  v("direction", l.direction);
  v("location", l.location);
  v("time_function", l.time_function);
  v("ramp_time", l.ramp_time);
}

template <class V>
void visit(V& v, AnalysisSpec& a) {
  v("type", a.type);
  v("nonlinear", a.nonlinear);
  v("end_time", a.end_time);
  v("dt_safety", a.dt_safety);
  v("dt_override", a.dt_override);
  v("rotary_inertia_scale", a.rotary_inertia_scale);
  v("static_method", a.static_method);
  v("zeta", a.zeta);
  v("tol_residual", a.tol_residual);
  v("tol_kinetic", a.tol_kinetic);
  v("max_steps", a.max_steps);
  v("load_steps", a.load_steps);
  v("rebuild", a.rebuild);
  v("rebuild_interval", a.rebuild_interval);
  v("rebuild_threshold", a.rebuild_threshold);
  v("energy_tolerance", a.energy_tolerance);
}

template <class V>
void visit(V& v, ProbeSpec& p) {
  v("name", p.name);
  v("location", p.location);
}

template <class V>
void visit(V& v, LineSpec& l) {
  v("name", l.name);
  v("from", l.from);
  v("to", l.to);
  v("samples", l.samples);
}

template <class V>
void visit(V& v, OutputSpec& o) {
  v("probes", o.probes);
  v("lines", o.lines);
  v("reactions", o.reactions);
  v("frame_interval", o.frame_interval);
  v("frame_every_steps", o.frame_every_steps);
  v("history", o.history);
}

template <class V>
void visit(V& v, ReferenceValue& r) {
  v("name", r.name);
  v("probe", r.probe);
  v("component", r.component);
  v("measure", r.measure);
  v("window_from", r.window_from);
  v("window_to", r.window_to);
  v("expected", r.expected);
  v("tolerance", r.tolerance);
  v("source", r.source);
}

template <class V>
void visit(V& v, ReferenceCurve& r) {
  v("name", r.name);
  v("target", r.target);
  v("component", r.component);
  v("x", r.x);
  v("y", r.y);
  v("source", r.source);
}

template <class V>
void visit(V& v, Case& c) {
  v("schema", c.schema);
  v("name", c.name);
  v("description", c.description);
  v("geometry", c.geometry);
  v("material", c.material);
  v("discretisation", c.discretisation);
  v("supports", c.supports);
  v("loads", c.loads);
  v("analysis", c.analysis);
  v("outputs", c.outputs);
  v("references", c.references);
  v("reference_curves", c.reference_curves);
}

}  // namespace shellsph::case_fields
