// The crop box (issue 11, item 6) and the mode's parameters in the render-settings dock (item 7),
// driven with keys and the mouse under Xvfb: View > Crop Box shows the box in both 3D views, a
// drag of a face's handle crops both sides' mappers with the same planes in one undo step, the
// crop is kept in sessions and Reset Crop restores the volume's bounds; the iso value edited in
// the render-settings dock reaches the side's settings and its image.
#include "ComparisonView.h"
#include "CropBoxWidget.h"
#include "Document.h"
#include "LevoyDock.h"
#include "MainWindow.h"
#include "RenderSettingsDock.h"
#include "VtkViewport.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QPushButton>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolumeMapper.h>

#include <cmath>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
const QString kOut = QString::fromUtf8(VOXLAB_TEST_OUTPUT);
constexpr double kChanged = 0.5; // mean |difference| per channel that counts as a visible change
constexpr int kPlusXFaceCentre = 9; // vtkBoxRepresentation's points: 8 corners, then -x, +x, ... face centres

template <class T> T* child(QWidget& w, const char* name) {
  T* c = w.findChild<T*>(name);
  REQUIRE(c != nullptr);
  return c;
}

void showActive(MainWindow& window, const QString& source) {
  REQUIRE(testing::showAndLoad(window, {1280, 800}, source));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
}

void boxBounds(vtkBoxRepresentation* rep, double b[6]) {
  vtkNew<vtkPolyData> box;
  rep->GetPolyData(box);
  box->GetBounds(b);
}

// Where a world point shows in the viewport, in its widget coordinates.
QPoint onScreen(MainWindow& window, Side side, const double world[3]) {
  vtkRenderer* renderer = window.view()->scene().renderer(side);
  const double p[4] = {world[0], world[1], world[2], 1.0};
  renderer->SetWorldPoint(p);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  VtkViewport* viewport = window.view()->viewport();
  const double dpr = viewport->devicePixelRatioF();
  return {static_cast<int>(std::lround(display[0] / dpr)), static_cast<int>(std::lround(viewport->height() - display[1] / dpr))};
}

// Both sides' mappers crop to exactly the session's box, as a sub-volume.
void checkMappersCrop(MainWindow& window) {
  const CropBox& crop = window.document()->session().crop;
  for (Side side : {Side::Left, Side::Right}) {
    vtkVolumeMapper* m = window.view()->scene().mapper(side);
    INFO("side " << static_cast<int>(side));
    REQUIRE(m != nullptr);
    CHECK(m->GetCropping() == (crop.enabled ? 1 : 0));
    if (!crop.enabled) continue;
    CHECK(m->GetCroppingRegionFlags() == VTK_CROP_SUBVOLUME);
    const double* planes = m->GetCroppingRegionPlanes();
    for (int i = 0; i < 6; ++i) CHECK(planes[i] == crop.bounds[i]);
  }
}
} // namespace

