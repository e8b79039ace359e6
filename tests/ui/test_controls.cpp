// Consistent controls (issue 11, item 7), driven with mouse and keys: the plane's per-side
// controls are off for a mapper without the plane, "linked" holds for the pickers above the
// views, the screenshot dialog offers each scope's own size, file dialogs start in the folder
// used last, and the plane widget is in each view that cuts.
#include "ComparisonView.h"
#include "CutPlaneWidget.h"
#include "Document.h"
#include "MainWindow.h"
#include "ScreenshotDialog.h"
#include "VtkViewport.h"
#include "ui_test_helpers.h"
#include "vtk/MapperCatalog.h"

#include <catch2/catch.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkRenderer.h>

#include <functional>

using namespace voxlab;

namespace {
template <class T> T* child(QWidget& w, const char* name) {
  T* c = w.findChild<T*>(name);
  REQUIRE(c != nullptr);
  return c;
}

// Answers the next modal dialog of type T once it is up (the static dialogs run their own loop).
template <class T> void onNextModal(std::function<void(T*)> act) {
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, act] {
    if (auto* d = qobject_cast<T*>(QApplication::activeModalWidget())) {
      timer->stop();
      timer->deleteLater();
      act(d);
    }
  });
  timer->start();
}

void showActive(MainWindow& window, const QString& source) {
  REQUIRE(testing::showAndLoad(window, {1280, 800}, source));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
}
} // namespace

TEST_CASE("the plane's per-side mode and transfer function, and Levoy's mode, are off with the reason for VTK sides", "[ui][gl][controls]") {
  testing::app();
  WindowOptions o;
  o.leftMapper = "voxlab";
  o.rightMapper = "fixedpoint";
  MainWindow window(o);
  showActive(window, "generated:sphere:24");
  auto* viewSide = child<QComboBox>(window, "planeViewSide");
  auto* mode = child<QComboBox>(window, "planeMode");
  auto* transfer = child<QComboBox>(window, "planeTransfer");
  auto* hint = child<QLabel>(window, "planeSideHint");
  REQUIRE(viewSide->currentIndex() == 0);
  CHECK(mode->isEnabled());
  CHECK(hint->isHidden());

  // Page Down, not the arrows: those turn the camera (View menu shortcuts) wherever the focus is.
  QTest::keyClick(viewSide, Qt::Key_PageDown); // "Right view": VTK's fixed-point mapper
  REQUIRE(viewSide->currentIndex() == 1);
  CHECK_FALSE(mode->isEnabled());
  CHECK_FALSE(transfer->isEnabled());
  const QString why = QString::fromStdString(findMapper("fixedpoint")->label) + " ignores the cutting plane";
  CHECK(mode->toolTip().startsWith(why));
  CHECK(hint->text().startsWith(why));
  CHECK_FALSE(hint->isHidden());

  // The Levoy dock does not offer Levoy's mode to a side whose mapper has none.
  auto* levoySide = child<QComboBox>(window, "levoySide");
  auto* useLevoy = child<QPushButton>(window, "levoyUseMode");
  CHECK(useLevoy->isEnabled());
  QTest::keyClick(levoySide, Qt::Key_PageDown);
  REQUIRE(levoySide->currentIndex() == 1);
  CHECK_FALSE(useLevoy->isEnabled());
  CHECK(useLevoy->toolTip().startsWith(QString::fromStdString(findMapper("fixedpoint")->label) + " has no Levoy mode"));

  // Our mapper on the right (Home: the first in the picker above the view) enables them.
  auto* rightMapper = child<QComboBox>(window, "rightMapper");
  REQUIRE(rightMapper->itemData(0).toString().toStdString() == "voxlab");
  QTest::keyClick(rightMapper, Qt::Key_Home);
  REQUIRE(window.document()->session().sides[1].mapper == "voxlab");
  CHECK(mode->isEnabled());
  CHECK(transfer->isEnabled());
  CHECK(mode->toolTip().isEmpty());
  CHECK(hint->isHidden());
  CHECK(useLevoy->isEnabled());
}

