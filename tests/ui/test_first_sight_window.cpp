// First sight in the window (issue 11, item 3): a side switched to MIP in its picker shows the
// data's grey window, the slab check box clips both sides' mappers around the cutting plane,
// and the note over an empty whole-volume MinIP comes and goes with the data's facts.
#include "ComparisonView.h"
#include "Document.h"
#include "GreyWindow.h"
#include "MainWindow.h"
#include "Slab.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>

#include <QCheckBox>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSettings>
#include <QTest>

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkVolumeMapper.h>
#include <vtkVolumeProperty.h>
#include <vtkXMLImageDataWriter.h>

#include <functional>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
// generated:ramp:32's projection window (tests/app/test_first_sight_looks.cpp derives it).
constexpr double kRampBottom = 0.32 / 256.0, kRampTop = 255.84 / 256.0;

bool waitUntil(const std::function<bool()>& done, int ms = 30000) {
  for (int waited = 0; waited < ms; waited += 20) {
    if (done()) return true;
    QTest::qWait(20);
  }
  return done();
}

void showActive(MainWindow& window, const QString& source, const WindowOptions&) {
  REQUIRE(testing::showAndLoad(window, {1280, 800}, source));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
}

QCheckBox* slabBox(MainWindow& window) {
  auto* dock = window.findChild<QDockWidget*>("CutPlaneDock");
  REQUIRE(dock);
  dock->show();
  dock->raise();
  auto* box = window.findChild<QCheckBox*>("slabEnabled");
  REQUIRE(box);
  REQUIRE(waitUntil([&] { return box->isVisible(); }));
  return box;
}

int planeCount(vtkVolumeMapper* m) { return m->GetClippingPlanes() ? m->GetClippingPlanes()->GetNumberOfItems() : 0; }

// A CT-like sphere of 40 HU in air (-1000 HU), 32^3, written where the window can open it.
QString airSphereFile() {
  const QString path = QString::fromUtf8(VOXLAB_TEST_OUTPUT) + "/air-sphere.vti";
  vtkNew<vtkImageData> image;
  image->SetDimensions(32, 32, 32);
  vtkNew<vtkShortArray> a;
  a->SetNumberOfValues(32 * 32 * 32);
  vtkIdType i = 0;
  for (int z = 0; z < 32; ++z)
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x, ++i) {
        const double d2 = (x - 15.5) * (x - 15.5) + (y - 15.5) * (y - 15.5) + (z - 15.5) * (z - 15.5);
        a->SetValue(i, d2 < 100 ? 40 : -1000);
      }
  a->SetName("scalars");
  image->GetPointData()->SetScalars(a);
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetFileName(path.toStdString().c_str());
  w->SetInputData(image);
  REQUIRE(w->Write() == 1);
  return path;
}
} // namespace

TEST_CASE("a side switched to MIP in its picker shows the data's grey window, and back in composite the preset's",
          "[ui][gl][first-sight]") {
  testing::app();
  const WindowOptions o = testing::cpuWindowOptions();
  MainWindow window(o);
  showActive(window, "generated:ramp:32", o);
  auto* leftMode = window.findChild<QComboBox*>("leftMode");
  REQUIRE(leftMode);
  const TransferFunction composite = window.document()->session().tf(TransferChoice::Front);

  QTest::keyClick(leftMode, Qt::Key_PageDown); // composite -> mip (as test_controls.cpp's picker test)
  REQUIRE(window.document()->session().sides[0].mode == core::RenderMode::Mip);
  const TransferFunction& grey = window.document()->session().tf(TransferChoice::Front);
  REQUIRE(grey.color().size() == 2);
  CHECK_THAT(grey.color().front().x, WithinAbs(kRampBottom, 1e-6));
  CHECK_THAT(grey.color().back().x, WithinAbs(kRampTop, 1e-6));
  CHECK(grey.color().front().r == 0.0);
  CHECK(grey.color().back().r == 1.0);
  // What the left mapper renders with: the same two nodes in VTK's function.
  vtkColorTransferFunction* vtkColor = window.view()->scene().property(Side::Left)->GetRGBTransferFunction(0);
  REQUIRE(vtkColor->GetSize() == 2);
  double node[6];
  vtkColor->GetNodeValue(0, node);
  CHECK_THAT(node[0], WithinAbs(kRampBottom, 1e-6));
  vtkColor->GetNodeValue(1, node);
  CHECK_THAT(node[0], WithinAbs(kRampTop, 1e-6));
  CHECK(node[1] == 1.0);

  QTest::keyClick(leftMode, Qt::Key_PageUp); // back to composite: nobody edited the window
  REQUIRE(window.document()->session().sides[0].mode == core::RenderMode::Composite);
  CHECK(window.document()->session().tf(TransferChoice::Front) == composite);
}

