#pragma once
// The explicit solver: state, one Newmark step (beta = 0, gamma = 1/2, eq. 34-37), the
// quasi-static velocity smoothing (eq. 38) and the bookkeeping a run needs. Used by run_case;
// tests drive it directly.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/boundary/constraints.hpp"
#include "core/boundary/loads.hpp"
#include "core/geometry/generator.hpp"
#include "core/model/case.hpp"
#include "core/shell/director_control.hpp"
#include "core/shell/kernel.hpp"
#include "core/shell/tables.hpp"
#include "core/simulation/result.hpp"
#include "core/solve/constrained.hpp"

namespace shellsph {

// Everything precomputed from a case before the first step.
struct Setup {
  Case input;
  geometry::Discretised disc;
  std::unique_ptr<shell::Kernel> kernel;
  boundary::Constraints constraints;
  std::vector<double> mass;     // kg per particle
  std::vector<double> inertia;  // kg m^2 per particle (rotary inertia, scaled)
  double rotary_scale = 1.0;
  double shear_alpha = 0.0;         // shear stabilisation in use (case.hpp, automatic resolved)
  boundary::LoadSet loads;          // every external load with its own time function
  NeighbourList smoothing;          // particle neighbours (support radius) of each particle
  std::vector<double> smoothing_w;  // kernel weights in the same pair order (velocity smoothing)
  std::vector<double> field_N;      // MLS shape functions at the particles, same pair order:
                                    // field value u(X_a) = sum_b N_b(X_a) u_b
  // Hourglass control of the directors on the same pairs (nonlinear kinematics;
  // director_control.hpp).
  shell::DirectorControl director_control;
  std::vector<ProbeInfo> probes;
  struct LineSamples {
    std::string name;
    std::vector<double> arc;
    std::vector<Vec3> position;
    std::vector<shell::PointShape> shape;
  };
  std::vector<LineSamples> lines;
  double support_factor = 0;
  // The stages prepare() assembled, in order (the first entries of the run's stage list).
  std::vector<std::string> stages;
};

// Validates the case and builds the setup. Throws InputError naming the field.
// Automatic shear stabilisation: alpha kAutoShearAlpha when thickness / spacing < kThinShell.
// Measured on the clamped plate, 9 x 9 quarter, order 2: d/a = 0.001 and 0.0001 without it
// -59 % and -99 %, with alpha 0.01 / 0.02 / 0.05 / 0.1: -4.5 / -2.6 / -1.1 / -0.26 %; applied
// to the Scordelis-Lo roof at 13 x 13 (thickness / spacing 0.17, not thin) it would soften B
// from +0.68 % to +0.86 / +0.99 / +1.25 / +1.54 %: hence only for thin shells.
constexpr double kThinShell = 0.1, kAutoShearAlpha = 0.05;
Setup prepare(const Case& c);
// The same on a particle set made elsewhere (an imported mesh, core/geometry/mesh_discretise):
// c.geometry gives only the thickness; the edges named by c.supports are disc.edge_nodes'.
Setup prepare(const Case& c, geometry::Discretised disc);
// run_case (simulation.hpp) on a prepared set-up.
class RunObserver;
RunResult run_prepared(Setup setup, RunObserver* observer = nullptr,
                       const std::atomic<bool>* stop = nullptr);

struct StableStep {
  double dt_stable = 0;  // s, 2 / omega_max of the discrete system (power iteration)
  double omega_max = 0;
  double dt_membrane = 0, dt_shear = 0, dt_rotation = 0;  // s, analytic estimates
  std::string limited_by;
};
StableStep stable_step(const Setup& s);

class Solver {
 public:
  explicit Solver(Setup& setup);
  // Advance one step of size dt to time t + dt.
  void step(double dt);
  // Eq. 38: v <- v + zeta (smoothed(v) - v), also for the angular velocities.
  void smooth_velocities(double zeta);
  void zero_velocities();
  void damp_velocities(double factor);
  // Kinetic damping, called after each step of size dt: when the kinetic energy has passed a
  // peak, the state is moved back to the peak (interpolated through the last three kinetic
  // energies, the displacements and rotations by a backward Taylor step) and every velocity is
  // zeroed. Returns true when it did. Without the move back the reset comes up to a step late,
  // and a mode near the stable limit is left ringing: it then peaks every few steps and the
  // slow modes hardly move (docs/method.md, "Kinetic damping").
  bool kinetic_damping(double dt);

