// Smoke test of the docks under Xvfb: each dock is driven as a user would (mouse on the
// editors, the controls' values) and the rendered image must change; undo and redo restore
// the exact image; a saved session reopens to the same image and renders headless to it.
#include "ComparisonView.h"
#include "CutPlaneDock.h"
#include "CutPlaneWidget.h"
#include "Document.h"
#include "LevoyDock.h"
#include "LevoyTriangleEditor.h"
#include "MainWindow.h"
#include "RenderSettingsDock.h"
#include "SceneSetup.h"
#include "TransferFunctionDock.h"
#include "TransferFunctionEditor.h"
#include "VtkViewport.h"
#include "vtk/RayCastMapper.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPushButton>
#include <QTest>
#include <QUndoStack>

#include <vtkCommand.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkRenderer.h>

#include <cmath>

using namespace voxlab;
using namespace voxlab::testing;

namespace {
const QString kOut = QString::fromUtf8(VOXLAB_TEST_OUTPUT);
constexpr double kChanged = 0.5;   // mean |difference| per channel that counts as a visible change
constexpr double kSame = 1e-9;     // CPU renders of the same settings are bit-identical

template <typename T> T* child(QWidget& w, const char* name) {
  T* c = w.findChild<T*>(name);
  if (!c) FAIL("no child named " << name);
  return c;
}

void drag(QWidget* w, QPointF from, QPointF to) {
  QTest::mousePress(w, Qt::LeftButton, {}, from.toPoint());
  QTest::mouseMove(w, ((from + to) / 2).toPoint());
  QTest::mouseMove(w, to.toPoint());
  QTest::mouseRelease(w, Qt::LeftButton, {}, to.toPoint());
}

void selectData(QComboBox* combo, int data) { combo->setCurrentIndex(combo->findData(data)); }
} // namespace

