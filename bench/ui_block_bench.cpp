// How long the UI thread is blocked per frame (issue 11), for each mapper of the catalogue:
// the real window (under Xvfb when there is no display), one mapper in a single view, a left
// drag of N steps and a release, driven with Qt mouse events. For every paint it records how
// long VTK's render call held the UI thread; a 5 ms timer records the event loop's longest
// stall (what a menu or a key press would wait). After the release it waits until the full
// frame is on screen (ours computes it on a worker) and reports how long that took.
// Prints a table; asserts nothing.
//
//   xvfb-run -a -s "-screen 0 1600x1000x24" nice -n 19 build/release/bin/voxlab_bench_ui_block
//       [--input SOURCE] [--size 1280x800] [--steps 8] [--mappers voxlab,gpu,fixedpoint,smart]
#include <vtkSMPTools.h> // before Qt's `emit`

#include "ComparisonView.h"
#include "MainWindow.h"
#include "VtkViewport.h"
#include "vtk/MapperCatalog.h"
#include "vtk/RayCastMapper.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace voxlab;

namespace {
constexpr int kFrameTimeoutMs = 300000;
constexpr int kTickMs = 5; // the probe timer's interval

struct Options {
  QString input; // empty: the window's default volume
  int width = 1280, height = 800;
  int steps = 8;
  std::vector<std::string> mappers;
};

struct Phase {
  std::vector<double> renderMs; // per paint: VTK's render call on the UI thread
  double maxStallMs = 0;        // longest gap between two ticks of the probe timer
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
double maxOf(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

// Ticks every kTickMs and remembers the longest gap since `reset()`.
class StallProbe {
public:
  StallProbe() {
    timer_.setInterval(kTickMs);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const double now = clock_.nsecsElapsed() / 1e6;
      maxGap_ = std::max(maxGap_, now - last_);
      last_ = now;
    });
    clock_.start();
    timer_.start();
  }
  void reset() {
    last_ = clock_.nsecsElapsed() / 1e6;
    maxGap_ = 0;
  }
  double maxStallMs() {
    const double now = clock_.nsecsElapsed() / 1e6; // a stall still going on counts too
    return std::max(maxGap_, now - last_);
  }

private:
  QTimer timer_;
  QElapsedTimer clock_;
  double last_ = 0, maxGap_ = 0;
};

// Runs events until `done` or the timeout; true when done.
template <class F> bool runUntil(F done, int timeoutMs) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeoutMs) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 2);
  }
  return true;
}

void sendMouse(QWidget* w, QEvent::Type type, QPoint p, Qt::MouseButtons buttons) {
  QMouseEvent e(type, QPointF(p), w->mapToGlobal(QPointF(p)), Qt::LeftButton, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &e);
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (a == "--help" || a == "-h") {
      std::printf("usage: voxlab_bench_ui_block [--input SOURCE] [--size WxH] [--steps N] [--mappers a,b,...]\n");
      return false;
    } else if (a == "--input" && (v = value())) {
      o.input = v;
    } else if (a == "--size" && (v = value())) {
      if (std::sscanf(v, "%dx%d", &o.width, &o.height) != 2 || o.width < 200 || o.height < 200) {
        std::fprintf(stderr, "--size wants WxH of at least 200x200, got '%s'\n", v);
        return false;
      }
    } else if (a == "--steps" && (v = value())) {
      o.steps = std::atoi(v);
      if (o.steps < 1 || o.steps > 1000) {
        std::fprintf(stderr, "--steps wants 1 to 1000, got '%s'\n", v);
        return false;
      }
    } else if (a == "--mappers" && (v = value())) {
      for (const QString& m : QString(v).split(',', Qt::SkipEmptyParts)) {
        if (!findMapper(m.toStdString())) {
          std::fprintf(stderr, "unknown mapper '%s' (known: %s)\n", m.toUtf8().constData(), mapperIdList().c_str());
          return false;
        }
        o.mappers.push_back(m.toStdString());
      }
    } else {
      std::fprintf(stderr, "unknown or incomplete option '%s' (see --help)\n", a.c_str());
      return false;
    }
  }
  if (o.mappers.empty())
    for (const auto& m : mapperCatalog()) o.mappers.push_back(m.id);
  return true;
}

struct Row {
  std::string mapper;
  Phase drag, release;
  double fullFrameMs = 0; // release -> full frame on screen
  bool ok = false;
};

