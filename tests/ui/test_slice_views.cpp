// Slice views and window/level (issue 11, item 4), driven with real key, wheel and mouse events
// under Xvfb: Ctrl+L switches to "3D + three slices" and back (remembered), the wheel and Page
// Up/Down step a slice by the expected count, a click puts the crosshair on the voxel under it in
// every view and in the 3D views, a right-drag changes window and level by the expected amounts,
// and the status bar reads the voxel under the mouse: its index, position and value, equal to the
// generated volume's analytic value (and HU on CT-like data, drawn with that window).
#include "ComparisonView.h"
#include "Crosshair3D.h"
#include "Document.h"
#include "MainWindow.h"
#include "SliceCursor.h"
#include "SlicePanel.h"
#include "SliceView.h"
#include "ViewLayoutArea.h"
#include "core/AnalyticField.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QRegularExpression>
#include <QSettings>
#include <QSplitter>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNew.h>

#include <cmath>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
constexpr int kN = 25; // generated volumes: 25^3 voxels, spacing 1, origin 0; centre voxel 12

void showActive(MainWindow& window, const QString& source) {
  REQUIRE(testing::showAndLoad(window, {1280, 800}, source));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
}

SliceView* sliceView(MainWindow& w, SliceOrientation o) { return w.layoutArea()->slices()->view(o); }

// Ctrl+L from the 3D layout, then until every slice view has drawn a frame.
void switchToSlices(MainWindow& window) {
  REQUIRE(window.layoutArea()->arrangement() == ViewArrangement::ThreeD);
  QTest::keyClick(&window, Qt::Key_L, Qt::ControlModifier);
  REQUIRE(window.layoutArea()->arrangement() == ViewArrangement::ThreeDAndSlices);
  for (SliceOrientation o : kSliceOrientations) {
    SliceView* v = sliceView(window, o);
    QSignalSpy drawn(v, &VtkViewport::frameRendered);
    v->requestRender();
    REQUIRE(testing::waitFor(drawn, 10000));
  }
}

// The widget pixel whose centre shows world point p, from the view's VTK camera alone: parallel
// scale = half the view's height in world units, and the screen axes the camera has.
QPoint pixelOf(SliceView* v, const Vec3& p) {
  vtkCamera* cam = v->camera();
  double fp[3], up[3], dop[3];
  cam->GetFocalPoint(fp);
  cam->GetViewUp(up);
  cam->GetDirectionOfProjection(dop);
  const double right[3] = {dop[1] * up[2] - dop[2] * up[1], dop[2] * up[0] - dop[0] * up[2], dop[0] * up[1] - dop[1] * up[0]};
  const double perPixel = 2.0 * cam->GetParallelScale() / v->height();
  double u = 0, w = 0;
  for (int a = 0; a < 3; ++a) {
    u += (p[static_cast<std::size_t>(a)] - fp[a]) * right[a];
    w += (p[static_cast<std::size_t>(a)] - fp[a]) * up[a];
  }
  return {static_cast<int>(std::lround(0.5 * v->width() - 0.5 + u / perPixel)),
          static_cast<int>(std::lround(0.5 * v->height() - 0.5 - w / perPixel))};
}

Vec3 at(int i, int j, int k) { return {double(i), double(j), double(k)}; } // spacing 1, origin 0

void wheel(QWidget* w, int delta) {
  const QPointF pos(w->width() / 2.0, w->height() / 2.0);
  QWheelEvent e(pos, w->mapToGlobal(pos), QPoint(), QPoint(0, delta), Qt::NoButton, Qt::NoModifier,
                Qt::NoScrollPhase, false);
  QApplication::sendEvent(w, &e);
}

void checkWorld(const Vec3& got, const Vec3& want) {
  INFO("got (" << got[0] << ", " << got[1] << ", " << got[2] << ")");
  for (std::size_t a = 0; a < 3; ++a) CHECK_THAT(got[a], WithinAbs(want[a], 1e-9));
}

QString readout(MainWindow& w) { return w.findChild<QLabel*>("sliceReadout")->text(); }

// The mouse moves over `view` with no button held, as the window system reports it (QTest's
// widget overload would move the X pointer and return before the event comes back).
void hover(MainWindow& w, SliceView* view, QPoint p) { QTest::mouseMove(w.windowHandle(), view->mapTo(&w, p)); }

struct ForgetArrangement {
  ForgetArrangement() { QSettings().remove("view/arrangement"); }
  ~ForgetArrangement() { QSettings().remove("view/arrangement"); }
};
} // namespace

