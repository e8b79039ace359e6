// voxlab: the viewer, and the headless `info` and `render` commands.
#include "AccuracyStudy.h"
#include "Cli.h"
#include "MainWindow.h"
#include "VtkViewport.h"

#include <QApplication>
#include <QGuiApplication>
#include <QSurfaceFormat>

#include <cstdlib>
#include <cstring>
#include <iostream>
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

int runViewer(int argc, char** argv, const std::vector<std::string>& args) {
  voxlab::WindowOptions options;
  QString source;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&]() -> QString {
      if (i + 1 >= args.size()) {
        std::cerr << "voxlab: " << a << " needs a value\n";
        std::exit(2);
      }
      return QString::fromStdString(args[++i]);
    };
    if (a == "--left") options.leftMapper = next();
    else if (a == "--right") options.rightMapper = next();
    else if (a == "--preset") options.preset = next();
    else if (a == "--left-mode") options.leftMode = next();
    else if (a == "--right-mode") options.rightMode = next();
    else if (a == "--screenshot") options.screenshot = next();
    else if (a == "--single") options.single = true;
    else if (a.rfind("--", 0) == 0) {
      std::cerr << "voxlab: unknown option '" << a << "'\n" << voxlab::usageText();
      return 2;
    } else source = QString::fromStdString(a);
  }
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
  QApplication::setApplicationVersion("0.1.0");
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
  if (source.isEmpty()) {
    window.openDefault();
  } else {
    window.openSource(source);
  }
  return QApplication::exec();
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  // Before any command: user presets live under these names (QStandardPaths::AppDataLocation).
  QCoreApplication::setOrganizationName("VoxLab");
  QCoreApplication::setApplicationName("VoxLab");
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    std::cout << voxlab::usageText();
    return 0;
  }
  if (!args.empty() && args[0] == "--version") {
    std::cout << "voxlab 0.1.0\n";
    return 0;
  }
  if (!args.empty() && args[0] == "info") {
    return voxlab::runInfoCommand({args.begin() + 1, args.end()});
  }
  if (args.size() >= 2 && args[0] == "bench" && args[1] == "accuracy") {
    if (!haveDisplay()) {
      reexecUnderXvfb(argc, argv);
    }
    qputenv("QT_QPA_PLATFORM", "offscreen"); // the plots are drawn with QPainter, no window
    QGuiApplication app(argc, argv);
    return voxlab::runAccuracyBench({args.begin() + 2, args.end()});
  }
  if (!args.empty() && args[0] == "bench") {
    std::cerr << "voxlab bench: the benchmark is 'accuracy'\n" << voxlab::accuracyUsage();
    return 2;
  }
  if (!args.empty() && args[0] == "render") {
    if (!haveDisplay()) {
      reexecUnderXvfb(argc, argv);
    }
    return voxlab::runRenderCommand({args.begin() + 1, args.end()});
  }
  return runViewer(argc, argv, args);
}
