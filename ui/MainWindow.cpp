#include "MainWindow.h"

#include "AsyncLoader.h"
#include "ComparisonView.h"
#include "DicomSeries.h"
#include "Document.h"
#include "CutPlaneDock.h"
#include "CutPlaneWidget.h"
#include "InfoDock.h"
#include "LevoyDock.h"
#include "RenderSettingsDock.h"
#include "TransferFunctionDock.h"
#include "OffscreenRender.h"
#include "SampleVolumes.h"
#include "ScreenshotDialog.h"
#include "TransferPreset.h"
#include "VolumeFormat.h"
#include "VtkViewport.h"
#include "vtk/MapperCatalog.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

namespace voxlab {
namespace {
constexpr int kMaxRecentFiles = 10;
constexpr double kOrbitStepDeg = 15.0;
constexpr double kZoomStep = 1.2;
constexpr double kPanStep = 0.05;
constexpr int kMessageMs = 8000;

QImage toQImage(const RgbImage& rgb) {
  QImage img(rgb.pixels.data(), rgb.width, rgb.height, rgb.width * 3, QImage::Format_RGB888);
  return img.mirrored(false, true); // OpenGL rows run bottom to top
}
} // namespace

MainWindow::MainWindow(const WindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  setObjectName("VoxLabMainWindow");
  setWindowTitle("VoxLab");
  setAcceptDrops(true);
  document_ = new Document(this);
  loader_ = new AsyncLoader(this);
  view_ = new ComparisonView(document_, this);
  setCentralWidget(view_);
  info_ = new InfoDock(document_, this);
  addDockWidget(Qt::RightDockWidgetArea, info_);
  buildDocks();
  buildStatusBar();
  buildMenus();
  restoreSettings();

  connect(loader_, &AsyncLoader::progress, this, [this](double f) {
    progress_->setValue(static_cast<int>(f * 100.0));
  });
  connect(loader_, &AsyncLoader::finished, this, &MainWindow::onLoaded);
  connect(view_, &ComparisonView::frameTimesChanged, this, [this](double l, double r) {
    frameTimes_->setText(r > 0 ? tr("left %1 ms · right %2 ms").arg(l, 0, 'f', 1).arg(r, 0, 'f', 1)
                               : tr("%1 ms").arg(l, 0, 'f', 1));
    if (!options_.screenshot.isEmpty() && !screenshotTaken_ && document_->hasVolume()) {
      QTimer::singleShot(0, this, &MainWindow::finishScreenshotMode);
    }
  });
  connect(document_, &Document::propertyChanged, this, [this] {
    for (QAction* a : presetGroup_->actions()) {
      a->setChecked(a->data().toString().toStdString() == document_->presetId());
    }
  });
  resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildStatusBar() {
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(200);
  progress_->setVisible(false);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setVisible(false);
  connect(cancel_, &QPushButton::clicked, loader_, &AsyncLoader::cancel);
  frameTimes_ = new QLabel(this);
  statusBar()->addPermanentWidget(frameTimes_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
}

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
  QMenu* docks = viewMenu->addMenu(tr("&Docks"));
  int dockKey = 3;
  for (QDockWidget* d : std::initializer_list<QDockWidget*>{info_, tfDock_, levoyDock_, planeDock_, settingsDock_}) {
    QAction* toggle = d->toggleViewAction();
    toggle->setShortcut(QKeySequence(QString("Ctrl+%1").arg(dockKey++)));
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
  connect(document_, &Document::propertyChanged, shading, [this, shading] {
    shading->setChecked(document_->session().sides[0].shading.enabled);
  });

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
    connect(a, &QAction::triggered, this, [this, id = p.id] { document_->applyPreset(id); });
  }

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

void MainWindow::addRecent(const QString& source) {
  if (source.startsWith("generated:")) {
    return;
  }
  recent_.removeAll(source);
  recent_.prepend(source);
  while (recent_.size() > kMaxRecentFiles) {
    recent_.removeLast();
  }
  updateRecentMenu();
}

void MainWindow::openDefault() {
  std::string why;
  const SampleVolume s = defaultSample(why);
  if (!why.empty()) {
    statusBar()->showMessage(QString::fromStdString(why), 4 * kMessageMs);
    if (options_.screenshot.isEmpty()) {
      auto* box = new QMessageBox(QMessageBox::Information, tr("Default data missing"),
                                  QString::fromStdString(why), QMessageBox::Ok, this);
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->setModal(false);
      box->show();
    }
  }
  openSource(QString::fromStdString(s.source), QString::fromStdString(s.modality));
}

void MainWindow::openSource(const QString& source, const QString& modalityHint) {
  LoadOptions options;
  options.modalityHint = modalityHint.toStdString();
  if (detectFormat(source.toStdString()) == VolumeFormat::Dicom && QFileInfo(source).isDir()) {
    std::vector<DicomSeriesInfo> series;
    std::string error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool found = findDicomSeries(source.toStdString(), series, error);
    QApplication::restoreOverrideCursor();
    if (!found) {
      showError(tr("Cannot open DICOM folder"), QString::fromStdString(error));
      emit loadFinished(false, QString::fromStdString(error));
      return;
    }
    if (series.size() > 1 && options_.screenshot.isEmpty()) {
      QStringList items;
      for (const auto& s : series) {
        items << QString::fromStdString(s.label());
      }
      bool ok = false;
      const QString pick = QInputDialog::getItem(this, tr("Choose a DICOM series"),
                                                 tr("The folder holds %1 series:").arg(series.size()),
                                                 items, 0, false, &ok);
      if (!ok) {
        return;
      }
      options.dicomSeries = static_cast<int>(items.indexOf(pick));
    }
  }
  progress_->setValue(0);
  progress_->setVisible(true);
  cancel_->setVisible(true);
  statusBar()->showMessage(tr("Loading %1…").arg(source));
  loader_->start(source, options);
}

void MainWindow::onLoaded(const LoadResult& result) {
  progress_->setVisible(false);
  cancel_->setVisible(false);
  const QString source = loader_->source();
  if (result.cancelled) {
    pendingSession_.reset();
    statusBar()->showMessage(tr("Loading cancelled; the previous volume stays open"), kMessageMs);
    emit loadFinished(false, tr("cancelled"));
    return;
  }
  if (!result.ok) {
    pendingSession_.reset();
    statusBar()->clearMessage();
    showError(tr("Cannot open volume"), QString::fromStdString(result.error) +
                                            tr("\n\nThe previous volume stays open."));
    emit loadFinished(false, QString::fromStdString(result.error));
    return;
  }
  const QString preset = !options_.preset.isEmpty() ? options_.preset : QString();
  document_->setVolume(result.volume, preset.toStdString());
  undo_->clear(); // edits of the previous volume's functions do not apply to this one
  if (pendingSession_) {
    applySession(*pendingSession_);
    pendingSession_.reset();
  }
  options_.preset.clear(); // a preset named on the command line applies to the first volume only
  setWindowTitle(QString("VoxLab — %1").arg(QString::fromStdString(result.volume.displayName)));
  statusBar()->showMessage(tr("Loaded %1").arg(source), kMessageMs);
  addRecent(source);
  saveSettings();
  emit loadFinished(true, QString());
}

void MainWindow::showError(const QString& title, const QString& message) {
  if (!options_.screenshot.isEmpty()) {
    qWarning("voxlab: %s", qPrintable(message));
    return;
  }
  // Window-modal but not blocking: loading and rendering go on behind it.
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setObjectName("errorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::chooseFile() {
  QSettings settings;
  QStringList filters;
  for (const std::string& f : fileDialogFilters()) {
    filters << QString::fromStdString(f);
  }
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Volume"),
                                                    settings.value("lastDir", QDir::homePath()).toString(),
                                                    filters.join(";;"));
  if (!path.isEmpty()) {
    settings.setValue("lastDir", QFileInfo(path).absolutePath());
    openSource(path);
  }
}

void MainWindow::chooseDicomFolder() {
  QSettings settings;
  const QString dir = QFileDialog::getExistingDirectory(
      this, tr("Open DICOM Folder"), settings.value("lastDir", QDir::homePath()).toString());
  if (!dir.isEmpty()) {
    settings.setValue("lastDir", dir);
    openSource(dir);
  }
}

void MainWindow::saveScreenshot() {
  const QSize deviceSize = view_->viewport()->size() * view_->viewport()->devicePixelRatioF();
  ScreenshotDialog dialog(view_->layout() == ViewLayout::SideBySide, deviceSize, this);
  if (dialog.exec() != QDialog::Accepted) {
    return;
  }
  const ScreenshotChoice c = dialog.choice();
  QSettings settings;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save Screenshot"), settings.value("lastShotDir", QDir::homePath()).toString() + "/voxlab.png",
      tr("PNG images (*.png)"));
  if (path.isEmpty()) {
    return;
  }
  settings.setValue("lastShotDir", QFileInfo(path).absolutePath());
  QImage image;
  if (c.windowSize) {
    image = view_->grab(c.scope);
  } else if (document_->hasVolume()) {
    // Render the same scene again offscreen at the requested size.
    OffscreenRequest req;
    ComparisonScene& scene = view_->scene();
    const bool both = c.scope == ScreenshotScope::WholeView && scene.layout() == ViewLayout::SideBySide;
    const Side first = c.scope == ScreenshotScope::RightSide ? Side::Right : Side::Left;
    req.leftMapper = scene.mapperId(first);
    req.technique[0] = scene.technique(first);
    req.technique[1] = scene.technique(Side::Right);
    req.rightProperty = both ? document_->property(1) : nullptr;
    req.rightMapper = both ? scene.mapperId(Side::Right) : std::string();
    req.width = c.size.width();
    req.height = c.size.height();
    req.camera = scene.camera();
    req.timedFrames = 0;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    OffscreenResult r = renderOffscreen(document_->volume(), document_->property(static_cast<int>(first)), req);
    QApplication::restoreOverrideCursor();
    view_->viewport()->requestRender(); // our GL context was not current while VTK rendered
    if (!r.ok) {
      showError(tr("Screenshot failed"), QString::fromStdString(r.error));
      return;
    }
    image = toQImage(r.image);
  }
  if (image.isNull() || !image.save(path, "PNG")) {
    showError(tr("Screenshot failed"), tr("Could not write %1").arg(path));
    return;
  }
  statusBar()->showMessage(tr("Saved %1 (%2 × %3)").arg(path).arg(image.width()).arg(image.height()), kMessageMs);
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
         "<tr><td>Alt+1 … Alt+5</td><td>transfer-function presets</td></tr>"
         "<tr><td>Ctrl+O, Ctrl+Shift+O</td><td>open file, open DICOM folder</td></tr>"
         "<tr><td>Ctrl+Shift+S</td><td>save screenshot</td></tr>"
         "<tr><td>Ctrl+S, Ctrl+Alt+O</td><td>save session, open session</td></tr>"
         "<tr><td>Ctrl+Z, Ctrl+Shift+Z</td><td>undo, redo transfer-function and plane edits</td></tr>"
         "<tr><td>Ctrl+3 … Ctrl+7</td><td>show or hide the docks</td></tr>"
         "<tr><td>P</td><td>show or hide the cutting-plane widget (drag the plane or its arrow)</td></tr>"
         "</table>"));
}

