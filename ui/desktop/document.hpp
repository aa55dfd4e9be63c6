#pragma once
// The open project: a case, its undo stack, the file it came from and the result of the last
// run (if any). Every change of the case goes through the undo stack (edit_commands.hpp).
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <memory>

#include "core/model/case.hpp"
#include "core/simulation/result.hpp"

namespace shellsph::desktop {

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  const Case& currentCase() const { return case_; }
  QUndoStack* undoStack() { return &undo_; }

  // Pushes an undoable edit that replaces the case by `after`. Edits with the same merge_key
  // pushed in quick succession (a typing burst, a spin-box drag) merge into one undo step.
  void edit(const QString& command_name, const Case& after, const QString& merge_key = {});
  // Sets one property (by its JSON path, see case_properties.hpp) as an undoable edit named
  // "Edit <label>"; mergeable edits of the same property merge. False when the path is unknown
  // or the value is unchanged (no undo step).
  bool editProperty(const QString& path, const QVariant& value, bool mergeable);
  // Replaces everything (new or opened project): clears the undo stack, marks clean.
  void reset(const Case& c, std::shared_ptr<const RunResult> result, const QString& path);

  // Result of the last run (nullptr when none). Setting it marks the project modified.
  std::shared_ptr<const RunResult> result() const { return result_; }
  void setResult(std::shared_ptr<const RunResult> r);
  // True when the result was computed from exactly the current case.
  bool resultIsCurrent() const;

  const QString& path() const { return path_; }
  void setSaved(const QString& path);  // after a successful save
  bool isModified() const { return !undo_.isClean() || result_unsaved_; }
  QString displayName() const;

  // Used by the undo commands only.
  void applyCase(const Case& c);

 signals:
  void caseChanged();
  void resultChanged();
  void modifiedChanged(bool modified);
  void pathChanged(const QString& path);

 private:
  void emitModified();
  Case case_;
  QUndoStack undo_;
  QString path_;
  std::shared_ptr<const RunResult> result_;
  int result_case_revision_ = -1;
  int case_revision_ = 0;
  bool result_unsaved_ = false;
  bool last_modified_ = false;
};

}  // namespace shellsph::desktop
