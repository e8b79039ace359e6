#pragma once
// Small pickers the docks and the view share: render modes, which view, which side of the plane.
#include <QComboBox>
#include <QCoreApplication>

#include "core/RenderParams.h"

namespace voxlab {

inline void fillModeCombo(QComboBox* combo) {
  for (core::RenderMode m : {core::RenderMode::Composite, core::RenderMode::Mip, core::RenderMode::MinIp,
                             core::RenderMode::Isosurface, core::RenderMode::Levoy, core::RenderMode::Slicer}) {
    combo->addItem(QString::fromLatin1(core::modeName(m)), static_cast<int>(m));
  }
}

// Items carry 0 and 1: left/right, or front/back of the cutting plane.
inline QComboBox* makePairCombo(QWidget* parent, const char* objectName, const QString& first, const QString& second) {
  auto* combo = new QComboBox(parent);
  combo->setObjectName(objectName);
  combo->addItem(first, 0);
  combo->addItem(second, 1);
  return combo;
}

inline QComboBox* makeViewSideCombo(QWidget* parent, const char* objectName) {
  return makePairCombo(parent, objectName, QCoreApplication::translate("voxlab", "Left view"),
                       QCoreApplication::translate("voxlab", "Right view"));
}

inline QComboBox* makePlaneSideCombo(QWidget* parent, const char* objectName) {
  return makePairCombo(parent, objectName, QCoreApplication::translate("voxlab", "Front of the plane"),
                       QCoreApplication::translate("voxlab", "Back of the plane"));
}

} // namespace voxlab
