// The 3D views' orientation marker and colour legend (issue 11, item 5) under Xvfb, driven by
// the keys and buttons a user presses: O and C change what is drawn in the marker's corner and
// the legend's strip of both sides and nothing else, without a new frame from our mapper; they
// are remembered; the cube's faces come from the direction matrix; the legend spans the
// transfer function's range (in HU for CT); the standard-view buttons turn the camera; the
// editors' value ticks are the nice-ticks lists their labels fit. Plus the docs/ui.md
// screenshots of these views ([.overlay-docs], hidden from ctest).
#include "ComparisonView.h"
#include "Document.h"
#include "LevoyDock.h"
#include "LevoyTriangleEditor.h"
#include "MainWindow.h"
#include "TransferFunctionDock.h"
#include "TransferFunctionEditor.h"
#include "ViewLayoutArea.h"
#include "ViewOverlays.h"
#include "ui_test_helpers.h"
#include "vtk/RayCastMapper.h"

#include <catch2/catch.hpp>

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMouseEvent>
#include <QSettings>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

#include <vtkAnnotatedCubeActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>

#include <atomic>
#include <cstdio>

using namespace voxlab;
using namespace voxlab::testing;
using Catch::Matchers::WithinAbs;

namespace {
// Mean |difference| per channel, 8-bit levels: a region with the marker or legend drawn against
// the same region without differs by far more than kDrawn; regions they do not touch by less
// than kUntouched (the same full frame of our mapper, shown again).
constexpr double kDrawn = 8.0;
constexpr double kUntouched = 0.01;
// A turned cube against the same cube unturned (which differs by 0): its faces' letters and
// shading move; measured 7.7 from superior to anterior.
constexpr double kTurned = 3.0;

// A new user's settings, with the marker and legend on as for a user (the suite starts with
// them off, ui_test_helpers.h); off again afterwards.
struct ForgetOverlays {
  ForgetOverlays() {
    forget();
    ViewOverlays::setShownByDefault(true);
  }
  ~ForgetOverlays() {
    forget();
    ViewOverlays::setShownByDefault(false);
  }
  static void forget() {
    QSettings s;
    s.remove("view/orientationMarker");
    s.remove("view/colorLegend");
    s.remove("view/arrangement");
    s.remove("window/state");
    s.remove("view/converge"); // our frames stay put while the view rests
  }
};

void showActive(MainWindow& window, const QString& source) {
  REQUIRE(showAndLoad(window, {1280, 800}, source));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  REQUIRE(window.view()->waitForFullFrames(120000));
}

QImage frame(MainWindow& window) {
  REQUIRE(window.view()->waitForFullFrames(120000));
  return window.view()->grab(ScreenshotScope::WholeView);
}

// The view without the given rectangles (filled black in both), for "nothing else changed".
QImage without(QImage image, std::initializer_list<QRect> rects) {
  for (const QRect& r : rects) {
    for (int y = std::max(0, r.top() - 2); y <= std::min(image.height() - 1, r.bottom() + 2); ++y)
      for (int x = std::max(0, r.left() - 2); x <= std::min(image.width() - 1, r.right() + 2); ++x) image.setPixel(x, y, 0xff000000);
  }
  return image;
}

QAction* action(MainWindow& w, const char* name) {
  QAction* a = w.findChild<QAction*>(name);
  REQUIRE(a);
  return a;
}
} // namespace