TEST_CASE("the crop box shows in both views and a drag of its handle crops both mappers alike", "[ui][gl][crop]") {
  testing::app();
  WindowOptions options = testing::cpuWindowOptions();
  options.rightMapper = "fixedpoint"; // ours beside a VTK side: both crop through VTK's API
  MainWindow window(options);
  showActive(window, "generated:sphere:48");
  Document* doc = window.document();
  CropBoxWidget* crop = window.cropWidget();
  QAction* action = child<QAction>(window, "actionCropBox");
  double volume[6];
  doc->volumeBounds(volume);
  CHECK_FALSE(doc->session().crop.enabled);
  CHECK_FALSE(action->isChecked());
  CHECK(crop->widget(Side::Left)->GetEnabled() == 0);
  checkMappersCrop(window);

  // B turns the crop on: the box is the volume's bounds, in both views, and both mappers crop to it.
  QTest::keyClick(&window, Qt::Key_B);
  REQUIRE(doc->session().crop.enabled);
  CHECK(action->isChecked());
  for (Side side : {Side::Left, Side::Right}) {
    REQUIRE(crop->widget(side)->GetEnabled() == 1);
    double b[6];
    boxBounds(crop->representation(side), b);
    for (int i = 0; i < 6; ++i) CHECK_THAT(b[i], WithinAbs(volume[i], 1e-9));
  }
  checkMappersCrop(window);
  const QImage whole = window.view()->grab(ScreenshotScope::WholeView); // renders: the handles get their places

  // Drag the +x face's handle in the right view (VTK's side) to the left with the mouse.
  double handle[3];
  {
    vtkNew<vtkPolyData> box;
    crop->representation(Side::Right)->GetPolyData(box);
    box->GetPoint(kPlusXFaceCentre, handle);
  }
  REQUIRE_THAT(handle[0], WithinAbs(volume[1], 1e-9));
  VtkViewport* viewport = window.view()->viewport();
  const QPoint press = onScreen(window, Side::Right, handle);
  REQUIRE(press.x() > viewport->width() / 2);
  // While the box moves the window asks for interactive frames (our mapper's coarse path).
  struct Rates {
    vtkRenderWindow* window;
    double duringDrag = 0;
  } rates{viewport->renderWindow()};
  vtkNew<vtkCallbackCommand> onDrag;
  onDrag->SetClientData(&rates);
  onDrag->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* r = static_cast<Rates*>(client);
    r->duringDrag = r->window->GetDesiredUpdateRate();
  });
  crop->widget(Side::Right)->AddObserver(vtkCommand::InteractionEvent, onDrag);
  QTest::mousePress(viewport, Qt::LeftButton, {}, press);
  QTest::mouseMove(viewport, press - QPoint(15, 0));
  QTest::mouseMove(viewport, press - QPoint(30, 0));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, press - QPoint(30, 0));
  crop->widget(Side::Right)->RemoveObserver(onDrag);
  constexpr double kInteractiveRate = 1.0; // frames/s above which the mappers render coarse
  CHECK(rates.duringDrag >= kInteractiveRate);
  CHECK(viewport->renderWindow()->GetDesiredUpdateRate() < kInteractiveRate); // still again after release
  const CropBox& moved = doc->session().crop;
  INFO("x max " << moved.bounds[1] << " of " << volume[1]);
  CHECK(moved.bounds[1] < volume[1] - 1.0); // the +x face came in
  CHECK(moved.bounds[1] > volume[0]);
  for (int i : {0, 2, 3, 4, 5}) CHECK(moved.bounds[i] == volume[i]); // and nothing else moved
  CHECK(window.undoStack()->count() == 2); // crop on, one drag
  checkMappersCrop(window);
  // The left view's box shows the same crop.
  double left[6], right[6];
  boxBounds(crop->representation(Side::Left), left);
  boxBounds(crop->representation(Side::Right), right);
  for (int i = 0; i < 6; ++i) CHECK_THAT(left[i], WithinAbs(right[i], 1e-9));
  CHECK(testing::meanAbsDiff(whole, window.view()->grab(ScreenshotScope::WholeView)) > kChanged);

  // Undo puts the box back; B again turns the crop off and hides the boxes.
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  CHECK(doc->session().crop.bounds[1] == volume[1]);
  QTest::keyClick(&window, Qt::Key_B);
  CHECK_FALSE(doc->session().crop.enabled);
  CHECK_FALSE(action->isChecked());
  CHECK(crop->widget(Side::Left)->GetEnabled() == 0);
  CHECK(crop->widget(Side::Right)->GetEnabled() == 0);
  checkMappersCrop(window);
}

TEST_CASE("the crop is kept in a session, and Reset Crop gives back the whole volume", "[ui][gl][crop]") {
  testing::app();
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, "generated:sphere:32");
  Document* doc = window.document();
  double volume[6];
  doc->volumeBounds(volume);
  QTest::keyClick(&window, Qt::Key_B);
  REQUIRE(doc->session().crop.enabled);
  // Move the box as a drag would: the representation's new bounds, then the widget's events.
  double b[6] = {volume[0] + 3, volume[1] - 5, volume[2], volume[3] - 8, volume[4] + 1, volume[5]};
  vtkBoxWidget2* widget = window.cropWidget()->widget(Side::Left);
  window.cropWidget()->representation(Side::Left)->PlaceWidget(b);
  widget->InvokeEvent(vtkCommand::StartInteractionEvent);
  widget->InvokeEvent(vtkCommand::InteractionEvent);
  widget->InvokeEvent(vtkCommand::EndInteractionEvent);
  for (int i = 0; i < 6; ++i) REQUIRE_THAT(doc->session().crop.bounds[i], WithinAbs(b[i], 1e-9));
  checkMappersCrop(window);
  const CropBox saved = doc->session().crop;

  const QString path = kOut + "/crop_session.json";
  QString error;
  REQUIRE(window.saveSessionTo(path, error));
  QTest::keyClick(&window, Qt::Key_B, Qt::ShiftModifier); // Reset Crop
  for (int i = 0; i < 6; ++i) CHECK(doc->session().crop.bounds[i] == volume[i]);
  CHECK(doc->session().crop.enabled);
  QTest::keyClick(&window, Qt::Key_B); // off
  REQUIRE_FALSE(doc->session().crop.enabled);

  QSignalSpy loaded(&window, &MainWindow::loadFinished);
  REQUIRE(window.openSession(path, error));
  REQUIRE(testing::waitFor(loaded, 60000));
  CHECK(doc->session().crop == saved);
  CHECK(child<QAction>(window, "actionCropBox")->isChecked());
  double shown[6];
  boxBounds(window.cropWidget()->representation(Side::Right), shown);
  for (int i = 0; i < 6; ++i) CHECK_THAT(shown[i], WithinAbs(saved.bounds[i], 1e-9));
  checkMappersCrop(window);

  // A smaller volume: the box no longer fits, so it is reset to the new bounds and the status says so.
  REQUIRE(testing::showAndLoad(window, {1280, 800}, "generated:sphere:16"));
  double small[6];
  doc->volumeBounds(small);
  CHECK(doc->cropWasReset());
  for (int i = 0; i < 6; ++i) CHECK(doc->session().crop.bounds[i] == small[i]);
  CHECK(window.statusBar()->currentMessage().contains("crop box did not fit"));
}

