#pragma once
// The discretised shell: particles on the mid-surface and stress points (quadrature points),
// in the reference configuration. Structure of arrays: entry i belongs to particle i.
// Built once by core/geometry + core/neighbors + core/mls; never changed during a run except
// by an explicit neighbour rebuild.
#include <map>
#include <string>
#include <vector>

#include "core/model/vec.hpp"

namespace shellsph {

struct ParticleSet {
  std::vector<Vec3> position;  // m, reference mid-surface points X_a
  std::vector<Vec3> normal;    // unit reference normals D_a
  std::vector<Vec3> tangent1;  // unit local frame (tangent1, tangent2, normal), right-handed
  std::vector<Vec3> tangent2;
  std::vector<double> area;                           // m^2, tributary mid-surface area
  std::vector<double> thickness;                      // m
  std::vector<std::array<double, 2>> surface_coords;  // user surface coordinates (see LineSpec)
  std::size_t size() const { return position.size(); }
};

struct StressPointSet {
  std::vector<Vec3> position;  // m, on the reference mid-surface
  std::vector<Vec3> normal;
  std::vector<Vec3> tangent1;
  std::vector<Vec3> tangent2;
  std::vector<double> weight;     // m^2, quadrature weight (area)
  std::vector<double> thickness;  // m
  std::size_t size() const { return position.size(); }
};

// Compressed neighbour list in a deterministic order: the neighbours of point i are
// index[offset[i] .. offset[i+1]) in increasing particle index.
struct NeighbourList {
  std::vector<int> offset;
  std::vector<int> index;
  int count(int i) const { return offset[i + 1] - offset[i]; }
};

struct ShellModel {
  ParticleSet particles;
  StressPointSet stress_points;
  // Named edges: particle indices along each edge, in order along the edge.
  std::map<std::string, std::vector<int>> edges;
  // Surface triangulation over particle indices (for display and exports), counter-clockwise
  // seen from the normal side.
  std::vector<std::array<int, 3>> triangles;
  // Named surface regions (the physical surface groups of an imported mesh; none on the
  // parametric shapes): indices into `triangles` of each region. For display and picking; the
  // loads read the regions' stress points (geometry::Discretised::regions). Not kept in projects
  // (a reopened project rebuilds its model from the case).
  std::map<std::string, std::vector<int>> regions;
  double spacing = 0.0;  // m, nominal particle spacing
  bool flat = false;     // all normals equal: curvature terms can be skipped
};

}  // namespace shellsph
