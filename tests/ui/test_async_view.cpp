// The window never waits for our mapper's full frame (issue 11): while a full frame computes
// on the worker the event loop runs (a timer fires, the job still open), the frame arrives by
// itself through the posted re-render, and a mouse drag shows coarse frames computed on the
// worker, with no full job until the release starts one. The VTK side's tooltip says it renders on the UI thread.
#include <vtkSMPTools.h> // before Qt's `emit`

#include "ComparisonDock.h"
#include "ComparisonView.h"
#include "MainWindow.h"
#include "VtkViewport.h"
#include "ui_test_helpers.h"
#include "vtk/RayCastMapper.h"

#include <catch2/catch.hpp>

#include <QAction>
#include <QComboBox>
#include <QSpinBox>
#include <QLabel>
#include <QTest>
#include <QTimer>

#include <vtkRenderer.h>
#include <vtkVolumeCollection.h>

#include <atomic>
#include <cmath>
#include <chrono>
#include <thread>

using namespace voxlab;
using namespace voxlab::testing;

namespace {
const QString kSource = "generated:marschner-lobb:48";
constexpr int kFrameTimeoutMs = 120000;
} // namespace

TEST_CASE("async view: the event loop runs while a full frame computes", "[ui][gl][async]") {
  app();
  MainWindow window(cpuWindowOptions());
  REQUIRE(showAndLoad(window, {1100, 700}, kSource));
  ComparisonView* view = window.view();
  view->setLayout(ViewLayout::Single);
  auto* ours = RayCastMapper::SafeDownCast(view->scene().mapper(Side::Left));
  REQUIRE(ours != nullptr);
  REQUIRE(ours->GetAsyncFullFrames());
  REQUIRE(view->waitForFullFrames(kFrameTimeoutMs));

  // Hold the next job open until a timer has fired on the UI thread.
  std::atomic<bool> release{false};
  std::atomic<int> entered{0};
  ours->SetFrameJobHookForTesting([&](const std::atomic<bool>& cancel) {
    ++entered;
    for (int i = 0; i < kFrameTimeoutMs && !release && !cancel; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  view->orbit(20.0, 0.0); // a still frame: coarse now, full on the worker
  REQUIRE(QTest::qWaitFor([&] { return entered > 0; }, kFrameTimeoutMs));
  CHECK_FALSE(ours->GetShownFrameFull());
  bool fired = false, pendingWhenFired = false;
  QTimer::singleShot(10, [&] {
    fired = true;
    pendingWhenFired = ours->IsFullFramePending();
  });
  CHECK(QTest::qWaitFor([&] { return fired; }, 5000));
  CHECK(pendingWhenFired); // the timer ran while the job was still computing
  release = true;
  // Nobody asks for the frame: the finished job posts its own re-render.
  CHECK(QTest::qWaitFor([&] { return ours->GetShownFrameFull(); }, kFrameTimeoutMs));
  vtkVolumeCollection* volumes = view->scene().renderer(Side::Left)->GetVolumes();
  volumes->InitTraversal();
  CHECK(ours->GetShownFrameKey() == ours->FrameKey(view->scene().renderer(Side::Left), volumes->GetNextVolume()));
  ours->SetFrameJobHookForTesting({});
}

TEST_CASE("async view: a mouse drag shows coarse frames from the worker, the release computes the full one", "[ui][gl][async]") {
  app();
  MainWindow window(cpuWindowOptions());
  REQUIRE(showAndLoad(window, {1100, 700}, kSource));
  ComparisonView* view = window.view();
  view->setLayout(ViewLayout::Single);
  auto* ours = RayCastMapper::SafeDownCast(view->scene().mapper(Side::Left));
  REQUIRE(ours != nullptr);
  REQUIRE(view->waitForFullFrames(kFrameTimeoutMs));
  VtkViewport* vp = view->viewport();
  QSignalSpy frames(vp, &VtkViewport::frameRendered);
  const QPoint c = vp->rect().center();
  QTest::mousePress(vp, Qt::LeftButton, Qt::NoModifier, c);
  bool fullJobWhileDragging = false;
  for (int i = 1; i <= 4; ++i) {
    frames.clear();
    QTest::mouseMove(vp, c + QPoint(12 * i, 4 * i));
    REQUIRE(waitFor(frames, kFrameTimeoutMs));
    fullJobWhileDragging = fullJobWhileDragging || ours->IsFullFramePending();
  }
  CHECK_FALSE(fullJobWhileDragging);
  // The coarse frame of the last position arrives by itself (computed on the worker).
  vtkVolumeCollection* volumes = view->scene().renderer(Side::Left)->GetVolumes();
  volumes->InitTraversal();
  vtkVolume* volume = volumes->GetNextVolume();
  const std::uint64_t dragged = ours->FrameKey(view->scene().renderer(Side::Left), volume);
  CHECK(QTest::qWaitFor([&] { return ours->GetShownFrameKey() == dragged; }, kFrameTimeoutMs));
  CHECK_FALSE(ours->GetShownFrameFull());
  CHECK_FALSE(ours->IsFullFramePending());
  frames.clear();
  QTest::mouseRelease(vp, Qt::LeftButton, Qt::NoModifier, c + QPoint(48, 16));
  REQUIRE(waitFor(frames, kFrameTimeoutMs));
  CHECK(ours->GetShownFrameKey() == dragged); // the release keeps the last coarse frame
  CHECK(QTest::qWaitFor([&] { return ours->GetShownFrameFull(); }, kFrameTimeoutMs));
  CHECK(ours->GetShownFrameKey() == dragged);
}

TEST_CASE("async view: VTK's sides say they render on the UI thread", "[ui][gl][async]") {
  app();
  WindowOptions o;
  o.leftMapper = "voxlab";
  o.rightMapper = "fixedpoint";
  MainWindow window(o);
  REQUIRE(showAndLoad(window, {1100, 700}, kSource));
  auto* leftTime = window.findChild<QLabel*>("leftFrameTime");
  auto* rightTime = window.findChild<QLabel*>("rightFrameTime");
  REQUIRE(leftTime != nullptr);
  REQUIRE(rightTime != nullptr);
  CHECK(rightTime->toolTip().contains("on the UI thread"));
  CHECK(leftTime->toolTip().contains("off the UI thread"));
  CHECK(window.findChild<QComboBox*>("rightMapper")->toolTip().contains("on the UI thread"));
  CHECK(window.view()->scene().rendersOffUiThread(Side::Left));
  CHECK_FALSE(window.view()->scene().rendersOffUiThread(Side::Right));
}

TEST_CASE("async view: Compare and Measure run off the UI thread", "[ui][gl][async][comparison]") {
  app();
  MainWindow window(cpuWindowOptions());
  REQUIRE(showAndLoad(window, {1100, 700}, kSource));
  ComparisonDock* dock = window.comparisonDock();
  dock->toggleViewAction()->setChecked(false);
  dock->toggleViewAction()->trigger();
  QTest::qWait(50);
  dock->setTarget(ComparisonDock::Target::LeftVsRight);
  // A timer due at once fires while the sides render: the event loop runs meanwhile.
  bool busyWhenFired = false;
  QTimer::singleShot(0, [&] { busyWhenFired = dock->isBusy(); });
  REQUIRE(dock->compare());
  CHECK(busyWhenFired);
  CHECK_FALSE(dock->isBusy());
  CHECK(std::isinf(dock->metrics().psnr)); // identical sides, from the copies of the scene

  dock->findChild<QSpinBox*>("comparisonFrames")->setValue(2);
  busyWhenFired = false;
  QTimer::singleShot(0, [&] { busyWhenFired = dock->isBusy(); });
  REQUIRE(dock->measure());
  CHECK(busyWhenFired);
  CHECK(dock->sides().timedFrames == 2);
  CHECK(dock->sides().medianFrameMs[0] > 0.0);
}
