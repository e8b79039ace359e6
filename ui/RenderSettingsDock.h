#pragma once
// Dock with each side's render settings: mode, shading and its coefficients, interpolation,
// sample step, interactive coarsening, thread count, and the parameters of the mode the side
// renders (issue 11, item 7): the iso value and colour in front of and behind the cutting
// plane, shown for iso, and which Levoy triangle to edit, shown for Levoy. With "link" on, an
// edit applies to both sides. Render settings are not undoable; the iso look is (as the Levoy
// triangle and the plane are). The dock edits the document's session and holds no copy of it.
#include <QDockWidget>

#include <functional>

#include "SideSettings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QPushButton;
class QSpinBox;
class QUndoStack;

namespace voxlab {

class Document;

class RenderSettingsDock : public QDockWidget {
  Q_OBJECT
public:
  RenderSettingsDock(Document* document, QUndoStack* undo, QWidget* parent = nullptr);

signals:
  // "Edit the triangle…": the Levoy dock should show this view side's (0 left, 1 right)
  // triangle in front of (0) or behind (1) the plane.
  void levoyTriangleRequested(int side, int planeSide);

private:
  void buildModeParameters(QWidget* body, QFormLayout* form);
  void edit(const std::function<void(SideSettings&)>& change);
  void editLook(const std::function<void(SideLook&)>& change, const QString& text);
  void refresh();
  void refreshModeParameters();

  Document* document_;
  QComboBox* side_;
  QCheckBox* linked_;
  QComboBox* mode_;
  QCheckBox* shade_;
  QDoubleSpinBox* ambient_;
  QDoubleSpinBox* diffuse_;
  QDoubleSpinBox* specular_;
  QDoubleSpinBox* power_;
  QComboBox* interpolation_;
  QDoubleSpinBox* step_;
  QCheckBox* interactive_;
  QSpinBox* imageFactor_;
  QDoubleSpinBox* stepFactor_;
  QSpinBox* threads_;
  // The mode's parameters.
  QUndoStack* undo_;
  QGroupBox* isoGroup_;
  QComboBox* isoPlaneSide_;
  QCheckBox* autoIso_;
  QDoubleSpinBox* iso_;
  QCheckBox* autoIsoColor_;
  QPushButton* isoColor_;
  QGroupBox* levoyGroup_;
  QComboBox* levoyPlaneSide_;
  QPushButton* levoyEdit_;
};

} // namespace voxlab
