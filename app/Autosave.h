#pragma once
// Crash recovery for the window's session: a debounced autosave to the application data folder
// and a "running" marker that tells the next start whether the last one ended abnormally.
//
// In the folder (QStandardPaths::AppDataLocation unless one is given):
//   autosave.json  the session, written atomically (saveSession) `delay` ms after the last change
//   autosave.lock  a QLockFile (PID, host, program) held while a viewer runs; a clean exit
//                  removes it, a crash or SIGKILL leaves it behind with a PID no longer alive
// A second viewer running beside a first finds the marker held and does not autosave, so two
// windows never write over each other's autosave. No widgets and no QSettings.
#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>

#include <functional>
#include <memory>
#include <optional>

#include "Session.h"

namespace voxlab {

class Autosave : public QObject {
  Q_OBJECT
public:
  static constexpr int kDefaultDelayMs = 2000;

  // `folder` empty: QStandardPaths::AppDataLocation. The delay is kDefaultDelayMs unless the
  // environment variable VOXLAB_AUTOSAVE_DELAY_MS holds a number of milliseconds (tests).
  explicit Autosave(const QString& folder = {}, QObject* parent = nullptr);
  ~Autosave() override; // a clean end: the same as finish()

  QString folder() const { return folder_; }
  QString filePath() const;   // folder/autosave.json
  QString markerPath() const; // folder/autosave.lock

  // A viewer ended without a clean exit: the marker is there, the process that wrote it is no
  // longer alive, and an autosave file is present. Reads only; call before start().
  bool needsRestore() const;

  // Takes the marker (a stale one left by a dead process is replaced). False when another
  // living viewer holds it or the folder cannot be written: this instance then never writes.
  bool start();
  bool running() const { return static_cast<bool>(lock_); }

  // What to write: the session now, or nothing (no volume open yet).
  void setSessionSource(std::function<std::optional<Session>()> source) { source_ = std::move(source); }
  void setDelay(int ms) { timer_.setInterval(ms); }
  int delay() const { return timer_.interval(); }

  // A change: (re)starts the debounce, so a burst of changes writes once, `delay` ms after the
  // last one. Nothing happens before start().
  void changed();
  // Writes now when a change is pending; true when nothing failed.
  bool flush();
  // A clean exit: stops the timer, removes the marker and the autosave file (they belong to
  // this run only, so the next start never offers a session the user closed on purpose).
  void finish();
  // The user declined to restore: the old autosave is kept once as autosave.discarded.json.
  void discardPrevious();

  int writes() const { return writes_; } // successful writes since construction

signals:
  void saved(const QString& path);
  void saveFailed(const QString& error);

private:
  bool write();

  QString folder_;
  QTimer timer_;
  std::unique_ptr<QLockFile> lock_;
  std::function<std::optional<Session>()> source_;
  int writes_ = 0;
};

} // namespace voxlab
