#pragma once
// Dock with each side's render settings: mode, shading and its coefficients, interpolation,
// sample step, interactive coarsening, thread count. With "link" on, an edit applies to both
// sides. Render settings are not undoable (only transfer-function and plane edits are).
#include <QDockWidget>

#include <functional>

#include "SideSettings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace voxlab {

class Document;

class RenderSettingsDock : public QDockWidget {
  Q_OBJECT
public:
  explicit RenderSettingsDock(Document* document, QWidget* parent = nullptr);

private:
  void edit(const std::function<void(SideSettings&)>& change);
  void refresh();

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
};

} // namespace voxlab