TEST_CASE("O and C draw and hide the orientation marker and the colour legend in both views", "[ui][gl][overlays]") {
  app();
  ForgetOverlays forget;
  MainWindow window(cpuWindowOptions());
  showActive(window, "generated:sphere:32");
  ViewOverlays* overlays = window.overlays();
  REQUIRE(overlays);
  CHECK(overlays->markerShown()); // on for a new user
  CHECK(overlays->legendShown());
  CHECK(action(window, "actionOrientationMarker")->isChecked());
  CHECK(action(window, "actionColorLegend")->isChecked());
  const QRect marker[2] = {overlays->markerRect(Side::Left), overlays->markerRect(Side::Right)};
  // The legend's labels and outline reach a few pixels past its rectangle: exclude a margin.
  const QRect legend[2] = {overlays->legendRect(Side::Left).adjusted(-8, -8, 8, 8),
                           overlays->legendRect(Side::Right).adjusted(-8, -8, 8, 8)};
  INFO("marker rects " << marker[0].x() << "," << marker[0].y() << " " << marker[0].width() << " / " << marker[1].x());
  REQUIRE(marker[0].width() >= 60);
  REQUIRE(legend[0].height() > 100);

  // Our mapper computes no new frame for them: count its jobs from here on.
  std::atomic<int> jobs{0};
  RayCastMapper* ours[2];
  for (int i = 0; i < 2; ++i) {
    ours[i] = RayCastMapper::SafeDownCast(window.view()->scene().mapper(static_cast<Side>(i)));
    REQUIRE(ours[i]);
    ours[i]->SetFrameJobHookForTesting([&jobs](const std::atomic<bool>&) { ++jobs; });
  }
  const std::uint64_t key[2] = {ours[0]->GetShownFrameKey(), ours[1]->GetShownFrameKey()};
  const QImage both = frame(window);
  const int before = jobs.load();

  QTest::keyClick(&window, Qt::Key_O);
  CHECK_FALSE(overlays->markerShown());
  CHECK_FALSE(action(window, "actionOrientationMarker")->isChecked());
  const QImage noMarker = frame(window);
  for (int i = 0; i < 2; ++i) {
    INFO("side " << i << ": marker corner differs by " << meanAbsDiff(both.copy(marker[i]), noMarker.copy(marker[i])));
    CHECK(meanAbsDiff(both.copy(marker[i]), noMarker.copy(marker[i])) > kDrawn);
    CHECK(ours[i]->GetShownFrameKey() == key[i]);
    CHECK(ours[i]->GetShownFrameFull());
  }
  CHECK(meanAbsDiff(without(both, {marker[0], marker[1]}), without(noMarker, {marker[0], marker[1]})) < kUntouched);

  QTest::keyClick(&window, Qt::Key_C);
  CHECK_FALSE(overlays->legendShown());
  const QImage bare = frame(window);
  for (int i = 0; i < 2; ++i) {
    INFO("side " << i << ": legend strip differs by " << meanAbsDiff(noMarker.copy(legend[i]), bare.copy(legend[i])));
    CHECK(meanAbsDiff(noMarker.copy(legend[i]), bare.copy(legend[i])) > kDrawn);
  }
  CHECK(meanAbsDiff(without(noMarker, {legend[0], legend[1]}), without(bare, {legend[0], legend[1]})) < kUntouched);

  // Back on: the same pixels as at first; and all along the same full frames, none computed.
  QTest::keyClick(&window, Qt::Key_O);
  QTest::keyClick(&window, Qt::Key_C);
  CHECK(meanAbsDiff(both, frame(window)) < kUntouched);
  CHECK(jobs.load() == before);
  for (int i = 0; i < 2; ++i) CHECK(ours[i]->GetShownFrameKey() == key[i]);

  // Turning the camera turns the cube: the marker corner changes with the view.
  // (The sphere opens looking down z, as Superior does: Anterior is another view.)
  QTest::keyClick(&window, Qt::Key_1, Qt::ControlModifier | Qt::AltModifier); // anterior
  const QImage fromFront = frame(window);
  CHECK(meanAbsDiff(both.copy(marker[0]), fromFront.copy(marker[0])) > kTurned);

  // Not interactive: a drag that starts on the marker turns the camera, it does not move the marker.
  {
    VtkViewport* vp = window.view()->viewport();
    const double dpr = vp->devicePixelRatioF();
    const QPoint start = (QPointF(marker[0].center()) / dpr).toPoint();
    double dirBefore[3], dirAfter[3], viewport[4], viewportAfter[4];
    window.view()->scene().camera()->GetDirectionOfProjection(dirBefore);
    overlays->marker(Side::Left)->GetViewport(viewport);
    QTest::mousePress(vp, Qt::LeftButton, {}, start);
    for (int step = 1; step <= 4; ++step) {
      QMouseEvent move(QEvent::MouseMove, QPointF(start - QPoint(12 * step, 6 * step)), vp->mapToGlobal(QPointF(start - QPoint(12 * step, 6 * step))),
                       Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(vp, &move);
    }
    QTest::mouseRelease(vp, Qt::LeftButton, {}, start - QPoint(48, 24));
    window.view()->scene().camera()->GetDirectionOfProjection(dirAfter);
    overlays->marker(Side::Left)->GetViewport(viewportAfter);
    CHECK(std::abs(dirAfter[0] - dirBefore[0]) + std::abs(dirAfter[1] - dirBefore[1]) + std::abs(dirAfter[2] - dirBefore[2]) > 0.05);
    for (int k = 0; k < 4; ++k) CHECK(viewportAfter[k] == viewport[k]);
  }

  // One view (Ctrl+1): the left marker moves to the whole view's corner, the right one is gone.
  QTest::keyClick(&window, Qt::Key_1, Qt::ControlModifier);
  REQUIRE(window.view()->layout() == ViewLayout::Single);
  CHECK(overlays->marker(Side::Left)->GetEnabled());
  CHECK_FALSE(overlays->marker(Side::Right)->GetEnabled());
  CHECK(overlays->markerRect(Side::Left).right() > marker[1].left());
  QTest::keyClick(&window, Qt::Key_2, Qt::ControlModifier);
  for (int i = 0; i < 2; ++i) ours[i]->SetFrameJobHookForTesting({});
}

TEST_CASE("the marker and legend toggles are remembered by the next window", "[ui][gl][overlays]") {
  app();
  ForgetOverlays forget;
  {
    MainWindow window(cpuWindowOptions());
    showActive(window, "generated:sphere:16");
    QTest::keyClick(&window, Qt::Key_O);
    QTest::keyClick(&window, Qt::Key_C);
    CHECK(QSettings().value("view/orientationMarker").toBool() == false);
    CHECK(QSettings().value("view/colorLegend").toBool() == false);
  }
  MainWindow again(cpuWindowOptions());
  showActive(again, "generated:sphere:16");
  CHECK_FALSE(again.overlays()->markerShown());
  CHECK_FALSE(again.overlays()->legendShown());
  CHECK_FALSE(action(again, "actionOrientationMarker")->isChecked());
  CHECK_FALSE(again.overlays()->marker(Side::Left)->GetEnabled());
  CHECK_FALSE(again.overlays()->legend(Side::Left)->GetVisibility());
  QTest::keyClick(&again, Qt::Key_C);
  CHECK(QSettings().value("view/colorLegend").toBool());
  CHECK(again.overlays()->legend(Side::Right)->GetVisibility());
}

TEST_CASE("the cube's faces name the patient directions of the data's axes", "[ui][gl][overlays]") {
  app();
  ForgetOverlays forget;
  MainWindow window(cpuWindowOptions());
  showActive(window, "generated:sphere:16");
  vtkAnnotatedCubeActor* cube = window.overlays()->cube(Side::Left);
  // The identity direction: RAS, i to the right, j to the front, k up.
  CHECK(std::string(cube->GetXPlusFaceText()) == "R");
  CHECK(std::string(cube->GetXMinusFaceText()) == "L");
  CHECK(std::string(cube->GetYPlusFaceText()) == "A");
  CHECK(std::string(cube->GetYMinusFaceText()) == "P");
  CHECK(std::string(cube->GetZPlusFaceText()) == "S");
  CHECK(std::string(cube->GetZMinusFaceText()) == "I");

  // Turned 90 degrees about z (i anterior, j to the left), then 45 degrees: oblique letters.
  struct Case {
    double d[9];
    const char *xp, *xm, *yp, *ym;
  };
  const double h = std::sqrt(0.5);
  for (const Case& c : {Case{{0, -1, 0, 1, 0, 0, 0, 0, 1}, "A", "P", "L", "R"},
                        Case{{h, -h, 0, h, h, 0, 0, 0, 1}, "RA", "LP", "LA", "RP"}}) {
    LoadedVolume v = window.document()->volume();
    vtkNew<vtkImageData> turned;
    turned->DeepCopy(v.image);
    turned->SetDirectionMatrix(c.d);
    v.image = turned;
    window.document()->setVolume(v);
    CHECK(std::string(cube->GetXPlusFaceText()) == c.xp);
    CHECK(std::string(cube->GetXMinusFaceText()) == c.xm);
    CHECK(std::string(cube->GetYPlusFaceText()) == c.yp);
    CHECK(std::string(cube->GetYMinusFaceText()) == c.ym);
    CHECK(std::string(cube->GetZPlusFaceText()) == "S");
    // The cube is turned as the data is: its +x face looks where index axis i runs.
    const double face[4] = {1, 0, 0, 0};
    double world[4];
    cube->GetUserMatrix()->MultiplyPoint(face, world);
    CHECK_THAT(world[0], WithinAbs(c.d[0], 1e-12));
    CHECK_THAT(world[1], WithinAbs(c.d[3], 1e-12));
    CHECK_THAT(world[2], WithinAbs(c.d[6], 1e-12));
  }
}

TEST_CASE("the legend spans each side's transfer function, in HU for CT", "[ui][gl][overlays]") {
  app();
  ForgetOverlays forget;
  MainWindow window(cpuWindowOptions());
  showActive(window, "generated:sphere:16");
  Document* doc = window.document();
  auto check = [&](const char* title) {
    for (int i = 0; i < 2; ++i) {
      const Session& s = doc->session();
      const TransferFunction& tf = s.tf(s.sides[static_cast<std::size_t>(i)].frontTransfer);
      vtkScalarBarActor* legend = window.overlays()->legend(static_cast<Side>(i));
      const double* range = legend->GetLookupTable()->GetRange();
      INFO("side " << i << " legend " << range[0] << " .. " << range[1] << ", function " << tf.lo() << " .. " << tf.hi());
      CHECK_THAT(range[0], WithinAbs(tf.lo(), 1e-9));
      CHECK_THAT(range[1], WithinAbs(tf.hi(), 1e-9));
      CHECK(std::string(legend->GetTitle()) == title);
      // Its colours are the function's (VTK's evaluation of the same points).
      for (double t : {0.0, 0.3, 0.5, 0.9, 1.0}) {
        const double x = tf.lo() + t * (tf.hi() - tf.lo());
        double rgb[3];
        legend->GetLookupTable()->GetColor(x, rgb);
        const ColorPoint c = tf.colorAt(x);
        CHECK_THAT(rgb[0], WithinAbs(c.r, 2e-3));
        CHECK_THAT(rgb[1], WithinAbs(c.g, 2e-3));
        CHECK_THAT(rgb[2], WithinAbs(c.b, 2e-3));
      }
    }
  };
  check("value");
  // A function with a narrower colour ramp: the legend still covers the whole range.
  Session s = doc->session();
  TransferFunction& tf = s.tf(TransferChoice::Front);
  const double lo = tf.lo(), hi = tf.hi();
  tf.insertColor({lo + 0.4 * (hi - lo), 1, 0, 0});
  tf.insertColor({lo + 0.6 * (hi - lo), 0, 0, 1});
  doc->setSession(s);
  check("value");

  // CT (int16 with air): HU.
  vtkNew<vtkImageData> ct;
  ct->SetDimensions(12, 12, 8);
  ct->AllocateScalars(VTK_SHORT, 1);
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) *static_cast<short*>(ct->GetScalarPointer(i, j, k)) = static_cast<short>(-1000 + 150 * i);
  LoadedVolume v = doc->volume();
  v.image = ct;
  v.info.scalarType = "short";
  v.info.dims[0] = v.info.dims[1] = 12;
  v.info.dims[2] = 8;
  v.info.range[0] = -1000;
  v.info.range[1] = 650;
  doc->setVolume(v);
  check("HU");
}

