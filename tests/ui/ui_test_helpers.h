#pragma once
// Shared set-up of the UI smoke tests: one QApplication in test mode (the user's settings stay
// out of it), waiting on signals, and image measures.
#include "MainWindow.h"
#include "ViewOverlays.h"
#include "VtkViewport.h"

#include <QApplication>
#include <QImage>
#include <QSignalSpy>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace voxlab::testing {

inline QApplication& app() {
  static int argc = 1;
  static char name[] = "voxlab_ui_tests";
  static char* argv[] = {name, nullptr};
  static QApplication* instance = [] {
    QStandardPaths::setTestModeEnabled(true);
    VtkViewport::setDefaultSurfaceFormat();
    auto* a = new QApplication(argc, argv);
    QApplication::setOrganizationName("VoxLabTests");
    // Every test process starts from no settings, as on a fresh machine, in a folder of its
    // own: settings a previous test left in ~/.qttest (the comparison dock's auto-measure, a
    // converging view, the window's layout) made later tests depend on the order they ran in,
    // and ctest -j runs several test processes at once, each clearing and writing the file
    // (the file-dialog test lost its last folder to a neighbour).
    static QTemporaryDir settings;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
    QSettings().clear();
    QSettings().sync();
    // The 3D views' marker and legend would count as image content in the tests that measure
    // the volume's pixels (is it blank, does it match the headless render): off unless a test
    // turns them on (test_view_overlays.cpp).
    ViewOverlays::setShownByDefault(false);
    return a;
  }();
  return *instance;
}

inline bool waitFor(QSignalSpy& spy, int ms) { return spy.count() > 0 || spy.wait(ms); }

// VoxLab's CPU ray caster on both sides in composite: identical settings give identical pixels.
inline WindowOptions cpuWindowOptions() {
  WindowOptions o;
  o.leftMapper = o.rightMapper = "voxlab";
  o.leftMode = o.rightMode = "composite";
  return o;
}

// Shows the window at `size` and loads `source` (empty: the default volume); true once loaded.
inline bool showAndLoad(MainWindow& window, QSize size, const QString& source) {
  window.resize(size);
  window.show();
  QSignalSpy loaded(&window, &MainWindow::loadFinished);
  if (source.isEmpty()) {
    window.openDefault();
  } else {
    window.openSource(source);
  }
  constexpr int kLoadTimeoutMs = 120000;
  return waitFor(loaded, kLoadTimeoutMs) && loaded.takeFirst().at(0).toBool();
}

inline double stddevOfLuma(const QImage& img) {
  double sum = 0, sum2 = 0;
  const int n = img.width() * img.height();
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const double v = qGray(img.pixel(x, y));
      sum += v;
      sum2 += v * v;
    }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

// Mean absolute difference per channel (0..255); 255 when the sizes differ.
inline double meanAbsDiff(const QImage& a, const QImage& b) {
  if (a.size() != b.size() || a.isNull()) return 255.0;
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
      sum += std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) + std::abs(qBlue(p) - qBlue(q));
    }
  return sum / (3.0 * a.width() * a.height());
}

} // namespace voxlab::testing
