#include "ui/desktop/study_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/model/errors.hpp"
#include "core/schema/case_schema.hpp"
#include "core/study/runner.hpp"
#include "ui/desktop/plot_widget.hpp"
#include "ui/desktop/study_controller.hpp"

namespace shellsph::desktop {

namespace {

QString number(double v) {
  return QString::number(v, 'g', 4);
}

// Values a preset starts with for this case (from the schema row): a resolution series coarse
// to the case's own resolution, else the row's study values.
QString default_values(const QString& path, const Case& c) {
  const schema::Located at = schema::locate(path.toStdString());
  if (!at.field) return {};
  if ((at.field->roles & schema::kResolution) && at.field->kind == schema::Kind::Number) {
    const double h = schema::number(at.field->get(c, 0));
    return h > 0 ? QString("%1,%2,%3").arg(number(4 * h), number(2 * h), number(h)) : QString();
  }
  return QString::fromStdString(at.field->study_values);
}

// Whether the case uses the setting (no preset for what the case does not run): the schema's
// applies rule; a resolution must be set.
bool uses(const QString& path, const Case& c) {
  const schema::Located at = schema::locate(path.toStdString());
  if (!at.field) return false;
  if ((at.field->roles & schema::kResolution) && schema::number(at.field->get(c, 0)) <= 0)
    return false;
  return at.field->applies_to(c);
}

// What the Run-on choice shows for each of the core's executors.
QString executor_label(const std::string& name) {
  if (name == "local") return QObject::tr("This computer");
  if (name == "slurm") return QObject::tr("Slurm cluster");
  return QString::fromStdString(name);
}

// The varied path named by a check_plan / parse_variation message, or "".
QString path_in_message(const QString& msg) {
  for (const QString& lead : {QString("--vary combination "), QString("--vary ")})
    if (msg.startsWith(lead)) return msg.mid(lead.size()).section('=', 0, 0);
  return {};
}

}  // namespace

StudyPanel::StudyPanel(QWidget* parent) : QWidget(parent), controller_(new StudyController(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(createControls());
  plot_stack_ = new QStackedWidget(this);
  auto* placeholder = new QLabel(tr("The work-precision diagram (relative error against wall "
                                    "time, log-log) appears here as each run finishes."),
                                 this);
  placeholder->setAlignment(Qt::AlignCenter);
  placeholder->setWordWrap(true);
  placeholder->setStyleSheet("color: #666; background: white; border: 1px solid #ccc;");
  plot_ = new PlotWidget(this);
  plot_->setObjectName("studyPlot");
  plot_stack_->addWidget(placeholder);
  plot_stack_->addWidget(plot_);
  split->addWidget(plot_stack_);
  table_ = new QTableWidget(0, 0, this);
  table_->setObjectName("studyTable");
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setDefaultSectionSize(22);
  split->addWidget(table_);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 3);
  split->setStretchFactor(2, 3);
  layout->addWidget(split);

  connect(controller_, &StudyController::started, this, &StudyPanel::onStarted);
  connect(controller_, &StudyController::runStarted, this, &StudyPanel::onRunStarted);
  connect(controller_, &StudyController::rowFinished, this,
          [this](int index, int) { onRowFinished(index); });
  connect(controller_, &StudyController::note, this, [this](const QString& text) {
    status_->setText(text);
    status_->setToolTip(text);
  });
  connect(controller_, &StudyController::finished, this, &StudyPanel::onFinished);
  rebuildTable();
  updateButtons();
}

QWidget* StudyPanel::createControls() {
  auto* box = new QWidget(this);
  auto* v = new QVBoxLayout(box);
  v->setContentsMargins(0, 0, 4, 0);
  auto* vary = new QGroupBox(tr("Vary"), box);
  auto* grid = new QGridLayout(vary);
  grid->setContentsMargins(6, 4, 6, 4);
  grid->setVerticalSpacing(2);
  // The presets are the schema rows with the study role, named and explained by their rows.
  for (const schema::Field& f : schema::fields()) {
    if (!(f.roles & schema::kStudyPreset)) continue;
    QString label = QString::fromStdString(f.label) +
                    (f.unit.empty() ? "" : " [" + QString::fromStdString(f.unit) + "]");
    QString tip = QString::fromStdString(f.tooltip);
    if (f.roles & schema::kResolution)
      tip = tr("Resolution series: gives the observed convergence order");
    if (f.numeric() && f.range.limited())
      tip += (tip.isEmpty() ? "" : "; ") + QString::fromStdString(f.range.allowed(f.unit));
    if (f.kind == schema::Kind::Choice) {
      QStringList names;
      for (const schema::Choice& ch : f.choices)
        names << QString::fromStdString(ch.name) + " (" + QString::fromStdString(ch.label) + ")";
      tip = names.join(", ");
    }
    addPreset(vary, grid, QString::fromStdString(f.pattern()), label, tip);
  }
  extra_ = new QPlainTextEdit(vary);
  extra_->setObjectName("studyExtra");
  extra_->setPlaceholderText(
      tr("More: one PATH=V1,V2,... per line, e.g.\ndiscretisation.support_factor=1.6,2.0"));
  extra_->setFixedHeight(46);
  extra_->setToolTip(tr("Any case field by its dotted JSON path (as shellsph run --set)"));
  grid->addWidget(extra_, grid->rowCount(), 0, 1, 2);
  v->addWidget(vary);

  auto* limit = new QHBoxLayout;
  limit->addWidget(new QLabel(tr("Time limit per run"), box));
  timeout_ = new QDoubleSpinBox(box);
  timeout_->setRange(0, 1e6);
  timeout_->setDecimals(0);
  timeout_->setSuffix(" s");
  timeout_->setSpecialValueText(tr("none"));
  limit->addWidget(timeout_, 1);
  v->addLayout(limit);
  v->addWidget(createExecutorControls(box));
  v->addStretch(1);

  // The inputs scroll when the panel is short (their full height would otherwise be the
  // minimum of the dock area they share with Plots and Log, and the window's minimum height
  // with it: no 1280 x 720 screen); the buttons, progress and messages stay in sight below.
  auto* column = new QWidget(this);
  auto* cv = new QVBoxLayout(column);
  cv->setContentsMargins(0, 0, 0, 0);
  auto* inputs = new QScrollArea(column);
  inputs->setObjectName("studyInputs");
  inputs->setWidget(box);
  inputs->setWidgetResizable(true);
  inputs->setFrameShape(QFrame::NoFrame);
  inputs->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  cv->addWidget(inputs, 1);
  auto* actions = new QWidget(column);
  v = new QVBoxLayout(actions);
  v->setContentsMargins(0, 0, 4, 0);
  cv->addWidget(actions);
  box = actions;

  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(tr("Start study"), box);
  start_->setObjectName("studyStart");
  stop_ = new QPushButton(tr("Stop"), box);
  stop_->setObjectName("studyStop");
  export_ = new QPushButton(tr("Export..."), box);
  export_->setObjectName("studyExport");
  export_->setToolTip(tr("Write study.csv, study.md, study.png and case.json to a folder"));
  for (QPushButton* b : {start_, stop_, export_}) buttons->addWidget(b);
  v->addLayout(buttons);
  connect(start_, &QPushButton::clicked, this, [this] { startStudy(); });
  connect(stop_, &QPushButton::clicked, this, &StudyPanel::stopStudy);
  connect(export_, &QPushButton::clicked, this, &StudyPanel::chooseExportFolder);

  progress_ = new QProgressBar(box);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setFormat(tr("no study run yet"));
  v->addWidget(progress_);
  status_ = new QLabel(
      tr("Each run is a separate shellsph process; wall time and memory are its own."), box);
  status_->setObjectName("studyStatus");
  status_->setWordWrap(true);
  status_->setStyleSheet("color: #444;");
  v->addWidget(status_);
  message_ = new QLabel(box);
  message_->setObjectName("studyMessage");
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->setStyleSheet("color: #b00020;");
  message_->hide();
  v->addWidget(message_);
  column->setMinimumWidth(320 + inputs->verticalScrollBar()->sizeHint().width());
  column->setMaximumWidth(420 + inputs->verticalScrollBar()->sizeHint().width());
  return column;
}

QWidget* StudyPanel::createExecutorControls(QWidget* parent) {
  auto* group = new QGroupBox(tr("Run on"), parent);
  auto* v = new QVBoxLayout(group);
  v->setContentsMargins(6, 4, 6, 4);
  v->setSpacing(2);
  executor_ = new QComboBox(group);
  executor_->setObjectName("studyExecutor");
  for (const std::string& name : study::executor_names())
    executor_->addItem(executor_label(name), QString::fromStdString(name));
  executor_->setToolTip(
      tr("Where the runs go: child processes on this computer, or one Slurm "
         "job array (a task per run) on a cluster"));
  v->addWidget(executor_);
  executor_pages_ = new QStackedWidget(group);

  auto* local = new QWidget(executor_pages_);
  auto* lf = new QFormLayout(local);
  lf->setContentsMargins(0, 2, 0, 0);
  jobs_ = new QSpinBox(local);
  jobs_->setObjectName("studyJobs");
  jobs_->setRange(1, 256);
  jobs_->setValue(study::available_cores());
  jobs_->setToolTip(
      tr("Runs at the same time (default: one per core). Each gets "
         "OMP_NUM_THREADS = cores / runs, so that together they do not "
         "oversubscribe the machine; study.md says how many ran at once."));
  lf->addRow(tr("Runs at once"), jobs_);
  jobs_hint_ = new QLabel(local);
  jobs_hint_->setObjectName("studyJobsHint");
  jobs_hint_->setWordWrap(true);
  jobs_hint_->setStyleSheet("color: #666;");
  lf->addRow(jobs_hint_);
  executor_pages_->addWidget(local);

  auto* slurm = new QWidget(executor_pages_);
  auto* sf = new QFormLayout(slurm);
  sf->setContentsMargins(0, 2, 0, 0);
  sf->setVerticalSpacing(2);
  auto line = [&](const char* name, const QString& placeholder, const QString& tip) {
    auto* e = new QLineEdit(slurm);
    e->setObjectName(QString("study:") + name);
    e->setPlaceholderText(placeholder);
    e->setToolTip(tip);
    return e;
  };
  folder_ = line("folder", tr("on a file system the nodes share"),
                 tr("Study folder: case.json, runs/ (each task's input and output), study.csv, "
                    "study.md. The cluster's nodes must see it under the same path."));
  browse_ = new QPushButton(tr("..."), slurm);
  browse_->setObjectName("studyBrowse");
  browse_->setFixedWidth(28);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString d =
        QFileDialog::getExistingDirectory(this, tr("Study folder (shared)"), folder_->text());
    if (!d.isEmpty()) folder_->setText(d);
  });
  auto* folder_row = new QHBoxLayout;
  folder_row->addWidget(folder_, 1);
  folder_row->addWidget(browse_);
  sf->addRow(tr("Folder"), folder_row);
  partition_ = line("partition", tr("cluster default"), tr("sbatch --partition"));
  sf->addRow(tr("Partition"), partition_);
  time_limit_ = line("time", tr("partition default"),
                     tr("sbatch --time per run: minutes, H:MM:SS or D-HH:MM"));
  sf->addRow(tr("Time limit"), time_limit_);
  memory_ = line("memory", tr("cluster default"), tr("sbatch --mem per run, e.g. 2G"));
  sf->addRow(tr("Memory"), memory_);
  sbatch_ = line("sbatch", tr("e.g. --account=proj --qos=short"),
                 tr("Further sbatch options, separated by spaces, passed as they are"));
  sf->addRow(tr("sbatch"), sbatch_);
  remote_ = line("remote", tr("this program's path"),
                 tr("shellsph as the nodes see it (default: the path of the one running here)"));
  sf->addRow(tr("Executable"), remote_);
  tasks_ = new QSpinBox(slurm);
  tasks_->setObjectName("study:tasks");
  tasks_->setRange(0, 100000);
  tasks_->setSpecialValueText(tr("no limit"));
  tasks_->setToolTip(tr("Array tasks running at once (sbatch --array=...%N)"));
  sf->addRow(tr("Tasks at once"), tasks_);
  executor_pages_->addWidget(slurm);
  v->addWidget(executor_pages_);

  connect(executor_, &QComboBox::currentIndexChanged, this, [this](int i) {
    executor_pages_->setCurrentIndex(i);
    updateExecutorHint();
  });
  connect(jobs_, &QSpinBox::valueChanged, this, [this] { updateExecutorHint(); });
  // An error about these controls goes away once one of them is edited.
  for (QLineEdit* e : {folder_, partition_, time_limit_, memory_, sbatch_, remote_})
    connect(e, &QLineEdit::textEdited, this, [this] { showError({}); });
  connect(executor_, &QComboBox::currentIndexChanged, this, [this] { showError({}); });
  updateExecutorHint();
  return group;
}