TEST_CASE("the iso value and colour are edited in the render-settings dock, for the iso mode", "[ui][gl][crop][controls]") {
  testing::app();
  MainWindow window(testing::cpuWindowOptions()); // ours on both sides, composite
  showActive(window, "generated:sphere:48");
  Document* doc = window.document();
  window.settingsDock()->show();
  window.settingsDock()->raise();
  auto* isoGroup = child<QGroupBox>(window, "settingsIsoGroup");
  CHECK_FALSE(isoGroup->isVisible()); // composite has no iso value
  CHECK_FALSE(child<QGroupBox>(window, "settingsLevoyGroup")->isVisible());
  auto* mode = child<QComboBox>(window, "settingsMode");
  mode->setCurrentIndex(mode->findData(static_cast<int>(core::RenderMode::Isosurface)));
  REQUIRE(doc->session().sides[0].mode == core::RenderMode::Isosurface);
  REQUIRE(isoGroup->isVisible());
  auto* autoIso = child<QCheckBox>(window, "settingsIsoAuto");
  auto* iso = child<QDoubleSpinBox>(window, "settingsIso");
  CHECK(autoIso->isChecked());
  CHECK_FALSE(iso->isEnabled());
  auto shot = [&] { return window.view()->grab(ScreenshotScope::LeftSide); };
  const QImage automatic = shot();

  // Untick "auto", type a value: the left side's settings, its technique and its image take it.
  QTest::mouseClick(autoIso, Qt::LeftButton, {}, QPoint(4, autoIso->height() / 2));
  REQUIRE_FALSE(autoIso->isChecked());
  REQUIRE(iso->isEnabled());
  const double lo = doc->valueMin(), hi = doc->valueMax();
  const double value = lo + 0.3 * (hi - lo);
  iso->setFocus();
  iso->selectAll();
  QTest::keyClicks(iso, QString::number(value, 'f', 3));
  QTest::keyClick(iso, Qt::Key_Return);
  const float expected = static_cast<float>(std::round(value * 1000.0) / 1000.0);
  CHECK_THAT(doc->session().sides[0].front.isoValue, WithinAbs(expected, 1e-6));
  CHECK_THAT(doc->technique(0).front.isoValue, WithinAbs(expected, 1e-6));
  CHECK(std::isnan(doc->session().sides[1].front.isoValue)); // not linked: the right side keeps auto
  const QImage typed = shot();
  CHECK(testing::meanAbsDiff(automatic, typed) > kChanged);
  // The iso colour: untick its "auto", the side gets a colour of its own and the image changes.
  auto* autoColor = child<QCheckBox>(window, "settingsIsoColorAuto");
  autoColor->click();
  CHECK(doc->session().sides[0].front.isoColor.has_value());
  CHECK(doc->technique(0).front.isoColor.has_value());
  // Undoable as the plane and triangle edits are.
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  CHECK_FALSE(doc->session().sides[0].front.isoColor.has_value());
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
  CHECK(std::isnan(doc->session().sides[0].front.isoValue));
  CHECK(testing::meanAbsDiff(automatic, shot()) < 1e-9);

  // Linked, an edit reaches both sides.
  child<QCheckBox>(window, "settingsLinked")->setChecked(true);
  REQUIRE(doc->session().sides[1].mode == core::RenderMode::Isosurface);
  autoIso->click();
  iso->setValue(lo + 0.6 * (hi - lo));
  CHECK_THAT(doc->session().sides[0].front.isoValue, WithinAbs(iso->value(), 1e-6));
  CHECK_THAT(doc->session().sides[1].front.isoValue, WithinAbs(iso->value(), 1e-6));
  CHECK_THAT(doc->technique(1).front.isoValue, WithinAbs(iso->value(), 1e-6));

  // Levoy: its group opens the Levoy dock on the side's triangle.
  mode->setCurrentIndex(mode->findData(static_cast<int>(core::RenderMode::Levoy)));
  CHECK_FALSE(isoGroup->isVisible());
  REQUIRE(child<QGroupBox>(window, "settingsLevoyGroup")->isVisible());
  child<QComboBox>(window, "settingsSide")->setCurrentIndex(1);
  child<QPushButton>(window, "settingsLevoyEdit")->click();
  CHECK(child<QComboBox>(window, "levoySide")->currentData().toInt() == 1);
  CHECK(child<QComboBox>(window, "levoyPlaneSide")->currentData().toInt() == 0);
  QApplication::processEvents();
  CHECK(window.levoyDock()->isVisible());
  CHECK_FALSE(window.levoyDock()->visibleRegion().isEmpty()); // its tab in front
}
