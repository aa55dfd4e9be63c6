#include "ui/desktop/main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QHeaderView>
#include <QJsonObject>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <tuple>

#include "ui/desktop/case_tree.hpp"
#include "ui/desktop/file_io.hpp"
#include "ui/desktop/icons.hpp"
#include "ui/desktop/preview_builder.hpp"
#include "ui/desktop/property_editor.hpp"
#include "ui/desktop/results_panel.hpp"
#include "ui/desktop/study_controller.hpp"
#include "ui/desktop/study_panel.hpp"
#include "ui/desktop/vtk_view_widget.hpp"
#include "ui/scene/plots.hpp"

namespace shellsph::desktop {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      doc_(new Document(this)),
      run_(new RunController(this)),
      preview_(new PreviewBuilder(this)) {
  setObjectName("ShellSPHMainWindow");
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  view_ = new VtkViewWidget(this);
  view_->setObjectName("view3d");
  scene_ = std::make_unique<ModelScene>(view_->renderer());
  view_->setAfterCameraReset([this] { scene_->fitBesideBar(); });  // a result beside its bar
  setCentralWidget(view_);
  // Picking: the value under the resting mouse (status bar), a click pins it.
  view_->setMouseTracking(true);
  hover_timer_ = new QTimer(this);
  hover_timer_->setSingleShot(true);
  hover_timer_->setInterval(60);  // pick once the mouse rests, not on every move
  connect(hover_timer_, &QTimer::timeout, this, [this] { onHover(hover_pixel_); });
  connect(view_, &VtkViewWidget::hovered, this, [this](QPoint p) {
    hover_pixel_ = p;
    if (!hover_timer_->isActive()) hover_timer_->start();
  });
  connect(view_, &VtkViewWidget::leftView, this, [this] {
    hover_timer_->stop();
    if (pick_label_) pick_label_->setText(picks_.empty() ? QString() : pick_label_->toolTip());
  });
  connect(view_, &VtkViewWidget::clicked, this, [this](QPoint p, Qt::KeyboardModifiers m) {
    if (action("pickFeature")->isChecked()) {  // the menu opens under the mouse
      const double dpr = view_->devicePixelRatioF();
      const QPoint local(int(p.x() / dpr), int(view_->height() - 1 - p.y() / dpr));
      showAttachMenu(p, view_->mapToGlobal(local));
      return;
    }
    const bool probe = (m & Qt::ControlModifier) || action("pickProbe")->isChecked();
    pickAt(p, probe);
    action("pickProbe")->setChecked(false);
  });
  // A right click (no drag): what can be attached to the edge or region under the mouse.
  connect(view_, &VtkViewWidget::contextClicked, this, &MainWindow::showAttachMenu);
  // Ctrl+Z / Ctrl+Shift+Z go to the document while a property field has focus (the field's
  // own text undo would swallow them otherwise).
  qApp->installEventFilter(this);
  createActions();
  createDocks();
  createMenus();
  createStatusBar();

  connect(doc_, &Document::caseChanged, this, &MainWindow::onCaseChanged);
  connect(doc_, &Document::modifiedChanged, this, [this] { updateTitle(); });
  connect(doc_, &Document::pathChanged, this, [this] { updateTitle(); });
  connect(doc_, &Document::caseChanged, this, [this] { updateStaleWarning(); });
  connect(doc_, &Document::resultChanged, this, [this] {
    const auto r = doc_->result();
    std::vector<QString> frames;  // named as the plots name them
    if (r)
      for (int k = 0; k < int(r->frames.size()); ++k)
        frames.push_back(QString::fromStdString(scene::frame_description(*r, k)));
    results_->setFrames(frames, false);
    results_->setStabilityMode(
        r && scene::has_stability_mode(*r)
            ? QString::fromStdString(scene::stability_mode_label(r->stability))
            : QString());
    if (r && !r->frames.empty())
      results_->setAvailableFields(r->frames.back(),
                                   model_ ? model_->particles.thickness : std::vector<double>{});
    updateReferenceTable(r.get());
    showResultFrame();
    if (r) updatePickPlots(*r);
  });
  connect(preview_, &PreviewBuilder::built, this, &MainWindow::onPreviewBuilt);
  connect(run_, &RunController::stateChanged, this, &MainWindow::onRunState);
  connect(run_, &RunController::progress, this, &MainWindow::onProgress);
  connect(run_, &RunController::liveUpdate, this, &MainWindow::onLive);
  connect(run_, &RunController::finished, this, &MainWindow::onRunFinished);
  connect(run_, &RunController::failed, this, &MainWindow::onRunFailed);
  connect(run_, &RunController::logLine, this, &MainWindow::appendLog);

  resize(1500, 950);
  newFromCase(default_case());
}

MainWindow::~MainWindow() {
  qApp->removeEventFilter(this);
  // Stop a running solver before the widgets it reports to go away.
  run_->stop();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride && editor_) {
    auto* w = qobject_cast<QWidget*>(watched);
    const auto* k = static_cast<QKeyEvent*>(event);
    const bool undo_key = k->matches(QKeySequence::Undo) || k->matches(QKeySequence::Redo) ||
                          QKeySequence(k->keyCombination()) == QKeySequence(Qt::CTRL | Qt::Key_Y);
    if (undo_key && w && (w == editor_ || editor_->isAncestorOf(w))) {
      // Not accepted: the shortcut map hands the key to the window's Undo / Redo actions.
      event->ignore();
      return true;
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

QAction* MainWindow::addAction(const QString& name, const QString& text, const QKeySequence& key,
                               const QIcon& icon) {
  auto* a = new QAction(icon, text, this);
  a->setObjectName(name);
  if (!key.isEmpty()) {
    a->setShortcut(key);
    a->setToolTip(
        QString("%1 (%2)").arg(QString(text).remove('&'), key.toString(QKeySequence::NativeText)));
  }
  actions_[name] = a;
  return a;
}

QAction* MainWindow::action(const QString& name) const {
  auto it = actions_.find(name);
  return it == actions_.end() ? nullptr : it->second;
}

void MainWindow::createActions() {
  QStyle* st = style();
  connect(addAction("new", tr("&New"), QKeySequence::New, st->standardIcon(QStyle::SP_FileIcon)),
          &QAction::triggered, this, [this] { fileNew({}); });
  connect(addAction("open", tr("&Open..."), QKeySequence::Open,
                    st->standardIcon(QStyle::SP_DialogOpenButton)),
          &QAction::triggered, this, &MainWindow::fileOpen);
  connect(addAction("importSurface", tr("New from &surface file..."),
                    QKeySequence(Qt::CTRL | Qt::Key_I)),
          &QAction::triggered, this, &MainWindow::fileImportSurface);
  connect(addAction("save", tr("&Save"), QKeySequence::Save,
                    st->standardIcon(QStyle::SP_DialogSaveButton)),
          &QAction::triggered, this, &MainWindow::fileSave);
  connect(addAction("saveAs", tr("Save &As..."), QKeySequence::SaveAs), &QAction::triggered, this,
          &MainWindow::fileSaveAs);
  connect(addAction("exportPng", tr("View as &PNG..."), QKeySequence(Qt::CTRL | Qt::Key_E)),
          &QAction::triggered, this, [this] { runExport(Export::ViewPng); });
  connect(addAction("exportPlots", tr("Plots as PNG..."), {}), &QAction::triggered, this,
          [this] { runExport(Export::PlotPngs); });
  connect(addAction("exportCsv", tr("Probes and lines as &CSV..."), {}), &QAction::triggered, this,
          [this] { runExport(Export::Csv); });
  connect(addAction("exportVtu", tr("&VTU series (ParaView)..."), {}), &QAction::triggered, this,
          [this] { runExport(Export::Vtu); });
  connect(addAction("exportAnimation", tr("&Animation (MP4, GIF or PNG series)..."), {}),
          &QAction::triggered, this, [this] { runExport(Export::Animation); });
  connect(addAction("quit", tr("&Quit"), QKeySequence::Quit), &QAction::triggered, this,
          &QWidget::close);

  QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setIcon(icon_undo());
  undo->setObjectName("undo");
  actions_["undo"] = undo;
  QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
  redo->setIcon(icon_redo());
  redo->setObjectName("redo");
  actions_["redo"] = redo;

  connect(addAction("run", tr("&Run"), QKeySequence(Qt::Key_F5), icon_run()), &QAction::triggered,
          this, &MainWindow::startRun);
  connect(addAction("pause", tr("&Pause"), QKeySequence(Qt::Key_F6), icon_pause()),
          &QAction::triggered, this, &MainWindow::togglePause);
  connect(addAction("stop", tr("&Stop"), QKeySequence(Qt::SHIFT | Qt::Key_F5), icon_stop()),
          &QAction::triggered, run_, &RunController::stop);

  connect(addAction("resetCamera", tr("&Reset camera"), QKeySequence(Qt::CTRL | Qt::Key_0),
                    icon_view("fit")),
          &QAction::triggered, view_, &VtkViewWidget::resetCamera);
  const std::pair<const char*, StandardView> views[] = {
      {"iso", StandardView::Iso},      {"top", StandardView::Top},   {"front", StandardView::Front},
      {"right", StandardView::Right},  {"back", StandardView::Back}, {"left", StandardView::Left},
      {"bottom", StandardView::Bottom}};
  int k = 1;
  for (const auto& [name, v] : views) {
    const QString label = QString(name).left(1).toUpper() + QString(name).mid(1);
    QAction* a = addAction(QString("view_") + name, tr("%1 view").arg(label),
                           QKeySequence(Qt::CTRL | (Qt::Key_0 + k++)), icon_view(name));
    const StandardView sv = v;
    connect(a, &QAction::triggered, this, [this, sv] { view_->setStandardView(sv); });
  }
  struct Toggle {
    const char* name;
    const char* text;
    bool Overlays::*member;
  };
  const Toggle toggles[] = {{"showParticles", "Particles", &Overlays::particles},
                            {"showStressPoints", "Stress points", &Overlays::stress_points},
                            {"showSupports", "Supports", &Overlays::supports},
                            {"showProbes", "Probes", &Overlays::probes},
                            {"showOutline", "Undeformed outline", &Overlays::undeformed_outline},
                            {"showNames", "Edge and region names", &Overlays::names}};
  for (const auto& t : toggles) {
    QAction* a = addAction(t.name, tr(t.text), {}, icon_toggle(t.name));
    a->setCheckable(true);
    a->setChecked(visibility_.*(t.member));
    auto member = t.member;
    connect(a, &QAction::toggled, this, [this, member](bool on) {
      // Particle dots: one choice for the preview, one for results (off by default there, so
      // that the contour shows, as in ParaView/PrePoMax).
      if (member == &Overlays::particles && showing_result_)
        result_particles_ = on;
      else
        visibility_.*member = on;
      showResultFrame();
    });
  }
  // Live view rate (Run > Live view): what the display may cost during a run.
  live_modes_ = new QActionGroup(this);
  const std::pair<LiveMode, const char*> modes[] = {
      {LiveMode::Automatic, "Automatic (display at most 10 % of the solver's CPU)"},
      {LiveMode::EverySecond, "At most every second"},
      {LiveMode::EveryFiveSeconds, "At most every 5 seconds"},
      {LiveMode::Unlimited, "Every 0.1 s, no CPU limit (GPU)"},
      {LiveMode::Off, "Off (show the result when the run ends)"}};
  for (const auto& [mode, text] : modes) {
    QAction* a = addAction(QString("live_") + to_string(mode), tr(text), {});
    a->setCheckable(true);
    a->setChecked(mode == LiveMode::Automatic);
    live_modes_->addAction(a);
    const LiveMode m = mode;
    connect(a, &QAction::triggered, this, [this, m] { run_->setLiveMode(m); });
  }
  // Projection (View > Projection): automatic = parallel for the axis views.
  auto* projections = new QActionGroup(this);
  const std::tuple<Projection, const char*, const char*> projs[] = {
      {Projection::Auto, "projAuto", "Automatic (parallel for top, front, side views)"},
      {Projection::Parallel, "projParallel", "Parallel"},
      {Projection::Perspective, "projPerspective", "Perspective"}};
  for (const auto& [proj, name, text] : projs) {
    QAction* a = addAction(name, tr(text), {});
    a->setCheckable(true);
    a->setChecked(proj == Projection::Auto);
    projections->addAction(a);
    const Projection p = proj;
    connect(a, &QAction::triggered, this, [this, p] { view_->setProjection(p); });
  }
  QAction* pick = addAction("pickProbe", tr("Probe by click"), {}, icon_toggle("showProbes"));
  pick->setCheckable(true);
  pick->setToolTip(
      tr("Click on the model to add a probe there (Ctrl+click does the same); a "
         "plain click pins the value under the mouse"));
  QAction* attach =
      addAction("pickFeature", tr("Attach to edge or region"), {}, icon_toggle("showSupports"));
  attach->setCheckable(true);
  attach->setToolTip(
      tr("Click near a named edge, or on a named region, to attach a support or a load to it "
         "(a right click does the same)"));
  connect(attach, &QAction::toggled, this, [this](bool on) {
    if (on) action("pickProbe")->setChecked(false);
  });
  connect(pick, &QAction::toggled, this, [this](bool on) {
    if (on) action("pickFeature")->setChecked(false);
  });
  connect(addAction("help", tr("&User guide"), QKeySequence::HelpContents), &QAction::triggered,
          this, [this] { showHelp(); });
  connect(addAction("helpFields", tr("&Fields and sign conventions"), {}), &QAction::triggered,
          this, [this] { showHelp("Fields and sign conventions"); });
  connect(addAction("helpSupports", tr("&Supports and loads"), {}), &QAction::triggered, this,
          [this] { showHelp("Supports and loads"); });
  connect(addAction("clearPicks", tr("Clear picked points"), {}), &QAction::triggered, this,
          [this] {
            picks_.clear();
            pick_copies_.clear();
            scene_->setPicks(picks_);
            if (pick_label_) pick_label_->clear(), pick_label_->setToolTip({});
            if (const auto r = doc_->result()) updatePickPlots(*r);
            view_->requestRender();
          });

  createDisplayActions();

  QAction* play = addAction("play", tr("Play / pause frames"), QKeySequence(Qt::Key_Space));
  play->setShortcutContext(Qt::WindowShortcut);
  connect(play, &QAction::triggered, this,
          [this] { results_->setPlaying(!results_->isPlaying()); });
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(action("new"));
  template_menu_ = file->addMenu(tr("New from &template"));
  rebuildTemplateMenu();
  file->addAction(action("importSurface"));
  file->addAction(action("open"));
  recent_menu_ = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction(action("save"));
  file->addAction(action("saveAs"));
  QMenu* exp = file->addMenu(tr("&Export"));
  for (const char* n : {"exportPng", "exportPlots", "exportCsv", "exportVtu", "exportAnimation"})
    exp->addAction(action(n));
  file->addSeparator();
  file->addAction(action("quit"));

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(action("undo"));
  edit->addAction(action("redo"));

  view_menu_ = menuBar()->addMenu(tr("&View"));
  view_menu_->addAction(action("resetCamera"));
  for (const char* n : {"view_iso", "view_top", "view_front", "view_right", "view_back",
                        "view_left", "view_bottom"})
    view_menu_->addAction(action(n));
  QMenu* proj = view_menu_->addMenu(tr("&Projection"));
  for (const char* n : {"projAuto", "projParallel", "projPerspective"}) proj->addAction(action(n));
  createDisplayMenu(view_menu_);
  view_menu_->addSeparator();
  for (const char* n : {"showParticles", "showStressPoints", "showSupports", "showProbes",
                        "showOutline", "showNames"})
    view_menu_->addAction(action(n));
  view_menu_->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view_menu_->addAction(d->toggleViewAction());

  view_menu_->addSeparator();
  view_menu_->addAction(action("pickProbe"));
  view_menu_->addAction(action("pickFeature"));
  view_menu_->addAction(action("clearPicks"));

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  for (const char* n : {"run", "pause", "stop"}) run->addAction(action(n));
  run->addSeparator();
  run->addAction(action("play"));
  QMenu* live = run->addMenu(tr("&Live view"));
  live->setObjectName("liveViewMenu");
  for (QAction* a : live_modes_->actions()) live->addAction(a);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(action("help"));
  help->addAction(action("helpFields"));
  help->addAction(action("helpSupports"));
  help->addSeparator();
  help->addAction(tr("About ShellSPH"), this, [this] {
    statusBar()->showMessage(tr("ShellSPH %1: meshfree SPH analysis of elastic shells")
                                 .arg(QApplication::applicationVersion()),
                             5000);
  });

  QToolBar* tb = addToolBar(tr("Main"));
  tb->setObjectName("mainToolBar");
  tb->setIconSize(QSize(20, 20));
  for (const char* n : {"new", "open", "save"}) tb->addAction(action(n));
  tb->addSeparator();
  tb->addAction(action("undo"));
  tb->addAction(action("redo"));
  tb->addSeparator();
  for (const char* n : {"run", "pause", "stop"}) tb->addAction(action(n));
  QToolBar* vb = addToolBar(tr("View"));
  vb->setObjectName("viewToolBar");
  vb->setIconSize(QSize(20, 20));
  vb->addAction(action("resetCamera"));
  for (const char* n : {"view_iso", "view_top", "view_front", "view_right"})
    vb->addAction(action(n));
  vb->addSeparator();
  for (const char* n :
       {"showParticles", "showStressPoints", "showSupports", "showProbes", "showOutline"})
    vb->addAction(action(n));
  vb->addAction(action("pickProbe"));
  vb->addAction(action("pickFeature"));
}

void MainWindow::createDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea a) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(a, d);
    return d;
  };
  tree_ = new CaseTree(this);
  tree_->setObjectName("caseTree");
  editor_ = new PropertyEditor(this);
  editor_->setObjectName("propertyEditor");
  auto* left = new QSplitter(Qt::Vertical, this);
  left->addWidget(tree_);
  left->addWidget(editor_);
  left->setStretchFactor(0, 2);
  left->setStretchFactor(1, 3);
  QDockWidget* model_dock = dock(tr("Model"), "modelDock", left, Qt::LeftDockWidgetArea);
  model_dock->setMinimumWidth(330);
  connect(tree_, &CaseTree::nodeSelected, this,
          [this](const NodeRef& n) { editor_->show(doc_->currentCase(), n); });
  connect(tree_, &CaseTree::addRequested, this, [this](NodeKind k) { onAddItem(int(k)); });
  connect(tree_, &CaseTree::removeRequested, this, &MainWindow::onRemoveItem);
  connect(editor_, &PropertyEditor::edited, this, &MainWindow::onPropertyEdited);

