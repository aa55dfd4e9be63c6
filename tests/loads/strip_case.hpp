#pragma once
// The cantilever plate strip of the load and support tests (test_edge_loads, test_supports,
// test_mesh_loads), defined once: length L = 1 m along x in [-0.5, 0.5], width b = 0.2 m,
// thickness t = 0.05 m, E = 1 GPa, nu = 0 (no anticlastic coupling: the strip bends as a
// Timoshenko beam with the EI and kGA below), linear static, implicit, residual tolerance 1e-10.
// Each test adds its own supports, loads and probes.
#include "core/model/case.hpp"

namespace strip_case {

constexpr double kL = 1.0, kB = 0.2, kT = 0.05, kE = 1e9;
constexpr double kI = kB * kT * kT * kT / 12, kA = kB * kT, kG = kE / 2, kK = 5.0 / 6;

// The strip's material and analysis on the geometry already in c (a plate or a mesh file).
inline shellsph::Case with_strip_model(shellsph::Case c) {
  using namespace shellsph;
  c.geometry.thickness = kT;
  c.material = {kE, 0.0, 1000.0, kK};
  c.analysis.type = AnalysisType::Static;
  c.analysis.static_method = StaticMethod::Implicit;
  c.analysis.nonlinear = false;
  c.analysis.tol_residual = 1e-10;
  return c;
}

// The parametric strip on a count_u x count_v particle grid.
inline shellsph::Case plate(int count_u = 21, int count_v = 5) {
  using namespace shellsph;
  Case c;
  c.name = "strip";
  c.geometry.type = GeometryType::Plate;
  c.geometry.size_x = kL, c.geometry.size_y = kB;
  c.discretisation.count_u = count_u, c.discretisation.count_v = count_v;
  return with_strip_model(c);
}

}  // namespace strip_case
