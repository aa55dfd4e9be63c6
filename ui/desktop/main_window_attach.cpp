// MainWindow: selecting a named edge or surface region (or a particle) in the 3D view and
// attaching a support or a load to it (the view's context menu). What may be attached comes from
// the case schema (case_properties: attach_options); the edit goes through the document's undo
// stack like an item added in the case tree.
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
  switch (f.kind) {
    case PickedFeature::Kind::Edge:
      return AttachTarget::Edge;
    case PickedFeature::Kind::Point:
      return AttachTarget::Point;
    default:
      return AttachTarget::Region;
  }
}

QString feature_text(const PickedFeature& f) {
  const QString name = QString::fromStdString(f.name);
  switch (f.kind) {
    case PickedFeature::Kind::Edge:
      return QObject::tr("edge %1").arg(name);
    case PickedFeature::Kind::Point:
      return QObject::tr("particle %1").arg(f.particle);
    default:
      return QObject::tr("region %1").arg(name);
  }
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

PickedFeature MainWindow::particleAt(QPoint pixel) const {
  PickedFeature p;
  const scene::PickedValue v = pickedAt(pixel);
  if (!v.hit || v.copy != 0 || v.particle < 0) return p;
  p.kind = PickedFeature::Kind::Point;
  p.particle = v.particle;
  return p;
}

QMenu* MainWindow::attachMenu(const PickedFeature& f, QWidget* parent, const PickedFeature& point) {
  if (f.kind == PickedFeature::Kind::None && point.kind != PickedFeature::Kind::Point)
    return nullptr;
  auto* menu = new QMenu(parent);
  menu->setObjectName("attachMenu");
  const auto add_section = [&](const PickedFeature& at) {
    const bool is_point = at.kind == PickedFeature::Kind::Point;
    const QString name = is_point ? feature_text(at) : QString::fromStdString(at.name);
    const QString prefix = is_point ? "attachPoint" : "attach";
    menu->addSection(feature_text(at));
    QMenu* supports = nullptr;
    QMenu* loads = nullptr;
    for (const AttachOption& o : attach_options(doc_->currentCase(), target_of(at))) {
      QMenu*& sub = o.support ? supports : loads;
      if (!sub) {
        QString title;
        if (is_point)
          title = o.support ? tr("Add point support at %1") : tr("Add point load at %1");
        else
          title = o.support ? tr("Add support on %1") : tr("Add load on %1");
        sub = menu->addMenu(title.arg(name));
        sub->setObjectName(prefix + (o.support ? "SupportMenu" : "LoadMenu"));
      }
      QAction* a = sub->addAction(o.label);
      a->setObjectName(prefix + (o.support ? "Support:" : "Load:") +
                       QString::fromStdString(o.type));
      connect(a, &QAction::triggered, this, [this, at, o] { attachTo(at, o); });
    }
  };
  if (f.kind != PickedFeature::Kind::None) add_section(f);
  if (point.kind == PickedFeature::Kind::Point) add_section(point);
  return menu;
}

bool MainWindow::attachTo(const PickedFeature& f, const AttachOption& o) {
  if (run_->isBusy()) {
    statusBar()->showMessage(tr("Supports and loads cannot be added while a run is going"), 4000);
    return false;
  }
  bool known = false;
  if (model_) {
    switch (f.kind) {
      case PickedFeature::Kind::Edge:
        known = model_->edges.count(f.name) > 0;
        break;
      case PickedFeature::Kind::Region:
        known = model_->regions.count(f.name) > 0;
        break;
      case PickedFeature::Kind::Point:
        known = f.particle >= 0 && std::size_t(f.particle) < model_->particles.size();
        break;
      case PickedFeature::Kind::None:
        break;
    }
  }
  if (!known) {
    statusBar()->showMessage(tr("The model has no %1").arg(feature_text(f)), 4000);
    return false;
  }
  Case c = doc_->currentCase();
  NodeRef node;
  try {
    const Vec3 at = f.kind == PickedFeature::Kind::Point
                        ? model_->particles.position[std::size_t(f.particle)]
                        : Vec3{0, 0, 0};
    node = attach(c, o, target_of(f), f.name, at);
  } catch (const std::exception& e) {
    statusBar()->showMessage(QString::fromStdString(e.what()), 6000);
    return false;
  }
  const QString what = o.support ? tr("support") : tr("load");
  const QString where = f.kind == PickedFeature::Kind::Point
                            ? tr("at %1").arg(feature_text(f))
                            : tr("on %1").arg(QString::fromStdString(f.name));
  doc_->edit(tr("Add %1: %2 %3").arg(what, o.label, where), c);
  tree_->selectNode(node);
  statusBar()->showMessage(
      tr("Added %1 (%2) %3: set its values in the property editor").arg(what, o.label, where),
      6000);
  return true;
}

void MainWindow::showAttachMenu(QPoint pixel, QPoint global) {
  const PickedFeature f = selectFeatureAt(pixel);
  QMenu* menu = attachMenu(f, this, particleAt(pixel));
  if (!menu) return;
  menu->setAttribute(Qt::WA_DeleteOnClose);
  menu->popup(global);
}

}  // namespace shellsph::desktop