TEST_CASE("Ctrl+L shows three slice views beside the 3D views, labelled from the direction, and is remembered",
          "[ui][gl][slices]") {
  testing::app();
  ForgetArrangement forget;
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, QString("generated:sphere:%1").arg(kN));
  ViewLayoutArea* area = window.layoutArea();
  CHECK(area->slices()->isHidden());
  CHECK_FALSE(area->crosshair3D().visible());
  switchToSlices(window);
  CHECK(area->slices()->isVisible());
  CHECK(window.view()->isVisible()); // the 3D views stay, beside the slices
  CHECK(window.view()->width() > area->slices()->width());
  for (SliceOrientation o : kSliceOrientations) {
    CHECK(sliceView(window, o)->isVisible());
    CHECK(sliceView(window, o)->height() > 100);
  }
  CHECK(readout(window).startsWith("crosshair voxel (12, 12, 12)"));
  CHECK(QSettings().value("view/arrangement").toString() == "3d-slices");

  // The crosshair is in both 3D views, at the centre voxel.
  REQUIRE(area->crosshair3D().visible());
  CHECK(area->crosshair3D().actor(0)->GetVisibility());
  CHECK(area->crosshair3D().actor(1)->GetVisibility());
  checkWorld(area->crosshair3D().centre(), at(12, 12, 12));

  // Radiological views of RAS data (identity direction): the letters and VTK's cameras agree.
  SliceView* axial = sliceView(window, SliceOrientation::Axial);
  SliceView* coronal = sliceView(window, SliceOrientation::Coronal);
  SliceView* sagittal = sliceView(window, SliceOrientation::Sagittal);
  auto edges = [](SliceView* v) { // left, right, top, bottom
    return v->annotation(6) + v->annotation(5) + v->annotation(7).trimmed() + v->annotation(4).trimmed();
  };
  CHECK(edges(axial) == "RLAP");
  CHECK(edges(coronal) == "RLSI");
  CHECK(edges(sagittal) == "APSI");
  CHECK(axial->annotation(2) == "Axial  k 12 / 24");
  double dop[3], up[3];
  axial->camera()->GetDirectionOfProjection(dop);
  axial->camera()->GetViewUp(up);
  CHECK_THAT(dop[2], WithinAbs(1.0, 1e-9)); // from the feet
  CHECK_THAT(up[1], WithinAbs(1.0, 1e-9));  // anterior up
  sagittal->camera()->GetDirectionOfProjection(dop);
  CHECK_THAT(dop[0], WithinAbs(1.0, 1e-9)); // from the patient's left
  CHECK(axial->camera()->GetParallelProjection());

  // A new window opens in the remembered layout; Ctrl+L there goes back to the 3D views alone.
  {
    MainWindow again(testing::cpuWindowOptions());
    CHECK(again.layoutArea()->arrangement() == ViewArrangement::ThreeDAndSlices);
    CHECK(again.findChild<QAction*>("actionLayoutSlices")->isChecked());
  }
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  QTest::keyClick(&window, Qt::Key_L, Qt::ControlModifier);
  CHECK(area->arrangement() == ViewArrangement::ThreeD);
  CHECK(area->slices()->isHidden());
  CHECK(readout(window).isEmpty());
  CHECK_FALSE(area->crosshair3D().actor(0)->GetVisibility());
  CHECK(window.findChild<QAction*>("actionLayout3D")->isChecked());
  CHECK(QSettings().value("view/arrangement").toString() == "3d");
  // The menu entry does the same.
  window.findChild<QAction*>("actionLayoutSlices")->trigger();
  CHECK(area->arrangement() == ViewArrangement::ThreeDAndSlices);
  window.findChild<QAction*>("actionLayout3D")->trigger();
}

