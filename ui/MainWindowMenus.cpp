// The main window's menus, the sample and recent-file lists and the shortcut overview.
#include "MainWindow.h"

#include "ComparisonDock.h"
#include "ComparisonView.h"
#include "ConvergeActions.h"
#include "CropBoxWidget.h"
#include "CutPlaneDock.h"
#include "CutPlaneWidget.h"
#include "Document.h"
#include "InfoDock.h"
#include "LevoyDock.h"
#include "RenderSettingsDock.h"
#include "SessionEdit.h"
#include "SampleVolumes.h"
#include "TransferFunctionDock.h"
#include "TransferPreset.h"
#include "ViewLayoutArea.h"
#include "ViewOverlays.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QUndoStack>

namespace voxlab {
namespace {
constexpr double kOrbitStepDeg = 15.0;
constexpr double kZoomStep = 1.2;
constexpr double kPanStep = 0.05;
} // namespace

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::chooseFile);
  file->addAction(tr("Open &DICOM Folder…"), QKeySequence(tr("Ctrl+Shift+O")), this,
                  &MainWindow::chooseDicomFolder);
  fillSampleMenu(file->addMenu(tr("Open &Sample")));
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  updateRecentMenu();
  file->addSeparator();
  file->addAction(tr("Open Sess&ion…"), QKeySequence(tr("Ctrl+Alt+O")), this, &MainWindow::chooseSessionToOpen);
  file->addAction(tr("Sa&ve Session…"), QKeySequence::Save, this, &MainWindow::chooseSessionToSave);
  file->addSeparator();
  file->addAction(tr("Save &Screenshot…"), QKeySequence(tr("Ctrl+Shift+S")), this,
                  &MainWindow::saveScreenshot);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence(tr("Ctrl+Z")));
  undo->setObjectName("actionUndo");
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  redo->setObjectName("actionRedo");
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  viewMenu->addAction(tr("&Reset Camera"), QKeySequence(tr("R")), view_, &ComparisonView::resetCamera);
  // The six standard directions (RAS: +x right, +y anterior, +z superior), Ctrl+Alt+1 .. 6.
  QMenu* standard = viewMenu->addMenu(tr("Standard &Views"));
  struct Direction {
    const char* name;
    const char* key;
    ViewOrientation orientation;
  };
  static const Direction kDirections[] = {{QT_TR_NOOP("&Anterior"), "Ctrl+Alt+1", ViewOrientation::Anterior},
                                          {QT_TR_NOOP("&Posterior"), "Ctrl+Alt+2", ViewOrientation::Posterior},
                                          {QT_TR_NOOP("&Left"), "Ctrl+Alt+3", ViewOrientation::Left},
                                          {QT_TR_NOOP("&Right"), "Ctrl+Alt+4", ViewOrientation::Right},
                                          {QT_TR_NOOP("&Superior"), "Ctrl+Alt+5", ViewOrientation::Superior},
                                          {QT_TR_NOOP("&Inferior"), "Ctrl+Alt+6", ViewOrientation::Inferior}};
  for (const Direction& d : kDirections) {
    QAction* a = standard->addAction(tr(d.name), QKeySequence(QString::fromLatin1(d.key)), this, [this, o = d.orientation] {
      view_->scene().resetCamera(o);
      view_->render();
      emit view_->cameraMoved();
    });
    a->setObjectName(QStringLiteral("actionView") + QString(tr(d.name)).remove('&'));
  }
  auto* layouts = new QActionGroup(this);
  QAction* side = viewMenu->addAction(tr("&Side by Side"), QKeySequence(tr("Ctrl+2")), this,
                                      [this] { view_->setLayout(ViewLayout::SideBySide); });
  QAction* single = viewMenu->addAction(tr("Si&ngle View"), QKeySequence(tr("Ctrl+1")), this,
                                        [this] { view_->setLayout(ViewLayout::Single); });
  for (QAction* a : {side, single}) {
    a->setCheckable(true);
    layouts->addAction(a);
  }
  side->setObjectName("actionSideBySide");
  single->setObjectName("actionSingle");
  (view_->layout() == ViewLayout::SideBySide ? side : single)->setChecked(true);
  layoutArea_->addLayoutMenu(viewMenu);
  viewMenu->addSeparator();
  struct Move { const char* text; const char* key; double az, el; };
  for (const Move& m : {Move{"Rotate Left", "Left", -kOrbitStepDeg, 0}, Move{"Rotate Right", "Right", kOrbitStepDeg, 0},
                        Move{"Rotate Up", "Up", 0, kOrbitStepDeg}, Move{"Rotate Down", "Down", 0, -kOrbitStepDeg}}) {
    viewMenu->addAction(tr(m.text), QKeySequence(tr(m.key)), this,
                        [this, m] { view_->orbit(m.az, m.el); });
  }
  viewMenu->addAction(tr("Zoom &In"), QKeySequence(tr("+")), this, [this] { view_->zoom(kZoomStep); });
  viewMenu->addAction(tr("Zoom &Out"), QKeySequence(tr("-")), this, [this] { view_->zoom(1.0 / kZoomStep); });
  struct Pan { const char* text; const char* key; double dx, dy; };
  for (const Pan& p : {Pan{"Pan Left", "Shift+Left", kPanStep, 0}, Pan{"Pan Right", "Shift+Right", -kPanStep, 0},
                       Pan{"Pan Up", "Shift+Up", 0, -kPanStep}, Pan{"Pan Down", "Shift+Down", 0, kPanStep}}) {
    viewMenu->addAction(tr(p.text), QKeySequence(tr(p.key)), this,
                        [this, p] { view_->pan(p.dx, p.dy); });
  }
  viewMenu->addSeparator();
  QAction* planeWidget = viewMenu->addAction(tr("Cutting &Plane Widget"), QKeySequence(tr("P")), this, [this](bool on) {
    planeWidget_->setShown(on);
    if (options_.screenshot.isEmpty()) QSettings().setValue("view/planeWidget", on);
  });
  planeWidget->setCheckable(true);
  planeWidget->setChecked(planeWidget_->shown());
  planeWidget->setObjectName("actionPlaneWidget");
  // The crop box: both sides render only what is inside it (its handles move its faces).
  QAction* crop = viewMenu->addAction(tr("&Crop Box"), QKeySequence(tr("B")), this,
                                      [this](bool on) { cropWidget_->setCropping(on); });
  crop->setCheckable(true);
  crop->setObjectName("actionCropBox");
  connect(cropWidget_, &CropBoxWidget::croppingChanged, crop, &QAction::setChecked);
  QAction* resetCrop = viewMenu->addAction(tr("R&eset Crop"), QKeySequence(tr("Shift+B")), cropWidget_, &CropBoxWidget::reset);
  resetCrop->setObjectName("actionResetCrop");
  QMenu* docks = viewMenu->addMenu(tr("&Docks"));
  int dockKey = 3;
  for (QDockWidget* d : std::initializer_list<QDockWidget*>{info_, tfDock_, levoyDock_, planeDock_, settingsDock_, comparisonDock_}) {
    QAction* toggle = d->toggleViewAction();
    toggle->setShortcut(QKeySequence(QString("Ctrl+%1").arg(dockKey++)));
    // A dock brought back comes to the front of its tab group, not behind the current tab.
    connect(toggle, &QAction::triggered, d, [d](bool on) {
      if (on) d->raise();
    });
    docks->addAction(toggle);
  }
  connect(view_, &ComparisonView::mapperChanged, this, [this] { saveSettings(); });
  QAction* shading = viewMenu->addAction(tr("&Shading"), QKeySequence(tr("S")), this, [this](bool on) {
    Session s = document_->session();
    for (SideSettings& one : s.sides) one.shading.enabled = on;
    document_->setSession(s);
  });
  shading->setCheckable(true);
  shading->setObjectName("actionShading");
  addConvergeActions(viewMenu, view_, this);
  connect(document_, &Document::propertyChanged, shading, [this, shading] {
    shading->setChecked(document_->session().sides[0].shading.enabled);
  });
  // The orientation marker and colour legend of the 3D views (O, C) and the standard-views tool bar.
  overlays_ = new ViewOverlays(document_, view_, options_.screenshot.isEmpty(), this);
  overlays_->addActions(viewMenu, this);

  presetMenu_ = menuBar()->addMenu(tr("&Presets"));
  presetGroup_ = new QActionGroup(this);
  int n = 1;
  for (const auto& p : builtinPresets()) {
    QAction* a = presetMenu_->addAction(QString::fromStdString(p.name));
    a->setData(QString::fromStdString(p.id));
    a->setToolTip(QString::fromStdString(p.description));
    a->setCheckable(true);
    a->setShortcut(QKeySequence(QString("Alt+%1").arg(n++)));
    presetGroup_->addAction(a);
    connect(a, &QAction::triggered, this, [this, id = p.id] { applyPresetWithUndo(undo_, document_, id); });
  }
  // User presets (saved from the transfer-function dock) after the built-ins, read anew each time.
  connect(presetMenu_, &QMenu::aboutToShow, this, [this] {
    for (QAction* a : presetMenu_->actions()) {
      if (a->property("userPreset").toBool()) delete a;
    }
    const std::vector<TransferPreset> user = userPresets();
    if (!user.empty()) presetMenu_->addSeparator()->setProperty("userPreset", true);
    for (const auto& p : user) {
      QAction* a = presetMenu_->addAction(QString::fromStdString(p.name));
      a->setProperty("userPreset", true);
      a->setData(QString::fromStdString(p.id));
      a->setCheckable(true);
      a->setChecked(p.id == document_->presetId());
      presetGroup_->addAction(a);
      connect(a, &QAction::triggered, this, [this, id = p.id] { applyPresetWithUndo(undo_, document_, id); });
    }
  });

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard and Mouse"), QKeySequence::HelpContents, this, &MainWindow::showShortcuts);
  help->addAction(tr("&About VoxLab"), this, [this] {
    QMessageBox::about(this, tr("About VoxLab"),
                       tr("<b>VoxLab</b> %1<br>Compare volume ray casters on the same data, camera "
                          "and transfer function.<br>Qt %2, VTK 9.1.")
                           .arg(QApplication::applicationVersion(), qVersion()));
  });
}

