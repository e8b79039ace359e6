#include "MainWindow.h"

#include "AsyncLoader.h"
#include "Autosave.h"
#include "ComparisonView.h"
#include "DicomSeries.h"
#include "Document.h"
#include "InfoDock.h"
#include "LastFolder.h"
#include "SampleVolumes.h"
#include "TransferPreset.h"
#include "VolumeFormat.h"
#include "ViewLayoutArea.h"
#include "VtkViewport.h"
#include "PluginStatus.h"
#include "vtk/MapperCatalog.h"

#include <QAction>
#include <QActionGroup>
#include <QStringList>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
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
constexpr int kMessageMs = 8000;
} // namespace

MainWindow::MainWindow(const WindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  setObjectName("VoxLabMainWindow");
  setWindowTitle("VoxLab");
  setAcceptDrops(true);
  document_ = new Document(this);
  loader_ = new AsyncLoader(this);
  view_ = new ComparisonView(document_, this);
  layoutArea_ = new ViewLayoutArea(document_, view_, options.screenshot.isEmpty(), this);
  setCentralWidget(layoutArea_);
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
    showFrameStats();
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
  frameTimes_->setObjectName("frameTimes");
  // Room for any pair of times, so the text is never cut while the status bar catches up.
  frameTimes_->setMinimumWidth(frameTimes_->fontMetrics().horizontalAdvance(tr("left %1 ms · right %1 ms").arg("9999.9")));
  frameTimes_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  // What our mapper's last frame did; ignored by the layout so a long line never widens the
  // window (the full text is the tooltip too).
  frameStats_ = new QLabel(this);
  frameStats_->setObjectName("frameStats");
  frameStats_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  statusBar()->addWidget(layoutArea_->readout());
  statusBar()->addWidget(frameStats_, 1);
  statusBar()->addPermanentWidget(frameTimes_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  if (QLabel* skipped = makePluginStatusLabel(this)) statusBar()->addPermanentWidget(skipped);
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
  statusBar()->showMessage(document_->cropWasReset() ? tr("Loaded %1; the crop box did not fit it and was reset").arg(source)
                                                    : tr("Loaded %1").arg(source), kMessageMs);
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
  QStringList filters;
  for (const std::string& f : fileDialogFilters()) {
    filters << QString::fromStdString(f);
  }
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Volume"), lastFolder(), filters.join(";;"));
  if (!path.isEmpty()) {
    rememberFolder(path);
    openSource(path);
  }
}

void MainWindow::chooseDicomFolder() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open DICOM Folder"), lastFolder());
  if (!dir.isEmpty()) {
    rememberFolder(dir, true);
    openSource(dir);
  }
}

void MainWindow::restoreSettings() {
  QSettings s;
  restoreGeometry(s.value("window/geometry").toByteArray());
  if (!restoreState(s.value("window/state").toByteArray())) {
    fitDockAreas();
  }
  recent_ = s.value("recentFiles").toStringList();
  updateRecentMenu();
  // The command line, else what was used last, else the catalogue's default pair in the default
  // mode (what `voxlab render` renders without --mapper).
  for (Side side : {Side::Left, Side::Right}) {
    const bool l = side == Side::Left;
    const QString mapper = l ? options_.leftMapper : options_.rightMapper;
    const QString fallback = QString::fromStdString(defaultMapper(l ? 0 : 1).id);
    view_->setMapper(side, (mapper.isEmpty() ? s.value(l ? "view/leftMapper" : "view/rightMapper", fallback).toString()
                                             : mapper).toStdString());
    const QString given = l ? options_.leftMode : options_.rightMode;
    const QString fallbackMode = QString::fromLatin1(core::modeName(SideSettings{}.mode));
    core::RenderMode mode = SideSettings{}.mode;
    core::parseMode((given.isEmpty() ? s.value(l ? "view/leftMode" : "view/rightMode", fallbackMode).toString() : given)
                        .toStdString(),
                    mode);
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

void MainWindow::closeEvent(QCloseEvent* event) {
  loader_->cancel();
  saveSettings();
  if (autosave_) autosave_->finish(); // a clean exit: no restore offered next time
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

void MainWindow::showFrameStats() {
  QStringList parts;
  const bool both = view_->scene().layout() == ViewLayout::SideBySide;
  for (Side side : {Side::Left, Side::Right}) {
    if (side == Side::Right && !both) break;
    const std::string stats = view_->scene().frameStats(side);
    if (stats.empty()) continue;
    parts << tr("%1 (ours, %2 ms): %3")
                 .arg(side == Side::Left ? tr("left") : tr("right"))
                 .arg(view_->scene().lastFrameMs(side), 0, 'f', 1)
                 .arg(QString::fromStdString(stats));
  }
  frameStats_->setText(parts.join(QStringLiteral("  ·  ")));
  frameStats_->setToolTip(parts.join(QStringLiteral("\n")));
}

} // namespace voxlab
