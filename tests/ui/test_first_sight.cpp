// First sight (issue 11, item 3, the window's part): a preset sets the whole technique, and a
// MinIP that can show nothing (decided from the data: MinIpCoverage.h) says why in the view
// instead of looking broken.
#include "ComparisonView.h"
#include "Document.h"
#include "MainWindow.h"
#include "VtkViewport.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QTest>
#include <QUndoStack>

#include <functional>

using namespace voxlab;

namespace {
void showActive(MainWindow& window, QSize size, const QString& source) {
  REQUIRE(testing::showAndLoad(window, size, source));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
}

// Lets frames render and the view look at them until `done` holds (false after `ms`).
bool waitUntil(const std::function<bool()>& done, int ms = 60000) {
  for (int waited = 0; waited < ms; waited += 20) {
    if (done()) return true;
    QTest::qWait(20);
  }
  return done();
}

core::RenderMode sideMode(MainWindow& w, int side) { return w.document()->session().sides[static_cast<std::size_t>(side)].mode; }
} // namespace

TEST_CASE("a preset without a technique of its own resets it: CT skin and bone after CT MIP is composite", "[ui][gl][first-sight]") {
  testing::app();
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, {900, 600}, "generated:sphere:24");
  auto* leftMode = window.findChild<QComboBox*>("leftMode");
  auto* rightMode = window.findChild<QComboBox*>("rightMode");
  REQUIRE(leftMode);
  REQUIRE(rightMode);

  QTest::keyClick(&window, Qt::Key_6, Qt::AltModifier); // Presets > CT MIP (angiography)
  REQUIRE(window.document()->presetId() == "ct-mip");
  CHECK(sideMode(window, 0) == core::RenderMode::Mip);
  CHECK(sideMode(window, 1) == core::RenderMode::Mip);
  CHECK(window.document()->session().sides[0].stepVoxels == 0.5);

  QTest::keyClick(&window, Qt::Key_1, Qt::AltModifier); // Presets > CT skin and bone
  REQUIRE(window.document()->presetId() == "ct-skin-bone");
  const SideSettings defaults;
  for (int side = 0; side < 2; ++side) {
    INFO("side " << side);
    CHECK(sideMode(window, side) == core::RenderMode::Composite);
    CHECK(window.document()->session().sides[static_cast<std::size_t>(side)].stepVoxels == defaults.stepVoxels);
    CHECK(window.document()->session().sides[static_cast<std::size_t>(side)].shading.enabled); // the preset's own
  }
  CHECK(leftMode->currentData().toInt() == static_cast<int>(core::RenderMode::Composite));
  CHECK(rightMode->currentData().toInt() == static_cast<int>(core::RenderMode::Composite));
  CHECK(window.view()->scene().technique(Side::Right).mode == core::RenderMode::Composite);

  // One undo step back to CT MIP, mode included.
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  CHECK(sideMode(window, 0) == core::RenderMode::Mip);
  CHECK(sideMode(window, 1) == core::RenderMode::Mip);
}

TEST_CASE("a MinIP whose every ray is transparent says so in the view", "[ui][gl][first-sight]") {
  testing::app();
  WindowOptions o = testing::cpuWindowOptions();
  o.leftMode = o.rightMode = "minip";
  MainWindow window(o);
  showActive(window, {900, 600}, "generated:ramp:32");
  ComparisonView* view = window.view();
  QLabel* left = view->emptyHint(Side::Left);
  QLabel* right = view->emptyHint(Side::Right);
  REQUIRE(sideMode(window, 0) == core::RenderMode::MinIp);
  // A ramp's MinIP shows the ramp: no hint.
  QSignalSpy frames(view->viewport(), &VtkViewport::frameRendered);
  view->render();
  REQUIRE(testing::waitFor(frames, 30000));
  QTest::qWait(50);
  CHECK(testing::stddevOfLuma(view->grab(ScreenshotScope::LeftSide)) > 10.0);
  CHECK(left->isHidden());
  CHECK(right->isHidden());

  // Every value transparent: the MinIP is empty on both sides and each says why.
  TransferFunction clear = window.document()->session().transfer[0];
  for (int i = 0; i < static_cast<int>(clear.opacity().size()); ++i) {
    clear.moveOpacity(i, {clear.opacity()[static_cast<std::size_t>(i)].x, 0.0});
  }
  window.document()->setTransfer(TransferChoice::Front, clear);
  window.document()->setTransfer(TransferChoice::Back, clear);
  REQUIRE(waitUntil([&] { return left->isVisible() && right->isVisible(); }));
  CHECK(left->text().contains("MinIP of the whole volume sees only background"));
  CHECK(left->text().contains("transparent"));
  CHECK(left->geometry().right() <= view->viewport()->width() / 2);  // over its own side
  CHECK(right->geometry().left() >= view->viewport()->width() / 2);

  // The left side in composite (Page Up three times from minip in its picker): its note goes,
  // the right one stays.
  auto* leftMode = window.findChild<QComboBox*>("leftMode");
  REQUIRE(leftMode);
  while (leftMode->currentIndex() > 0) QTest::keyClick(leftMode, Qt::Key_PageUp);
  REQUIRE(sideMode(window, 0) == core::RenderMode::Composite);
  REQUIRE(waitUntil([&] { return left->isHidden(); }));
  CHECK(right->isVisible());
}

TEST_CASE("the head CT's MinIP is empty and says why", "[ui][gl][first-sight][data]") {
  const QString ct = QString(VOXLAB_SHARED_DATA) + "/ct/invesalius_cranium_ct.mhd";
  if (!QFileInfo::exists(ct)) {
    WARN("skipped: " << ct.toStdString() << " is absent");
    return;
  }
  testing::app();
  WindowOptions o = testing::cpuWindowOptions();
  o.leftMode = o.rightMode = "minip";
  o.rightMapper = "fixedpoint"; // VTK's mapper too: the note comes from the data, not the mapper
  MainWindow window(o);
  showActive(window, {800, 500}, ct);
  REQUIRE(waitUntil([&] { return window.view()->emptyHint(Side::Left)->isVisible() &&
                                 window.view()->emptyHint(Side::Right)->isVisible(); }));
  CHECK(window.view()->emptyHint(Side::Left)->text().contains("sees only air"));
}
