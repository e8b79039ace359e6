// Smoke test of the window under Xvfb: it opens, loads a file, renders both sides, shows the
// info, and a bad file leaves the loaded volume in place.
#include "ComparisonView.h"
#include "Document.h"
#include "MainWindow.h"
#include "VtkViewport.h"
#include "ui_test_helpers.h"
#include "vtk/RayCastMapper.h"

#include <catch2/catch.hpp>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>

#include <vtkImageData.h>

#include <cmath>

using namespace voxlab;

using namespace voxlab::testing;

TEST_CASE("the main window loads, renders both sides and keeps state on a bad file", "[ui][gl]") {
  app();
  WindowOptions options;
  options.leftMapper = "gpu";
  options.rightMapper = "fixedpoint";
  MainWindow window(options);
  REQUIRE(showAndLoad(window, {900, 600}, "generated:sphere:48"));
  QSignalSpy loaded(&window, &MainWindow::loadFinished);
  REQUIRE(window.document()->hasVolume());
  CHECK(window.document()->volume().info.dims[0] == 48);

  QSignalSpy frames(window.view()->viewport(), &VtkViewport::frameRendered);
  window.view()->render();
  REQUIRE(waitFor(frames, 30000));
  const QImage left = window.view()->grab(ScreenshotScope::LeftSide);
  const QImage right = window.view()->grab(ScreenshotScope::RightSide);
  REQUIRE_FALSE(left.isNull());
  CHECK(left.width() > 100);
  // A black or uniform frame (the classic FBO trap) has no contrast; the sphere has plenty.
  CHECK(stddevOfLuma(left) > 10.0);
  CHECK(stddevOfLuma(right) > 10.0);
  CHECK(window.view()->scene().lastFrameMs(Side::Left) > 0.0);
  CHECK(window.view()->scene().lastFrameMs(Side::Right) > 0.0);
  auto* info = window.findChild<QLabel*>("infoText");
  REQUIRE(info != nullptr);
  CHECK(info->text().contains("48 × 48 × 48"));

  // A bad file: an error, and the sphere stays loaded.
  window.openSource("/nonexistent/broken.mhd");
  REQUIRE(waitFor(loaded, 30000));
  CHECK_FALSE(loaded.takeFirst().at(0).toBool());
  CHECK(window.document()->volume().info.dims[0] == 48);
}

TEST_CASE("the status bar says what our side's last frame did, and nothing for VTK's", "[ui][gl]") {
  app();
  WindowOptions options;
  options.leftMapper = "voxlab";
  options.rightMapper = "fixedpoint";
  MainWindow window(options);
  REQUIRE(showAndLoad(window, {900, 600}, "generated:sphere:48"));
  QSignalSpy frames(window.view()->viewport(), &VtkViewport::frameRendered);
  window.view()->render();
  REQUIRE(waitFor(frames, 30000));
  QApplication::processEvents();
  auto* stats = window.findChild<QLabel*>("frameStats");
  REQUIRE(stats != nullptr);
  const QString text = stats->text();
  INFO(text.toStdString());
  // Our left side, with the counts of its frame; the fixed-point side reports none.
  CHECK(text.startsWith("left (ours, "));
  CHECK(text.contains("M stepped"));
  CHECK(text.contains("M skipped by empty space"));
  CHECK(text.contains("M contributing"));
  CHECK(text.contains("rays ended early"));
  CHECK_FALSE(text.contains("right"));
  CHECK(window.view()->scene().frameStats(Side::Right).empty());
  CHECK(window.view()->scene().frameStats(Side::Left) ==
        RayCastMapper::SafeDownCast(window.view()->scene().mapper(Side::Left))->GetLastStats().describe());
  // The line never widens the window.
  CHECK(window.minimumSizeHint().width() <= 1024);
}
