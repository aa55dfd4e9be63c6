#pragma once
// What the live view of a run may cost. The display (GUI thread, plus Mesa's llvmpipe
// rasteriser threads on software OpenGL) and the solver share the CPU; the live view is
// throttled so that the display's CPU time stays within a fraction (10 %) of the solver's,
// counted from the start of the run, whatever a render costs on this machine. The user picks
// the mode (Run > Live view): automatic (the budget), a fixed slower rate, or off.
#include <string>

namespace shellsph::desktop {

enum class LiveMode {
  Automatic,  // at most every 0.1 s, and only while display CPU <= budget * solver CPU
  EverySecond,
  EveryFiveSeconds,
  Unlimited,  // every 0.1 s, no CPU budget (a workstation with a GPU)
  Off,        // no live frames: the result appears when the run ends
};

// CPU time of this process split into display and solver [s]: display = the calling thread
// (call it on the GUI thread) + Mesa's rasteriser threads (named "llvmpipe-N", read from
// /proc/self/task on Linux); solver = the rest of the process (the solver thread and its
// OpenMP team; Qt's helper threads are negligible), ended threads included.
struct CpuSplit {
  double display = 0.0, solver = 0.0;
};
CpuSplit sample_cpu_split();

// Decides when the live view may show a frame or update the status line. Predictive: an
// update is shown only if the display's CPU since the run started, plus what the update is
// expected to cost, stays within the fraction of the solver's CPU. What an update costs is
// measured: the display CPU from showing it to the next check (its repaint). The estimates
// carry over to the next run in the same window; before the first measurement the repaint at
// the run's start stands for both.
// A run's first live frame costs several later ones: it builds the result display (the result
// scene's first render compiles its shaders, the plot views are created, each with a GL
// context and a first render; bench_gui_live, roof at 0.3 m on llvmpipe: first frame 0.3 s,
// later ones 0.1 s). It has its own estimate: the first frame measured in the last run, before
// any the prior the window gives (setFirstFramePrior). So on a short run the first frame waits
// until the solver has earned it, and a run too short to earn it shows none: its result is
// drawn when it ends anyway. For the same reason no frame is shown when the run is predicted
// to end within a second (kUsefulSeconds): it would be replaced by the result at once.
class LiveBudget {
 public:
  explicit LiveBudget(double fraction = 0.10) : fraction_(fraction) {}
  static constexpr double kUsefulSeconds = 1.0;
  void setMode(LiveMode m) { mode_ = m; }
  // Expected display CPU [s] of a run's first live frame until one has been measured (the
  // window: twice its 3D view's first render, for the result scene's and a plot view's first
  // renders). Not used once a first frame was measured.
  void setFirstFramePrior(double seconds) { first_frame_prior_ = seconds; }
  LiveMode mode() const { return mode_; }
  double fraction() const { return fraction_; }
  // A run starts: `cpu` and `wall` [s] are the reference for what follows.
  void start(const CpuSplit& cpu, double wall);
  // Is a check worth a CPU sample at `wall` (sampling reads /proc)? False while the mode's
  // interval has not passed for either kind of update, or while the solver cannot yet have
  // earned the next update even at full speed on every core.
  bool due(double wall) const;
  // May a live frame be shown now? `cpu` is the current split, `wall` the current time [s],
  // `remaining` the run's predicted remaining wall time [s] (negative: unknown). When true the
  // caller shows one and calls shown(wall, cpu).
  bool allow(const CpuSplit& cpu, double wall, double remaining = -1);
  void shown(double wall, const CpuSplit& cpu);
  // May the status line (step, ETA, progress bar) be updated now? At most once a second
  // (Unlimited: every 0.1 s), within the same budget in every mode but Unlimited, and at
  // least every 5 s. A status update shown with a frame costs nothing extra (one repaint);
  // one shown alone must leave room for the next frame (frames first).
  bool allowStatus(const CpuSplit& cpu, double wall);
  void statusShown(double wall, const CpuSplit& cpu);
  // At every check: attributes the display CPU since the last update shown to it.
  void measure(const CpuSplit& cpu);
  // Display and solver CPU since start() [s].
  CpuSplit used(const CpuSplit& cpu) const;
  // Minimum interval between live frames of the mode [s] (infinite for Off).
  double minInterval() const;
  // Expected display CPU of a live frame and of a status update [s] (negative: not measured).
  double frameCost() const { return frame_cost_; }
  // Expected display CPU of the next live frame [s]: the first frame's estimate while the run
  // has shown none.
  double nextFrameCost() const;
  double statusCost() const { return status_cost_; }

 private:
  enum class Last { None, Start, Frame, Status };
  bool fits(const CpuSplit& cpu, double cost, double wall);
  LiveMode mode_ = LiveMode::Automatic;
  double fraction_;
  CpuSplit start_;
  double last_shown_ = -1e300;
  double last_status_ = -1e300;
  double not_before_ = -1e300;  // no update can fit before then (see due())
  Last last_ = Last::None;      // the update whose cost measure() attributes next
  double display_at_last_ = 0;  // display CPU when it was shown
  double frame_cost_ = -1, status_cost_ = -1;
  double first_frame_cost_ = -1;   // measured on the last run's first frame
  double first_frame_prior_ = -1;  // until then
  long frames_ = 0;                // shown in this run
  bool measuring_first_ = false;   // the frame measure() attributes next is the run's first
};

const char* to_string(LiveMode m);

}  // namespace shellsph::desktop
