#pragma once
// Dock with the 1D transfer-function editor: front or back function, histogram scale, numeric
// entry for the selected point, presets, and JSON files. Edits are undoable.
#include <QDockWidget>

#include "SideSettings.h"
#include "TransferFunction.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QPushButton;
class QUndoStack;

namespace voxlab {

class Document;
class TransferFunctionEditor;

class TransferFunctionDock : public QDockWidget {
  Q_OBJECT
public:
  TransferFunctionDock(Document* document, QUndoStack* undo, QWidget* parent = nullptr);
  TransferFunctionEditor* editor() const { return editor_; }
  TransferChoice which() const;
  void setWhich(TransferChoice which);

  // Without dialogs, for the menu actions and tests; false with a reason in `error`.
  bool saveFunction(const QString& path, QString& error) const;
  bool loadFunction(const QString& path, QString& error);

signals:
  void interacting(bool on); // a point is being dragged

private:
  void refresh();
  void refreshPresets();
  void refreshNumbers();
  void commit(const TransferFunction& tf, int mergeKey, const QString& text);
  void numbersEdited();
  void pickColor();

  Document* document_;
  QUndoStack* undo_;
  TransferFunctionEditor* editor_;
  QComboBox* which_;
  QCheckBox* log_;
  QDoubleSpinBox* position_;
  QDoubleSpinBox* opacity_;
  QPushButton* color_;
  QComboBox* presets_;
  int dragKey_ = -1;
};

} // namespace voxlab
