// View > Standard Views: each of the six directions, by its Ctrl+Alt+digit shortcut as a user
// presses it, puts the 3D views' camera on that side of the volume with the stated up.
#include "ComparisonView.h"
#include "MainWindow.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QTest>

#include <vtkCamera.h>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

TEST_CASE("Ctrl+Alt+1 .. 6 show the volume from the six standard directions", "[ui][gl][views]") {
  testing::app();
  MainWindow window(testing::cpuWindowOptions());
  REQUIRE(testing::showAndLoad(window, {1280, 800}, "generated:sphere:32"));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  struct Expect {
    Qt::Key key;
    double dop[3], up[3]; // direction of projection (camera to focal point), view up
  };
  const Expect cases[] = {{Qt::Key_1, {0, -1, 0}, {0, 0, 1}}, {Qt::Key_2, {0, 1, 0}, {0, 0, 1}},
                          {Qt::Key_3, {1, 0, 0}, {0, 0, 1}},  {Qt::Key_4, {-1, 0, 0}, {0, 0, 1}},
                          {Qt::Key_5, {0, 0, -1}, {0, 1, 0}}, {Qt::Key_6, {0, 0, 1}, {0, 1, 0}}};
  for (const Expect& e : cases) {
    QTest::keyClick(&window, e.key, Qt::ControlModifier | Qt::AltModifier);
    QTest::qWait(20);
    double dop[3], up[3];
    vtkCamera* cam = window.view()->scene().camera();
    cam->GetDirectionOfProjection(dop);
    cam->GetViewUp(up);
    INFO("Ctrl+Alt+" << (e.key - Qt::Key_0));
    for (int a = 0; a < 3; ++a) {
      CHECK_THAT(dop[a], WithinAbs(e.dop[a], 1e-9));
      CHECK_THAT(up[a], WithinAbs(e.up[a], 1e-9));
    }
  }
  // R goes back to the volume's own first view (the sphere has no modality: down z).
  QTest::keyClick(&window, Qt::Key_R);
  QTest::qWait(20);
  double dop[3];
  window.view()->scene().camera()->GetDirectionOfProjection(dop);
  CHECK_THAT(dop[2], WithinAbs(-1.0, 1e-9));
}
