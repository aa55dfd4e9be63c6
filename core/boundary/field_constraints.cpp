#include "core/boundary/field_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/model/errors.hpp"

namespace shellsph::boundary {

void FieldConstraints::finalise(const std::vector<double>& mass, std::size_t particles) {
  coef.resize(shape.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int k = support.offset[r]; k < support.offset[r + 1]; ++k) coef[k] = shape[k] * rows[r].dir;
  inv_mass_.resize(particles);
  for (std::size_t j = 0; j < particles; ++j) inv_mass_[j] = 1.0 / mass[j];
  build_pattern(particles);
  factorise();
}

void FieldConstraints::finalise_rotations(const std::vector<double>& inertia, const std::vector<Vec3>& directors) {
  inv_mass_.resize(inertia.size());
  for (std::size_t j = 0; j < inertia.size(); ++j) inv_mass_[j] = 1.0 / inertia[j];
  coef.resize(shape.size());
  build_pattern(inertia.size());
  update_rotations(directors);
}

void FieldConstraints::update_rotations(const std::vector<Vec3>& directors) {
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int k = support.offset[r]; k < support.offset[r + 1]; ++k)
      coef[k] = shape[k] * cross(directors[support.index[k]], rows[r].dir);
  factorise();
}

// Pairs of rows sharing a particle j give S_rs = sum_j coef_rj . coef_sj / m_j (r >= s).
void FieldConstraints::build_pattern(std::size_t particles) {
  const int nr = static_cast<int>(rows.size());
  rhs_.resize(nr), mu_.resize(nr);
  pairs_.clear(), entry_value_.clear();
  if (nr == 0) return;
  std::vector<std::vector<std::pair<int, int>>> by_particle(particles);  // (row, slot)
  for (int r = 0; r < nr; ++r)
    for (int k = support.offset[r]; k < support.offset[r + 1]; ++k) by_particle[support.index[k]].push_back({r, k});
  std::map<std::pair<int, int>, int> entry_of;
  for (std::size_t j = 0; j < particles; ++j)
    for (auto [r, kr] : by_particle[j])
      for (auto [s, ks] : by_particle[j]) {
        if (s > r) continue;
        auto it = entry_of.emplace(std::make_pair(r, s), static_cast<int>(entry_of.size())).first;
        pairs_.push_back({it->second, kr, ks, static_cast<int>(j)});
      }
  std::vector<Eigen::Triplet<double>> t;
  for (auto& [rs, e] : entry_of) t.emplace_back(rs.first, rs.second, 1.0);
  S_.resize(nr, nr);
  S_.setFromTriplets(t.begin(), t.end());
  entry_value_.assign(entry_of.size(), 0);
  for (auto& [rs, e] : entry_of) entry_value_[e] = static_cast<int>(&S_.coeffRef(rs.first, rs.second) - S_.valuePtr());
  solver_ = std::make_shared<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>>();
  solver_->analyzePattern(S_);
}

void FieldConstraints::factorise() {
  if (rows.empty()) return;
  std::fill(S_.valuePtr(), S_.valuePtr() + S_.nonZeros(), 0.0);
  for (const Pair& p : pairs_) S_.valuePtr()[entry_value_[p.entry]] += dot(coef[p.kr], coef[p.ks]) * inv_mass_[p.j];
  solver_->factorize(S_);
  bool ok = solver_->info() == Eigen::Success;
  if (ok) {  // a zero or negative pivot means dependent rows
    const Eigen::VectorXd D = solver_->vectorD();
    ok = D.minCoeff() > 1e-12 * std::max(D.maxCoeff(), 1e-300);
  }
  require(ok, "supports", "the supports are contradictory or redundant on the MLS field (singular constraint matrix)");
}

void FieldConstraints::project(std::vector<Vec3>& a, bool velocities, std::vector<double>* multipliers) const {
  target_.resize(rows.size());  // scratch member: no allocation per step
  for (std::size_t r = 0; r < rows.size(); ++r) target_[r] = velocities ? rows[r].velocity : 0.0;
  project_to(a, target_, multipliers);
}

void FieldConstraints::project_to(std::vector<Vec3>& a, const std::vector<double>& target,
                                  std::vector<double>* multipliers) const {
  const int nr = static_cast<int>(rows.size());
  if (nr == 0) return;
  for (int r = 0; r < nr; ++r) {
    double c = 0;
    for (int k = support.offset[r]; k < support.offset[r + 1]; ++k) c += dot(coef[k], a[support.index[k]]);
    rhs_[r] = c - target[r];
  }
  mu_ = solver_->solve(rhs_);
  for (int r = 0; r < nr; ++r)
    for (int k = support.offset[r]; k < support.offset[r + 1]; ++k) {
      const int j = support.index[k];
      a[j] = a[j] - (inv_mass_[j] * mu_[r]) * coef[k];
    }
  if (multipliers) {
    multipliers->resize(nr);
    for (int r = 0; r < nr; ++r) (*multipliers)[r] = -mu_[r];
  }
}

void FieldConstraints::rotation_drift(const std::vector<Vec3>& w, const std::vector<Vec3>& directors,
                                      std::vector<double>& out) const {
  out.assign(rows.size(), 0.0);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int k = support.offset[r]; k < support.offset[r + 1]; ++k) {
      const int j = support.index[k];
      out[r] += shape[k] * dot(cross(cross(w[j], directors[j]), rows[r].dir), w[j]);
    }
}

void FieldConstraints::forces(const std::vector<double>& lambda, std::vector<Vec3>& f) const {
  for (auto& v : f) v = {0, 0, 0};
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int k = support.offset[r]; k < support.offset[r + 1]; ++k)
      f[support.index[k]] = f[support.index[k]] + lambda[r] * coef[k];
}

double FieldConstraints::violation(const std::vector<Vec3>& a, bool velocities) const {
  double worst = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double c = 0;
    for (int k = support.offset[r]; k < support.offset[r + 1]; ++k) c += dot(coef[k], a[support.index[k]]);
    worst = std::max(worst, std::abs(c - (velocities ? rows[r].velocity : 0.0)));
  }
  return worst;
}

}  // namespace shellsph::boundary
