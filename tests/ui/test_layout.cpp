// The window fits a laptop (issue 11, item 1): with the default docks its minimum width is at
// most 1024 px, every dock tab shows its whole title, and showing a dock never resizes the
// window. Needs a window manager-free X server (Xvfb): sizes are what Qt computes.
#include "ComparisonDock.h"
#include "CutPlaneDock.h"
#include "LevoyDock.h"
#include "MainWindow.h"
#include "TransferFunctionDock.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QAction>
#include <QDockWidget>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTabBar>
#include <QTest>

using namespace voxlab;

namespace {
void forgetLayout() {
  QSettings s;
  s.remove("window/geometry");
  s.remove("window/state");
}

QString dockSizes(MainWindow& w) {
  QString s = QString("window min %1x%2; central min %3;")
                  .arg(w.minimumSizeHint().width())
                  .arg(w.minimumSizeHint().height())
                  .arg(w.centralWidget()->minimumSizeHint().width());
  for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
    s += QString(" %1 min %2 contents %3 width %4 shown %5;")
             .arg(d->objectName())
             .arg(d->minimumSizeHint().width())
             .arg(qobject_cast<QScrollArea*>(d->widget()) ? qobject_cast<QScrollArea*>(d->widget())->widget()->minimumSizeHint().width() : -1)
             .arg(d->width())
             .arg(d->isVisible());
  }
  return s;
}
} // namespace

// No shown dock scrolls sideways: at the window's size every dock's contents fit its width.
static void checkNoSidewaysScrolling(MainWindow& w) {
  for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
    auto* scroll = qobject_cast<QScrollArea*>(d->widget());
    if (!d->isVisible() || !scroll || d->visibleRegion().isEmpty()) continue;
    INFO(d->objectName().toStdString() << " " << d->width() << " px, contents need "
                                       << scroll->widget()->minimumSizeHint().width());
    CHECK_FALSE(scroll->horizontalScrollBar()->isVisible());
  }
}

TEST_CASE("at 1280x800 with the default data no dock scrolls sideways", "[ui][gl][layout]") {
  testing::app();
  forgetLayout();
  MainWindow window(testing::cpuWindowOptions());
  REQUIRE(testing::showAndLoad(window, {1280, 800}, QString())); // the head CT, or Marschner-Lobb
  QApplication::processEvents();
  checkNoSidewaysScrolling(window);
  for (QDockWidget* d : {static_cast<QDockWidget*>(window.planeDock()), static_cast<QDockWidget*>(window.levoyDock()),
                         static_cast<QDockWidget*>(window.comparisonDock())}) {
    d->toggleViewAction()->setChecked(false);
    d->toggleViewAction()->trigger(); // shown and raised, as from View > Docks
    QApplication::processEvents();
    checkNoSidewaysScrolling(window);
  }
  CHECK(window.size() == QSize(1280, 800));
}

TEST_CASE("the window with its default docks fits 1280x800 and docks do not resize it", "[ui][gl][layout]") {
  testing::app();
  forgetLayout();
  MainWindow window(testing::cpuWindowOptions());
  REQUIRE(testing::showAndLoad(window, {1280, 800}, "generated:sphere:32"));
  window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&window));
  INFO(dockSizes(window).toStdString());
  CHECK(window.minimumSizeHint().width() <= 1024);
  CHECK(window.minimumSizeHint().height() <= 800);
  CHECK(window.size() == QSize(1280, 800));

  // Every tab of a tabbed dock area shows its whole short title (no elided "Transfer func..."),
  // and its tooltip the full name.
  auto checkTabs = [&window] {
    int tabs = 0;
    for (QTabBar* bar : window.findChildren<QTabBar*>()) {
      if (!bar->isVisible()) continue;
      for (int i = 0; i < bar->count(); ++i, ++tabs) {
        INFO(bar->tabText(i).toStdString());
        CHECK(bar->tabRect(i).width() >= bar->fontMetrics().horizontalAdvance(bar->tabText(i)));
        QDockWidget* dock = nullptr;
        for (QDockWidget* d : window.findChildren<QDockWidget*>()) {
          if (d->windowTitle() == bar->tabText(i)) dock = d;
        }
        REQUIRE(dock != nullptr);
        CHECK(bar->tabToolTip(i) == dock->toggleViewAction()->text());
        CHECK(bar->tabToolTip(i).size() >= bar->tabText(i).size());
      }
    }
    return tabs;
  };
  CHECK(checkTabs() == 5); // info, transfer function, Levoy; render settings, cutting plane
  CHECK(window.transferDock()->toggleViewAction()->text() == "Transfer function");
  CHECK(window.transferDock()->windowTitle() == "Transfer");

  // Showing the comparison dock (Ctrl+8) leaves the window as it was, and so does hiding it.
  ComparisonDock* comparison = window.comparisonDock();
  REQUIRE_FALSE(comparison->isVisible());
  QTest::keyClick(&window, Qt::Key_8, Qt::ControlModifier);
  QTest::qWait(50);
  REQUIRE(comparison->isVisible());
  INFO(dockSizes(window).toStdString());
  CHECK(window.size() == QSize(1280, 800));
  CHECK(window.minimumSizeHint().width() <= 1024);
  CHECK(checkTabs() == 6);
  // It comes to the front of its tab group and lays out at its own width: the heat map spans
  // the dock but for the group's margins, not the 45 px it had when the dock was squeezed.
  auto* image = comparison->findChild<QWidget*>("comparisonImage");
  REQUIRE(image != nullptr);
  CHECK(image->isVisible());
  CHECK(image->width() >= comparison->width() - 80);
  CHECK(image->height() >= 120);
  QTest::keyClick(&window, Qt::Key_8, Qt::ControlModifier);
  QTest::qWait(50);
  CHECK_FALSE(comparison->isVisible());
  CHECK(window.size() == QSize(1280, 800));
}