void MainWindow::restoreSettings() {
  QSettings s;
  restoreGeometry(s.value("window/geometry").toByteArray());
  restoreState(s.value("window/state").toByteArray());
  recent_ = s.value("recentFiles").toStringList();
  updateRecentMenu();
  const QString left = options_.leftMapper.isEmpty() ? s.value("view/leftMapper", "voxlab").toString() : options_.leftMapper;
  const QString right = options_.rightMapper.isEmpty() ? s.value("view/rightMapper", "fixedpoint").toString()
                                                       : options_.rightMapper;
  view_->setMapper(Side::Left, left.toStdString());
  view_->setMapper(Side::Right, right.toStdString());
  for (Side side : {Side::Left, Side::Right}) {
    const QString key = side == Side::Left ? "view/leftMode" : "view/rightMode";
    const QString given = side == Side::Left ? options_.leftMode : options_.rightMode;
    core::RenderMode mode = core::RenderMode::Composite;
    core::parseMode((given.isEmpty() ? s.value(key, "composite").toString() : given).toStdString(), mode);
    view_->setMode(side, mode);
  }
  const bool single = options_.single || s.value("view/layout").toString() == "single";
  view_->setLayout(single ? ViewLayout::Single : ViewLayout::SideBySide);
  for (QAction* a : findChildren<QAction*>()) {
    if (a->objectName() == (single ? "actionSingle" : "actionSideBySide")) {
      a->setChecked(true);
    }
  }
}

