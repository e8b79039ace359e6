// Not a test: the screenshots of docs/ui.md, taken as a new user would make them — the default
// head CT, bone made visible with the CT bone preset, the skull cut open by a plane with an
// isosurface in front of it and compositing behind, each dock grabbed on its own. Hidden from
// ctest ([.docs]); run it as docs/ui.md says.
#include "ComparisonView.h"
#include "CutPlaneDock.h"
#include "Document.h"
#include "LevoyDock.h"
#include "MainWindow.h"
#include "RenderSettingsDock.h"
#include "TransferFunctionDock.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QSettings>

using namespace voxlab;
using namespace voxlab::testing;

namespace {
constexpr int kMaxDocWidth = 900; // keeps each PNG well under 200 KB

void save(QImage image, const QString& dir, const QString& name) {
  if (image.width() > kMaxDocWidth) image = image.scaledToWidth(kMaxDocWidth, Qt::SmoothTransformation);
  const QString path = dir + "/" + name;
  REQUIRE(image.save(path, "PNG", 9));
  std::printf("wrote %s (%dx%d, %lld bytes)\n", qPrintable(path), image.width(), image.height(),
              static_cast<long long>(QFileInfo(path).size()));
}
} // namespace

TEST_CASE("docs/ui.md screenshots", "[.docs]") {
  app();
  const QByteArray env = qgetenv("VOXLAB_DOCS_OUT");
  const QString dir = env.isEmpty() ? QString::fromUtf8(VOXLAB_TEST_OUTPUT) + "/docs" : QString::fromUtf8(env);
  QDir().mkpath(dir);
  QSettings().clear(); // the default layout, not the one another test left behind
  MainWindow window(cpuWindowOptions());
  REQUIRE(showAndLoad(window, {1280, 800}, {})); // the head CT, or Marschner-Lobb when it is missing
  Document* doc = window.document();
  REQUIRE(doc->applyPreset("ct-bone"));
  Session s = doc->session();
  // Behind the plane the skin preset, so the cut shows skin on one half and bone on the other.
  s.tf(TransferChoice::Back) = TransferFunction::fromPreset(*findPreset("ct-skin-bone"), doc->valueMin(), doc->valueMax());
  s.plane.enabled = true;
  s.plane.setNormal(1, 0, 0); // left-right: one half of the skull each way
  s.side(0).mode = core::RenderMode::Isosurface;
  s.side(0).backMode = core::RenderMode::Composite;
  s.side(1).mode = core::RenderMode::Composite;
  s.side(1).backMode = core::RenderMode::Composite;
  doc->setSession(s);
  window.view()->orbit(35, 10);

  window.transferDock()->raise();
  window.settingsDock()->raise();
  QApplication::processEvents(); // a raised tab lays out before it is grabbed
  window.view()->waitForFullFrames(600000); // our mapper's full frames, not its coarse placeholders
  save(window.grab().toImage(), dir, "window.png");
  save(window.transferDock()->grab().toImage(), dir, "dock-transfer-function.png");
  save(window.settingsDock()->grab().toImage(), dir, "dock-render-settings.png");
  window.levoyDock()->raise();
  QApplication::processEvents();
  save(window.levoyDock()->grab().toImage(), dir, "dock-levoy.png");
  window.planeDock()->raise();
  QApplication::processEvents();
  save(window.planeDock()->grab().toImage(), dir, "dock-cutting-plane.png");

  // The session of this view, for `voxlab render --session` (docs/ui.md shows the comparison).
  const QString out = QString::fromUtf8(VOXLAB_TEST_OUTPUT);
  QString error;
  REQUIRE(window.saveSessionTo(out + "/cranium-cut.session.json", error));
  const QImage view = window.view()->grab(ScreenshotScope::WholeView);
  REQUIRE(view.save(out + "/cranium-cut.window.png"));
  std::printf("session %s/cranium-cut.session.json, view %dx%d\n", qPrintable(out), view.width(), view.height());
}
