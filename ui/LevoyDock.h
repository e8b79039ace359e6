#pragma once
// Dock with the 2D transfer function of the Levoy mode: the triangle over the value x
// gradient-magnitude histogram, its colour and opacity, for each side of the view and of the
// cutting plane. Edits are undoable.
#include <QDockWidget>

#include <functional>

#include "SideSettings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QPushButton;
class QUndoStack;

namespace voxlab {

class Document;
class LevoyTriangleEditor;

class LevoyDock : public QDockWidget {
  Q_OBJECT
public:
  LevoyDock(Document* document, QUndoStack* undo, QWidget* parent = nullptr);
  LevoyTriangleEditor* editor() const { return editor_; }
  // Shows and raises the dock on one triangle: view side 0 left / 1 right, plane side 0 front / 1 back.
  void showTriangle(int side, int planeSide);

signals:
  void interacting(bool on);

private:
  const SideLook& look() const;
  void edit(const std::function<void(SideLook&)>& change, int mergeKey, const QString& text);
  void refresh();
  void refreshHistogram();

  Document* document_;
  QUndoStack* undo_;
  QComboBox* side_;
  QComboBox* planeSide_;
  LevoyTriangleEditor* editor_;
  QDoubleSpinBox* base_;
  QDoubleSpinBox* radius_;
  QDoubleSpinBox* opacity_;
  QPushButton* color_;
  QCheckBox* autoColor_;
  QPushButton* useMode_;
  int dragKey_ = -1;
};

} // namespace voxlab