TEST_CASE("linked sides take a mode picked above either view", "[ui][gl][controls]") {
  testing::app();
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, "generated:sphere:24");
  auto* linked = child<QCheckBox>(window, "settingsLinked");
  auto* leftMode = child<QComboBox>(window, "leftMode");
  auto* rightMode = child<QComboBox>(window, "rightMode");
  REQUIRE_FALSE(linked->isChecked());
  QTest::mouseClick(linked, Qt::LeftButton);
  REQUIRE(window.document()->session().linked);

  QTest::keyClick(leftMode, Qt::Key_PageDown); // composite -> mip
  CHECK(window.document()->session().sides[0].mode == core::RenderMode::Mip);
  CHECK(window.document()->session().sides[1].mode == core::RenderMode::Mip);
  CHECK(rightMode->currentData().toInt() == static_cast<int>(core::RenderMode::Mip));
  CHECK(window.view()->scene().technique(Side::Right).mode == core::RenderMode::Mip);
  QTest::keyClick(rightMode, Qt::Key_PageDown); // mip -> minip, from the right picker
  CHECK(window.document()->session().sides[0].mode == core::RenderMode::MinIp);
  CHECK(window.document()->session().sides[1].mode == core::RenderMode::MinIp);

  QTest::mouseClick(linked, Qt::LeftButton); // unlinked: one side only
  REQUIRE_FALSE(window.document()->session().linked);
  QTest::keyClick(leftMode, Qt::Key_PageUp); // minip -> mip
  CHECK(window.document()->session().sides[0].mode == core::RenderMode::Mip);
  CHECK(window.document()->session().sides[1].mode == core::RenderMode::MinIp);
}

TEST_CASE("the screenshot dialog offers and labels each scope's own size", "[ui][controls]") {
  testing::app();
  ScreenshotDialog dialog(true, QSize(1001, 600));
  dialog.show();
  REQUIRE(QTest::qWaitForWindowExposed(&dialog));
  auto* windowSize = child<QCheckBox>(dialog, "shotWindowSize");
  auto* summary = child<QLabel>(dialog, "shotSummary");
  CHECK(windowSize->text() == "At window size (1001 × 600)");
  CHECK(child<QRadioButton>(dialog, "shotLeft")->text() == "Left side (500 × 600)");
  CHECK(child<QRadioButton>(dialog, "shotRight")->text() == "Right side (501 × 600)");

  QTest::mouseClick(child<QRadioButton>(dialog, "shotLeft"), Qt::LeftButton);
  CHECK(windowSize->text() == "At window size (500 × 600)");
  CHECK(summary->text() == "Saves left side: 500 × 600 px");
  QTest::mouseClick(windowSize, Qt::LeftButton); // a larger size: twice the side, same shape
  ScreenshotChoice c = dialog.choice();
  CHECK(c.scope == ScreenshotScope::LeftSide);
  CHECK_FALSE(c.windowSize);
  CHECK(c.size == QSize(1000, 1200));
  CHECK(summary->text() == "Saves left side: 1000 × 1200 px");
  QTest::mouseClick(child<QRadioButton>(dialog, "shotRight"), Qt::LeftButton);
  CHECK(dialog.choice().size == QSize(1002, 1200));
  CHECK(summary->text() == "Saves right side: 1002 × 1200 px");

  // Room for the whole title beside a window manager's buttons.
  CHECK(dialog.minimumWidth() >= dialog.fontMetrics().horizontalAdvance("Save Screenshot") + 160);
  // A single view offers no sides.
  ScreenshotDialog single(false, QSize(800, 600));
  CHECK_FALSE(child<QRadioButton>(single, "shotLeft")->isEnabled());
}