TEST_CASE("the wheel and Page Up / Page Down step a view's slice by the expected count", "[ui][gl][slices]") {
  testing::app();
  ForgetArrangement forget;
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, QString("generated:sphere:%1").arg(kN));
  switchToSlices(window);
  SliceCursor* cursor = window.layoutArea()->cursor();
  SliceView* axial = sliceView(window, SliceOrientation::Axial);
  SliceView* coronal = sliceView(window, SliceOrientation::Coronal);
  SliceView* sagittal = sliceView(window, SliceOrientation::Sagittal);
  REQUIRE(cursor->voxel() == Index3{12, 12, 12});

  wheel(axial, 3 * 120); // three notches forward: three slices up
  CHECK(axial->sliceIndex() == 15);
  CHECK(axial->shownSlice() == 15);
  CHECK(cursor->voxel() == Index3{12, 12, 15});
  checkWorld(coronal->crosshairCentre(), at(12, 12, 15)); // the other views' crosshair follows
  checkWorld(window.layoutArea()->crosshair3D().centre(), at(12, 12, 15));
  CHECK(axial->annotation(2) == "Axial  k 15 / 24");
  wheel(axial, 60); // half notches (a high-resolution wheel) add up to one step
  CHECK(axial->sliceIndex() == 15);
  wheel(axial, 60);
  CHECK(axial->sliceIndex() == 16);

  axial->setFocus(Qt::OtherFocusReason);
  QTest::keyClick(axial, Qt::Key_PageDown);
  QTest::keyClick(axial, Qt::Key_PageDown);
  CHECK(axial->sliceIndex() == 14);
  QTest::keyClick(axial, Qt::Key_PageUp);
  CHECK(axial->sliceIndex() == 15);

  wheel(axial, -30 * 120); // past the first slice: stops there
  CHECK(axial->sliceIndex() == 0);
  CHECK(axial->shownSlice() == 0);
  wheel(sagittal, 2 * 120); // another view steps its own axis
  CHECK(cursor->voxel() == Index3{14, 12, 0});
  CHECK(sagittal->shownSlice() == 14);
  CHECK(coronal->sliceIndex() == 12);
}

TEST_CASE("a click puts the crosshair on the voxel under it, in every view and the 3D views", "[ui][gl][slices]") {
  testing::app();
  ForgetArrangement forget;
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, QString("generated:sphere:%1").arg(kN));
  switchToSlices(window);
  SliceCursor* cursor = window.layoutArea()->cursor();
  SliceView* axial = sliceView(window, SliceOrientation::Axial);
  SliceView* coronal = sliceView(window, SliceOrientation::Coronal);
  SliceView* sagittal = sliceView(window, SliceOrientation::Sagittal);
  const double voxelPixels = axial->height() / (2.0 * axial->camera()->GetParallelScale());
  INFO("a voxel is " << voxelPixels << " px");
  REQUIRE(voxelPixels > 4); // so the pixel chosen is well inside its voxel

  QTest::mouseClick(axial, Qt::LeftButton, {}, pixelOf(axial, at(5, 18, 12)));
  CHECK(cursor->voxel() == Index3{5, 18, 12});
  CHECK(sagittal->sliceIndex() == 5);
  CHECK(sagittal->shownSlice() == 5);
  CHECK(coronal->sliceIndex() == 18);
  checkWorld(axial->crosshairCentre(), at(5, 18, 12));
  checkWorld(window.layoutArea()->crosshair3D().centre(), at(5, 18, 12));

  // A drag carries it along; the slice the view shows stays.
  QTest::mousePress(axial, Qt::LeftButton, {}, pixelOf(axial, at(5, 18, 12)));
  QTest::mouseMove(axial, pixelOf(axial, at(12, 10, 12)));
  QTest::mouseMove(axial, pixelOf(axial, at(20, 3, 12)));
  QTest::mouseRelease(axial, Qt::LeftButton, {}, pixelOf(axial, at(20, 3, 12)));
  CHECK(cursor->voxel() == Index3{20, 3, 12});

  // In the coronal view a click sets i and k; j is the coronal slice.
  QTest::mouseClick(coronal, Qt::LeftButton, {}, pixelOf(coronal, at(7, 3, 2)));
  CHECK(cursor->voxel() == Index3{7, 3, 2});
  CHECK(axial->sliceIndex() == 2);
  checkWorld(sagittal->crosshairCentre(), at(7, 3, 2));
}