TEST_CASE("each dock edits the rendered image, undo and redo and sessions reproduce it", "[ui][gl][docks]") {
  app();
  MainWindow window(cpuWindowOptions());
  REQUIRE(showAndLoad(window, {1280, 800}, "generated:marschner-lobb:48"));
  QSignalSpy loaded(&window, &MainWindow::loadFinished);
  Document* doc = window.document();
  QUndoStack* undo = window.undoStack();
  auto shot = [&] { return window.view()->grab(ScreenshotScope::LeftSide); };
  const QImage base = shot();
  REQUIRE(stddevOfLuma(base) > 5.0);

  // The layout of every dock is kept by saveState.
  const QByteArray state = window.saveState();
  for (const char* name : {"TransferFunctionDock", "LevoyDock", "CutPlaneDock", "RenderSettingsDock", "InfoDock"}) {
    QByteArray utf16be; // how QDataStream stores the object names
    for (const char* c = name; *c; ++c) utf16be.append('\0').append(*c);
    INFO(name);
    CHECK(state.contains(utf16be));
  }

  // 1D transfer function: the mouse adds a point and drags it; undo and redo.
  window.transferDock()->raise();
  TransferFunctionEditor* editor = window.transferDock()->editor();
  REQUIRE(editor->isVisible());
  const TransferFunction original = doc->session().tf(TransferChoice::Front);
  const double lo = original.lo(), hi = original.hi();
  // While the point is held the view renders at interactive quality, at full quality after.
  auto* leftMapper = RayCastMapper::SafeDownCast(window.view()->scene().mapper(Side::Left));
  REQUIRE(leftMapper != nullptr);
  const QPointF from = editor->opacityPointPos(lo + 0.55 * (hi - lo), 0.95);
  QTest::mousePress(editor, Qt::LeftButton, {}, from.toPoint());
  QTest::mouseMove(editor, (from + QPointF(5, 0)).toPoint());
  shot();
  CHECK(leftMapper->GetLastFrameInteractive());
  QTest::mouseRelease(editor, Qt::LeftButton, {}, (from + QPointF(5, 0)).toPoint());
  shot();
  CHECK_FALSE(leftMapper->GetLastFrameInteractive());
  child<QAction>(window, "actionUndo")->trigger();
  REQUIRE(doc->session().tf(TransferChoice::Front) == original);
  undo->clear();
  drag(editor, editor->opacityPointPos(lo + 0.55 * (hi - lo), 0.95), editor->opacityPointPos(lo + 0.6 * (hi - lo), 0.95));
  const TransferFunction& edited = doc->session().tf(TransferChoice::Front);
  REQUIRE(edited.opacity().size() == original.opacity().size() + 1);
  for (std::size_t i = 1; i < edited.opacity().size(); ++i) CHECK(edited.opacity()[i - 1].x < edited.opacity()[i].x);
  CHECK(undo->count() == 1); // press, drag and release are one step
  const QImage withPoint = shot();
  CHECK(meanAbsDiff(base, withPoint) > kChanged);
  child<QAction>(window, "actionUndo")->trigger();
  CHECK(doc->session().tf(TransferChoice::Front) == original);
  CHECK(meanAbsDiff(base, shot()) < kSame);
  child<QAction>(window, "actionRedo")->trigger();
  CHECK(doc->session().tf(TransferChoice::Front).opacity().size() == original.opacity().size() + 1);
  CHECK(meanAbsDiff(withPoint, shot()) < kSame);
  // Numeric entry on the selected point, and right click deletes it.
  const int added = 1; // between the ramp's two ends
  editor->select(PointKind::Opacity, added);
  child<QDoubleSpinBox>(window, "tfOpacity")->setValue(0.0);
  CHECK(doc->session().tf(TransferChoice::Front).opacity()[added].a == 0.0);
  const OpacityPoint p = doc->session().tf(TransferChoice::Front).opacity()[added];
  QTest::mouseClick(editor, Qt::RightButton, {}, editor->opacityPointPos(p.x, p.a).toPoint());
  CHECK(doc->session().tf(TransferChoice::Front).opacity().size() == original.opacity().size());
  // The back function is separate.
  window.transferDock()->setWhich(TransferChoice::Back);
  drag(editor, editor->opacityPointPos(lo + 0.3 * (hi - lo), 0.5), editor->opacityPointPos(lo + 0.3 * (hi - lo), 0.5));
  CHECK(doc->session().tf(TransferChoice::Back).opacity().size() == original.opacity().size() + 1);
  CHECK(doc->session().tf(TransferChoice::Front).opacity().size() == original.opacity().size());

  // Render settings: the left side's mode, then linked sides.
  window.settingsDock()->raise();
  QImage before = shot();
  selectData(child<QComboBox>(window, "settingsMode"), static_cast<int>(core::RenderMode::Mip));
  CHECK(doc->session().sides[0].mode == core::RenderMode::Mip);
  CHECK(doc->session().sides[1].mode == core::RenderMode::Composite);
  CHECK(meanAbsDiff(before, shot()) > kChanged);
  child<QCheckBox>(window, "settingsLinked")->setChecked(true);
  CHECK(doc->session().sides[1].mode == core::RenderMode::Mip);
  child<QCheckBox>(window, "settingsShade")->setChecked(true);
  CHECK(doc->session().sides[0].shading.enabled);
  CHECK(doc->session().sides[1].shading.enabled);
  selectData(child<QComboBox>(window, "settingsMode"), static_cast<int>(core::RenderMode::Composite));

  // Cutting plane: on, iso in front and composite behind, then moved; undo moves it back.
  window.planeDock()->raise();
  before = shot();
  child<QCheckBox>(window, "planeEnabled")->setChecked(true);
  selectData(child<QComboBox>(window, "planeViewSide"), 0);
  selectData(child<QComboBox>(window, "planeSide"), 0);
  selectData(child<QComboBox>(window, "planeMode"), static_cast<int>(core::RenderMode::Isosurface));
  CHECK(doc->session().plane.enabled);
  CHECK(doc->session().sides[0].mode == core::RenderMode::Isosurface);
  CHECK(doc->session().sides[0].backMode == core::RenderMode::Composite);
  const QImage cut = shot();
  CHECK(meanAbsDiff(before, cut) > kChanged);
  child<QDoubleSpinBox>(window, "planeOffset")->setValue(12.0);
  CHECK(doc->session().plane.offset == 12.0);
  CHECK(meanAbsDiff(cut, shot()) > kChanged);
  child<QAction>(window, "actionUndo")->trigger();
  CHECK(doc->session().plane.offset == 0.0);
  CHECK(meanAbsDiff(cut, shot()) < kSame);
  // The widget in the 3D view shows the plane and moving it is an undoable plane edit.
  vtkImplicitPlaneWidget2* widget = window.planeWidget()->widget();
  REQUIRE(widget->GetEnabled() == 1);
  auto* rep = vtkImplicitPlaneRepresentation::SafeDownCast(widget->GetRepresentation());
  REQUIRE(rep != nullptr);
  double origin[3];
  rep->GetOrigin(origin);
  const double centre = 0.5 * (doc->volume().info.dims[2] - 1) * doc->volume().info.spacing[2] + doc->volume().info.origin[2];
  CHECK_THAT(origin[2], Catch::Matchers::WithinAbs(centre, 1e-9)); // the default normal is +z, offset 0
  origin[2] += 4.0;
  rep->SetOrigin(origin);
  widget->InvokeEvent(vtkCommand::StartInteractionEvent);
  widget->InvokeEvent(vtkCommand::InteractionEvent);
  widget->InvokeEvent(vtkCommand::EndInteractionEvent);
  CHECK_THAT(doc->session().plane.offset, Catch::Matchers::WithinAbs(4.0, 1e-9));
  child<QAction>(window, "actionUndo")->trigger();
  CHECK(doc->session().plane.offset == 0.0);
  rep->GetOrigin(origin);
  CHECK_THAT(origin[2], Catch::Matchers::WithinAbs(centre, 1e-9));

  // Levoy's triangle: that side in Levoy mode, then the apex dragged with the mouse.
  selectData(child<QComboBox>(window, "planeMode"), static_cast<int>(core::RenderMode::Composite));
  child<QCheckBox>(window, "planeEnabled")->setChecked(false);
  window.levoyDock()->raise();
  child<QPushButton>(window, "levoyUseMode")->click();
  CHECK(doc->session().sides[0].mode == core::RenderMode::Levoy);
  LevoyTriangleEditor* triangle = window.levoyDock()->editor();
  REQUIRE(triangle->isVisible());
  child<QDoubleSpinBox>(window, "levoyRadius")->setValue(0.3);
  child<QDoubleSpinBox>(window, "levoyOpacity")->setValue(1.0);
  child<QDoubleSpinBox>(window, "levoyBase")->setValue(lo + 0.4 * (hi - lo));
  REQUIRE_THAT(doc->session().sides[0].front.levoyBase, Catch::Matchers::WithinAbs(lo + 0.4 * (hi - lo), 1e-3));
  before = shot();
  const double baseBefore = doc->session().sides[0].front.levoyBase;
  drag(triangle, triangle->apexPos(), triangle->apexPos() + QPointF(triangle->width() * 0.2, 0));
  CHECK(doc->session().sides[0].front.levoyBase > baseBefore);
  CHECK(meanAbsDiff(before, shot()) > kChanged);
  const float radiusBefore = doc->session().sides[0].front.levoyRadiusFraction;
  drag(triangle, triangle->rightCornerPos(), triangle->rightCornerPos() - QPointF(triangle->width() * 0.1, 0));
  CHECK(doc->session().sides[0].front.levoyRadiusFraction < radiusBefore);

  // Session: save, change, reopen: the same settings and the same image, also headless.
  child<QCheckBox>(window, "planeEnabled")->setChecked(true);
  const QImage saved = window.view()->grab(ScreenshotScope::WholeView);
  const QString path = kOut + "/ui_session.json";
  QString error;
  REQUIRE(window.saveSessionTo(path, error));
  const Session savedSession = window.currentSession();
  child<QCheckBox>(window, "planeEnabled")->setChecked(false);
  selectData(child<QComboBox>(window, "settingsMode"), static_cast<int>(core::RenderMode::Mip));
  CHECK(meanAbsDiff(saved, window.view()->grab(ScreenshotScope::WholeView)) > kChanged);
  REQUIRE(window.openSession(path, error));
  REQUIRE(waitFor(loaded, 30000));
  CHECK(doc->session().plane == savedSession.plane);
  CHECK(doc->session().sides[0] == savedSession.sides[0]);
  CHECK(doc->session().sides[1] == savedSession.sides[1]);
  CHECK(doc->session().transfer[0] == savedSession.transfer[0]);
  const QImage reopened = window.view()->grab(ScreenshotScope::WholeView);
  // The volume is bit-identical; the plane widget's lines may land a pixel apart.
  const int w2 = saved.width() / 2;
  CHECK(meanAbsDiff(saved.copy(w2, 0, saved.width() - w2, saved.height()),
                    reopened.copy(w2, 0, reopened.width() - w2, reopened.height())) < kSame);
  CHECK(meanAbsDiff(saved, reopened) < 0.01);
  reopened.save(kOut + "/ui_session_window.png");

  Session fromFile;
  REQUIRE(loadSession(path, fromFile, error));
  const OffscreenResult headless = renderSession(fromFile, doc->volume(), reopened.width(), reopened.height());
  REQUIRE(headless.ok);
  const QImage offscreen = QImage(headless.image.pixels.data(), headless.image.width, headless.image.height,
                                  headless.image.width * 3, QImage::Format_RGB888)
                               .mirrored(false, true)
                               .convertToFormat(reopened.format());
  offscreen.save(kOut + "/ui_session_headless.png");
  // The right halves: the left one also shows the plane widget, which headless renders leave out.
  const int half = reopened.width() / 2;
  const QImage windowRight = reopened.copy(half, 0, reopened.width() - half, reopened.height());
  const QImage headlessRight = offscreen.copy(half, 0, offscreen.width() - half, offscreen.height());
  constexpr double kHeadlessSame = 0.5;
  INFO("window vs headless (right half): mean |difference| " << meanAbsDiff(windowRight, headlessRight));
  CHECK(meanAbsDiff(windowRight, headlessRight) < kHeadlessSame);
  CHECK(stddevOfLuma(windowRight) > 5.0);

  // A broken session changes nothing.
  QFile broken(kOut + "/ui_broken_session.json");
  REQUIRE(broken.open(QIODevice::WriteOnly));
  broken.write("{\"voxlabSession\": 1, \"sides\": 3");
  broken.close();
  const Session beforeBroken = doc->session();
  CHECK_FALSE(window.openSession(broken.fileName(), error));
  CHECK(error.contains("ui_broken_session.json"));
  CHECK(doc->session().sides[0] == beforeBroken.sides[0]);
  CHECK(doc->session().plane == beforeBroken.plane);
}