TEST_CASE("file dialogs start in the folder the last one used", "[ui][gl][controls]") {
  testing::app();
  QTemporaryDir first, second;
  REQUIRE(first.isValid());
  REQUIRE(second.isValid());
  QSettings().setValue("lastDir", first.path());
  // Qt's own dialogs, which the test can find and answer, whatever platform theme is around.
  QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
  MainWindow window(testing::cpuWindowOptions());
  showActive(window, "generated:sphere:24");

  // Ctrl+Shift+S: the screenshot dialog, then a save dialog in the last folder; saving elsewhere
  // makes that folder the last one.
  QString shotDialogDir;
  const QString shot = QDir(second.path()).filePath("shot.png");
  onNextModal<ScreenshotDialog>([&](ScreenshotDialog* d) {
    onNextModal<QFileDialog>([&](QFileDialog* f) {
      shotDialogDir = f->directory().absolutePath();
      // Qt's own dialog leaves its file name field alone in selectFile while that field has the
      // focus, which it may or may not have by now (about 1 run in 6 under load kept the
      // initial voxlab.png in the last folder): take the focus away first.
      if (QWidget* focused = f->focusWidget()) focused->clearFocus();
      f->selectFile(shot);
      QMetaObject::invokeMethod(f, "accept"); // the Save button
    });
    d->accept();
  });
  QTest::keyClick(&window, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
  CHECK(QFileInfo(shotDialogDir) == QFileInfo(first.path()));
  // The window grabs once our sides show their full frame, which now comes from a worker:
  // the file appears after a few event-loop turns, not within the key press (up to 10 s).
  for (int i = 0; i < 200 && !QFileInfo::exists(shot); ++i) QTest::qWait(50);
  CHECK(QFileInfo::exists(shot));

  // Ctrl+O then starts there (back in the window: without a window manager the closed dialogs
  // leave no window active).
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  QString openDialogDir;
  onNextModal<QFileDialog>([&](QFileDialog* f) {
    openDialogDir = f->directory().absolutePath();
    f->reject();
  });
  QTest::keyClick(&window, Qt::Key_O, Qt::ControlModifier);
  CHECK(QFileInfo(openDialogDir) == QFileInfo(second.path()));
  CHECK(QFileInfo(QSettings().value("lastDir").toString()) == QFileInfo(second.path()));
}

TEST_CASE("the plane widget is in each view whose mapper cuts, and a drag in the right view moves the plane", "[ui][gl][controls]") {
  testing::app();
  MainWindow window(testing::cpuWindowOptions()); // our ray caster on both sides
  showActive(window, "generated:sphere:48");
  Document* doc = window.document();
  CutPlaneSettings plane;
  plane.enabled = true;
  plane.setNormal(1, 0, 1); // tilted towards the default camera, so the plane faces it
  doc->setPlane(plane);
  window.view()->grab(ScreenshotScope::WholeView); // renders, which builds the widgets' geometry
  vtkImplicitPlaneWidget2* left = window.planeWidget()->widget(Side::Left);
  vtkImplicitPlaneWidget2* right = window.planeWidget()->widget(Side::Right);
  REQUIRE(left->GetEnabled() == 1);
  REQUIRE(right->GetEnabled() == 1);

  // Press on the plane in the right view, off its centre (which holds the normal's handles), drag.
  auto* rep = vtkImplicitPlaneRepresentation::SafeDownCast(right->GetRepresentation());
  REQUIRE(rep != nullptr);
  double origin[3];
  rep->GetOrigin(origin);
  vtkRenderer* renderer = window.view()->scene().renderer(Side::Right);
  const double onPlane[4] = {origin[0] - 6.0, origin[1] + 8.0, origin[2] + 6.0, 1.0};
  renderer->SetWorldPoint(onPlane);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  VtkViewport* viewport = window.view()->viewport();
  const double dpr = viewport->devicePixelRatioF();
  const QPoint press(static_cast<int>(display[0] / dpr), static_cast<int>(viewport->height() - display[1] / dpr));
  REQUIRE(press.x() > viewport->width() / 2); // in the right view
  QTest::mousePress(viewport, Qt::LeftButton, {}, press);
  QTest::mouseMove(viewport, press + QPoint(20, 0));
  QTest::mouseMove(viewport, press + QPoint(40, 0));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, press + QPoint(40, 0));
  const double offset = doc->session().plane.offset;
  CHECK(offset != 0.0);
  CHECK(window.undoStack()->count() == 1);
  // The left view's widget shows the moved plane too.
  double leftOrigin[3], rightOrigin[3];
  vtkImplicitPlaneRepresentation::SafeDownCast(left->GetRepresentation())->GetOrigin(leftOrigin);
  rep->GetOrigin(rightOrigin);
  for (int a = 0; a < 3; ++a) CHECK_THAT(leftOrigin[a], Catch::Matchers::WithinAbs(rightOrigin[a], 1e-6));

  // VTK's smart mapper on the right (End: the last in its picker) ignores the plane: no widget there.
  auto* rightMapper = child<QComboBox>(window, "rightMapper");
  QTest::keyClick(rightMapper, Qt::Key_End);
  REQUIRE_FALSE(findMapper(doc->session().sides[1].mapper)->cutPlane);
  CHECK(right->GetEnabled() == 0);
  CHECK(left->GetEnabled() == 1);
  // Ours again, then one view (Ctrl+1): the right widget goes with the right view.
  QTest::keyClick(rightMapper, Qt::Key_Home);
  CHECK(right->GetEnabled() == 1);
  QTest::keyClick(&window, Qt::Key_1, Qt::ControlModifier);
  REQUIRE(window.view()->layout() == ViewLayout::Single);
  CHECK(right->GetEnabled() == 0);
  CHECK(left->GetEnabled() == 1);
}
