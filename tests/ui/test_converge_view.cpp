// Converge While Still in the window (issue 12 item 4): Ctrl+R turns it on for our side and
// persists, the resting view then accumulates the frames the settings allow with the status
// bar saying so, and Ctrl+R again turns it off.
#include <vtkSMPTools.h> // before Qt's `emit`

#include "ComparisonView.h"
#include "MainWindow.h"
#include "ui_test_helpers.h"
#include "vtk/RayCastMapper.h"

#include <catch2/catch.hpp>

#include <QLabel>
#include <QSettings>
#include <QTest>

using namespace voxlab;
using namespace voxlab::testing;

TEST_CASE("converge while still: Ctrl+R accumulates frames on our side and persists", "[ui][gl][converge]") {
  app();
  QSettings s;
  s.setValue("view/converge", false);
  s.setValue("view/convergeFrames", 6);
  s.setValue("view/convergeThreshold", 0.0); // every frame up to the count
  {
    MainWindow window(cpuWindowOptions());
    REQUIRE(showAndLoad(window, {900, 600}, "generated:marschner-lobb:48"));
    window.view()->setLayout(ViewLayout::Single);
    auto* ours = RayCastMapper::SafeDownCast(window.view()->scene().mapper(Side::Left));
    REQUIRE(ours != nullptr);
    CHECK_FALSE(ours->GetConverge());
    REQUIRE(window.view()->waitForFullFrames(120000));
    window.activateWindow();
    REQUIRE(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_R, Qt::ControlModifier);
    CHECK(ours->GetConverge());
    CHECK(QSettings().value("view/converge").toBool());
    // The frames arrive by themselves (each finished job posts a re-render).
    CHECK(QTest::qWaitFor([&] { return ours->GetConvergedFrames() == 6; }, 120000));
    CHECK(QTest::qWaitFor([&] { return !ours->IsFramePending(); }, 120000));
    CHECK_FALSE(ours->IsConverging());
    CHECK(ours->GetConvergedFrames() == 6); // the count caps it
    auto* stats = window.findChild<QLabel*>("frameStats");
    REQUIRE(stats != nullptr);
    CHECK(QTest::qWaitFor([&] { return stats->text().contains("converged 6 frames"); }, 10000));
    INFO("status: " << stats->text().toStdString());
    QTest::keyClick(&window, Qt::Key_R, Qt::ControlModifier);
    CHECK_FALSE(ours->GetConverge());
    CHECK_FALSE(QSettings().value("view/converge").toBool());
  }
  s.remove("view/converge");
  s.remove("view/convergeFrames");
  s.remove("view/convergeThreshold");
}