TEST_CASE("a right-drag sets window and level by the expected amounts, and so do the numbers", "[ui][gl][slices]") {
  testing::app();
  ForgetArrangement forget;
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, QString("generated:sphere:%1").arg(kN));
  switchToSlices(window);
  SliceCursor* cursor = window.layoutArea()->cursor();
  SliceView* axial = sliceView(window, SliceOrientation::Axial);
  const VolumeInfo& info = window.document()->volume().info;
  const double perPixel = (info.range[1] - info.range[0]) / kDragPixelsPerRange;
  const WindowLevel before = cursor->window();
  CHECK(before == defaultWindow(info));
  const Index3 crosshair = cursor->voxel();

  const QPoint start(axial->width() / 2, axial->height() / 2);
  QTest::mousePress(axial, Qt::RightButton, {}, start);
  QTest::mouseMove(axial, start + QPoint(40, -20));
  QTest::mouseMove(axial, start + QPoint(80, -40)); // right 80, up 40
  QTest::mouseRelease(axial, Qt::RightButton, {}, start + QPoint(80, -40));
  const WindowLevel after = cursor->window();
  CHECK_THAT(after.width, WithinAbs(before.width + 80 * perPixel, 1e-12));
  CHECK_THAT(after.level, WithinAbs(before.level + 40 * perPixel, 1e-12));
  CHECK(cursor->voxel() == crosshair); // the right button does not move the crosshair
  for (SliceOrientation o : kSliceOrientations) CHECK(sliceView(window, o)->shownWindow() == after);
  auto* width = window.findChild<QDoubleSpinBox*>("sliceWindow");
  auto* level = window.findChild<QDoubleSpinBox*>("sliceLevel");
  const double shown = std::pow(10.0, -width->decimals());
  CHECK_THAT(width->value(), WithinAbs(after.width, shown));
  CHECK_THAT(level->value(), WithinAbs(after.level, shown));
  CHECK(axial->annotation(0).startsWith("W "));

  // Typed numbers apply on Enter.
  level->setFocus(Qt::OtherFocusReason);
  QTest::keyClick(level, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(level, "0.25");
  QTest::keyClick(level, Qt::Key_Return);
  CHECK_THAT(cursor->window().level, WithinAbs(0.25, 1e-12));
  CHECK(axial->shownWindow().level == cursor->window().level);
  // The picker says "Custom" now; its first entry, Default, restores the data's window.
  auto* preset = window.findChild<QComboBox*>("sliceWindowPreset");
  CHECK(preset->count() == 1); // not CT: no CT windows
  CHECK(preset->currentIndex() == -1);
  preset->setFocus(Qt::OtherFocusReason);
  QTest::keyClick(preset, Qt::Key_Home);
  CHECK(cursor->window() == before);
  CHECK(preset->currentIndex() == 0);
}

TEST_CASE("the status bar reads the voxel under the mouse: index, mm and the generated volume's value",
          "[ui][gl][slices]") {
  testing::app();
  ForgetArrangement forget;
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, QString("generated:sphere:%1").arg(kN));
  switchToSlices(window);
  SliceView* axial = sliceView(window, SliceOrientation::Axial);
  SliceView* sagittal = sliceView(window, SliceOrientation::Sagittal);
  const QRegularExpression line("^voxel \\((\\d+), (\\d+), (\\d+)\\) · \\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\\) mm · ([-0-9.e]+)$");
  struct Probe {
    SliceView* view;
    int i, j, k;
  };
  for (const Probe& p : {Probe{axial, 5, 18, 12}, Probe{axial, 0, 24, 12}, Probe{sagittal, 12, 3, 21}}) {
    hover(window, p.view, pixelOf(p.view, at(p.i, p.j, p.k)));
    const QString text = readout(window);
    INFO(text.toStdString());
    const auto m = line.match(text);
    REQUIRE(m.hasMatch());
    CHECK(m.captured(1).toInt() == p.i);
    CHECK(m.captured(2).toInt() == p.j);
    CHECK(m.captured(3).toInt() == p.k);
    CHECK_THAT(m.captured(4).toDouble(), WithinAbs(p.i, 1e-9)); // spacing 1, origin 0
    CHECK_THAT(m.captured(6).toDouble(), WithinAbs(p.k, 1e-9));
    const double truth = core::evaluateField(core::AnalyticFieldKind::SphereDistance, core::nodeCoordinate(p.i, kN),
                                             core::nodeCoordinate(p.j, kN), core::nodeCoordinate(p.k, kN));
    CHECK_THAT(m.captured(7).toDouble(), WithinAbs(truth, 5e-6 * std::max(1.0, truth)));
  }
  // Away from the views the readout is the crosshair's voxel again.
  QEvent leave(QEvent::Leave);
  QApplication::sendEvent(sagittal, &leave);
  CHECK(readout(window).startsWith("crosshair voxel (12, 12, 12)"));
}

