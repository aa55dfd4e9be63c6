#pragma once
// Small shared helpers of the core tests: case builders for the four shapes and a few
// vector/matrix utilities. Header only; each test includes what it uses.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/model/case.hpp"
#include "core/shell/rotation.hpp"

namespace testing {

using shellsph::Case;
using shellsph::GeometryType;
using shellsph::Portion;
using shellsph::Vec3;
using shellsph::boundary::Mat3;

constexpr double kPi = 3.14159265358979323846;

inline Case named_case(const std::string& name) {  // every case has a name (validate_case)
  Case c;
  c.name = name;
  return c;
}

// Geometry of each shape with the paper's proportions, scaled to about 1 m, and a particle
// count that keeps the tests fast.
inline Case shape_case(GeometryType type, Portion portion, int count_u, int count_v,
                       int order = 2) {
  Case c = named_case("test");
  auto& g = c.geometry;
  g.type = type;
  g.portion = portion;
  switch (type) {
    case GeometryType::Mesh:
      break;  // an imported surface: tests/io/test_mesh_case.cpp
    case GeometryType::Plate:
      g.size_x = 1.0, g.size_y = 0.8, g.thickness = 0.02;
      break;
    case GeometryType::Cylinder:
      g.radius = 0.762, g.length = 1.524, g.half_angle_deg = 40, g.thickness = 0.0076;
      break;
    case GeometryType::SphericalCap:
      g.radius = 0.5657, g.half_angle_deg = 26.67, g.thickness = 0.0104;
      break;
    case GeometryType::Cone:
      g.bottom_radius = 0.508, g.top_radius = 0.254, g.height = 0.254, g.thickness = 0.0127;
      break;
    case GeometryType::Disc:
      g.radius = 0.5, g.thickness = 0.01;
      break;
    case GeometryType::Annulus:
      g.radius = 0.5, g.inner_radius = 0.2, g.thickness = 0.01;
      break;
    case GeometryType::SphericalZone:
      g.radius = 0.5, g.hole_angle_deg = 18, g.half_angle_deg = 90, g.thickness = 0.005;
      break;
    case GeometryType::Tube:
      g.radius = 0.3, g.length = 1.0, g.thickness = 0.005;
      break;
    case GeometryType::PlateWithHole:  // full: an offset hole
      g.size_x = 1.0, g.size_y = 0.8, g.hole_radius = 0.15, g.thickness = 0.01;
      if (portion == Portion::Full) g.hole_x = 0.1, g.hole_y = -0.05;
      break;
    case GeometryType::Revolution:  // a straight meridian (exact): the cone's frustum
      g.meridian_r = {0.5, 0.3}, g.meridian_z = {0.0, 0.4}, g.thickness = 0.01;
      break;
  }
  c.discretisation.count_u = count_u;
  c.discretisation.count_v = count_v;
  c.discretisation.mls_order = order;
  return c;
}

// Clamped square plate of side a (full: edges x/y min/max clamped; quarter: x_min, y_min
// symmetry) with a uniform fixed pressure q against the normal.
inline Case clamped_plate(Portion portion, int count, double a, double d, double q) {
  Case c = named_case("clamped_plate");
  c.geometry.type = GeometryType::Plate;
  c.geometry.portion = portion;
  c.geometry.size_x = c.geometry.size_y = a;
  c.geometry.thickness = d;
  c.discretisation.count_u = c.discretisation.count_v = count;
  const bool quarter = portion == Portion::Quarter;
  for (const char* e : {"x_max", "y_max"})
    c.supports.push_back({e, shellsph::SupportType::Clamped});
  for (const char* e : {"x_min", "y_min"})
    c.supports.push_back(
        {e, quarter ? shellsph::SupportType::Symmetry : shellsph::SupportType::Clamped});
  shellsph::LoadSpec l;
  l.type = shellsph::LoadType::Pressure;
  l.magnitude = q;
  c.loads.push_back(l);
  return c;
}

// The benchmark spherical cap (docs/benchmarks.md section 3) as a quarter model: symmetry planes,
// the rim supported as given, the 4.1369 MPa pressure (following the normal when asked);
// discretisation and analysis are the caller's.
inline Case benchmark_cap(shellsph::SupportType rim, bool follower = false) {
  Case c = named_case("test");
  c.geometry.type = GeometryType::SphericalCap, c.geometry.portion = Portion::Quarter;
  c.geometry.radius = 0.56566, c.geometry.half_angle_deg = 26.67, c.geometry.thickness = 0.010414;
  c.material = {7.2395e10, 0.3, 2618.3, 5.0 / 6};
  c.supports = {{"sym_x", shellsph::SupportType::Symmetry},
                {"sym_y", shellsph::SupportType::Symmetry},
                {"rim", rim}};
  shellsph::LoadSpec p;
  p.type = shellsph::LoadType::Pressure, p.magnitude = 4.1369e6, p.follower = follower;
  c.loads = {p};
  return c;
}

inline Vec3 mat_vec(const Mat3& M, const Vec3& v) {
  return shellsph::boundary::mat_vec(M, v);
}

// Deterministic unit vector from a seed (for "arbitrary" rotation axes).
inline Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v{n(rng), n(rng), n(rng)};
  return shellsph::normalized(v);
}

inline double max_abs(const Mat3& A) {
  double m = 0;
  for (double x : A) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace testing
