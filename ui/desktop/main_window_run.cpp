// MainWindow: running the case on the worker thread, live updates and result display.
#include <QAction>
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QScrollBar>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTime>
#include <QTimer>
#include <algorithm>
#include <cmath>

#include "core/simulation/progress_estimate.hpp"
#include "ui/desktop/main_window.hpp"
#include "ui/desktop/plot_data.hpp"
#include "ui/desktop/plot_widget.hpp"
#include "ui/desktop/results_panel.hpp"
#include "ui/desktop/study_controller.hpp"
#include "ui/desktop/study_panel.hpp"
#include "ui/desktop/vtk_view_widget.hpp"

namespace shellsph::desktop {

namespace {

QString duration(double s) {
  return QString::fromStdString(format_duration(s));
}

// SI unit of a reference quantity: the component's, or seconds for the time of an extremum.
const char* reference_unit(const ReferenceValue& q) {
  if (q.measure == Measure::TimeOfMin || q.measure == Measure::TimeOfMax) return "s";
  switch (q.component) {
    case Component::Rx:
    case Component::Ry:
    case Component::Rz:
      return "rad";
    case Component::Fx:
    case Component::Fy:
    case Component::Fz:
      return "N";
    default:
      return "m";
  }
}

// A value with a prefixed unit chosen for the row (mm, um, ms, kN...), 5 significant digits.
QString with_unit(double v, const scene::DisplayUnit& u) {
  return QString("%1 %2").arg(QString::number(v * u.scale, 'g', 5), QString::fromStdString(u.unit));
}

}  // namespace

void MainWindow::startRun() {
  if (run_->isBusy() || !validation_error_.isEmpty() || !model_ || study_->controller()->isBusy())
    return;
  log_->clear();
  live_.reset();
  results_->setFrames({}, true);
  raise_plots_ = true;  // the live plots come to the front with the run's first plot
  live_label_->clear();
  // The run's first live frame renders the result scene for the first time (its shaders) and
  // creates the plot views (a GL context and a first render each): about two first renders of
  // a view, as measured on this machine by the 3D view's (live_budget.hpp).
  if (view_->firstRenderCpu() >= 0) run_->setFirstFramePrior(2 * view_->firstRenderCpu());
  appendLog(tr("Running %1 (%2 particles)").arg(doc_->displayName()).arg(model_->particles.size()));
  run_->start(doc_->currentCase());
}

void MainWindow::togglePause() {
  if (run_->state() == RunController::State::Paused)
    run_->resume();
  else
    run_->pause();
}

void MainWindow::onRunState(RunController::State s) {
  static const char* names[] = {"Ready", "Running", "Paused", "Stopping"};
  state_label_->setText(tr(names[int(s)]));
  if (s == RunController::State::Idle) {
    speed_label_->clear();
    eta_label_->clear();
  }
  updateActions();
}

void MainWindow::onProgress(const Progress& p) {
  const Case& c = doc_->currentCase();
  const double f = std::clamp(p.fraction, 0.0, 1.0);
  progress_->setValue(int(f * 1000));
  const QString percent = QString::number(int(100 * f)) + " %";
  if (c.analysis.type == AnalysisType::Dynamic)
    progress_->setFormat(tr("%1  t = %2 of %3 s")
                             .arg(percent)
                             .arg(p.time, 0, 'g', 4)
                             .arg(c.analysis.end_time, 0, 'g', 4));
  else  // static: progress is that of log(residual) from its start to the tolerance
    progress_->setFormat(tr("%1  residual %2 (tol %3)")
                             .arg(percent)
                             .arg(p.residual, 0, 'e', 2)
                             .arg(c.analysis.tol_residual, 0, 'e', 1));
  speed_label_->setText(tr("step %1, %2 steps/s").arg(p.step).arg(p.steps_per_second, 0, 'f', 0));
  eta_label_->setText(p.eta_s < 0 ? tr("ETA estimating...") : tr("ETA %1").arg(duration(p.eta_s)));
  const CpuSplit cpu = run_->cpuUsed();
  if (cpu.solver > 0.5)
    live_label_->setText(
        tr("display %1 % of solver CPU").arg(100 * cpu.display / cpu.solver, 0, 'f', 0));
}

void MainWindow::onLive(std::shared_ptr<const LiveUpdate> u) {
  if (!live_)
    results_->setAvailableFields(u->frame,
                                 model_ ? model_->particles.thickness
                                        : std::vector<double>{});  // first live frame of the run
  live_ = std::move(u);
  showResultFrame();
  updatePlots(live_->so_far, -1);
}

void MainWindow::onRunFinished(std::shared_ptr<const RunResult> r) {
  live_.reset();
  const CpuSplit cpu = run_->cpuUsed();
  appendLog(tr("Run %1: %2 steps, %3 frames, %4 wall; CPU: solver %5, display %6 (%7 %)")
                .arg(to_string(r->status))
                .arg(r->stats.steps)
                .arg(r->frames.size())
                .arg(duration(r->stats.wall_s), duration(cpu.solver), duration(cpu.display))
                .arg(cpu.solver > 0 ? 100 * cpu.display / cpu.solver : 0.0, 0, 'f', 1));
  if (!r->message.empty()) appendLog(QString::fromStdString(r->message));
  // Nonlinear statics: is the converged state a stable equilibrium (core/analysis/stability)?
  const Stability verdict = r->stability.verdict;
  // (its line "stability: ..." is already in the log panel, from the run log)
  const QString stability = QString::fromStdString(r->stability.message);
  const QString status = verdict == Stability::NotChecked
                             ? QString::fromLatin1(to_string(r->status))
                             : tr("%1 (%2)").arg(to_string(r->status)).arg(to_string(verdict));
  progress_->setValue(1000);
  progress_->setFormat(status);
  doc_->setResult(r);  // resultChanged: frames, slider, reference table, view
  updatePlots(*r, results_->currentFrame());
  const bool warn = verdict == Stability::Unstable || verdict == Stability::NearSingular;
  // A warning stays in the status bar until the next message.
  statusBar()->showMessage(
      warn ? tr("Run %1: %2").arg(status, stability) : tr("Run %1").arg(status), warn ? 0 : 8000);
}

void MainWindow::onRunFailed(const QString& message) {
  live_.reset();
  appendLog(tr("Run failed: %1").arg(message));
  progress_->setFormat(tr("failed"));
  statusBar()->showMessage(message, 10000);
  showResultFrame();
}

void MainWindow::appendLog(const QString& line) {
  log_->appendPlainText(QTime::currentTime().toString("HH:mm:ss  ") + line);
}

const Frame* MainWindow::shownFrame(const RunResult** run_out) const {
  const Frame* frame = nullptr;
  const RunResult* run = nullptr;
  const auto result = doc_->result();
  if (live_) {
    frame = &live_->frame;
    run = &live_->so_far;
  } else if (result && doc_->resultIsCurrent() && results_->showsStabilityMode() &&
             scene::has_stability_mode(*result)) {
    frame = &result->stability.mode;  // Scene::show knows it by its address in the run
    run = result.get();
  } else if (result && doc_->resultIsCurrent() && !result->frames.empty()) {
    const int k = std::clamp(results_->currentFrame(), 0, int(result->frames.size()) - 1);
    frame = &result->frames[std::size_t(k)];
    run = result.get();
  }
  if (!model_ || (frame && frame->displacement.size() != model_->particles.size()))
    frame = nullptr, run = nullptr;
  if (run_out) *run_out = run;
  return frame;
}

void MainWindow::showResultFrame() {
  if (!scene_->hasModel() || !model_) return;
  const RunResult* run = nullptr;
  const Frame* frame = shownFrame(&run);
  // Particle dots: one setting for the preview, one for results; the toggle shows the one
  // that applies.
  const bool bar_appears = frame && !showing_result_;
  if (showing_result_ != (frame != nullptr)) {
    showing_result_ = frame != nullptr;
    const QSignalBlocker block(action("showParticles"));
    action("showParticles")
        ->setChecked(showing_result_ ? result_particles_ : visibility_.particles);
  }
  Overlays overlays = visibility_;
  if (showing_result_) overlays.particles = result_particles_;
  if (!frame) {
    scene_->showPreview(overlays);
    scene_state_ = {};
  } else {
    try {
      scene_state_ = scene_->showFrame(*frame, *run, displayOptions(), overlays);
      results_->setState(scene_state_);
    } catch (const std::exception& e) {  // e.g. a field this run did not save, a bad range
      statusBar()->showMessage(QString::fromStdString(e.what()), 6000);
    }
  }
  // A result mirrored to the full shape is bigger than the model: the camera fits it once.
  // Otherwise the first result keeps the preview's camera, moved clear of its scalar bar.
  if (updateFitBounds() && fit_mirrored_ && camera_fitted_)
    view_->resetCamera();
  else if (bar_appears)
    scene_->fitBesideBar();
  scene_->setPicks(picks_, pick_copies_);  // the markers follow the shape shown
  view_->requestRender();
  if (!live_ && run) updatePlots(*run, results_->currentFrame());
  updateSectionPlot(frame ? run : nullptr,
                    live_ || results_->showsStabilityMode() ? -1 : results_->currentFrame());
}

void MainWindow::updatePlots(const RunResult& r, int frame) {
  const std::vector<PlotData> plots = plots_for(r, frame);
  // Keep existing plot widgets (matched by id), add new ones, drop those no longer present.
  std::map<QString, PlotWidget*> existing;
  for (int i = 0; i < plots_->count(); ++i)
    if (auto* w = qobject_cast<PlotWidget*>(plots_->widget(i))) existing[w->data().id] = w;
  for (std::size_t i = 0; i < plots.size(); ++i) {
    PlotWidget* w = existing.count(plots[i].id) ? existing[plots[i].id] : nullptr;
    if (!w) {
      w = new PlotWidget(plots_);
      w->setObjectName("plot:" + plots[i].id);
      plots_->insertTab(int(i), w, plots[i].tab);
    }
    existing.erase(plots[i].id);
    w->setData(plots[i]);
  }
  for (auto& [id, w] : existing) {
    if (id.startsWith("pick:") || id == "section") continue;  // the view's own plots
    plots_->removeTab(plots_->indexOf(w));
    w->deleteLater();
  }
  // No empty plot panel: the dock appears with the first plot the run produces.
  const bool show = plots_->count() > 0;
  if (show && plot_dock_->isHidden()) {
    plot_dock_->show();
    if (!tabifiedDockWidgets(plot_dock_).contains(log_dock_))
      resizeDocks({plot_dock_, log_dock_}, {2 * width() / 3, width() / 3}, Qt::Horizontal);
  } else if (!show) {
    plot_dock_->hide();
  }
  // A run's live plots are what the user watches: their tab comes in front of the Study tab.
  if (show && raise_plots_) {
    bringToFront(plot_dock_);
    // A dock just shown joins its tab group only when the event loop runs: raise it again then.
    QTimer::singleShot(0, plot_dock_, [d = plot_dock_] { bringToFront(d); });
    raise_plots_ = false;
  }
}

void MainWindow::updateReferenceTable(const RunResult* r) {
  // Before a run the table lists the case's reference quantities with their expected values.
  const Case& c = doc_->currentCase();
  const bool computed = r && !r->reference.empty();
  const int rows = computed ? int(r->reference.size()) : int(c.references.size());
  reference_->setRowCount(rows);
  for (int row = 0; row < rows; ++row) {
    QStringList cells;
    QString source;
    bool pass = false;
    // The unit comes from the reference's definition (the run's copy of the case when the
    // row is computed: same order as its references).
    const auto& defs = computed ? r->input.references : c.references;
    const ReferenceValue* def = std::size_t(row) < defs.size() ? &defs[std::size_t(row)] : nullptr;
    const std::string si = def ? reference_unit(*def) : "";
    if (computed) {
      const ReferenceResult& q = r->reference[std::size_t(row)];
      const scene::DisplayUnit u =
          scene::display_unit(si, std::max(std::abs(q.expected), std::abs(q.computed)));
      // Signed: (computed - expected) / |expected|, as the study report writes it.
      const double signed_error =
          q.expected != 0 ? (q.computed - q.expected) / std::abs(q.expected) : q.computed;
      cells = {QString::fromStdString(q.quantity), with_unit(q.expected, u),
               with_unit(q.computed, u),
               q.expected != 0 ? QString::asprintf("%+.2f %%", 100 * signed_error)
                               : with_unit(signed_error, u),
               (q.pass ? tr("pass (%1 %)") : tr("FAIL (%1 %)"))
                   .arg(QString::number(100 * q.tolerance, 'g', 3))};
      source = QString::fromStdString(q.source);
      pass = q.pass;
    } else {
      const ReferenceValue& q = c.references[std::size_t(row)];
      const scene::DisplayUnit u = scene::display_unit(si, std::abs(q.expected));
      cells = {QString::fromStdString(q.name), with_unit(q.expected, u), "-", "-",
               tr("tol. %1 %").arg(QString::number(100 * q.tolerance, 'g', 3))};
      source = QString::fromStdString(q.source);
    }
    for (int col = 0; col < cells.size(); ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (col == 4 && computed)
        item->setForeground(pass ? QColor(20, 130, 40) : QColor(190, 20, 20));
      item->setToolTip(col == 0 ? cells[0] + "\n" + source : source);
      if (col > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      reference_->setItem(row, col, item);
    }
  }
  reference_->resizeColumnsToContents();
  // Tall enough for every row without a vertical scroll bar (up to 8 rows).
  const int shown = std::min(rows, 8);
  int h = reference_->horizontalHeader()->height() + 2 * reference_->frameWidth() + 4;
  for (int row = 0; row < shown; ++row) h += reference_->rowHeight(row);
  if (reference_->horizontalScrollBar()->isVisible())
    h += reference_->horizontalScrollBar()->height();
  reference_->setMinimumHeight(rows > 0 ? h : 0);
  fitReferenceDock();
  // Once more when the window is laid out (a case opened before the window is shown).
  QTimer::singleShot(0, this, [this] { fitReferenceDock(); });
  // The panel exists only for cases with reference data.
  reference_dock_->setVisible(!c.references.empty());
}

void MainWindow::fitReferenceDock() {
  // Wide enough for every column on one line, up to 30 % of the window; below that the
  // quantity (stretched, word-wrapped) wraps in what the other columns leave.
  const int rows = reference_->rowCount();
  int need = 2 * reference_->frameWidth() + 4;
  for (int col = 1; col < reference_->columnCount(); ++col) need += reference_->columnWidth(col);
  int name = reference_->horizontalHeader()->sectionSizeHint(0);  // the stretched column
  for (int row = 0; row < rows; ++row)
    name = std::max(name,
                    reference_->fontMetrics().horizontalAdvance(reference_->item(row, 0)->text()) +
                        12);  // + cell margins
  need += name;
  if (rows > 0 && need > reference_->width())
    resizeDocks({reference_dock_}, {std::min(need + 16, int(0.3 * width()))}, Qt::Horizontal);
}

}  // namespace shellsph::desktop