  double time() const { return t_; }
  long steps() const { return steps_; }
  double kinetic_energy() const;
  double strain_energy() const { return forces_.strain_energy; }
  double external_work() const { return work_ext_; }
  double support_work() const { return work_support_; }
  double dissipated() const { return dissipated_; }
  double residual() const;  // static: |free (f_ext - f_int)| / |f_ext|
  // Rayleigh estimate of the lowest frequency squared from the current displacement.
  double rayleigh_omega2() const;

  // Implicit static solution (core/simulation/implicit.cpp): Newton with load steps on the
  // same discretisation; the tangent is the exact Jacobian of the explicit forces.
  struct ImplicitReport {
    int iterations = 0, colours = 0;
    double residual = 0;
    bool converged = false;
    bool failed = false;  // refused or broken down (message says why): no result
    std::string message;
    std::vector<std::string> notes;  // for the run log: system size, solver, factor
    std::string solver;              // SpdSolver::kind(): "envelope", "cholmod" or "cg"
    double factor_bytes = 0, factor_nnz = 0, factor_flops = 0;  // CHOLMOD symbolic analysis
    int increments = 0, cutbacks = 0, line_search_cuts = 0;     // load stepping
    std::vector<double> load_path;  // arc length: load factor after each converged increment
    double max_load_factor = 0;     // arc length: highest load factor on the path
  };
  ImplicitReport solve_implicit(int load_steps, double tol, int max_iterations,
                                const std::function<void(int, double)>& progress,
                                solve::LinearSolver method = solve::LinearSolver::Automatic);
  // Arc-length path following (implicit.cpp) from the current state at load factor 0 until the
  // load factor passes 1 (then load control to exactly 1), through limit points and
  // snap-through: Crisfield's spherical constraint or Riks's normal plane. The first arc
  // length is that of 1 / load_steps of the load; on_increment(load factor) after each
  // converged increment.
  enum class ArcLength { Crisfield, Riks };
  ImplicitReport solve_arc_length(ArcLength kind, int load_steps, double tol, int max_increments,
                                  const std::function<void(int, double)>& progress,
                                  const std::function<void(double)>& on_increment = nullptr,
                                  solve::LinearSolver method = solve::LinearSolver::Automatic);
  double load_scale() const { return load_scale_; }  // implicit: current load factor
  // The linearised static problem (implicit.cpp), the one Newton, the arc length and the
  // stability check (core/analysis/stability.cpp) factorise: the dofs (3 translations, then
  // the nrot[a] free rotations of particle a about rb[a][i]: director increment rb x d; dofs of
  // particle a from first[a]), the support rows C dq = g and the exact tangent K = -dR/dq as
  // local matrices of elements: local(e, k) on the dofs of the particles
  // elements->index[elements->offset[e] ..) in that order (each particle's dofs consecutive; a
  // particle listed twice: its blocks add). The elements are the stress points (the kernel's
  // tables T.nb); a further energy term with couplings of its own appends elements after them.
  // Of the current state (the follower pressure of the last force evaluation), or with
  // `reference` of the undeformed, unloaded state (no stress, no load stiffness; g = 0). The
  // local matrices own copies of the state they read.
  struct Linearisation {
    std::vector<std::array<Vec3, 2>> rb;
    std::vector<int> nrot, first;
    solve::ConstraintRows rows;
    std::vector<double> g;
    const NeighbourList* elements = nullptr;  // the setup's (outlives the linearisation)
    solve::LocalMatrix local;
    // The stress points followed by the director hourglass control's elements (one per
    // particle: the particle, then its support), when the term is active; elements points here.
    std::shared_ptr<const NeighbourList> own_elements;
    // The state linearised about: positions and directors of the particles.
    std::shared_ptr<const std::vector<Vec3>> position, director;
  };
  Linearisation linearise(bool reference = false) const;
  // The tangent K = -dR/dq of the current state on the full dofs (3 translations and the free
  // rotations of each particle, supports not applied): exact (the stress points' local
  // matrices) or by central differences of the residual. Dense: small models (tests).
  Eigen::MatrixXd dense_tangent(bool exact);