Row measure(const Options& o, const std::string& mapper, StallProbe& probe, const QString& autosave) {
  Row row;
  row.mapper = mapper;
  WindowOptions w;
  w.leftMapper = w.rightMapper = QString::fromStdString(mapper);
  w.leftMode = w.rightMode = "composite";
  w.single = true;
  w.autosaveFolder = autosave;
  w.restore = RestoreChoice::Discard;
  MainWindow window(w);
  window.resize(o.width, o.height);
  window.show();
  bool loaded = false, loadOk = false;
  QObject::connect(&window, &MainWindow::loadFinished, [&](bool ok, const QString&) { loaded = true; loadOk = ok; });
  if (o.input.isEmpty()) window.openDefault(); else window.openSource(o.input);
  if (!runUntil([&] { return loaded; }, kFrameTimeoutMs) || !loadOk) {
    std::fprintf(stderr, "%s: the volume did not load\n", mapper.c_str());
    return row;
  }
  ComparisonView* view = window.view();
  view->setLayout(ViewLayout::Single);
  VtkViewport* vp = view->viewport();
  int frames = 0;
  QObject::connect(vp, &VtkViewport::frameRendered, [&] { ++frames; });
  auto* ours = RayCastMapper::SafeDownCast(view->scene().mapper(Side::Left));
  view->render();
  runUntil([&] { return frames > 0; }, kFrameTimeoutMs);
  view->waitForFullFrames(kFrameTimeoutMs);
  runUntil([] { return false; }, 300); // let the first frames and the docks settle

  const QPoint c = vp->rect().center();
  const int stride = std::max(2, vp->width() / (4 * o.steps)); // a quarter turn's drag or so
  sendMouse(vp, QEvent::MouseButtonPress, c, Qt::LeftButton);
  probe.reset();
  for (int i = 1; i <= o.steps; ++i) {
    const int before = frames;
    sendMouse(vp, QEvent::MouseMove, c + QPoint(stride * i, stride * i / 3), Qt::LeftButton);
    if (!runUntil([&] { return frames > before; }, kFrameTimeoutMs)) return row;
    row.drag.renderMs.push_back(vp->lastRenderMs());
  }
  row.drag.maxStallMs = probe.maxStallMs();

  probe.reset();
  QElapsedTimer sinceRelease;
  sinceRelease.start();
  int before = frames;
  sendMouse(vp, QEvent::MouseButtonRelease, c + QPoint(stride * o.steps, stride * o.steps / 3), Qt::NoButton);
  if (!runUntil([&] { return frames > before; }, kFrameTimeoutMs)) return row;
  row.release.renderMs.push_back(vp->lastRenderMs());
  // Ours: the full frame arrives by itself (a posted re-render) once the worker is done.
  while (ours && !ours->GetShownFrameFull()) {
    before = frames;
    if (!runUntil([&] { return frames > before; }, kFrameTimeoutMs)) return row;
    row.release.renderMs.push_back(vp->lastRenderMs());
  }
  row.fullFrameMs = sinceRelease.nsecsElapsed() / 1e6;
  row.release.maxStallMs = probe.maxStallMs();
  row.ok = true;
  return row;
}
} // namespace

int main(int argc, char** argv) {
  QStandardPaths::setTestModeEnabled(true); // the user's settings stay out of it
  VtkViewport::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("VoxLabBench");
  Options o;
  if (!parse(argc, argv, o)) return 2;
  QTemporaryDir autosave;
  StallProbe probe;
  std::printf("UI thread blocked per frame: one view at %dx%d, a drag of %d steps and a release\n", o.width,
              o.height, o.steps);
  std::printf("(render = VTK's render call per paint on the UI thread; stall = the event loop's longest gap,\n"
              " probed every %d ms; full = from the release to the full frame on screen)\n\n", kTickMs);
  std::printf("| mapper | drag: render median ms | drag: render max ms | drag: stall max ms | release: paints | "
              "release: render max ms | release: stall max ms | full frame after release ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  int failed = 0;
  for (const std::string& m : o.mappers) {
    const Row r = measure(o, m, probe, autosave.path());
    if (!r.ok) {
      std::printf("| %s | (failed) | | | | | | |\n", m.c_str());
      ++failed;
      continue;
    }
    std::printf("| %s | %.1f | %.1f | %.1f | %zu | %.1f | %.1f | %.0f |\n", m.c_str(), median(r.drag.renderMs),
                maxOf(r.drag.renderMs), r.drag.maxStallMs, r.release.renderMs.size(), maxOf(r.release.renderMs),
                r.release.maxStallMs, r.fullFrameMs);
    std::fflush(stdout);
  }
  return failed ? 1 : 0;
}