TEST_CASE("the standard-view buttons turn the camera as Ctrl+Alt+1..6 do", "[ui][gl][overlays][views]") {
  app();
  ForgetOverlays forget;
  MainWindow window(cpuWindowOptions());
  showActive(window, "generated:sphere:16");
  QToolBar* bar = window.overlays()->toolBar();
  REQUIRE(bar);
  REQUIRE(bar->isVisible());
  struct Expect {
    const char* action;
    const char* letter;
    double dop[3];
  };
  for (const Expect& e : {Expect{"actionViewAnterior", "A", {0, -1, 0}}, Expect{"actionViewPosterior", "P", {0, 1, 0}},
                          Expect{"actionViewLeft", "L", {1, 0, 0}}, Expect{"actionViewRight", "R", {-1, 0, 0}},
                          Expect{"actionViewSuperior", "S", {0, 0, -1}}, Expect{"actionViewInferior", "I", {0, 0, 1}}}) {
    QAction* a = action(window, e.action);
    auto* button = qobject_cast<QToolButton*>(bar->widgetForAction(a));
    REQUIRE(button);
    CHECK(button->text() == e.letter);
    CHECK(button->toolTip().contains(a->shortcut().toString(QKeySequence::NativeText)));
    QTest::mouseClick(button, Qt::LeftButton);
    double dop[3];
    window.view()->scene().camera()->GetDirectionOfProjection(dop);
    INFO(e.action);
    for (int k = 0; k < 3; ++k) CHECK_THAT(dop[k], WithinAbs(e.dop[k], 1e-9));
  }
  // The toggles are on the bar too.
  auto* cube = qobject_cast<QToolButton*>(bar->widgetForAction(action(window, "actionOrientationMarker")));
  REQUIRE(cube);
  QTest::mouseClick(cube, Qt::LeftButton);
  CHECK_FALSE(window.overlays()->markerShown());
  QTest::mouseClick(cube, Qt::LeftButton);
  CHECK(window.overlays()->markerShown());
}

