// MainWindow: editing the case (property edits, list items), validation and the live preview.
#include <QAction>
#include <QDockWidget>
#include <QJsonObject>
#include <QStatusBar>

#include "core/io/case_json.hpp"
#include "core/model/errors.hpp"
#include "ui/desktop/case_tree.hpp"
#include "ui/desktop/main_window.hpp"
#include "ui/desktop/preview_builder.hpp"
#include "ui/desktop/property_editor.hpp"
#include "ui/desktop/results_panel.hpp"
#include "ui/desktop/study_controller.hpp"
#include "ui/desktop/study_panel.hpp"
#include "ui/desktop/vtk_view_widget.hpp"

namespace shellsph::desktop {

namespace {

// The core's validation of the whole case: {path, message}, both empty when the case is valid.
std::pair<QString, QString> validate(const Case& c) {
  try {
    validate_case(c);
  } catch (const InputError& e) {
    return {QString::fromStdString(e.path()), QString::fromStdString(e.what())};
  }
  return {};
}

}  // namespace

bool MainWindow::previewPending() const {
  return preview_->isBusy();
}

void MainWindow::onCaseChanged() {
  const Case& c = doc_->currentCase();
  tree_->setCase(c);  // keeps the selection; emits nodeSelected only when it changes
  editor_->show(c, tree_->currentNode());
  const auto [path, message] = validate(c);
  validation_error_ = message;
  editor_->setIssue(path, message);
  if (message.isEmpty())
    preview_->request(c);  // build_preview discretises (and may refuse what it cannot build)
  if (!doc_->resultIsCurrent()) updateReferenceTable(nullptr);
  updateStudyPanel();
  updateTitle();
  updateActions();
}

void MainWindow::updateStudyPanel() {
  const Case& c = doc_->currentCase();
  study_->setCase(c);
  // A study measures the error against the case's references: no references, no panel. The
  // dock appears when a case gains references and goes when it loses them (a study in progress
  // is stopped then); in between the user may close and reopen it from the View menu.
  const bool offered = !c.references.empty();
  QAction* toggle = study_dock_->toggleViewAction();
  if (offered == toggle->isVisible()) return;
  toggle->setVisible(offered);
  study_dock_->setVisible(offered);
  if (!offered) study_->controller()->stop();
  if (!offered) return;
  // Room for the controls, the diagram and the table: most of the bottom, taller than a plot.
  bringToFront(study_dock_);
  if (!tabifiedDockWidgets(study_dock_).contains(log_dock_))
    resizeDocks({study_dock_, log_dock_}, {3 * width() / 4, width() / 4}, Qt::Horizontal);
  resizeDocks({study_dock_}, {std::min(360, int(0.4 * height()))}, Qt::Vertical);
}

void MainWindow::onPropertyEdited(const QString& path, const QVariant& value, bool mergeable) {
  doc_->editProperty(path, value, mergeable);
}

void MainWindow::onAddItem(int kind) {
  Case c = doc_->currentCase();
  QString name;
  NodeRef select;
  switch (static_cast<NodeKind>(kind)) {
    case NodeKind::Support: {
      const QStringList edges = edge_name_list(c);
      SupportSpec s;
      s.edge = edges.isEmpty() ? "" : edges.front().toStdString();
      c.supports.push_back(s);
      name = tr("Add support");
      select = {Section::Supports, NodeKind::Support, int(c.supports.size()) - 1};
      break;
    }
    case NodeKind::Load:
      c.loads.push_back(LoadSpec{});
      name = tr("Add load");
      select = {Section::Loads, NodeKind::Load, int(c.loads.size()) - 1};
      break;
    case NodeKind::Probe: {
      ProbeSpec p;
      p.name = "P" + std::to_string(c.outputs.probes.size() + 1);
      c.outputs.probes.push_back(p);
      name = tr("Add probe");
      select = {Section::Outputs, NodeKind::Probe, int(c.outputs.probes.size()) - 1};
      break;
    }
    case NodeKind::Line: {
      LineSpec l;
      l.name = "L" + std::to_string(c.outputs.lines.size() + 1);
      c.outputs.lines.push_back(l);
      name = tr("Add line");
      select = {Section::Outputs, NodeKind::Line, int(c.outputs.lines.size()) - 1};
      break;
    }
    case NodeKind::Section:
      return;
  }
  doc_->edit(name, c);
  tree_->selectNode(select);
}

void MainWindow::onRemoveItem(const NodeRef& n) {
  Case c = doc_->currentCase();
  const auto at = [&](auto& v) {
    if (n.index >= 0 && std::size_t(n.index) < v.size()) v.erase(v.begin() + n.index);
  };
  QString name;
  switch (n.kind) {
    case NodeKind::Support:
      at(c.supports), name = tr("Remove support");
      break;
    case NodeKind::Load:
      at(c.loads), name = tr("Remove load");
      break;
    case NodeKind::Probe:
      at(c.outputs.probes), name = tr("Remove probe");
      break;
    case NodeKind::Line:
      at(c.outputs.lines), name = tr("Remove line");
      break;
    case NodeKind::Section:
      return;
  }
  tree_->selectNode({n.section, NodeKind::Section, -1});
  doc_->edit(name, c);
}

void MainWindow::onPreviewBuilt(std::shared_ptr<const ShellModel> model, const Case& c,
                                const QString& path, const QString& error) {
  if (!model) {
    validation_error_ = error;
    editor_->setIssue(path, error);
    statusBar()->showMessage(error, 8000);
    updateActions();
    return;
  }
  model_ = std::move(model);
  scene_->setModel(*model_, c);
  fit_mirrored_ = false;  // the preview shows the modelled part; a mirrored result refits
  view_->setFitBounds(scene_->bounds());
  if (!camera_fitted_) {
    view_->setStandardView(StandardView::Iso);
    camera_fitted_ = true;
    if (pending_view_) {  // an opened project's saved camera and picks
      applyViewState(*pending_view_);
      pending_view_.reset();
    }
  }
  statusBar()->showMessage(tr("Model: %1 particles, %2 stress points")
                               .arg(model_->particles.size())
                               .arg(model_->stress_points.size()),
                           5000);
  // Principal stresses need the model's thicknesses: the field list is checked again.
  if (const auto r = doc_->result(); r && doc_->resultIsCurrent() && !r->frames.empty())
    results_->setAvailableFields(r->frames.back(), model_->particles.thickness);
  showResultFrame();
  updateActions();
}

}  // namespace shellsph::desktop
