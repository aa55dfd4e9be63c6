#include "ui/desktop/document.hpp"

#include <QFileInfo>

#include "ui/desktop/case_properties.hpp"
#include "ui/desktop/edit_commands.hpp"

namespace shellsph::desktop {

Document::Document(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool) { emitModified(); });
}

// The undo stack (a member) is destroyed after path_ and result_, and its destructor clears
// it, emitting cleanChanged when the document was modified: a document being destroyed must
// not announce that to receivers (the main window, itself half destroyed, read the title).
Document::~Document() {
  QObject::disconnect(&undo_, nullptr, this, nullptr);
}

void Document::edit(const QString& name, const Case& after, const QString& merge_key) {
  undo_.push(new CaseEditCommand(this, name, case_, after, merge_key));
}

bool Document::editProperty(const QString& path, const QVariant& value, bool mergeable) {
  Case c = case_;
  const Property p = find_property(c, path.toStdString());
  if (p.path.empty() || p.get(c) == value) return false;
  p.set(c, value);
  edit(tr("Edit %1").arg(p.label), c, mergeable ? path : QString());
  return true;
}

void Document::applyCase(const Case& c) {
  case_ = c;
  ++case_revision_;
  emit caseChanged();
  emitModified();
}

void Document::reset(const Case& c, std::shared_ptr<const RunResult> result, const QString& path) {
  undo_.clear();
  case_ = c;
  ++case_revision_;
  result_ = std::move(result);
  result_case_revision_ = result_ ? case_revision_ : -1;
  result_unsaved_ = false;
  undo_.setClean();
  path_ = path;
  emit pathChanged(path_);
  emit caseChanged();
  emit resultChanged();
  emitModified();
}

void Document::setResult(std::shared_ptr<const RunResult> r) {
  result_ = std::move(r);
  result_case_revision_ = case_revision_;
  result_unsaved_ = true;
  emit resultChanged();
  emitModified();
}

bool Document::resultIsCurrent() const {
  return result_ && result_case_revision_ == case_revision_;
}

void Document::setSaved(const QString& path) {
  path_ = path;
  result_unsaved_ = false;
  undo_.setClean();
  emit pathChanged(path_);
  emitModified();
}

QString Document::displayName() const {
  if (!path_.isEmpty()) return QFileInfo(path_).fileName();
  if (!case_.name.empty()) return QString::fromStdString(case_.name);
  return tr("Untitled");
}

void Document::emitModified() {
  const bool m = isModified();
  if (m != last_modified_) {
    last_modified_ = m;
    emit modifiedChanged(m);
  }
}

}  // namespace shellsph::desktop
