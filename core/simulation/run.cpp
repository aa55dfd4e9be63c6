// run_case: the stage list of a case, the static (quasi-static) and dynamic drivers, outputs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/analysis/stability.hpp"
#include "core/model/errors.hpp"
#include "core/simulation/progress_estimate.hpp"
#include "core/simulation/references.hpp"
#include "core/simulation/rigid_modes.hpp"
#include "core/simulation/simulation.hpp"
#include "core/simulation/solver.hpp"
#include "core/validate/validate_case.hpp"

namespace shellsph {
namespace {

bool is_implicit(const Case& c) {
  return c.analysis.type == AnalysisType::Static &&
         c.analysis.static_method == StaticMethod::Implicit;
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string fmt(double v, int prec = 4) {
  std::ostringstream s;
  s.precision(prec);
  s << v;
  return s.str();
}

class Driver {
 public:
  Driver(Setup setup, RunObserver* obs, const std::atomic<bool>* stop, Clock::time_point t0)
      : obs_(obs), stop_(stop), t0_(t0), setup_(std::move(setup)), solver_(setup_) {
    const Case& c = setup_.input;
    r_.input = c;
    r_.probes = setup_.probes;
    r_.stats.particles = setup_.disc.model.particles.size();
    r_.stats.stress_points = setup_.disc.model.stress_points.size();
    const bool explicit_steps = !is_implicit(c);
    r_.stats.rotary_inertia_scale = setup_.rotary_scale;
    const shell::Tables& T = setup_.kernel->tables();
    log("model: " + std::to_string(r_.stats.particles) + " particles, " +
        std::to_string(r_.stats.stress_points) + " stress points, MLS order " +
        std::to_string(c.discretisation.mls_order) + ", support " + fmt(setup_.support_factor) +
        " x spacing (" + fmt(setup_.disc.model.spacing) + " m), " +
        std::to_string(T.nb.index.size()) + " stress-point neighbours, moment-matrix condition " +
        fmt(T.min_condition, 3) + " .. " + fmt(T.max_condition, 3));
    if (!setup_.disc.surface) log_imported_surface(c);
    check_mechanism(c);  // before the costly stable-step estimate
    if (explicit_steps) {
      set_time_step(c);
      setup_stages_.push_back("stable_time_step");
      check_time_step(c);
    } else {
      check_masses(c);
    }
    assemble_stages();
    if (explicit_steps && setup_.rotary_scale != 1.0)
      log("rotary inertia scaled by " + fmt(setup_.rotary_scale) +
          " (thin shell: keeps the step membrane-governed; static results are unaffected)");
    const double d_over_h = c.geometry.thickness / setup_.disc.model.spacing;
    if (setup_.shear_alpha > 0)
      log("shear stabilisation: alpha " + fmt(setup_.shear_alpha) +
          (c.discretisation.shear_stabilization < 0
               ? " (automatic: thickness / spacing " + fmt(d_over_h, 3) + " < " + fmt(kThinShell) +
                     ")"
               : std::string()));
    else if (d_over_h < kThinShell)
      log("warning: thin shell, thickness / spacing = " + fmt(d_over_h, 3) +
          " with no shear stabilisation (MLS order " + std::to_string(c.discretisation.mls_order) +
          "): transverse shear locking is likely (measured: the clamped "
          "plate at d/a = 0.0001, 9 x 9, 99 % too stiff at order 2, 64 % at order 3); set "
          "discretisation.shear_stabilization to -1 (automatic) or refine");
    for (const auto& p : setup_.probes) {
      r_.histories.push_back({p.name, {}, {}, {}});
    }
    for (const auto& e : c.outputs.reactions) r_.reactions.push_back({e, {}, {}});
    r_.stats.setup_s = seconds_since(t0_);
    r_.stats.dt = dt_;
    r_.stages = stage_names();
  }

  // The run's stages in order: what prepare() built, the solver's force and step stages, the
  // driver's loop and final stages (the functions the run calls, in the order it calls them).
  std::vector<std::string> stage_names() const {
    std::vector<std::string> n = setup_.stages;
    n.insert(n.end(), setup_stages_.begin(), setup_stages_.end());
    for (const std::string& s : solver_.stages()) n.push_back(s);
    for (const auto* list : {&loop_, &final_})
      for (const Stage& s : *list) n.push_back(s.name);
    return n;
  }
  // How often each stage of stage_names() ran (setup stages once; solver stages per force
  // evaluation; the loop stages per call).
  std::vector<long> stage_runs() const {
    std::vector<long> k(setup_.stages.size() + setup_stages_.size(), 1);
    k.insert(k.end(), solver_.stages().size(), solver_.evaluations());
    for (const auto* list : {&loop_, &final_})
      for (const Stage& s : *list) k.push_back(s.runs);
    return k;
  }

  // Explicit runs only: the critical step of the discrete system (power iteration).
  void set_time_step(const Case& c) {
    const StableStep st = stable_step(setup_);
    r_.stats.dt_stable = st.dt_stable;
    r_.stats.dt_limited_by = st.limited_by;
    dt_ = c.analysis.dt_override > 0 ? c.analysis.dt_override : c.analysis.dt_safety * st.dt_stable;
    log("time step " + fmt(dt_) + " s; stable limit " + fmt(st.dt_stable) +
        " s (estimates: membrane " + fmt(st.dt_membrane) + ", shear " + fmt(st.dt_shear) +
        ", rotation " + fmt(st.dt_rotation) + "; the smallest is " + st.limited_by + ")");
    if (c.analysis.dt_override > 0 && dt_ > st.dt_stable)
      log("warning: the prescribed time step exceeds the computed stable limit by a factor " +
          fmt(dt_ / st.dt_stable) +
          (c.analysis.type == AnalysisType::Dynamic
               ? "; the energy balance is watched from the first step"
               : "; the quasi-static residual is watched every 10 steps"));
  }

  // A static case whose supports leave rigid-body motions free has no unique solution (kinetic
  // damping drifts for ever, the implicit system is singular): refused before any step, naming
  // the motions. A free body in a dynamic analysis is legitimate: only told.
  void check_mechanism(const Case& c) {
    if (c.analysis.type == AnalysisType::Static) {
      check_no_mechanism(setup_);
      return;
    }
    const std::vector<std::string> free = free_rigid_modes(setup_);
    if (!free.empty())
      log("note: the supports leave " + std::to_string(free.size()) +
          " rigid-body motion(s) free (" + free.front() + (free.size() > 1 ? ", ..." : "") +
          "): the body may drift");
  }

  // Explicit runs: a step that underflows (a density in the wrong units) would take steps that
  // advance nothing, and a dynamic run of more than kMaxSteps steps would not end in any
  // useful time: both are refused before the first step.
  static constexpr double kMinStep = 1e-30, kMaxSteps = 1e9;
  // Implicit runs take no time step, but their residual is measured through the particles'
  // masses (mass x the constrained acceleration): the same density in the wrong units makes it
  // overflow. The time a wave takes over one spacing is held to the explicit runs' bound.
  void check_masses(const Case& c) {
    const double transit =
        setup_.disc.model.spacing * std::sqrt(c.material.density / c.material.youngs_modulus);
    if (!(transit >= kMinStep))
      throw InputError("material.density",
                       fmt(c.material.density) + " kg/m^3 is not allowed with Young's modulus " +
                           fmt(c.material.youngs_modulus) + " Pa: a wave crosses one spacing in " +
                           fmt(transit) + " s (at least " + fmt(kMinStep) +
                           " s is needed for the particles' masses to be usable); check the "
                           "units of the material");
  }
  void check_time_step(const Case& c) {
    if (!(dt_ >= kMinStep) || !std::isfinite(dt_))
      throw InputError("material.density",
                       fmt(c.material.density) + " kg/m^3 is not allowed with Young's modulus " +
                           fmt(c.material.youngs_modulus) + " Pa: the stable time step is " +
                           fmt(dt_) + " s (at least " + fmt(kMinStep) +
                           " s is needed); check the units of the material");
    if (c.analysis.type == AnalysisType::Dynamic && c.analysis.end_time / dt_ > kMaxSteps)
      throw InputError("analysis.end_time",
                       fmt(c.analysis.end_time) + " s is not allowed with a time step of " +
                           fmt(dt_) + " s: about " + fmt(c.analysis.end_time / dt_, 3) +
                           " steps (at most " + fmt(kMaxSteps, 3) + ")");
  }

  RunResult run() {
    if (obs_) obs_->on_stages(r_.stages);
    const Clock::time_point t1 = Clock::now();
    run_loop();
    check_stability();
    r_.stats.steps = solver_.steps();
    r_.stats.wall_s = seconds_since(t1);
    r_.stats.peak_memory_mb = process_peak_memory_mb();
    for (Stage& s : final_) ++s.runs, s.run();
    // A failed quasi-static run never reached its solution: the history samples it kept before
    // the failure give no reference value (no number from a blow-up).
    if (r_.status == RunStatus::Failed && r_.input.analysis.type == AnalysisType::Static)
      for (ReferenceResult& q : r_.reference)
        if (q.source.find("not measurable") == std::string::npos)
          q.computed = 0, q.rel_error = 1, q.pass = false,
          q.source += " (not measurable: the run failed)";
    r_.stage_runs = stage_runs();
    r_.model = std::make_shared<const ShellModel>(std::move(setup_.disc.model));
    const std::string stability = r_.stability.verdict == Stability::NotChecked
                                      ? std::string()
                                      : std::string(" (") + to_string(r_.stability.verdict) + ")";
    log("finished: " + std::string(to_string(r_.status)) + stability + " after " +
        std::to_string(r_.stats.steps) + " steps in " + format_duration(r_.stats.wall_s) +
        (r_.message.empty() ? "" : ": " + r_.message));
    return std::move(r_);
  }

 private:
  // An imported surface: its size in metres (a file read in the wrong unit shows here) and edges.
  void log_imported_surface(const Case& c) {
    const auto& X = setup_.disc.model.particles.position;
    Vec3 lo = X.front(), hi = X.front();
    for (const Vec3& x : X)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
    std::string edges;
    for (const auto& e : setup_.disc.edge_nodes) edges += (edges.empty() ? "" : ", ") + e.first;
    log("surface " + c.geometry.mesh_file + " (" + std::string(to_string(c.geometry.mesh_unit)) +
        "): " + std::to_string(setup_.disc.model.triangles.size()) + " triangles, extent " +
        fmt(hi[0] - lo[0]) + " x " + fmt(hi[1] - lo[1]) + " x " + fmt(hi[2] - lo[2]) +
        " m; edges: " + (edges.empty() ? "none (closed)" : edges));
  }

  // Nonlinear static runs that ended on a (nearly) balanced state: is it a stable equilibrium?
  // (core/analysis/stability.hpp; costs about one tangent assembly and two factorisations.)
  void check_stability() {
    const AnalysisSpec& a = r_.input.analysis;
    if (a.type != AnalysisType::Static || !a.nonlinear) return;
    if (r_.status != RunStatus::Converged && r_.status != RunStatus::StepLimit) return;
    if (!solver_.finite_state()) return;
    r_.stability = analysis::check_stability(solver_);
    log("stability: " + r_.stability.message + " (check " + fmt(r_.stability.seconds, 3) + " s)");
  }

  void log(const std::string& line) {
    r_.log.push_back(line);
    if (obs_) obs_->on_log(line);
  }
  bool stop_requested() const { return stop_ && stop_->load(std::memory_order_relaxed); }

  // Abscissa of a history sample: the time, or the load factor on an arc-length path.
  // The abscissa of a history sample: the load factor on an arc-length path, the Newton
  // iteration of an implicit solve under load control, else the (pseudo-)time.
  double history_abscissa() const {
    if (arc_length_) return solver_.load_scale();
    return newton_iterates_ >= 0 ? static_cast<double>(newton_iterates_) : solver_.time();
  }
  void record_probes() {
    const double t = history_abscissa();
    for (std::size_t i = 0; i < setup_.probes.size(); ++i) {
      const int a = setup_.probes[i].particle;
      r_.histories[i].time.push_back(t);
      r_.histories[i].displacement.push_back(solver_.field_displacement(a));
      r_.histories[i].rotation.push_back(solver_.field_rotation(a));
    }
  }
  // A probe and reaction sample at the current step (each quasi-static frame has one).
  void record_history() {
    history_step_ = solver_.steps();
    record_probes(), record_reactions();
  }
  void record_reactions() {
    for (auto& rh : r_.reactions) {
      rh.time.push_back(history_abscissa());
      rh.force.push_back(solver_.reaction_on(rh.edge));
    }
  }

  EnergyRecord energy() const {
    return {solver_.time(), solver_.kinetic_energy(), solver_.strain_energy(),
            solver_.external_work() + solver_.support_work() - solver_.dissipated()};
  }

  // Returns false (and sets the failure) when the state is not finite or energy is created.
  bool healthy(double residual_growth = 0) {
    const long step = solver_.steps();
    const double k = solver_.kinetic_energy(), u = solver_.strain_energy();
    std::string quantity, detail;
    if (!std::isfinite(k) || !std::isfinite(u) || !solver_.finite_state()) {
      quantity = "state (displacements, velocities or energies)", detail = "non-finite value";
    } else {
      const double input = solver_.external_work() + solver_.support_work();
      const double created = k + u + solver_.dissipated() - input;
      peak_ = std::max({peak_, k + u, std::abs(input)});
      if (watch_energy(step) && peak_ > 0 &&
          std::abs(created) > r_.input.analysis.energy_tolerance * peak_) {
        quantity = "energy balance";
        detail = "kinetic + strain + dissipated - external work = " + fmt(created) +
                 " J against a peak energy of " + fmt(peak_) + " J";
      } else if (residual_growth > 1e3) {
        quantity = "quasi-static residual";
        detail = "grew by a factor " + fmt(residual_growth) + " above its minimum";
      }
    }
    if (quantity.empty()) return true;
    std::string cause;
    if (r_.stats.dt > r_.stats.dt_stable)
      cause = "time step too large (dt " + fmt(r_.stats.dt) + " s > stable limit " +
              fmt(r_.stats.dt_stable) + " s)";
    else if (setup_.kernel->tables().max_condition > 1e8)
      cause = "nearly singular MLS moment matrix (condition " +
              fmt(setup_.kernel->tables().max_condition, 3) + "): support too small";
    else
      cause =
          "time step too large for the deformed, stiffened state, or a load beyond a limit point; "
          "reduce analysis.dt_safety or ramp the load";
    r_.status = RunStatus::Failed;
    r_.message = NumericalFailure(step, quantity, cause, detail).what();
    log("error: " + r_.message);
    return false;
  }

  // The energy balance is judged after the start-up transient (20 steps), and in a dynamic run
  // from the first step when the step exceeds the stable limit: a short run must not complete
  // with a blown-up answer. A quasi-static run cannot complete without a converged residual:
  // there the growing residual names the instability (its first check, at step 10, would
  // otherwise fail on the energy before any healthy state is kept).
  bool watch_energy(long step) const {
    return step > 20 ||
           (r_.input.analysis.type == AnalysisType::Dynamic && r_.stats.dt > r_.stats.dt_stable);
  }

  void save_frame() {
    line_values_.resize(setup_.lines.size());
    for (std::size_t l = 0; l < setup_.lines.size(); ++l) {  // the MLS field at the line samples
      std::vector<Vec3> vals;
      for (const auto& sh : setup_.lines[l].shape) {
        Vec3 u{0, 0, 0};
        for (std::size_t k = 0; k < sh.particles.size(); ++k)
          u = u + sh.N[k] * solver_.displacement(sh.particles[k]);
        vals.push_back(u);
      }
      line_values_[l].push_back(std::move(vals));
    }
    Frame f = solver_.snapshot();
    // Newton's iterates take no time step: a frame of one is numbered by its iteration (as
    // step and pseudo-time), so that plays and plots of the run have an axis.
    if (newton_iterates_ >= 0) f.step = newton_iterates_, f.time = static_cast<double>(f.step);
    r_.frames.push_back(std::move(f));
    if (obs_) obs_->on_frame(r_.frames.back(), r_);
  }

  void progress(double fraction, double residual) {
    const double wall = seconds_since(t0_);
    if (!obs_ || wall - last_progress_ < 0.05) return;
    last_progress_ = wall;
    Progress p;
    p.step = solver_.steps(), p.time = solver_.time(), p.fraction = fraction, p.residual = residual;
    p.steps_per_second = p.step / std::max(wall - r_.stats.setup_s, 1e-9);
    p.eta_s = eta_.update(wall - r_.stats.setup_s, fraction);  // -1: not known yet
    p.fraction = eta_.fraction();
    obs_->on_progress(p);
    if (wall - last_live_ > 0.25) {  // live (not stored) frame for viewers
      last_live_ = wall;
      Frame f = solver_.snapshot();
      obs_->on_frame(f, r_);
    }
  }

  // The loop and final stages of this case; each stage is the function the run calls.
  void assemble_stages() {
    const Case& c = r_.input;
    const AnalysisSpec& a = c.analysis;
    const bool dynamic = a.type == AnalysisType::Dynamic;
    if (is_implicit(c)) {
      const std::string tangent = solver_.linear() ? "exact_linear" : "exact_nonlinear";
      arc_length_ = !solver_.linear() && a.path_following != PathFollowing::LoadControl;
      const std::string path =
          arc_length_ ? std::string(", arc_length(") + to_string(a.path_following) + ")" : "";
      loop_.push_back(
          {"quasi_static:implicit(newton, " + tangent + path + ")", [this] { return newton(); }});
    } else {
      loop_.push_back({"newmark_explicit", [this] {
                         solver_.step(dt_);
                         return true;
                       }});
      if (a.rebuild != RebuildTrigger::None)
        loop_.push_back({"neighbour_rebuild", [this] {
                           maybe_rebuild();
                           return true;
                         }});
      if (!dynamic) {
        loop_.push_back({std::string("quasi_static:") + to_string(a.static_method), [this] {
                           relax();
                           return true;
                         }});
        loop_.push_back({"convergence_check", [this] { return check_convergence(); }});
      } else {
        loop_.push_back({"energy_balance", [this] {
                           if (history_due()) return check_energy();
                           // between history samples, during the first 20 steps above the
                           // stable limit: every step (a short run is judged too)
                           const bool early =
                               solver_.steps() <= 20 && watch_energy(solver_.steps());
                           return !early || healthy();
                         }});
        if (!c.outputs.probes.empty() && c.outputs.history)
          loop_.push_back({"probe_history", [this] {
                             if (history_due()) record_probes();
                             return true;
                           }});
        if (!c.outputs.reactions.empty())
          loop_.push_back({"reaction_history", [this] {
                             if (history_due()) record_reactions();
                             return true;
                           }});
      }
    }
    if (!dynamic && (!c.outputs.probes.empty() || !c.outputs.reactions.empty()))
      final_.push_back({"probe_values", [this] {
                          // (an implicit run's iterates share the solution's step count, 0;
                          // an arc-length path recorded its last increment already)
                          if (r_.status != RunStatus::Failed && !arc_length_ &&
                              (is_implicit(r_.input) || history_step_ != solver_.steps()))
                            record_history();
                          return true;
                        }});
    if (!c.outputs.lines.empty())
      final_.push_back({"line_profiles", [this] {
                          fill_lines();
                          return true;
                        }});
    if (!c.references.empty())
      final_.push_back({"reference_comparison", [this] {
                          evaluate_references(r_);
                          return true;
                        }});
  }

  // Implicit static: Newton with load steps, or an arc-length path (one call of the loop stage).
  bool newton() {
    const AnalysisSpec& a = r_.input.analysis;
    auto report = [this, &a](int it, double res) {
      // A frame of each Newton iterate (the first is the start state), so that a static run
      // has frames to play, as an explicit one does; at most about 50.
      // (The converged iterate is the final frame, saved after the solve.) An arc-length path
      // keeps a frame and a history sample per converged increment instead.
      if (!arc_length_) newton_iterates_ = it;
      if (!arc_length_ && r_.frames.size() < 50 && !(it > 0 && res < a.tol_residual))
        save_frame(), record_history();
      r_.convergence.push_back({it, res, 0.0});
      log("Newton iteration " + std::to_string(it) + ": residual " + fmt(res, 3));
      if (obs_) {
        Progress p;
        p.step = it, p.residual = res;
        p.fraction = std::clamp(
            std::log(1.0 / std::max(res, 1e-300)) / std::log(1.0 / a.tol_residual), 0.0, 1.0);
        p.eta_s = eta_.update(seconds_since(t0_) - r_.stats.setup_s, p.fraction);
        p.fraction = eta_.fraction();
        obs_->on_progress(p);
      }
    };
    // Arc length: a history sample (abscissa: the load factor) per converged increment, and a
    // frame for each of the first 50.
    auto increment = [this](double) {
      if (r_.frames.size() < 50) save_frame();
      record_history();
    };
    const Solver::ImplicitReport rep =
        arc_length_
            ? solver_.solve_arc_length(
                  a.path_following == PathFollowing::Riks ? Solver::ArcLength::Riks
                                                          : Solver::ArcLength::Crisfield,
                  a.load_steps, a.tol_residual, 1000, report, increment, a.linear_solver)
            : solver_.solve_implicit(a.load_steps, a.tol_residual, 30, report, a.linear_solver);
    for (const std::string& n : rep.notes) log(n);
    r_.message = rep.message;
    if (!solver_.finite_state() || rep.failed) {
      r_.status = RunStatus::Failed;
      log("error: " + rep.message);
      return false;
    }
    r_.status = rep.converged ? RunStatus::Converged : RunStatus::StepLimit;
    if (!arc_length_) newton_iterates_ = rep.iterations;
    save_frame();
    return false;  // one solve
  }

  // Quasi-static explicit: the damping of the chosen method after each step.
  void relax() {
    const AnalysisSpec& a = r_.input.analysis;
    switch (a.static_method) {
      case StaticMethod::VelocitySmoothing:
        solver_.smooth_velocities(a.zeta);
        break;
      case StaticMethod::KineticDamping:  // back to each kinetic-energy peak, velocities zeroed
        solver_.kinetic_damping(dt_);
        break;
      case StaticMethod::Implicit:
        break;                               // a loop of its own (newton)
      case StaticMethod::DynamicRelaxation:  // viscous damping at 2 omega_min (Rayleigh estimate)
        if (solver_.steps() % 20 == 1) c_dr_ = 2.0 * std::sqrt(solver_.rayleigh_omega2());
        solver_.damp_velocities((1 - 0.5 * c_dr_ * dt_) / (1 + 0.5 * c_dr_ * dt_));
        break;
    }
  }

  // Quasi-static explicit, every kCheck steps: health, convergence and the step limit.
  // Returns false when the loop ends.
  static constexpr int kCheck = 10;
  bool check_convergence() {
    const AnalysisSpec& a = r_.input.analysis;
    const long n = solver_.steps();
    const long every = r_.input.outputs.frame_every_steps;
    if (every > 0 && n % every == 0) save_frame();
    if (n % kCheck != 0) return true;
    const double res = solver_.residual();
    if (r0_ < 0) r0_ = res;
    rmin_ = std::min(rmin_, res);
    const double kr = solver_.kinetic_energy() / std::max(solver_.strain_energy(), 1e-300);
    if (!healthy(res / std::max(rmin_, 1e-300))) {
      if (last_good_.step > 0) {  // keep the last good state (never a non-finite one)
        r_.frames.push_back(last_good_);
        log("kept the last good frame, step " + std::to_string(last_good_.step));
      }
      return false;
    }
    if (n >= next_good_) {  // at steps 10, 20, 40, ... then every 1000: early failures keep one too
      last_good_ = solver_.snapshot();
      next_good_ = n + std::clamp<long>(n, kCheck, 1000);
    }
    if (n % (kCheck * std::max<long>(1, n / 20000)) == 0) {
      r_.convergence.push_back({n, res, kr});
      r_.energies.push_back(energy());
    }
    const double frac = std::clamp(
        std::log(r0_ / std::max(res, 1e-300)) / std::log(r0_ / a.tol_residual), 0.0, 1.0);
    // frame_every_steps = 0: 50 to 100 frames evenly spaced in steps (the step count of a
    // quasi-static run is not known in advance: a frame every kCheck steps, and each time 100
    // are kept every other one is dropped and the spacing doubles), each with a probe-history
    // sample, so that the run can be played and its histories plotted.
    if (every <= 0 && n % (kCheck * static_stride_) == 0) {
      save_frame();
      record_history();
      if (r_.frames.size() >= 100) thin_static_frames();
    }
    progress(frac, res);
    if (res < a.tol_residual && kr < a.tol_kinetic) {
      r_.status = RunStatus::Converged;
      r_.message = "converged: residual " + fmt(res, 3) + ", kinetic/strain " + fmt(kr, 3);
      return false;
    }
    if (n >= a.max_steps) {
      r_.status = RunStatus::StepLimit;
      r_.message =
          "step limit " + std::to_string(a.max_steps) + " reached with residual " + fmt(res, 3);
      return false;
    }
    return true;
  }

  // Dynamic: histories and energy checks every hist_every_ steps and at the end.
  bool history_due() const {
    return solver_.steps() % hist_every_ == 0 || solver_.steps() == nsteps_;
  }
  bool check_energy() {
    if (!healthy()) return false;  // before recording: nothing non-finite is ever stored
    r_.energies.push_back(energy());
    return true;
  }

  bool maybe_rebuild() {
    const AnalysisSpec& a = r_.input.analysis;
    const bool due =
        (a.rebuild == RebuildTrigger::Interval && solver_.steps() % a.rebuild_interval == 0) ||
        (a.rebuild == RebuildTrigger::Displacement && solver_.steps() % 10 == 0 &&
         solver_.displacement_since_rebuild() > a.rebuild_threshold * setup_.disc.model.spacing);
    if (!due) return false;
    const std::size_t nb = solver_.rebuild_neighbours();
    ++r_.stats.neighbour_rebuilds;
    log("neighbour rebuild " + std::to_string(r_.stats.neighbour_rebuilds) + " at step " +
        std::to_string(solver_.steps()) + " (t = " + fmt(solver_.time()) +
        " s): " + std::to_string(nb) + " neighbours");
    return true;
  }

  // The run loop: the loop stages in order until one ends the run, a stop request, or (dynamic)
  // the end time.
  void run_loop() {
    const AnalysisSpec& a = r_.input.analysis;
    const bool dynamic = a.type == AnalysisType::Dynamic, implicit = is_implicit(r_.input);
    long frame_every = 0;
    if (dynamic) {
      nsteps_ = static_cast<long>(std::ceil(a.end_time / dt_ - 1e-9));
      dt_ = a.end_time / nsteps_;
      r_.stats.dt = dt_;
      const double fi =
          r_.input.outputs.frame_interval > 0 ? r_.input.outputs.frame_interval : a.end_time / 50;
      frame_every = std::max<long>(1, std::lround(fi / dt_));
      hist_every_ = std::max<long>(1, nsteps_ / 4000);
      save_frame();
      record_probes(), record_reactions();
      r_.energies.push_back(energy());
      r_.status = RunStatus::Completed;
    }
    while (true) {
      if (stop_requested()) {
        r_.status = RunStatus::Stopped;
        r_.message = dynamic ? "stopped by the user at t = " + fmt(solver_.time()) + " s"
                             : "stopped by the user";
        break;
      }
      bool go = true;
      for (Stage& s : loop_) {
        ++s.runs;
        if (!(go = s.run())) break;
      }
      if (!go) break;
      if (dynamic) {
        const long n = solver_.steps();
        if (n % frame_every == 0 || n == nsteps_) save_frame();
        progress(static_cast<double>(n) / nsteps_, 0);
        if (n >= nsteps_) break;
      }
    }
    if (!dynamic && !implicit && r_.status != RunStatus::Failed) {
      r_.convergence.push_back(
          {solver_.steps(), solver_.residual(),
           solver_.kinetic_energy() / std::max(solver_.strain_energy(), 1e-300)});
      if (!r_.frames.empty() && r_.frames.back().step == solver_.steps()) {  // saved at this step
        r_.frames.pop_back();
        for (auto& l : line_values_) l.pop_back();
      }
      save_frame();
    }
  }

  // Keeps every other frame of a quasi-static run (those at multiples of the doubled spacing).
  void thin_static_frames() {
    std::vector<Frame> kept;
    for (std::size_t i = 1; i < r_.frames.size(); i += 2) kept.push_back(std::move(r_.frames[i]));
    r_.frames = std::move(kept);
    for (auto& l : line_values_) {
      std::vector<std::vector<Vec3>> lk;
      for (std::size_t i = 1; i < l.size(); i += 2) lk.push_back(std::move(l[i]));
      l = std::move(lk);
    }
    static_stride_ *= 2;
  }

  void fill_lines() {
    line_values_.resize(setup_.lines.size());
    for (std::size_t l = 0; l < setup_.lines.size(); ++l) {
      LineProfile lp;
      lp.name = setup_.lines[l].name, lp.arc_length = setup_.lines[l].arc,
      lp.position = setup_.lines[l].position;
      lp.displacement = std::move(line_values_[l]);
      r_.lines.push_back(std::move(lp));
    }
  }

  struct Stage {
    std::string name;
    std::function<bool()> run;  // false: the run ends after this stage
    long runs = 0;
  };

  RunObserver* obs_;
  const std::atomic<bool>* stop_;
  Clock::time_point t0_;
  Setup setup_;
  Solver solver_;
  RunResult r_;
  Frame last_good_;  // static runs: a recent finite state, kept if the run fails
  long next_good_ = 0;
  bool arc_length_ = false;  // an implicit nonlinear run following its path by arc length
  long static_stride_ = 1,
       history_step_ = -1;  // quasi-static frames every kCheck * static_stride_ steps
  EtaEstimator eta_;
  std::vector<std::vector<std::vector<Vec3>>> line_values_;  // [line][frame][sample]
  double dt_ = 0, peak_ = 0, last_progress_ = -1, last_live_ = 0;
  long newton_iterates_ = -1;              // implicit under load control: Newton iterations so far
  std::vector<std::string> setup_stages_;  // stages the driver ran before the loop
  std::vector<Stage> loop_, final_;
  double r0_ = -1, rmin_ = INFINITY, c_dr_ = 0;  // quasi-static loop state
  long nsteps_ = 0, hist_every_ = 1;             // dynamic loop
};

}  // namespace

double process_peak_memory_mb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

ShellModel build_preview(const Case& c) {
  validate_case(c);  // discretise() no longer checks (core/validate is the one validator)
  geometry::Discretised d = geometry::discretise(c.geometry, c.discretisation);
  return std::move(d.model);
}

RunResult run_case(const Case& c, RunObserver* observer, const std::atomic<bool>* stop) {
  const Clock::time_point t0 = Clock::now();  // the set-up time includes prepare()
  Driver d(prepare(c), observer, stop, t0);
  return d.run();
}

RunResult run_prepared(Setup setup, RunObserver* observer, const std::atomic<bool>* stop) {
  Driver d(std::move(setup), observer, stop, Clock::now());
  return d.run();
}

}  // namespace shellsph
