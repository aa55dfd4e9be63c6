// MainWindow: selecting a named edge or surface region in the 3D view and attaching a support
// or a load to it (the view's context menu). What may be attached comes from the case schema
// (case_properties: attach_options); the edit goes through the document's undo stack like an
// item added in the case tree.
#include <QAction>
#include <QMenu>
#include <QStatusBar>

#include "ui/desktop/case_properties.hpp"
#include "ui/desktop/case_tree.hpp"
#include "ui/desktop/main_window.hpp"
#include "ui/desktop/vtk_view_widget.hpp"

namespace shellsph::desktop {

namespace {

AttachTarget target_of(const PickedFeature& f) {
  return f.kind == PickedFeature::Kind::Edge ? AttachTarget::Edge : AttachTarget::Region;
}

QString feature_text(const PickedFeature& f) {
  const QString name = QString::fromStdString(f.name);
  return f.kind == PickedFeature::Kind::Edge ? QObject::tr("edge %1").arg(name)
                                             : QObject::tr("region %1").arg(name);
}

}  // namespace

PickedFeature MainWindow::selectFeatureAt(QPoint pixel) {
  PickedFeature f;
  if (scene_->hasModel() && model_) f = scene_->featureAt(pixel.x(), pixel.y());
  scene_->setSelection(f);
  view_->requestRender();
  if (f.kind == PickedFeature::Kind::None)
    statusBar()->showMessage(tr("No edge or region here: click on a named edge or region"), 4000);
  else
    statusBar()->showMessage(tr("Selected %1").arg(feature_text(f)), 6000);
  return f;
}

PickedFeature MainWindow::selectedFeature() const {
  return scene_->selection();
}

QMenu* MainWindow::attachMenu(const PickedFeature& f, QWidget* parent) {
  if (f.kind == PickedFeature::Kind::None) return nullptr;
  auto* menu = new QMenu(parent);
  menu->setObjectName("attachMenu");
  menu->addSection(feature_text(f));
  const QString name = QString::fromStdString(f.name);
  QMenu* supports = nullptr;
  QMenu* loads = nullptr;
  for (const AttachOption& o : attach_options(doc_->currentCase(), target_of(f))) {
    QMenu*& sub = o.support ? supports : loads;
    if (!sub) {
      sub = menu->addMenu(o.support ? tr("Add support on %1").arg(name)
                                    : tr("Add load on %1").arg(name));
      sub->setObjectName(o.support ? "attachSupportMenu" : "attachLoadMenu");
    }
    QAction* a = sub->addAction(o.label);
    a->setObjectName(QString(o.support ? "attachSupport:" : "attachLoad:") +
                     QString::fromStdString(o.type));
    connect(a, &QAction::triggered, this, [this, f, o] { attachTo(f, o); });
  }
  return menu;
}

bool MainWindow::attachTo(const PickedFeature& f, const AttachOption& o) {
  if (run_->isBusy()) {
    statusBar()->showMessage(tr("Supports and loads cannot be added while a run is going"), 4000);
    return false;
  }
  const bool known =
      model_ && (f.kind == PickedFeature::Kind::Edge
                     ? model_->edges.count(f.name) > 0
                     : f.kind == PickedFeature::Kind::Region && model_->regions.count(f.name) > 0);
  if (!known) {
    statusBar()->showMessage(tr("The model has no %1").arg(feature_text(f)), 4000);
    return false;
  }
  Case c = doc_->currentCase();
  NodeRef node;
  try {
    node = attach(c, o, target_of(f), f.name);
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString::fromStdString(e.what()), 6000);
    return false;
  }
  const QString what = o.support ? tr("support") : tr("load");
  doc_->edit(tr("Add %1: %2 on %3").arg(what, o.label, QString::fromStdString(f.name)), c);
  tree_->selectNode(node);
  statusBar()->showMessage(tr("Added %1 (%2) on %3: set its values in the property editor")
                               .arg(what, o.label, feature_text(f)),
                           6000);
  return true;
}

void MainWindow::showAttachMenu(QPoint pixel, QPoint global) {
  const PickedFeature f = selectFeatureAt(pixel);
  QMenu* menu = attachMenu(f, this);
  if (!menu) return;
  menu->setAttribute(Qt::WA_DeleteOnClose);
  menu->popup(global);
}

}  // namespace shellsph::desktop
