#include "core/solve/constrained.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <sstream>

#include "core/model/value_range.hpp"

namespace shellsph::solve {
namespace {

std::string megabytes(double bytes) {
  // Fixed notation (a log read by scripts: 1720 MB, never 1.72e+03 MB), two significant
  // figures below 10 MB.
  std::ostringstream o;
  o << std::fixed
    << std::setprecision(bytes < 1e6   ? 2
                         : bytes < 1e7 ? 1
                                       : 0)
    << bytes / 1e6 << " MB";
  return o.str();
}

// Seconds on a clock: the process's CPU time (CLOCK_PROCESS_CPUTIME_ID, the sum over the team)
// or the wall time (CLOCK_MONOTONIC), for the phases' cost in the log.
double seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double cpu_seconds() {
  return seconds(CLOCK_PROCESS_CPUTIME_ID);
}
double wall_seconds() {
  return seconds(CLOCK_MONOTONIC);
}

}  // namespace

bool ConstrainedSolve::setup(const std::vector<int>& sp_offset, const std::vector<int>& sp_index,
                             const std::vector<int>& first, const ConstraintRows& rows,
                             std::string* message) {
  rows_ = rows;
  stress_points_ = static_cast<int>(sp_offset.size()) - 1;
  std::string why;
  const bool eliminable = elim_.build(first, rows, &why);
  // Elimination only while each slave expands into at most about one master term (rows fixing a
  // component, ties): a row of an MLS field constraint spans the ten to thirty particles of its
  // support, and eliminating its slave couples every stress point touching that slave to all of
  // them: more stiffness entries, more fill, and the slow path of the assembly (the roof at
  // spacing 0.5 m: assembly 0.19 s against 0.017 s, 196 k against 132 k entries; the pinched
  // cylinder at 14.7 m: 1.49 s against 0.065 s, 2.7 s against 0.87 s for the whole run, with
  // the same answers). The augmented Lagrangian keeps the system symmetric positive definite.
  Mode mode = eliminable && elim_.expansion_terms() <= static_cast<std::size_t>(rows.size())
                  ? Mode::Elimination
                  : Mode::AugmentedLagrangian;
  if (const char* env = std::getenv("SHELLSPH_SUPPORTS")) {  // diagnostics: elimination | augmented
    if (std::string(env) == "elimination") mode = Mode::Elimination;
    if (std::string(env) == "augmented") mode = Mode::AugmentedLagrangian;
  }
  if (force_mode) mode = *force_mode;
  if (mode == Mode::Elimination && !eliminable) {
    if (message) *message = why;
    return false;
  }
  // The augmented Lagrangian does not use the elimination built to choose: its expansions are
  // let go (17 MB at the 10,000-particle thin plate, 5 % of the iterative solver's peak).
  if (mode == Mode::AugmentedLagrangian) elim_ = Elimination{};
  std::vector<int> eo(sp_offset), ei(sp_index);
  row_particles_offset_.assign(1, 0), row_particles_.clear();
  if (mode == Mode::AugmentedLagrangian) {
    std::vector<int> ps;
    for (int r = 0; r < rows.size(); ++r) {
      ps.clear();
      for (int k = rows.offset[r]; k < rows.offset[r + 1]; ++k)
        ps.push_back(static_cast<int>(std::upper_bound(first.begin(), first.end(), rows.dof[k]) -
                                      first.begin()) -
                     1);
      std::sort(ps.begin(), ps.end());
      ps.erase(std::unique(ps.begin(), ps.end()), ps.end());
      row_particles_.insert(row_particles_.end(), ps.begin(), ps.end());
      row_particles_offset_.push_back(static_cast<int>(row_particles_.size()));
      ei.insert(ei.end(), ps.begin(), ps.end());
      eo.push_back(static_cast<int>(ei.size()));
    }
    identity_.build(first, ConstraintRows{}, nullptr);
  }
  const bool same = asm_ && mode == mode_ && mode == Mode::AugmentedLagrangian &&
                    eo == elem_offset_ && ei == elem_index_ && first == first_;
  mode_ = mode, first_ = first;
  if (!same) {
    elem_offset_ = std::move(eo), elem_index_ = std::move(ei);
    asm_ = std::make_unique<Assembler>(elem_offset_, elem_index_, first_);
    asm_->set_elimination(mode_ == Mode::Elimination ? elim_ : identity_);
  } else if (mode_ == Mode::Elimination) {
    asm_->set_elimination(elim_);
  }
  if (message) message->clear();
  return true;
}

void ConstrainedSolve::set_geometry(std::vector<Vec3> position, std::vector<Vec3> normal,
                                    std::vector<std::array<Vec3, 2>> rotation_basis) {
  position_ = std::move(position), normal_ = std::move(normal);
  rotation_basis_ = std::move(rotation_basis);
}

bool ConstrainedSolve::factorise(const LocalMatrix& local, LinearSolver method, double spacing,
                                 std::string* message) {
  const int nr = rows_.size();
  // Row weights: weight_factor x the largest stiffness diagonal of the row's own particle's
  // dofs that the row touches, over |c|^2 (dimensionally the row's own stiffness). The diagonal
  // is read off K assembled with the rows' weights at zero, and the rows' penalty elements are
  // added to it after. (A pass of its own computed the local matrix of every stress point at a
  // supported particle a second time: 9 % of the CPU of the Scordelis-Lo roof at 0.6 m.)
  weight_.assign(nr, 0.0);
  local_ = local;
  const double t0 = cpu_seconds(), w0 = wall_seconds();
  // Penalty element of row r: W c c^T on the full dofs of the row's particles.
  const LocalMatrix penalty = [&](int e, Eigen::MatrixXd& k) {
    const int r = e - stress_points_;
    int n = 0;
    for (int q = row_particles_offset_[r]; q < row_particles_offset_[r + 1]; ++q)
      n += first_[row_particles_[q] + 1] - first_[row_particles_[q]];
    Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
    for (int q = rows_.offset[r]; q < rows_.offset[r + 1]; ++q) {
      const int d = rows_.dof[q];
      int off = 0;
      for (int p = row_particles_offset_[r]; p < row_particles_offset_[r + 1]; ++p) {
        const int j = row_particles_[p];
        if (d >= first_[j] && d < first_[j + 1]) {
          c[off + d - first_[j]] += rows_.coef[q];
          break;
        }
        off += first_[j + 1] - first_[j];
      }
    }
    k.noalias() = weight_[r] * (c * c.transpose());
  };
  const UpperCsc& K = asm_->assemble([&](int e, Eigen::MatrixXd& k) {
    if (e < stress_points_) return local(e, k);
    k.resize(0, 0);  // the rows' penalty elements: zero, their weights are not known yet
  });
  notes.clear();
  // The rows, which CG let go after an earlier factorisation, for any solver but CG.
  if (method != LinearSolver::Iterative) asm_->restore_rows();
  const double t1 = cpu_seconds(), w1 = wall_seconds();
  double t2 = t1, w2 = w1;
  LinearSolver use = method;
  const double avail = available_fraction * available_memory();
  if (use != LinearSolver::Iterative) {
    const FactorEstimate est = spd_.analyse(K);
    t2 = cpu_seconds(), w2 = wall_seconds();
    const double need = est.factor_bytes + est.work_bytes;
    if (need > avail) {
      const double shrink = std::sqrt(need / avail);
      std::ostringstream m;
      m << "the Cholesky factor needs an estimated " << megabytes(need)
        << " (symbolic analysis: " << K.n << " equations, " << est.nnz << " entries of L) but "
        << megabytes(avail) << " may be used (" << 100 * available_fraction
        << " % of the memory available); use analysis.linear_solver = iterative (conjugate "
           "gradients: "
        << megabytes(SpdSolver::iterative_bytes(K)) << "), or a model about " << shrink
        << " x coarser (discretisation.spacing >= " << spacing * shrink << " m)";
      if (use == LinearSolver::Direct) {
        if (message) *message = m.str();
        return false;
      }
      notes.push_back(m.str() + ": solving iteratively");
      use = LinearSolver::Iterative;
    } else {
      use = LinearSolver::Direct;
    }
  }
  if (use == LinearSolver::Iterative && SpdSolver::iterative_bytes(K) > avail) {
    const double need = SpdSolver::iterative_bytes(K);
    if (message)
      *message = "the iterative solver needs an estimated " + megabytes(need) +
                 " beyond the stiffness (" + megabytes(static_cast<double>(K.bytes())) + ") but " +
                 megabytes(avail) + " may be used (" + format_number(100 * available_fraction) +
                 " % of the memory available): use a model about " +
                 format_number(std::sqrt(need / avail)) + " x coarser (discretisation.spacing >= " +
                 format_number(spacing * std::sqrt(need / avail)) + " m)";
    return false;
  }
  // The rows' penalty elements, weighted for the solver that will take K (after the choice:
  // the symbolic analysis reads only the pattern, which the zero weights already have).
  const double factor = use == LinearSolver::Iterative ? iterative_weight_factor : weight_factor;
  if (mode_ == Mode::AugmentedLagrangian && nr > 0) {
    // K's diagonal is the last entry of each column (UpperCsc); first_ numbers the full dofs,
    // which are K's own without an elimination.
    for (int r = 0; r < nr; ++r) {
      const int i = rows_.owner[r];
      double c2 = 0, kd = 0;
      for (int q = rows_.offset[r]; q < rows_.offset[r + 1]; ++q) {
        c2 += rows_.coef[q] * rows_.coef[q];
        const int d = rows_.dof[q];
        if (d >= first_[i] && d < first_[i + 1]) kd = std::max(kd, K.value[K.colptr[d + 1] - 1]);
      }
      weight_[r] = c2 > 0 ? factor * kd / c2 : 0.0;
    }
    asm_->add(stress_points_, stress_points_ + nr, penalty);
  }
  if (use == LinearSolver::Iterative) {
    CoarseSpace coarse;
    if (coarse_radius > 0 && !position_.empty() && position_.size() + 1 == first_.size()) {
      std::vector<int> map;
      if (mode_ == Mode::Elimination) {
        map.resize(first_.back());
        for (int d = 0; d < first_.back(); ++d) map[d] = elim_.master(d);
      }
      coarse = aggregate_coarse_space(position_, normal_, rotation_basis_, first_, map, K.n,
                                      spacing, coarse_radius);
    }
    spd_.coarse_budget = avail - SpdSolver::iterative_bytes(K);
    spd_.set_coarse_space(std::move(coarse));
  }
  // CG holds K's rows by runs (spd_solver.cpp): K's own rows are let go before its
  // preconditioner is made (they are K's largest integer array: 37 MB at 10,000 particles).
  if (use == LinearSolver::Iterative) {
    if (!K.row.empty()) spd_.keep_pattern(K);
    asm_->release_rows();
  }
  const bool factorised = spd_.factorise(K, use);
  const double t3 = cpu_seconds(), w3 = wall_seconds();
  if (!factorised) {
    if (message)
      *message = "the stiffness is not positive definite on the supported dofs (equation " +
                 std::to_string(spd_.failed_column()) + " of " + std::to_string(K.n) +
                 "): a free rigid-body mode, missing supports, or a limit point";
    return false;
  }
  std::ostringstream m;
  m << K.n << " equations ("
    << (mode_ == Mode::Elimination ? "supports eliminated master-slave, "
                                   : "supports by augmented Lagrangian, ")
    << nr << " rows), " << K.value.size() << " stiffness entries ("
    << megabytes(static_cast<double>(K.bytes())) << "), " << asm_->colours()
    << " assembly colours; ";
  if (spd_.method() == LinearSolver::Direct)
    m << spd_.direct_name() << ": " << spd_.estimate().nnz << " entries in L, "
      << megabytes(spd_.estimate().factor_bytes) << ", " << spd_.estimate().flops / 1e9 << " GFlop";
  else
    m << "conjugate gradients, incomplete Cholesky IC(0) preconditioner (diagonal shift "
      << spd_.cg_shift() << ")"
      << (spd_.coarse_size() > 0
              ? " with a coarse level of " + std::to_string(spd_.coarse_size()) + " unknowns"
          : spd_.coarse_note().empty() ? std::string()
                                       : ", " + spd_.coarse_note())
      << ", " << megabytes(spd_.peak_bytes());
  m << "; CPU: assembly " << t1 - t0 << " s, ordering and symbolic analysis " << t2 - t1
    << " s, factorisation " << t3 - t2 << " s; wall: " << w1 - w0 << ", " << w2 - w1 << ", "
    << w3 - w2 << " s";
  m << "; memory: assembly pattern " << megabytes(static_cast<double>(asm_->pattern_bytes()));
  if (spd_.method() == LinearSolver::Direct)
    m << (spd_.envelope(K.n) ? ", the envelope " : ", CHOLMOD's peak ")
      << megabytes(spd_.peak_bytes());
  notes.push_back(m.str());
  return true;
}

void ConstrainedSolve::apply_c(const std::vector<double>& q, std::vector<double>& cq) const {
  cq.assign(rows_.size(), 0.0);
  for (int r = 0; r < rows_.size(); ++r)
    for (int k = rows_.offset[r]; k < rows_.offset[r + 1]; ++k)
      cq[r] += rows_.coef[k] * q[rows_.dof[k]];
}

void ConstrainedSolve::apply_ct(const std::vector<double>& v, std::vector<double>& ctv) const {
  ctv.assign(first_.back(), 0.0);
  for (int r = 0; r < rows_.size(); ++r)
    for (int k = rows_.offset[r]; k < rows_.offset[r + 1]; ++k)
      ctv[rows_.dof[k]] += rows_.coef[k] * v[r];
}

void ConstrainedSolve::solve(const std::vector<double>& r, const std::vector<double>& g,
                             std::vector<double>& dq) {
  al_iterations_ = 0, al_error_ = 0, cg_iterations_ = 0;
  if (mode_ == Mode::Elimination) {
    // dq = T x + p, p = [C_s^-1 g; 0] the particular part, T^T K T x = T^T (r - K p).
    xm_.assign(elim_.reduced_size(), 0.0);
    elim_.expand(xm_, &g, p_);
    rhs_ = r;
    bool any = false;
    for (double v : p_) any = any || v != 0;
    if (any) {
      Eigen::MatrixXd k;
      std::vector<int> dofs;
      for (int s = 0; s < stress_points_; ++s) {
        dofs.clear();
        bool touches = false;
        for (int q = elem_offset_[s]; q < elem_offset_[s + 1]; ++q)
          for (int d = first_[elem_index_[q]]; d < first_[elem_index_[q] + 1]; ++d)
            dofs.push_back(d), touches = touches || p_[d] != 0;
        if (!touches) continue;
        local_(s, k);
        mirror_upper(k);
        for (std::size_t i = 0; i < dofs.size(); ++i)
          for (std::size_t j = 0; j < dofs.size(); ++j) rhs_[dofs[i]] -= k(i, j) * p_[dofs[j]];
      }
    }
    elim_.reduce(rhs_, rm_);
    spd_.solve(rm_, xm_);
    cg_iterations_ = spd_.cg_iterations();
    elim_.expand(xm_, &g, dq);
    return;
  }
  const int nr = rows_.size();
  mu_.assign(nr, 0.0);
  std::vector<double> v(nr);
  double scale_g = 0;
  for (double x : g) scale_g = std::max(scale_g, std::abs(x));
  double prev = INFINITY;
  for (int it = 0; it < 40; ++it) {
    rhs_ = r;
    if (nr > 0) {
      for (int q = 0; q < nr; ++q) v[q] = weight_[q] * g[q] - mu_[q];
      apply_ct(v, ctv_);
      for (std::size_t d = 0; d < r.size(); ++d) rhs_[d] += ctv_[d];
    }
    // CG: the early multiplier solves need only a fraction of the accuracy of the last ones
    // (inexact augmented Lagrangian): a hundredth of the last violation, at least the solver's
    // own tolerance, at most 1e-4; the iteration ends only after a solve to that tolerance.
    const bool inexact = spd_.method() == LinearSolver::Iterative && nr > 0;
    const double tol = !inexact  ? spd_.cg_tolerance
                       : it == 0 ? 1e-4
                                 : std::clamp(0.01 * prev, spd_.cg_tolerance, 1e-4);
    spd_.solve(rhs_, dq, it > 0, tol);
    ++al_iterations_, cg_iterations_ += spd_.cg_iterations();
    if (nr == 0) return;
    apply_c(dq, cx_);
    // Violation relative to the size of the step on the rows (or to g).
    // (translation and rotation rows apart: their units differ).
    double viol[2] = {0, 0}, size[2] = {scale_g, scale_g};
    for (int q = 0; q < nr; ++q) {
      const int d0 = rows_.dof[rows_.offset[q]];
      const int p =
          static_cast<int>(std::upper_bound(first_.begin(), first_.end(), d0) - first_.begin()) - 1;
      const int kind = d0 - first_[p] >= 3 ? 1 : 0;
      viol[kind] = std::max(viol[kind], std::abs(cx_[q] - g[q]));
      for (int k = rows_.offset[q]; k < rows_.offset[q + 1]; ++k)
        size[kind] = std::max(size[kind], std::abs(rows_.coef[k] * dq[rows_.dof[k]]));
    }
    al_error_ = 0;
    for (int kind = 0; kind < 2; ++kind)
      al_error_ = std::max(al_error_, size[kind] > 0 ? viol[kind] / size[kind] : viol[kind]);
    for (int q = 0; q < nr; ++q) mu_[q] += weight_[q] * (cx_[q] - g[q]);
    const bool accurate = tol <= spd_.cg_tolerance;
    if (accurate && (al_error_ < 1e-13 || (al_error_ < 1e-10 && al_error_ > 0.5 * prev))) break;
    prev = al_error_;
  }
}

}  // namespace shellsph::solve
