#pragma once
// Small pickers the docks and the view share: render modes, which view, which side of the plane.
#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QFrame>
#include <QScrollArea>

#include "core/RenderParams.h"

namespace voxlab {

// A dock's title: `tab` is short enough for a tab beside two others at the dock's narrowest,
// `full` names it in the View > Docks menu, its tooltip and its tab's tooltip (MainWindow).
inline void setDockTitles(QDockWidget* dock, const QString& tab, const QString& full) {
  dock->setWindowTitle(tab);
  dock->toggleViewAction()->setText(full);
  dock->setToolTip(full);
  dock->setProperty("fullTitle", full);
}

// The dock's contents inside a frameless scroll area: a dock can always be narrower and shorter
// than its contents (they scroll), so no dock forces the window wider than the screen or grows
// it when shown, and at the dock's own size the contents stretch to fill it.
inline void setScrollingWidget(QDockWidget* dock, QWidget* body) {
  auto* scroll = new QScrollArea(dock);
  scroll->setObjectName(dock->objectName() + "Scroll");
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(body);
  dock->setWidget(scroll);
}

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