  results_ = new ResultsPanel(this);
  results_->setObjectName("resultsPanel");
  dock(tr("Results"), "resultsDock", results_, Qt::RightDockWidgetArea)->setMinimumWidth(300);
  connect(results_, &ResultsPanel::frameChanged, this, [this] { showResultFrame(); });
  connect(results_, &ResultsPanel::settingsChanged, this, [this] { showResultFrame(); });

  reference_ = new QTableWidget(0, 5, this);
  reference_->setObjectName("referenceTable");
  reference_->setHorizontalHeaderLabels(
      {tr("Quantity"), tr("Expected"), tr("Computed"), tr("Error"), tr("Check")});
  reference_->horizontalHeaderItem(4)->setToolTip(
      tr("Pass when |error| is within the tolerance (in brackets) given with the reference "
         "value"));
  reference_->horizontalHeaderItem(3)->setToolTip(
      tr("Signed relative error (computed - expected) / |expected|"));
  // Every column fits its text (no cut labels): the numbers and the check as wide as their
  // text, the quantity's name takes the rest and wraps at its spaces when the dock is narrow
  // (1300 px window), so the table does not scroll sideways.
  reference_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  reference_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  reference_->horizontalHeader()->setStretchLastSection(false);
  reference_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  reference_->setWordWrap(true);
  reference_->setTextElideMode(Qt::ElideNone);
  reference_->verticalHeader()->hide();
  reference_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // A warning above the table when an edit made the reference values stale.
  auto* ref_box = new QWidget(this);
  auto* ref_layout = new QVBoxLayout(ref_box);
  ref_layout->setContentsMargins(0, 0, 0, 0);
  stale_label_ = new QLabel(ref_box);
  stale_label_->setObjectName("staleReferenceLabel");
  stale_label_->setWordWrap(true);
  stale_label_->setStyleSheet(
      "QLabel { color: #7a4500; background: #fff1cc; border: 1px solid #e0b050; padding: 4px; }");
  stale_label_->hide();
  ref_layout->addWidget(stale_label_);
  ref_layout->addWidget(reference_);
  reference_dock_ =
      dock(tr("Error vs reference"), "referenceDock", ref_box, Qt::RightDockWidgetArea);

