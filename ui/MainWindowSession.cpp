// The main window's docks and sessions (File > Save Session / Open Session), apart from the
// menus and loading in MainWindow.cpp.
#include "MainWindow.h"

#include "ComparisonDock.h"
#include "ComparisonView.h"
#include "CutPlaneDock.h"
#include "CropBoxWidget.h"
#include "CutPlaneWidget.h"
#include "Document.h"
#include "InfoDock.h"
#include "LevoyDock.h"
#include "LastFolder.h"
#include "RenderSettingsDock.h"
#include "SceneSetup.h"
#include "SessionEdit.h"
#include "TransferFunctionDock.h"
#include "VtkViewport.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QScrollArea>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QTimer>
#include <QUndoStack>

#include <vtkRenderer.h>

#include <algorithm>

namespace voxlab {

void MainWindow::buildDocks() {
  undo_ = new QUndoStack(this);
  tfDock_ = new TransferFunctionDock(document_, undo_, this);
  levoyDock_ = new LevoyDock(document_, undo_, this);
  planeDock_ = new CutPlaneDock(document_, undo_, this);
  settingsDock_ = new RenderSettingsDock(document_, undo_, this);
  planeWidget_ = new CutPlaneWidget(view_, document_, undo_, this);
  cropWidget_ = new CropBoxWidget(view_, document_, undo_, this);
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
  // Tabs show the docks' short titles; their tooltips the full names (Qt sets them to the tab text).
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    for (auto signal : {&QDockWidget::visibilityChanged, &QDockWidget::topLevelChanged}) {
      connect(d, signal, this, [this] { QTimer::singleShot(0, this, &MainWindow::updateDockTabToolTips); });
    }
    connect(d, &QDockWidget::dockLocationChanged, this,
            [this] { QTimer::singleShot(0, this, &MainWindow::updateDockTabToolTips); });
  }
  connect(tfDock_, &TransferFunctionDock::interacting, view_, &ComparisonView::setInteracting);
  connect(levoyDock_, &LevoyDock::interacting, view_, &ComparisonView::setInteracting);
  connect(planeDock_, &CutPlaneDock::interacting, view_, &ComparisonView::setInteracting);
  connect(settingsDock_, &RenderSettingsDock::levoyTriangleRequested, levoyDock_, &LevoyDock::showTriangle);
}

void MainWindow::fitDockAreas() {
  const int scrollBar = style()->pixelMetric(QStyle::PM_ScrollBarExtent);
  auto contentsWidth = [](QDockWidget* d) {
    auto* scroll = qobject_cast<QScrollArea*>(d->widget());
    return (scroll && scroll->widget() ? scroll->widget() : d->widget())->minimumSizeHint().width();
  };
  int width[2] = {0, 0}; // left, right
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    const Qt::DockWidgetArea area = dockWidgetArea(d);
    if (area == Qt::LeftDockWidgetArea || area == Qt::RightDockWidgetArea) {
      int& w = width[area == Qt::LeftDockWidgetArea ? 0 : 1];
      w = std::max(w, contentsWidth(d) + scrollBar);
    }
  }
  resizeDocks({settingsDock_, tfDock_}, {width[0], width[1]}, Qt::Horizontal);
}

void MainWindow::updateDockTabToolTips() {
  for (QTabBar* bar : findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
    for (int i = 0; i < bar->count(); ++i) {
      for (QDockWidget* d : findChildren<QDockWidget*>()) {
        if (d->windowTitle() == bar->tabText(i)) bar->setTabToolTip(i, d->property("fullTitle").toString());
      }
    }
  }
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
  // A session's crop box applies only where it fits this volume (an older session has none).
  if (document_->fitCrop(s)) statusBar()->showMessage(tr("The session's crop box does not fit this volume: reset"), 8000);
  document_->setSession(s, true); // as saved: no first-sight default replaces its functions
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
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Session"), lastFolder(), tr("VoxLab sessions (*.json)"));
  if (path.isEmpty()) return;
  rememberFolder(path);
  QString error;
  if (!openSession(path, error)) showError(tr("Cannot open session"), error + tr("\n\nNothing was changed."));
}

void MainWindow::chooseSessionToSave() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save Session"), inLastFolder("session.json"),
                                                    tr("VoxLab sessions (*.json)"));
  if (path.isEmpty()) return;
  rememberFolder(path);
  QString error;
  if (!saveSessionTo(path, error)) showError(tr("Cannot save session"), error);
}

} // namespace voxlab