void MainWindow::fillSampleMenu(QMenu* menu) {
  bool generatedSeparator = false;
  for (const SampleVolume& s : sampleVolumes()) {
    if (s.generated && !generatedSeparator) {
      menu->addSeparator();
      generatedSeparator = true;
    }
    QString text = QString::fromStdString(s.label);
    if (!s.available) {
      text += tr(" (install %1)").arg(QString::fromStdString(s.package));
    }
    QAction* a = menu->addAction(text);
    a->setEnabled(s.available);
    connect(a, &QAction::triggered, this, [this, s] {
      openSource(QString::fromStdString(s.source), QString::fromStdString(s.modality));
    });
  }
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  for (const QString& r : recent_) {
    recentMenu_->addAction(r, this, [this, r] { openSource(r); });
  }
  if (!recent_.isEmpty()) {
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("Clear List"), this, [this] {
      recent_.clear();
      updateRecentMenu();
      saveSettings();
    });
  }
  recentMenu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::showShortcuts() {
  QMessageBox::information(
      this, tr("Keyboard and Mouse"),
      tr("<table>"
         "<tr><td>Left drag</td><td>rotate</td></tr>"
         "<tr><td>Shift + left drag, middle drag</td><td>pan</td></tr>"
         "<tr><td>Right drag, wheel</td><td>zoom</td></tr>"
         "<tr><td>Ctrl + left drag</td><td>spin about the view axis</td></tr>"
         "<tr><td>R</td><td>reset camera</td></tr>"
         "<tr><td>Arrows / Shift + arrows</td><td>rotate / pan in steps</td></tr>"
         "<tr><td>+ / -</td><td>zoom in / out</td></tr>"
         "<tr><td>Ctrl+1 / Ctrl+2</td><td>single view / side by side</td></tr>"
         "<tr><td>Ctrl+L</td><td>next layout: 3D side by side, 3D + three slices</td></tr>"
         "<tr><td>Slice view: left click or drag</td><td>move the crosshair</td></tr>"
         "<tr><td>Slice view: wheel, Page Up / Page Down</td><td>next / previous slice</td></tr>"
         "<tr><td>Slice view: right drag</td><td>window (horizontal) and level (vertical)</td></tr>"
         "<tr><td>Alt+1 … Alt+6</td><td>presets (transfer function and technique)</td></tr>"
         "<tr><td>Ctrl+Alt+1 … Ctrl+Alt+6</td><td>standard views: anterior, posterior, left, right, superior, inferior</td></tr>"
         "<tr><td>Ctrl+O, Ctrl+Shift+O</td><td>open file, open DICOM folder</td></tr>"
         "<tr><td>Ctrl+Shift+S</td><td>save screenshot</td></tr>"
         "<tr><td>Ctrl+S, Ctrl+Alt+O</td><td>save session, open session</td></tr>"
         "<tr><td>Ctrl+Z, Ctrl+Shift+Z</td><td>undo, redo transfer-function and plane edits</td></tr>"
         "<tr><td>Ctrl+3 … Ctrl+8</td><td>show or hide the docks (Ctrl+8: comparison)</td></tr>"
         "<tr><td>P</td><td>show or hide the cutting-plane widget (drag the plane or its arrow)</td></tr>"
         "<tr><td>O / C</td><td>orientation marker / colour legend in the 3D views on or off</td></tr>"
         "<tr><td>B / Shift+B</td><td>crop box on or off (drag its handles) / reset the crop to the whole volume</td></tr>"
         "</table>"));
}

} // namespace voxlab