  plots_ = new QTabWidget(this);
  plots_->setObjectName("plotTabs");
  plots_->setDocumentMode(true);
  log_ = new QPlainTextEdit(this);
  log_->setObjectName("logPane");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(5000);
  log_->setFont(QFont("DejaVu Sans Mono", 9));
  QDockWidget* plot_dock = dock(tr("Plots"), "plotDock", plots_, Qt::BottomDockWidgetArea);
  plot_dock_ = plot_dock;
  QDockWidget* log_dock = dock(tr("Log"), "logDock", log_, Qt::BottomDockWidgetArea);
  log_dock_ = log_dock;
  splitDockWidget(plot_dock, log_dock, Qt::Horizontal);
  resizeDocks({plot_dock, log_dock}, {900, 450}, Qt::Horizontal);
  resizeDocks({plot_dock}, {300}, Qt::Vertical);

  // Study (error against run time): a tab next to the plots, only for cases with references.
  study_ = new StudyPanel(this);
  study_->setObjectName("studyPanel");
  study_dock_ = dock(tr("Study"), "studyDock", study_, Qt::BottomDockWidgetArea);
  tabifyDockWidget(plot_dock, study_dock_);
  study_dock_->hide();
  study_dock_->toggleViewAction()->setVisible(false);
  // One measurement at a time: a study and a run in this window would share the CPU and
  // distort the study's wall times.
  connect(study_, &StudyPanel::studyStarted, this, [this] { updateActions(); });
  connect(study_, &StudyPanel::studyFinished, this, [this] { updateActions(); });
}