namespace {
// Each label inside the widget, after the previous one with a gap, and drawn: the pixels where
// it says hold text (pixels that differ from the background behind the label's middle row).
template <class Editor>
void checkAxis(Editor* editor, const std::vector<Tick>& ticks, QRectF (Editor::*rectOf)(const Tick&) const, bool vertical) {
  REQUIRE(ticks.size() >= 2);
  const QImage shot = editor->grab().toImage();
  const double dpr = editor->devicePixelRatioF();
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const QRectF r = (editor->*rectOf)(ticks[i]);
    INFO("tick " << ticks[i].label << " at " << r.x() << "," << r.y() << " " << r.width() << "x" << r.height());
    CHECK(QRectF(editor->rect()).contains(r));
    if (i > 0) {
      const QRectF prev = (editor->*rectOf)(ticks[i - 1]);
      CHECK_FALSE(prev.intersects(r));
      if (vertical) CHECK(r.bottom() <= prev.top());
      else CHECK(r.left() >= prev.right());
    }
    int ink = 0;
    const QRect px = QRectF(r.topLeft() * dpr, r.size() * dpr).toAlignedRect().intersected(shot.rect());
    const QRgb bg = shot.pixel(std::max(0, px.left() - 1), px.center().y());
    for (int y = px.top(); y <= px.bottom(); ++y)
      for (int x = px.left(); x <= px.right(); ++x) ink += std::abs(qGray(shot.pixel(x, y)) - qGray(bg)) > 60;
    CHECK(ink >= 3);
  }
}
} // namespace