TEST_CASE("the plane widget in the 3D view follows the mouse", "[ui][gl][docks]") {
  app();
  WindowOptions options = cpuWindowOptions();
  options.single = true;
  MainWindow window(options);
  REQUIRE(showAndLoad(window, {1000, 700}, "generated:sphere:48"));
  Document* doc = window.document();
  CutPlaneSettings plane;
  plane.enabled = true;
  plane.setNormal(1, 0, 1); // tilted towards the default camera on +z, so the plane faces it
  doc->setPlane(plane);
  VtkViewport* viewport = window.view()->viewport();
  window.view()->grab(ScreenshotScope::WholeView); // renders, which builds the widget's geometry
  auto* rep = vtkImplicitPlaneRepresentation::SafeDownCast(window.planeWidget()->widget()->GetRepresentation());
  REQUIRE(rep != nullptr);
  // A point on the plane off its centre (the centre holds the normal's handles), on screen.
  double origin[3];
  rep->GetOrigin(origin);
  vtkRenderer* renderer = window.view()->scene().renderer(Side::Left);
  const double onPlane[4] = {origin[0] - 6.0, origin[1] + 8.0, origin[2] + 6.0, 1.0};
  renderer->SetWorldPoint(onPlane);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  const double dpr = viewport->devicePixelRatioF();
  const QPoint press(static_cast<int>(display[0] / dpr), static_cast<int>(viewport->height() - display[1] / dpr));
  const QPoint to = press + QPoint(40, 0);
  QTest::mousePress(viewport, Qt::LeftButton, {}, press);
  INFO("interaction state after the press: " << rep->GetInteractionState());
  QTest::mouseMove(viewport, press + QPoint(20, 0));
  QTest::mouseMove(viewport, to);
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, to);
  CHECK(doc->session().plane.offset != 0.0);
  CHECK(window.undoStack()->count() == 1);
}