void MainWindow::createStatusBar() {
  state_label_ = new QLabel(tr("Ready"), this);
  state_label_->setMinimumWidth(120);
  progress_ = new QProgressBar(this);
  progress_->setObjectName("runProgress");
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(360);
  progress_->setTextVisible(true);
  progress_->setFormat(tr("idle"));
  speed_label_ = new QLabel(this);
  eta_label_ = new QLabel(this);
  eta_label_->setObjectName("etaLabel");
  eta_label_->setMinimumWidth(150);  // "ETA 19 min 22 s" is never clipped
  speed_label_->setObjectName("speedLabel");
  state_label_->setObjectName("stateLabel");
  pick_label_ = new QLabel(this);
  pick_label_->setObjectName("pickLabel");
  live_label_ = new QLabel(this);
  live_label_->setObjectName("liveLabel");
  live_label_->setToolTip(
      tr("CPU time of the display (GUI thread and software OpenGL) against "
         "the solver's during this run (Run > Live view)"));
  statusBar()->addWidget(state_label_);
  statusBar()->addWidget(pick_label_, 1);
  statusBar()->addPermanentWidget(live_label_);
  statusBar()->addPermanentWidget(speed_label_);
  statusBar()->addPermanentWidget(eta_label_);
  statusBar()->addPermanentWidget(progress_);
}