TEST_CASE("the editors' value ticks: nice values whose labels never overlap", "[ui][gl][overlays][ticks]") {
  app();
  ForgetOverlays forget;
  MainWindow window(cpuWindowOptions());
  showActive(window, "generated:sphere:32");
  window.transferDock()->raise();
  QApplication::processEvents();
  auto* tf = window.transferDock()->findChild<TransferFunctionEditor*>();
  REQUIRE(tf);
  REQUIRE(tf->isVisible());
  const TransferFunction& f = tf->function();
  for (int width : {420, 260, 180}) {
    tf->resize(width, 200);
    QApplication::processEvents();
    const std::vector<Tick> ticks = tf->valueTicks();
    INFO("width " << width << ", " << ticks.size() << " ticks over " << f.lo() << " .. " << f.hi());
    // The nice-ticks list for the bar's width and this font (app/NiceTicks is tested exactly).
    const QFontMetricsF fm(tf->font());
    const std::vector<Tick> expected =
        fitTicks(f.lo(), f.hi(), tf->colorPointPos(f.hi()).x() - tf->colorPointPos(f.lo()).x(),
                 [&](const std::string& s) { return fm.horizontalAdvance(QString::fromStdString(s)); }, 1.5 * fm.averageCharWidth());
    REQUIRE(ticks.size() == expected.size());
    for (std::size_t i = 0; i < ticks.size(); ++i) CHECK(ticks[i].label == expected[i].label);
    checkAxis(tf, ticks, &TransferFunctionEditor::valueLabelRect, false);
    // A tick sits where the editor draws that value.
    CHECK_THAT(tf->colorPointPos(ticks[1].value).x(), WithinAbs(tf->colorPointPos(f.lo()).x() + ticks[1].position, 1e-6));
  }

  window.levoyDock()->raise();
  QApplication::processEvents();
  auto* levoy = window.levoyDock()->findChild<LevoyTriangleEditor*>();
  REQUIRE(levoy);
  levoy->resize(360, 240);
  QApplication::processEvents();
  checkAxis(levoy, levoy->valueTicks(), &LevoyTriangleEditor::valueLabelRect, false);
  checkAxis(levoy, levoy->gradientTicks(), &LevoyTriangleEditor::gradientLabelRect, true);
  CHECK(levoy->gradientTicks().front().value == 0.0);
}

