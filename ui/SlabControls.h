#pragma once
// The slab around the cutting plane (issue 11, item 3): a "Slab" check box and its thickness in
// millimetres, in the cutting-plane dock. Edits are undoable with the plane; the thickness the
// user last chose persists (QSettings "slab/thickness") and fits each volume loaded, within
// [kMinSlabThickness, the volume's extent]. Whether the slab is on is not persisted: a slab left
// on would hide most of the next volume without a word.
#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QUndoStack;

namespace voxlab {

class Document;

class SlabControls : public QWidget {
  Q_OBJECT
public:
  SlabControls(Document* document, QUndoStack* undo, QWidget* parent = nullptr);

private:
  void refresh();
  void fitToVolume();

  Document* document_;
  QUndoStack* undo_;
  QCheckBox* enabled_;
  QDoubleSpinBox* thickness_;
};

} // namespace voxlab