void StudyPanel::updateExecutorHint() {
  const int cores = study::available_cores();
  const int jobs = jobs_->value();
  jobs_hint_->setText(
      tr("%1 cores: OMP_NUM_THREADS=%2 per run%3")
          .arg(cores)
          .arg(study::threads_per_run(jobs, cores))
          .arg(jobs > 1 ? tr("; wall times are measured with %1 runs sharing the machine").arg(jobs)
                        : QString()));
}

QWidget* StudyPanel::executorField(const QString& name) const {
  if (name == "jobs") return jobs_;
  if (name == "folder") return folder_;
  if (name == "partition") return partition_;
  if (name == "time") return time_limit_;
  if (name == "memory") return memory_;
  if (name == "sbatch") return sbatch_;
  if (name == "remote") return remote_;
  if (name == "tasks") return tasks_;
  return nullptr;
}

StudyExecution StudyPanel::execution() const {
  StudyExecution e;
  e.executor =
      study::executor_from_name(executor_->currentData().toString().toStdString(), "Run on");
  if (e.executor == study::ExecutorKind::Local) {
    e.jobs = jobs_->value();
    return e;
  }
  e.jobs = tasks_->value();
  e.folder = folder_->text().trimmed();
  e.slurm.partition = partition_->text().trimmed().toStdString();
  e.slurm.time_limit = time_limit_->text().trimmed().toStdString();
  e.slurm.memory = memory_->text().trimmed().toStdString();
  e.slurm.executable = remote_->text().trimmed().toStdString();
  for (const QString& opt : sbatch_->text().split(' ', Qt::SkipEmptyParts)) {
    if (!opt.startsWith('-'))
      throw InputError("sbatch options", "'" + opt.toStdString() +
                                             "' is not an sbatch option (must start with '-', "
                                             "e.g. --account=proj)");
    e.slurm.extra.push_back(opt.toStdString());
  }
  e.slurm.poll_s = 2;
  return e;
}

