#pragma once
// Dock for the cutting plane: on/off, normal and offset (undoable), and per side of the view
// and of the plane the mode and which transfer function applies (the iso value and colour are
// the mode's parameters, in the render-settings dock).
// The same plane is drawn and dragged in the 3D views by CutPlaneWidget.
#include <QDockWidget>

#include <functional>

#include "SideSettings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QUndoStack;

namespace voxlab {

class Document;

class CutPlaneDock : public QDockWidget {
  Q_OBJECT
public:
  CutPlaneDock(Document* document, QUndoStack* undo, QWidget* parent = nullptr);

signals:
  void interacting(bool on);

private:
  void editPlane(const std::function<void(CutPlaneSettings&)>& change, int mergeKey, const QString& text);
  void editLook(const std::function<void(SideSettings&, SideLook&)>& change, const QString& text);
  double offsetLimit() const;
  void refresh();

  Document* document_;
  QUndoStack* undo_;
  QCheckBox* enabled_;
  QDoubleSpinBox* normal_[3];
  QDoubleSpinBox* offset_;
  QSlider* offsetSlider_;
  QComboBox* side_;
  QComboBox* planeSide_;
  QComboBox* mode_;
  QComboBox* transfer_;
  QLabel* sideHint_; // why the per-side controls are off for a mapper without the plane
  int dragKey_ = -1;
};

} // namespace voxlab
