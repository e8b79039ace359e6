// Crash recovery end to end (issue 10, item 8): the real viewer, started with some state on its
// command line, autosaves; killed with SIGKILL it leaves the marker and the session; the next
// window restores that session without asking (RestoreChoice::Restore), and its clean close
// leaves nothing to restore.
#include "Autosave.h"
#include "ComparisonView.h"
#include "Document.h"
#include "MainWindow.h"
#include "Session.h"
#include "test_skip.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace voxlab;

namespace {
constexpr int kStartLimitMs = 120000; // a limit for a stalled machine, never a pass condition

// The viewer's environment: a private home, so its application data folder (and its QSettings)
// are the test's own; a short autosave delay; never a dialog.
QProcessEnvironment viewerEnvironment(const QString& home) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("HOME", home);
  env.insert("XDG_DATA_HOME", home + "/data");
  env.insert("XDG_CONFIG_HOME", home + "/config");
  env.insert("XDG_CACHE_HOME", home + "/cache");
  env.insert("VOXLAB_AUTOSAVE_DELAY_MS", "100");
  env.insert("VOXLAB_NO_RESTORE_PROMPT", "discard");
  return env;
}

// Waits until `path` exists while `process` runs; false when it ended first or the limit passed.
bool waitForFile(QProcess& process, const QString& path) {
  for (int waited = 0; waited < kStartLimitMs; waited += 100) {
    if (QFileInfo(path).isFile()) return true;
    if (process.state() == QProcess::NotRunning) return false;
    QTest::qWait(100);
  }
  return false;
}
} // namespace

TEST_CASE("autosave: a viewer killed with SIGKILL leaves a session the next start restores", "[autosave][kill]") {
  testing::app();
  if (qEnvironmentVariableIsEmpty("DISPLAY")) {
    // Without a display the viewer re-executes itself under xvfb-run: the PID is not the viewer's.
    VOXLAB_SKIP("no DISPLAY (run under xvfb-run)");
  }
  QTemporaryDir home;
  REQUIRE(home.isValid());
  // Where QStandardPaths::AppDataLocation points for organisation and application "VoxLab".
  const QString folder = home.path() + "/data/VoxLab/VoxLab";
  const QString autosaveFile = folder + "/autosave.json";

  QProcess viewer;
  viewer.setProcessEnvironment(viewerEnvironment(home.path()));
  viewer.setProcessChannelMode(QProcess::MergedChannels);
  viewer.start(VOXLAB_BINARY, {"generated:sphere:32", "--left", "voxlab", "--right", "voxlab", "--left-mode", "iso",
                               "--right-mode", "mip", "--preset", "ct-skin-bone", "--single"});
  REQUIRE(viewer.waitForStarted(30000));
  const bool wrote = waitForFile(viewer, autosaveFile);
  INFO("viewer output: " << viewer.readAll().toStdString());
  REQUIRE(wrote);
  viewer.kill(); // SIGKILL: no destructor, no close event
  REQUIRE(viewer.waitForFinished(30000));
  CHECK(viewer.exitStatus() == QProcess::CrashExit);

  // The dead viewer's marker and its session are there.
  CHECK(QFileInfo::exists(folder + "/autosave.lock"));
  CHECK(Autosave(folder).needsRestore());
  Session saved;
  QString error;
  REQUIRE(loadSession(autosaveFile, saved, error));
  CHECK(saved.source == "generated:sphere:32");
  CHECK(saved.presetId == "ct-skin-bone");
  CHECK(saved.side(0).mode == core::RenderMode::Isosurface);
  CHECK(saved.side(1).mode == core::RenderMode::Mip);
  CHECK_FALSE(saved.sideBySide);
  CHECK(saved.camera.valid);

  // The next start restores it: both sides in composite from the options, side by side, the
  // session turns them into iso and MIP, single.
  WindowOptions options = testing::cpuWindowOptions();
  options.autosaveFolder = folder;
  options.restore = RestoreChoice::Restore;
  {
    MainWindow window(options);
    window.resize(900, 600);
    window.show();
    QSignalSpy loaded(&window, &MainWindow::loadFinished);
    REQUIRE(window.startAutosave());
    REQUIRE(testing::waitFor(loaded, kStartLimitMs));
    REQUIRE(loaded.takeFirst().at(0).toBool());
    CHECK(window.document()->volume().source == "generated:sphere:32");
    CHECK(window.document()->presetId() == "ct-skin-bone");
    CHECK(window.document()->session().sides[0].mode == core::RenderMode::Isosurface);
    CHECK(window.document()->session().sides[1].mode == core::RenderMode::Mip);
    CHECK(window.view()->layout() == ViewLayout::Single);
    // This window holds the marker now: a living viewer is no crash.
    REQUIRE(window.autosave() != nullptr);
    CHECK(window.autosave()->running());
    CHECK_FALSE(Autosave(folder).needsRestore());

    window.close(); // a clean exit
    CHECK_FALSE(QFileInfo::exists(folder + "/autosave.lock"));
    CHECK_FALSE(QFileInfo::exists(autosaveFile));
    CHECK_FALSE(Autosave(folder).needsRestore());
  }
}

TEST_CASE("autosave: a discarded restore starts fresh and keeps the old session aside", "[autosave]") {
  testing::app();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  // What a crashed viewer leaves: a session and a marker naming a process that is not alive.
  Session s;
  s.source = "generated:sphere:16";
  s.presetId = "ct-bone";
  s.transfer[0] = s.transfer[1] = TransferFunction(0.0, 1.0); // a ramp: sessions need points
  QString error;
  REQUIRE(saveSession(dir.path() + "/autosave.json", s, error));
  QProcess dead; // a PID that was a process and is no longer one
  dead.start("true");
  REQUIRE(dead.waitForStarted(30000));
  const qint64 deadPid = dead.processId();
  REQUIRE(dead.waitForFinished(30000));
  REQUIRE(deadPid > 0);
  QFile marker(dir.path() + "/autosave.lock"); // QLockFile's format: PID, program, host
  REQUIRE(marker.open(QIODevice::WriteOnly));
  marker.write(QByteArray::number(deadPid) + "\nvoxlab\n\n");
  marker.close();
  REQUIRE(Autosave(dir.path()).needsRestore());

  WindowOptions options = testing::cpuWindowOptions();
  options.autosaveFolder = dir.path();
  options.restore = RestoreChoice::Discard;
  MainWindow window(options);
  CHECK_FALSE(window.startAutosave()); // nothing restored: the caller opens its own volume
  REQUIRE(window.autosave() != nullptr);
  CHECK(window.autosave()->running()); // the stale marker is replaced by this window's
  CHECK_FALSE(QFileInfo::exists(dir.path() + "/autosave.json"));
  Session kept;
  const bool read = loadSession(dir.path() + "/autosave.discarded.json", kept, error);
  INFO(error.toStdString());
  REQUIRE(read);
  CHECK(kept.presetId == "ct-bone");
  CHECK_FALSE(window.document()->hasVolume());
}