void StudyPanel::addPreset(QWidget* parent, QGridLayout* grid, const QString& path,
                           const QString& label, const QString& tip) {
  Preset p;
  p.path = path;
  p.check = new QCheckBox(label, parent);
  p.check->setObjectName("vary:" + path);
  p.check->setToolTip(path + ": " + tip);
  p.values = new QLineEdit(parent);
  p.values->setObjectName("values:" + path);
  p.values->setToolTip(tr("Values separated by commas (%1)").arg(path));
  p.values->setEnabled(false);
  connect(p.check, &QCheckBox::toggled, p.values, &QWidget::setEnabled);
  connect(p.values, &QLineEdit::textEdited, p.values, [e = p.values] { e->setStyleSheet({}); });
  const int row = grid->rowCount();
  grid->addWidget(p.check, row, 0);
  grid->addWidget(p.values, row, 1);
  presets_.push_back(p);
}

void StudyPanel::setCase(const Case& c) {
  case_ = c;
  fillPresets(c);
}

void StudyPanel::fillPresets(const Case& c) {
  for (Preset& p : presets_) {
    p.offered = uses(p.path, c);
    p.check->setVisible(p.offered);
    p.values->setVisible(p.offered);
    if (!p.offered) p.check->setChecked(false);
    if (!p.values->isModified()) {
      p.values->setText(default_values(p.path, c));
      p.values->setCursorPosition(0);
    }
  }
  // A first study is a resolution series; afterwards the user's choice stays.
  if (!defaults_applied_ && !presets_.empty() && presets_.front().offered) {
    presets_.front().check->setChecked(true);
    defaults_applied_ = true;
  }
}

