// The main window's docks and sessions (File > Save Session / Open Session), apart from the
// menus and loading in MainWindow.cpp.
#include "MainWindow.h"

#include "ComparisonDock.h"
#include "ComparisonView.h"
#include "CutPlaneDock.h"
#include "CutPlaneWidget.h"
#include "Document.h"
#include "InfoDock.h"
#include "LevoyDock.h"
#include "RenderSettingsDock.h"
#include "SceneSetup.h"
#include "SessionEdit.h"
#include "TransferFunctionDock.h"
#include "VtkViewport.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include <vtkRenderer.h>

namespace voxlab {

void MainWindow::buildDocks() {
  undo_ = new QUndoStack(this);
  tfDock_ = new TransferFunctionDock(document_, undo_, this);
  levoyDock_ = new LevoyDock(document_, undo_, this);
  planeDock_ = new CutPlaneDock(document_, undo_, this);
  settingsDock_ = new RenderSettingsDock(document_, this);
  planeWidget_ = new CutPlaneWidget(view_, document_, undo_, this);
  comparisonDock_ = new ComparisonDock(view_, document_, this);
  planeWidget_->setShown(QSettings().value("view/planeWidget", true).toBool());
  // Editors on the right beside the volume info, settings and plane on the left; tabs keep the
  // window within a 1280 x 800 screen.
  tabifyDockWidget(info_, tfDock_);
  tabifyDockWidget(tfDock_, levoyDock_);
  addDockWidget(Qt::LeftDockWidgetArea, settingsDock_);
  tabifyDockWidget(settingsDock_, planeDock_);
  tabifyDockWidget(planeDock_, comparisonDock_); // hidden until asked for (Ctrl+8): it renders offscreen
  comparisonDock_->hide();
  tfDock_->raise();
  settingsDock_->raise();
  connect(tfDock_, &TransferFunctionDock::interacting, view_, &ComparisonView::setInteracting);
  connect(levoyDock_, &LevoyDock::interacting, view_, &ComparisonView::setInteracting);
  connect(planeDock_, &CutPlaneDock::interacting, view_, &ComparisonView::setInteracting);
}

Session MainWindow::currentSession() const {
  Session s = document_->session();
  s.camera = captureCamera(view_->scene().camera());
  s.sideBySide = view_->layout() == ViewLayout::SideBySide;
  return s;
}

bool MainWindow::saveSessionTo(const QString& path, QString& error) {
  if (!document_->hasVolume()) {
    error = tr("there is no volume open to save a session of");
    return false;
  }
  if (!saveSession(path, currentSession(), error)) return false;
  statusBar()->showMessage(tr("Saved session %1").arg(path), 8000);
  return true;
}

bool MainWindow::openSession(const QString& path, QString& error) {
  Session s;
  if (!loadSession(path, s, error)) return false; // nothing changed
  if (document_->hasVolume() && document_->volume().source == s.source) {
    applySession(s);
    emit loadFinished(true, QString());
    return true;
  }
  pendingSession_ = s;
  openSource(QString::fromStdString(s.source), QString::fromStdString(s.modality));
  return true;
}

void MainWindow::applySession(const Session& session) {
  Session s = session;
  s.source = document_->volume().source;
  document_->setSession(s);
  undo_->clear();
  view_->setLayout(s.sideBySide ? ViewLayout::SideBySide : ViewLayout::Single);
  for (QAction* a : findChildren<QAction*>()) {
    if (a->objectName() == (s.sideBySide ? "actionSideBySide" : "actionSingle")) a->setChecked(true);
  }
  if (s.camera.valid) {
    applyCamera(s.camera, view_->scene().camera());
    view_->scene().renderer(Side::Left)->ResetCameraClippingRange();
  }
  view_->render();
}

void MainWindow::chooseSessionToOpen() {
  QSettings settings;
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Session"),
                                                    settings.value("lastSessionDir", QDir::homePath()).toString(),
                                                    tr("VoxLab sessions (*.json)"));
  if (path.isEmpty()) return;
  settings.setValue("lastSessionDir", QFileInfo(path).absolutePath());
  QString error;
  if (!openSession(path, error)) showError(tr("Cannot open session"), error + tr("\n\nNothing was changed."));
}

void MainWindow::chooseSessionToSave() {
  QSettings settings;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save Session"), settings.value("lastSessionDir", QDir::homePath()).toString() + "/session.json",
      tr("VoxLab sessions (*.json)"));
  if (path.isEmpty()) return;
  settings.setValue("lastSessionDir", QFileInfo(path).absolutePath());
  QString error;
  if (!saveSessionTo(path, error)) showError(tr("Cannot save session"), error);
}

} // namespace voxlab