  // Re-search neighbours and recompute the MLS tables on the current configuration
  // (core/shell/rebuild.hpp); returns the new neighbour count.
  std::size_t rebuild_neighbours();
  // Largest |u - u at the last rebuild| over the particles (m).
  double displacement_since_rebuild() const;

  // The stages of a force evaluation and of a step, named from what compute_accelerations and
  // step() branch on (kinematics, the loads, the supports); and how many evaluations ran.
  std::vector<std::string> stages() const;
  long evaluations() const { return evaluations_; }

  Frame snapshot() const;
  Vec3 displacement(int a) const { return u_[a]; }  // particle parameter
  Vec3 field_displacement(int a) const;             // MLS field at the particle
  Vec3 field_rotation(int a) const;
  Vec3 rotation(int a) const;
  // Current unit director of particle a (reference normal turned by its rotation).
  Vec3 director(int a) const;
  Vec3 reaction_on(const std::string& edge) const;  // N, sum over the edge's particles
  bool finite_state() const;
  const Setup& setup() const { return s_; }
  bool linear() const { return linear_; }

 private:
  void compute_accelerations();
  void residual_vectors(std::vector<Vec3>& rt, std::vector<Vec3>& rr) const;
  void rotate_particle(int a, const Vec3& dphi);
  void extrapolate(const std::vector<Vec3>& u_prev, const std::vector<Vec3>& d_prev, double ratio);
  void move_state(double h);
  void move_work();
  int newton(double tol, int max_iterations, solve::LinearSolver method,
             solve::ConstrainedSolve& cs, ImplicitReport& rep,
             const std::function<void(int, double)>& progress, std::string& why);
  double follower_pressure() const;
  double residual_measure() const;
  double model_size() const;  // largest extent of the undeformed model (m)
  void rotation_basis(const std::vector<Vec3>& dirs, std::vector<std::array<Vec3, 2>>& rb,
                      std::vector<int>& nrot, std::vector<int>& first) const;
  void support_rows(const std::vector<Vec3>& dirs, bool reference,
                    const std::vector<std::array<Vec3, 2>>& rb, const std::vector<int>& nrot,
                    const std::vector<int>& first, solve::ConstraintRows& rows,
                    std::vector<double>& g) const;

  Setup& s_;
  bool linear_;
  std::size_t n_;
  double t_ = 0;
  bool final_loads_ = false;  // implicit solutions: loads at their final value (not at t_)
  long steps_ = 0;
  std::vector<Vec3> u_, v_, acc_;          // translations
  std::vector<Vec3> omega_, alpha_;        // angular velocity / acceleration (global)
  std::vector<Vec3> theta_;                // linear: rotation vector
  std::vector<boundary::Mat3> R_;          // nonlinear: rotation of the normal
  std::vector<Vec3> dir_;                  // current director (nonlinear) or increment (linear)
  std::vector<double> rot_target_;         // acceleration-level target of the rotation supports
  std::vector<Vec3> x_, du_;               // scratch: kernel positions, step increment
  std::vector<Vec3> smooth_v_, smooth_w_;  // scratch: smoothed velocities
  std::vector<Vec3> fext_, fext_prev_, reaction_, reaction_prev_;
  std::vector<Vec3> mext_, mext_prev_,
      dphi_;                        // applied moments (without drilling part), step rotations
  boundary::LoadOutput loads_out_;  // scratch: the assembled loads
  std::vector<double> lambda_;      // support reactions per constraint row (N)
  shell::Forces forces_;
  std::vector<Vec3> u_rebuild_;  // displacements at the last neighbour rebuild
  double load_scale_ = 1.0;      // implicit load stepping: multiplies every external load
  double work_ext_ = 0, work_support_ = 0, dissipated_ = 0;
  double kd_k1_ = 0, kd_k2_ = 0;  // kinetic energies one and two steps back (kinetic damping)
  long evaluations_ = 0;
};

}  // namespace shellsph
