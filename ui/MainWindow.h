#pragma once
// The VoxLab main window: menus, the comparison view, docks, loading with progress, recent
// files, drag and drop, screenshots and persistent settings. It computes no sample itself.
#include <QMainWindow>
#include <QStringList>

#include "VolumeLoader.h"

class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QActionGroup;

namespace voxlab {

class AsyncLoader;
class ComparisonView;
class Document;
class InfoDock;

struct WindowOptions {
  QString leftMapper;   // empty: as last time
  QString rightMapper;  // empty: as last time
  QString leftMode;     // slicer, mip, minip, composite, iso, levoy; empty: as last time
  QString rightMode;
  bool single = false;  // one view instead of two
  QString preset;       // empty: the preset suited to the data
  QString screenshot;   // render once, save the window here, quit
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
  Document* document() const { return document_; }

signals:
  void loadFinished(bool ok, const QString& error);

protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void buildMenus();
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

  WindowOptions options_;
  Document* document_;
  AsyncLoader* loader_;
  ComparisonView* view_;
  InfoDock* info_;
  QMenu* recentMenu_ = nullptr;
  QMenu* presetMenu_ = nullptr;
  QActionGroup* presetGroup_ = nullptr;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QLabel* frameTimes_;
  QStringList recent_;
  QString pendingModality_;
  QString pendingPreset_;
  bool screenshotTaken_ = false;
};

} // namespace voxlab
