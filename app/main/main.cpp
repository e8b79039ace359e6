// voxlab: the viewer, and the headless subcommands of Cli.h (info, render, bench ...).
#include "Cli.h"
#include "MainWindow.h"
#include "Version.h"
#include "VtkViewport.h"
#include "vtk/MapperCatalog.h"

#include <QApplication>
#include <QGuiApplication>
#include <QSurfaceFormat>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d && *d) || (w && *w);
}

// VTK's X render window aborts the process without an X server. With no display, run the
// same command under a private Xvfb when one is installed, else say what to do.
[[noreturn]] void reexecUnderXvfb(int argc, char** argv, const std::vector<std::string>& extra = {}) {
  if (std::getenv("VOXLAB_XVFB_CHILD") == nullptr) {
    setenv("VOXLAB_XVFB_CHILD", "1", 1);
    std::vector<char*> args{const_cast<char*>("xvfb-run"), const_cast<char*>("-a"),
                            const_cast<char*>("-s"), const_cast<char*>("-screen 0 1920x1200x24")};
    for (int i = 0; i < argc; ++i) {
      args.push_back(argv[i]);
    }
    for (const std::string& e : extra) {
      args.push_back(const_cast<char*>(e.c_str()));
    }
    args.push_back(nullptr);
    execvp("xvfb-run", args.data());
  }
  std::cerr << "voxlab: no display (DISPLAY is unset) and xvfb-run is not available; install "
               "xvfb or run under an X server\n";
  std::exit(3);
}

int runViewer(int argc, char** argv, const voxlab::ViewerArgs& args) {
  voxlab::WindowOptions options;
  options.leftMapper = QString::fromStdString(args.leftMapper);
  options.rightMapper = QString::fromStdString(args.rightMapper);
  options.leftMode = QString::fromStdString(args.leftMode);
  options.rightMode = QString::fromStdString(args.rightMode);
  options.preset = QString::fromStdString(args.preset);
  options.screenshot = QString::fromStdString(args.screenshot);
  options.single = args.single;
  const QString source = QString::fromStdString(args.source);
  if (!haveDisplay()) {
    // A window nobody can see would run forever: render the view once instead.
    std::vector<std::string> extra;
    if (options.screenshot.isEmpty()) {
      extra = {"--screenshot", "voxlab-screenshot.png"};
      std::cerr << "voxlab: no display; rendering the view once into voxlab-screenshot.png "
                   "instead of opening a window\n";
    }
    reexecUnderXvfb(argc, argv, extra);
  }
  voxlab::VtkViewport::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("VoxLab");
  QApplication::setApplicationName("VoxLab");
  QApplication::setApplicationVersion(VOXLAB_VERSION);
  voxlab::MainWindow window(options);
  window.show();
  if (!options.screenshot.isEmpty()) {
    QObject::connect(&window, &voxlab::MainWindow::loadFinished, &app, [](bool ok, const QString& error) {
      if (!ok) {
        std::cerr << "voxlab: " << error.toStdString() << "\n";
        QApplication::exit(1);
      }
    });
  }
  // After a crash the last session comes back instead of the default or the named volume (if
  // the user says so); from here on edits are autosaved.
  const bool restoring = window.startAutosave();
  if (restoring) {
    // the restored session names its own volume
  } else if (source.isEmpty()) {
    window.openDefault();
  } else {
    window.openSource(source);
  }
  return QApplication::exec();
}

} // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  // Before any command: user presets live under these names (QStandardPaths::AppDataLocation).
  QCoreApplication::setOrganizationName("VoxLab");
  QCoreApplication::setApplicationName("VoxLab");
  // Mapper plugins load with the catalogue; one that cannot is skipped and said here, once.
  for (const voxlab::PluginProblem& p : voxlab::pluginProblems()) {
    std::cerr << "voxlab: " << p.message() << "\n";
  }
  const voxlab::Dispatch d = voxlab::dispatchCommand(args, std::cout, std::cerr);
  if (d.exitCode) {
    return *d.exitCode; // --help, --version or bad arguments, already answered
  }
  if (!d.command) {
    return runViewer(argc, argv, d.viewer);
  }
  if (d.command->needsDisplay && !haveDisplay()) {
    reexecUnderXvfb(argc, argv);
  }
  std::unique_ptr<QGuiApplication> gui;
  if (d.command->needsGui) {
    qputenv("QT_QPA_PLATFORM", "offscreen"); // QPainter only, no window
    gui = std::make_unique<QGuiApplication>(argc, argv);
  }
  return d.command->run(d.args);
}
