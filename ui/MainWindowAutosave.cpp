// The main window's crash recovery: which edits schedule an autosave, and the offer to restore
// the session a viewer left behind when it did not close normally (app/Autosave.h).
#include "MainWindow.h"

#include "Autosave.h"
#include "ComparisonView.h"
#include "Document.h"

#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>

namespace voxlab {

bool MainWindow::startAutosave() {
  if (autosave_ || !options_.screenshot.isEmpty()) return false;
  auto* autosave = new Autosave(options_.autosaveFolder, this);
  const bool leftBehind = autosave->needsRestore(); // before start() replaces the stale marker
  if (!autosave->start()) {
    // Another viewer is running (it autosaves) or the folder cannot be written.
    qInfo("voxlab: not autosaving: %s is held by another VoxLab or cannot be written",
          qPrintable(autosave->markerPath()));
    delete autosave;
    return false;
  }
  autosave_ = autosave;
  autosave_->setSessionSource([this]() -> std::optional<Session> {
    if (!document_->hasVolume() || pendingSession_) return std::nullopt; // nothing yet, or a restore under way
    return currentSession();
  });
  // Everything File > Save Session would write: the settings of the docks (transfer functions,
  // Levoy, plane, render settings all go through the document), the volume, camera and layout.
  connect(document_, &Document::propertyChanged, autosave_, &Autosave::changed);
  connect(document_, &Document::volumeChanged, autosave_, &Autosave::changed);
  connect(view_, &ComparisonView::cameraMoved, autosave_, &Autosave::changed);
  connect(view_, &ComparisonView::layoutChanged, autosave_, &Autosave::changed);
  connect(view_, &ComparisonView::mapperChanged, autosave_, &Autosave::changed);
  connect(autosave_, &Autosave::saveFailed, this, [this](const QString& error) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 8000);
  });
  if (!leftBehind) return false;
  if (!askToRestore()) {
    autosave_->discardPrevious();
    return false;
  }
  QString error;
  if (!openSession(autosave_->filePath(), error)) {
    showError(tr("Cannot restore the last session"), error);
    autosave_->discardPrevious();
    return false;
  }
  statusBar()->showMessage(tr("Restoring the last session"), 8000);
  return true;
}

bool MainWindow::askToRestore() {
  RestoreChoice choice = options_.restore;
  if (choice == RestoreChoice::Ask && qEnvironmentVariableIsSet("VOXLAB_NO_RESTORE_PROMPT")) {
    choice = qEnvironmentVariable("VOXLAB_NO_RESTORE_PROMPT") == QLatin1String("restore") ? RestoreChoice::Restore
                                                                                           : RestoreChoice::Discard;
  }
  if (choice != RestoreChoice::Ask) return choice == RestoreChoice::Restore;
  QMessageBox box(QMessageBox::Question, tr("Restore session"),
                  tr("VoxLab did not close normally. Restore the last session?"), QMessageBox::NoButton, this);
  box.setObjectName("restoreBox");
  QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
  box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  box.setDefaultButton(restore);
  box.exec();
  return box.clickedButton() == restore;
}

} // namespace voxlab