// Not a test: the docs/ui.md screenshots of the 3D + three slices layout with the orientation
// marker and legend, the window at 1280x800. Run it as docs/ui.md says.
TEST_CASE("docs/ui.md screenshots of the marker, legend and layouts", "[.overlay-docs]") {
  app();
  ForgetOverlays forget;
  const QByteArray env = qgetenv("VOXLAB_DOCS_OUT");
  const QString dir = env.isEmpty() ? QString::fromUtf8(VOXLAB_TEST_OUTPUT) + "/docs" : QString::fromUtf8(env);
  QDir().mkpath(dir);
  QSettings().remove("window/geometry");
  MainWindow window(cpuWindowOptions());
  showActive(window, QString()); // the head CT, or Marschner-Lobb when it is missing
  REQUIRE(window.document()->applyPreset("ct-skin-bone"));
  QTest::keyClick(&window, Qt::Key_1, Qt::ControlModifier | Qt::AltModifier); // anterior
  window.view()->orbit(-30, 10);
  auto save = [&](QImage image, const QString& name) {
    const QString path = dir + "/" + name;
    REQUIRE(image.save(path, "PNG", 9));
    std::printf("wrote %s (%dx%d, %lld bytes)\n", qPrintable(path), image.width(), image.height(),
                static_cast<long long>(QFileInfo(path).size()));
  };
  REQUIRE(window.view()->waitForFullFrames(600000));
  save(window.view()->grab(ScreenshotScope::WholeView), "view-overlays.png");
  QTest::keyClick(&window, Qt::Key_L, Qt::ControlModifier);
  REQUIRE(window.layoutArea()->arrangement() == ViewArrangement::ThreeDAndSlices);
  QTest::qWait(400); // the slice views draw, the 3D views redraw once
  REQUIRE(window.view()->waitForFullFrames(600000));
  QApplication::processEvents();
  save(window.grab().toImage(), "layout-3d-slices.png");
}