void StudyPanel::setBlocked(const QString& reason) {
  blocked_ = reason;
  updateButtons();
}

QCheckBox* StudyPanel::presetCheck(const QString& path) const {
  for (const Preset& p : presets_)
    if (p.path == path && p.offered) return p.check;
  return nullptr;
}

QLineEdit* StudyPanel::presetValues(const QString& path) const {
  for (const Preset& p : presets_)
    if (p.path == path && p.offered) return p.values;
  return nullptr;
}

std::vector<study::Variation> StudyPanel::variations() const {
  std::vector<study::Variation> out;
  for (const Preset& p : presets_)
    if (p.offered && p.check->isChecked())
      out.push_back(study::parse_variation((p.path + "=" + p.values->text()).toStdString()));
  for (const QString& line : extra_->toPlainText().split('\n')) {
    if (line.trimmed().isEmpty()) continue;
    out.push_back(study::parse_variation(line.trimmed().toStdString()));
  }
  if (out.empty())
    throw InputError("vary",
                     "nothing to vary: tick a setting or type PATH=V1,V2,... (a study "
                     "needs at least one varied setting)");
  return out;
}

bool StudyPanel::startStudy(QString* error) {
  QString msg;
  try {
    if (!blocked_.isEmpty()) throw std::runtime_error(blocked_.toStdString());
    const std::vector<study::Variation> vars = variations();
    controller_->setExecution(execution());
    if (controller_->start(case_, vars, timeout_->value(), &msg)) {
      study_case_ = case_;
      showError({});
      return true;
    }
  } catch (const std::exception& e) {
    msg = QString::fromStdString(e.what());
  }
  if (msg.isEmpty()) msg = tr("a study is already running");
  showError(msg);
  if (error) *error = msg;
  return false;
}