void MainWindow::updateTitle() {
  setWindowTitle(QString("%1[*] - ShellSPH").arg(doc_->displayName()));
  setWindowModified(doc_->isModified());
}

void MainWindow::updateActions() {
  const auto s = run_->state();
  const bool idle = s == RunController::State::Idle;
  const bool studying = study_ && study_->controller()->isBusy();
  action("run")->setEnabled(idle && model_ && validation_error_.isEmpty() && !studying);
  action("run")->setToolTip(!validation_error_.isEmpty()
                                ? tr("Cannot run: %1").arg(validation_error_)
                            : studying ? tr("Cannot run while a study is running (Study panel)")
                                       : tr("Run (F5)"));
  if (study_) study_->setBlocked(idle ? QString() : tr("a run is in progress in this window"));
  action("pause")->setEnabled(s == RunController::State::Running ||
                              s == RunController::State::Paused);
  action("pause")->setText(s == RunController::State::Paused ? tr("&Resume") : tr("&Pause"));
  action("pause")->setIcon(s == RunController::State::Paused ? icon_run() : icon_pause());
  action("stop")->setEnabled(s == RunController::State::Running ||
                             s == RunController::State::Paused);
  for (const char* n : {"new", "open", "save", "saveAs"}) action(n)->setEnabled(idle);
  template_menu_->setEnabled(idle);
  recent_menu_->setEnabled(idle);
  const bool has_result = doc_->result() != nullptr;
  for (const char* n : {"exportCsv", "exportVtu", "exportPlots", "exportAnimation"})
    action(n)->setEnabled(idle && has_result);
  // Edits are locked while the solver runs: the run belongs to the case it started with.
  tree_->setEnabled(idle);
  editor_->setEnabled(idle);
  if (!idle) {
    action("undo")->setEnabled(false);
    action("redo")->setEnabled(false);
  } else {
    action("undo")->setEnabled(doc_->undoStack()->canUndo());
    action("redo")->setEnabled(doc_->undoStack()->canRedo());
  }
}

// On a small screen (below 1400 px wide, e.g. 1280 x 720) the Log becomes a tab next to Plots
// and Study, so that the study's controls, diagram and table get the full width; the bottom
// area takes at most 40 % of the height, leaving room for the model tree and the 3D view.
void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (bottom_arranged_) return;
  bottom_arranged_ = true;
  if (width() < 1400) {
    tabifyDockWidget(plot_dock_, log_dock_);
    bringToFront(plot_dock_);
  }
  const int bottom = std::min(360, int(0.4 * height()));
  resizeDocks({study_dock_->isVisible() ? study_dock_ : plot_dock_}, {bottom}, Qt::Vertical);
  // Now that the docks have their sizes, widen the reference dock to its table if needed.
  QTimer::singleShot(0, this, [this] {
    updateReferenceTable(doc_->resultIsCurrent() ? doc_->result().get() : nullptr);
  });
}

void MainWindow::bringToFront(QDockWidget* dock) {
  dock->lower();
  dock->raise();
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (run_->isBusy()) run_->stop();
  if (confirm_close_ && !maybeSave()) {
    e->ignore();
    return;
  }
  e->accept();
}

}  // namespace shellsph::desktop
