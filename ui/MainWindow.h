#pragma once
// The VoxLab main window: menus, the comparison view, docks, loading with progress, recent
// files, drag and drop, screenshots and persistent settings. It computes no sample itself.
#include <QMainWindow>
#include <QStringList>

#include <optional>

#include "Session.h"
#include "VolumeLoader.h"

class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QActionGroup;
class QUndoStack;

namespace voxlab {

class AsyncLoader;
class Autosave;
class ComparisonView;
class Document;
class InfoDock;
class ComparisonDock;
class CropBoxWidget;
class CutPlaneDock;
class CutPlaneWidget;
class LevoyDock;
class RenderSettingsDock;
class TransferFunctionDock;
class ViewLayoutArea;
class ViewOverlays;

// What to do with the session a viewer left behind when it did not close normally.
enum class RestoreChoice { Ask, Restore, Discard };

struct WindowOptions {
  QString leftMapper;   // empty: as last time
  QString rightMapper;  // empty: as last time
  QString leftMode;     // slicer, mip, minip, composite, iso, levoy; empty: as last time
  QString rightMode;
  bool single = false;  // one view instead of two
  QString preset;       // empty: the preset suited to the data
  QString screenshot;   // render once, save the window here, quit
  // Crash recovery (startAutosave): the folder of autosave.json and its marker (empty: the
  // application data folder), and the answer to "restore?" (Ask: a dialog, unless the
  // environment variable VOXLAB_NO_RESTORE_PROMPT is set: "restore" restores, anything else
  // discards, so scripted runs never wait on a dialog).
  QString autosaveFolder;
  RestoreChoice restore = RestoreChoice::Ask;
};

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(const WindowOptions& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a file, folder or generated spec; errors are shown and keep the current volume.
  void openSource(const QString& source, const QString& modalityHint = {});
  void openDefault();
  ComparisonView* view() const { return view_; }
  ViewLayoutArea* layoutArea() const { return layoutArea_; } // the 3D views and the slice views
  ViewOverlays* overlays() const { return overlays_; }       // marker and legend of the 3D views
  Document* document() const { return document_; }
  QUndoStack* undoStack() const { return undo_; }
  TransferFunctionDock* transferDock() const { return tfDock_; }
  LevoyDock* levoyDock() const { return levoyDock_; }
  CutPlaneDock* planeDock() const { return planeDock_; }
  RenderSettingsDock* settingsDock() const { return settingsDock_; }
  CutPlaneWidget* planeWidget() const { return planeWidget_; }
  CropBoxWidget* cropWidget() const { return cropWidget_; }
  ComparisonDock* comparisonDock() const { return comparisonDock_; }

  // What File > Save Session writes: the document's settings, the data source, the camera
  // and the layout.
  Session currentSession() const;
  bool saveSessionTo(const QString& path, QString& error);
  // Reads the file (a broken one: false, nothing changes) and loads its volume; the settings
  // apply when it has loaded (loadFinished), at once when the volume is already open.
  bool openSession(const QString& path, QString& error);

  // Starts autosaving the session (debounced) and, when the last viewer did not close normally,
  // restores its session as options.restore says. True when a restore began: the caller then
  // opens no other volume. Never in screenshot mode (scripted runs leave the autosave alone).
  bool startAutosave();
  Autosave* autosave() const { return autosave_; }

signals:
  void loadFinished(bool ok, const QString& error);

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void buildMenus();
  void buildDocks();
  void updateDockTabToolTips();
  void fitDockAreas(); // each dock area as wide as its widest dock's contents, the view gets the rest
  void applySession(const Session& session);
  void chooseSessionToOpen();
  void chooseSessionToSave();
  void buildStatusBar();
  void fillSampleMenu(QMenu* menu);
  void updateRecentMenu();
  void addRecent(const QString& source);
  void onLoaded(const LoadResult& result);
  void showError(const QString& title, const QString& message);
  void chooseFile();
  void chooseDicomFolder();
  void saveScreenshot();
  void showShortcuts();
  void restoreSettings();
  void saveSettings();
  void finishScreenshotMode();
  void showFrameStats(); // the status bar line of what our sides' last frames did
  bool askToRestore();

  WindowOptions options_;
  Document* document_;
  AsyncLoader* loader_;
  ComparisonView* view_;
  ViewLayoutArea* layoutArea_;
  ViewOverlays* overlays_ = nullptr;
  InfoDock* info_;
  QUndoStack* undo_;
  TransferFunctionDock* tfDock_ = nullptr;
  LevoyDock* levoyDock_ = nullptr;
  CutPlaneDock* planeDock_ = nullptr;
  RenderSettingsDock* settingsDock_ = nullptr;
  CutPlaneWidget* planeWidget_ = nullptr;
  CropBoxWidget* cropWidget_ = nullptr;
  ComparisonDock* comparisonDock_ = nullptr;
  std::optional<Session> pendingSession_;
  Autosave* autosave_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* presetMenu_ = nullptr;
  QActionGroup* presetGroup_ = nullptr;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QLabel* frameTimes_;
  QLabel* frameStats_;
  QStringList recent_;
  QString pendingModality_;
  QString pendingPreset_;
  bool screenshotTaken_ = false;
};

} // namespace voxlab