TEST_CASE("the slab check box clips both sides' mappers at the plane's point +- half the thickness",
          "[ui][gl][first-sight][slab]") {
  testing::app();
  QSettings().remove("slab/thickness"); // the data's default thickness, not a previous run's
  WindowOptions o = testing::cpuWindowOptions();
  o.rightMapper = "fixedpoint"; // VTK's mapper honours the planes natively
  MainWindow window(o);
  showActive(window, "generated:ramp:32", o);
  QCheckBox* box = slabBox(window);
  auto* thickness = window.findChild<QDoubleSpinBox*>("slabThickness");
  REQUIRE(thickness);
  CHECK_THAT(thickness->value(), WithinAbs(kDefaultSlabShare * 31, 0.05)); // not CT: a tenth of 31 voxels
  // The spin box keeps its maximum at its own decimals (QDoubleSpinBox rounds): 53.69 -> 53.7.
  CHECK_THAT(thickness->maximum(), WithinAbs(maxSlabThickness(window.document()->volume().info),
                                             0.5 * std::pow(10.0, -thickness->decimals()) + 1e-9));

  auto check = [&](double mm) {
    for (Side side : {Side::Left, Side::Right}) {
      INFO("side " << static_cast<int>(side) << ", thickness " << mm);
      vtkVolumeMapper* m = window.view()->scene().mapper(side);
      REQUIRE(planeCount(m) == 2);
      double z[2], nz[2];
      for (int i = 0; i < 2; ++i) {
        auto* p = m->GetClippingPlanes()->GetItem(i);
        z[i] = p->GetOrigin()[2];
        nz[i] = p->GetNormal()[2];
        CHECK_THAT(p->GetOrigin()[0], WithinAbs(15.5, 1e-9)); // the volume's centre, plane along z
      }
      CHECK_THAT(std::min(z[0], z[1]), WithinAbs(15.5 - mm / 2, 1e-9));
      CHECK_THAT(std::max(z[0], z[1]), WithinAbs(15.5 + mm / 2, 1e-9));
      CHECK(nz[z[0] < z[1] ? 0 : 1] == 1.0); // the lower plane keeps what lies above it
      CHECK(nz[z[0] < z[1] ? 1 : 0] == -1.0);
    }
  };
  REQUIRE(planeCount(window.view()->scene().mapper(Side::Left)) == 0);
  QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
  REQUIRE(window.document()->session().slab.enabled);
  check(thickness->value());

  thickness->setFocus();
  thickness->selectAll(); // the number, not the " mm"
  QTest::keyClicks(thickness, "6");
  QTest::keyClick(thickness, Qt::Key_Return);
  REQUIRE(window.document()->session().slab.thickness == 6.0);
  check(6.0);
  CHECK(QSettings().value("slab/thickness").toDouble() == 6.0);

  // The slab follows the plane: an offset moves both planes.
  auto* offset = window.findChild<QDoubleSpinBox*>("planeOffset");
  REQUIRE(offset);
  offset->setFocus();
  offset->selectAll();
  QTest::keyClicks(offset, "4");
  QTest::keyClick(offset, Qt::Key_Return);
  REQUIRE(window.document()->session().plane.offset == 4.0);
  {
    vtkVolumeMapper* m = window.view()->scene().mapper(Side::Right);
    REQUIRE(planeCount(m) == 2);
    const double a = m->GetClippingPlanes()->GetItem(0)->GetOrigin()[2], b = m->GetClippingPlanes()->GetItem(1)->GetOrigin()[2];
    CHECK_THAT(std::min(a, b), WithinAbs(19.5 - 3, 1e-9));
    CHECK_THAT(std::max(a, b), WithinAbs(19.5 + 3, 1e-9));
  }

  auto* undo = window.findChild<QAction*>("actionUndo");
  REQUIRE(undo);
  undo->trigger(); // the offset, then the thickness: each its own step
  CHECK(window.document()->session().plane.offset == 0.0);
  undo->trigger();
  CHECK(window.document()->session().slab.thickness != 6.0);
  CHECK(window.document()->session().slab.enabled);
  QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
  CHECK_FALSE(window.document()->session().slab.enabled);
  CHECK(planeCount(window.view()->scene().mapper(Side::Left)) == 0);
  CHECK(planeCount(window.view()->scene().mapper(Side::Right)) == 0);
  QSettings().remove("slab/thickness");
}

TEST_CASE("the note over a MinIP of the whole volume comes with air on its faces and goes with a slab",
          "[ui][gl][first-sight][slab]") {
  testing::app();
  QSettings().remove("slab/thickness");
  WindowOptions o = testing::cpuWindowOptions();
  o.leftMode = o.rightMode = "minip";
  o.rightMapper = "fixedpoint";
  MainWindow window(o);
  showActive(window, airSphereFile(), o);
  ComparisonView* view = window.view();
  QLabel* left = view->emptyHint(Side::Left);
  QLabel* right = view->emptyHint(Side::Right);
  REQUIRE(waitUntil([&] { return left->isVisible() && right->isVisible(); }));
  CHECK(left->text().contains("MinIP of the whole volume sees only air"));
  CHECK(left->text().contains("slab"));

  QCheckBox* box = slabBox(window);
  QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
  REQUIRE(window.document()->session().slab.enabled);
  CHECK(waitUntil([&] { return left->isHidden() && right->isHidden(); }));
  QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
  CHECK(waitUntil([&] { return left->isVisible() && right->isVisible(); }));

  // Giving air some opacity makes the MinIP show it: no note.
  TransferFunction tf = window.document()->session().tf(TransferChoice::Front);
  tf.insertOpacity({-1000.0, 0.5});
  window.document()->setTransfer(TransferChoice::Front, tf);
  CHECK(waitUntil([&] { return left->isHidden() && right->isHidden(); }));
}
