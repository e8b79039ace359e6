#include "Autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QSysInfo>

#include <cerrno>
#include <csignal>
#include <cstdlib>

#include <unistd.h>

namespace voxlab {
namespace {

// Whether `pid` is a living process running the program `program` (a reused PID of some other
// program is not the viewer that wrote the marker).
bool viewerAlive(qint64 pid, const QString& program) {
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM) return false;
  const QFileInfo exe(QStringLiteral("/proc/%1/exe").arg(pid));
  QString running = QFileInfo(exe.symLinkTarget()).fileName();
  if (running.endsWith(QLatin1String(" (deleted)"))) running.chop(10); // the binary was replaced since it started
  if (running.isEmpty() || program.isEmpty()) return true; // cannot tell: assume it is the viewer
  return running == QFileInfo(program).fileName();
}

int delayFromEnvironment() {
  bool ok = false;
  const int ms = qEnvironmentVariableIntValue("VOXLAB_AUTOSAVE_DELAY_MS", &ok);
  return ok && ms >= 0 && ms <= 600000 ? ms : Autosave::kDefaultDelayMs;
}

} // namespace

Autosave::Autosave(const QString& folder, QObject* parent)
    : QObject(parent),
      folder_(folder.isEmpty() ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) : folder) {
  timer_.setSingleShot(true);
  timer_.setInterval(delayFromEnvironment());
  connect(&timer_, &QTimer::timeout, this, &Autosave::write);
}

Autosave::~Autosave() { finish(); }

QString Autosave::filePath() const { return folder_ + QStringLiteral("/autosave.json"); }
QString Autosave::markerPath() const { return folder_ + QStringLiteral("/autosave.lock"); }

bool Autosave::needsRestore() const {
  if (!QFileInfo::exists(markerPath()) || !QFileInfo(filePath()).isFile()) return false;
  if (lock_) return false; // ours
  QLockFile marker(markerPath());
  qint64 pid = 0;
  QString host, program;
  if (!marker.getLockInfo(&pid, &host, &program)) return true; // unreadable: not a clean exit either
  if (!host.isEmpty() && host != QSysInfo::machineHostName()) return false; // another machine's
  return !viewerAlive(pid, program);
}

bool Autosave::start() {
  if (lock_) return true;
  if (!QDir().mkpath(folder_)) return false;
  auto lock = std::make_unique<QLockFile>(markerPath());
  lock->setStaleLockTime(0); // only a dead process's marker is stale, never an old living one
  if (!lock->tryLock(0)) return false;
  lock_ = std::move(lock);
  return true;
}

void Autosave::changed() {
  if (lock_) timer_.start(); // restarts a running timer: the debounce
}

bool Autosave::flush() {
  if (!timer_.isActive()) return true;
  timer_.stop();
  return write();
}

bool Autosave::write() {
  if (!lock_ || !source_) return true;
  const std::optional<Session> session = source_();
  if (!session) return true;
  QString error;
  if (!saveSession(filePath(), *session, error)) {
    emit saveFailed(error);
    return false;
  }
  ++writes_;
  emit saved(filePath());
  return true;
}

void Autosave::finish() {
  timer_.stop();
  if (!lock_) return;
  QFile::remove(filePath());
  lock_->unlock(); // removes the marker
  lock_.reset();
}

void Autosave::discardPrevious() {
  const QString kept = folder_ + QStringLiteral("/autosave.discarded.json");
  QFile::remove(kept);
  QFile::rename(filePath(), kept);
}

} // namespace voxlab
