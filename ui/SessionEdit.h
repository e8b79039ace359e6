#pragma once
// Undoable edits of the document's session. A command remembers the part of the session it
// changed (transfer functions, per-side looks, the plane or the crop box) before and after, so undoing a
// transfer-function edit never reverts an unrelated render setting made since. Consecutive
// edits of one drag merge into one step.
#include <QUndoCommand>

#include <functional>

#include "Session.h"

class QUndoStack;

namespace voxlab {

class Document;

enum class SessionPart { Transfer = 1, Looks = 2, Plane = 3, Whole = 4, Crop = 5 }; // Whole: presets, sessions

class SessionEdit : public QUndoCommand {
public:
  SessionEdit(Document* document, SessionPart part, const Session& before, const Session& after,
              const QString& text, int mergeKey);
  void undo() override;
  void redo() override;
  int id() const override { return mergeKey_ < 0 ? -1 : static_cast<int>(part_); }
  bool mergeWith(const QUndoCommand* other) override;

private:
  void apply(const Session& from);
  Document* document_;
  SessionPart part_;
  Session before_, after_;
  int mergeKey_;
};

// Applies `change` to a copy of the document's session and pushes it as one undo step. Edits
// with the same non-negative `mergeKey` in a row (one mouse drag) become one step.
void pushSessionEdit(QUndoStack* stack, Document* document, SessionPart part, const QString& text,
                     const std::function<void(Session&)>& change, int mergeKey = -1);

// Applies a built-in or user preset as one undo step; false for an unknown id.
bool applyPresetWithUndo(QUndoStack* stack, Document* document, const std::string& presetId);

// A fresh key for the next drag.
int nextMergeKey();

} // namespace voxlab