void StudyPanel::stopStudy() {
  controller_->stop();
  status_->setText(
      tr("Stopping: the running runs are killed (on Slurm: the job array is "
         "cancelled)..."));
}

void StudyPanel::showError(const QString& text) {
  // The core words its plan errors for the command line ("--vary PATH=VALUE: ...").
  QString shown = text;
  if (shown.startsWith("--vary ")) shown = tr("Vary ") + shown.mid(7);
  message_->setText(shown);
  message_->setVisible(!text.isEmpty());
  const QString bad = path_in_message(text);
  for (const Preset& p : presets_)
    p.values->setStyleSheet(!bad.isEmpty() && p.path == bad ? "background: #ffd6d6;" : "");
}

void StudyPanel::updateButtons() {
  const bool busy = controller_->isBusy();
  start_->setEnabled(!busy && blocked_.isEmpty());
  start_->setToolTip(blocked_.isEmpty() ? tr("Run every combination of the varied values")
                                        : tr("Cannot start: %1").arg(blocked_));
  stop_->setEnabled(busy);
  export_->setEnabled(!busy && !controller_->study().rows.empty());
  for (const Preset& p : presets_) {
    p.check->setEnabled(!busy);
    p.values->setEnabled(!busy && p.check->isChecked());
  }
  extra_->setReadOnly(busy);
  executor_->setEnabled(!busy);
  executor_pages_->setEnabled(!busy);
}

void StudyPanel::onStarted(int count) {
  running_.clear();
  run_total_ = count;
  progress_->setFormat(tr("%v of %m runs"));
  progress_->setRange(0, count);
  progress_->setValue(0);
  status_->setText(tr("Starting %1 runs...").arg(count));
  rebuildTable();
  rebuildPlot();
  updateButtons();
  emit studyStarted();
}

void StudyPanel::onRunStarted(int index, int count, const QString& what) {
  running_.insert(index);
  run_total_ = count;
  last_what_ = what;
  showRunning();
}

void StudyPanel::showRunning() {
  if (running_.empty()) return;
  if (running_.size() == 1) {
    status_->setText(
        tr("Run %1 of %2: %3").arg(*running_.begin() + 1).arg(run_total_).arg(last_what_));
    return;
  }
  QStringList numbers;
  for (const int i : running_) numbers << QString::number(i + 1);
  status_->setText(tr("Runs %1 of %2 running (%3 at once)")
                       .arg(numbers.join(", "))
                       .arg(run_total_)
                       .arg(running_.size()));
}

void StudyPanel::onRowFinished(int index) {
  running_.erase(index);
  showRunning();
  progress_->setValue(int(controller_->study().rows.size()));
  rebuildTable();
  rebuildPlot();
}

void StudyPanel::onFinished(bool stopped, const QString& error) {
  const auto& rows = controller_->study().rows;
  int ok = 0;
  for (const auto& r : rows) ok += r.status == "converged" || r.status == "completed";
  if (!error.isEmpty()) showError(error);
  running_.clear();
  const QString how = QString::fromStdString(controller_->study().execution);
  status_->setText(
      (stopped ? tr("Stopped after %1 of %2 runs.").arg(rows.size()).arg(controller_->runCount())
               : tr("Done: %1 runs, %2 succeeded.").arg(rows.size()).arg(ok)) +
      (how.isEmpty() ? QString() : tr(" Executed: %1.").arg(how)));
  progress_->setValue(int(rows.size()));
  rebuildTable();
  rebuildPlot();
  updateButtons();
  emit studyFinished();
}

}  // namespace shellsph::desktop