void MainWindow::saveSettings() {
  if (!options_.screenshot.isEmpty()) {
    return; // scripted runs leave the user's settings alone
  }
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  s.setValue("recentFiles", recent_);
  s.setValue("view/leftMapper", QString::fromStdString(view_->scene().mapperId(Side::Left)));
  s.setValue("view/rightMapper", QString::fromStdString(view_->scene().mapperId(Side::Right)));
  s.setValue("view/layout", view_->layout() == ViewLayout::Single ? "single" : "side-by-side");
  s.setValue("view/leftMode", core::modeName(view_->scene().technique(Side::Left).mode));
  s.setValue("view/rightMode", core::modeName(view_->scene().technique(Side::Right).mode));
}

void MainWindow::finishScreenshotMode() {
  if (screenshotTaken_) {
    return;
  }
  screenshotTaken_ = true;
  const QImage image = view_->grab(ScreenshotScope::WholeView);
  const bool saved = !image.isNull() && image.save(options_.screenshot, "PNG");
  const auto& scene = view_->scene();
  std::printf("screenshot %s: %s, %dx%d, left %s %.1f ms, right %s %.1f ms\n",
              saved ? "saved" : "FAILED", qPrintable(options_.screenshot), image.width(), image.height(),
              scene.mapperId(Side::Left).c_str(), scene.lastFrameMs(Side::Left),
              scene.layout() == ViewLayout::SideBySide ? scene.mapperId(Side::Right).c_str() : "-",
              scene.lastFrameMs(Side::Right));
  std::fflush(stdout);
  QApplication::exit(saved ? 0 : 1);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  loader_->cancel();
  saveSettings();
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls() && !event->mimeData()->urls().isEmpty() &&
      event->mimeData()->urls().first().isLocalFile()) {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = event->mimeData()->urls().first().toLocalFile();
  event->acceptProposedAction();
  openSource(path);
}

} // namespace voxlab