TEST_CASE("CT-like data reads in HU, opens with the soft-tissue window and draws with it", "[ui][gl][slices]") {
  testing::app();
  ForgetArrangement forget;
  // int16, 20 x 16 x 12 voxels of 0.8 x 0.8 x 2.5 mm, value -1000 + 40 i + 30 j + 40 k.
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  vtkNew<vtkImageData> image;
  image->SetDimensions(20, 16, 12);
  image->SetSpacing(0.8, 0.8, 2.5);
  image->AllocateScalars(VTK_SHORT, 1);
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 20; ++i)
        *static_cast<short*>(image->GetScalarPointer(i, j, k)) = static_cast<short>(-1000 + 40 * i + 30 * j + 40 * k);
  const QString path = dir.filePath("ct.mhd");
  vtkNew<vtkMetaImageWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.toUtf8().constData());
  writer->SetCompression(false);
  writer->Write();

  MainWindow window(testing::cpuWindowOptions());
  showActive(window, path);
  switchToSlices(window);
  SliceCursor* cursor = window.layoutArea()->cursor();
  REQUIRE(cursor->hounsfield());
  CHECK(cursor->voxel() == Index3{9, 7, 5});
  CHECK(cursor->window() == WindowLevel{400, 40});
  SliceView* axial = sliceView(window, SliceOrientation::Axial);

  hover(window, axial, pixelOf(axial, {3 * 0.8, 11 * 0.8, 5 * 2.5}));
  CHECK(readout(window) == "voxel (3, 11, 5) · (2.40, 8.80, 12.50) mm · -350 HU");

  // The slice is drawn with that window: voxel (12, 9, 5) holds -50 HU, 0.275 of the way up
  // the soft-tissue window [-160, 240].
  const Vec3 grey{12 * 0.8, 9 * 0.8, 5 * 2.5};
  hover(window, axial, pixelOf(axial, grey));
  CHECK(readout(window).endsWith("· -50 HU"));
  QImage frame = axial->grabFramebuffer();
  const QPoint px = pixelOf(axial, grey) * axial->devicePixelRatioF();
  CHECK(std::abs(qGray(frame.pixel(px)) - 0.275 * 255) <= 3);

  // The CT windows are offered; Bone (two down from Default) applies 1800/400 and redraws. Page
  // Down, not the arrows: those turn the 3D camera (View menu shortcuts) wherever the focus is.
  auto* preset = window.findChild<QComboBox*>("sliceWindowPreset");
  REQUIRE(preset->count() == 5);
  preset->setFocus(Qt::OtherFocusReason);
  QTest::keyClick(preset, Qt::Key_PageDown);
  QTest::keyClick(preset, Qt::Key_PageDown);
  CHECK(cursor->window() == WindowLevel{1800, 400});
  QSignalSpy drawn(axial, &VtkViewport::frameRendered);
  REQUIRE(testing::waitFor(drawn, 10000));
  frame = axial->grabFramebuffer();
  CHECK(std::abs(qGray(frame.pixel(px)) - (-50.0 + 500.0) / 1800.0 * 255) <= 3);
}

// Not a test: docs/ui.md's picture of the slice layout, at 1280x800 with the default docks — the
// default head CT (Marschner-Lobb when it is missing), the crosshair moved off the centre with a
// click in the axial view. Hidden from ctest ([.slice-docs]); run it as docs/ui.md says.
TEST_CASE("docs/ui.md screenshot of the slice views", "[.slice-docs]") {
  testing::app();
  ForgetArrangement forget;
  const QByteArray env = qgetenv("VOXLAB_DOCS_OUT");
  const QString dir = env.isEmpty() ? QString::fromUtf8(VOXLAB_TEST_OUTPUT) + "/docs" : QString::fromUtf8(env);
  QDir().mkpath(dir);
  QSettings().remove("window/geometry");
  QSettings().remove("window/state");
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, QString());
  switchToSlices(window);
  SliceView* axial = sliceView(window, SliceOrientation::Axial);
  QTest::mouseClick(axial, Qt::LeftButton, {}, QPoint(axial->width() * 3 / 5, axial->height() * 2 / 5));
  hover(window, axial, QPoint(axial->width() * 2 / 5, axial->height() / 2));
  QTest::qWait(400); // the 3D views redraw once after the crosshair moved
  QApplication::processEvents();
  const QString path = dir + "/slice-views.png";
  QImage image = window.grab().toImage();
  if (image.width() > 900) image = image.scaledToWidth(900, Qt::SmoothTransformation);
  REQUIRE(image.save(path, "PNG", 9));
  std::printf("wrote %s (%dx%d)\n", qPrintable(path), image.width(), image.height());
}
