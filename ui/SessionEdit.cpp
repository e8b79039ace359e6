#include "SessionEdit.h"

#include "Document.h"
#include "TransferPreset.h"

#include <QCoreApplication>
#include <QUndoStack>

namespace voxlab {
namespace {
void copyPart(SessionPart part, const Session& from, Session& to) {
  switch (part) {
  case SessionPart::Transfer: to.transfer = from.transfer; break;
  case SessionPart::Looks:
    for (std::size_t i = 0; i < 2; ++i) {
      to.sides[i].front = from.sides[i].front;
      to.sides[i].back = from.sides[i].back;
      to.sides[i].frontTransfer = from.sides[i].frontTransfer;
      to.sides[i].backTransfer = from.sides[i].backTransfer;
    }
    break;
  case SessionPart::Plane: to.plane = from.plane; to.slab = from.slab; break;
  case SessionPart::Crop: to.crop = from.crop; break;
  case SessionPart::Whole: to = from; break;
  }
}
} // namespace

SessionEdit::SessionEdit(Document* document, SessionPart part, const Session& before, const Session& after,
                         const QString& text, int mergeKey)
    : QUndoCommand(text), document_(document), part_(part), before_(before), after_(after), mergeKey_(mergeKey) {}

void SessionEdit::apply(const Session& from) {
  Session s = document_->session();
  copyPart(part_, from, s);
  document_->setSession(s);
}

void SessionEdit::undo() { apply(before_); }
void SessionEdit::redo() { apply(after_); }

bool SessionEdit::mergeWith(const QUndoCommand* other) {
  const auto* o = static_cast<const SessionEdit*>(other);
  if (o->mergeKey_ != mergeKey_ || o->part_ != part_) return false;
  after_ = o->after_;
  return true;
}

void pushSessionEdit(QUndoStack* stack, Document* document, SessionPart part, const QString& text,
                     const std::function<void(Session&)>& change, int mergeKey) {
  const Session before = document->session();
  Session after = before;
  change(after);
  stack->push(new SessionEdit(document, part, before, after, text, mergeKey)); // push runs redo()
}

bool applyPresetWithUndo(QUndoStack* stack, Document* document, const std::string& presetId) {
  std::optional<TransferPreset> preset = lookupPreset(presetId);
  if (!preset) return false;
  // Applying a preset sets the whole technique: one without a technique of its own (CT skin and
  // bone) means the default one, not whatever the last preset left (CT MIP's MIP).
  if (!preset->mode) {
    const SideSettings defaults;
    preset->mode = defaults.mode;
    preset->stepVoxels = defaults.stepVoxels;
    preset->interactive = defaults.interactive;
  }
  const Session before = document->session();
  if (!document->applyPreset(*preset)) return false;
  stack->push(new SessionEdit(document, SessionPart::Whole, before, document->session(),
                              QCoreApplication::translate("voxlab", "Apply preset"), -1));
  return true;
}

int nextMergeKey() {
  static int key = 0;
  return ++key;
}

} // namespace voxlab
