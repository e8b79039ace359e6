// The comparison dock under Xvfb: identical sides compare as identical (PSNR infinite, SSIM 1,
// a black heat map), a changed side does not; frame times are medians of N frames; the
// reference renders and its cancel changes nothing; the ray probe lists our mapper's samples
// with a non-decreasing accumulated alpha and says "not available" for VTK's mappers; the
// accuracy study of the scene plots error against time, and its cancel keeps the last plot.
#include "AccuracyPlot.h"
#include "ComparisonDock.h"
#include "ComparisonImageWidget.h"
#include "ComparisonView.h"
#include "MainWindow.h"
#include "RayProbePanel.h"
#include "VtkViewport.h"
#include "ui_test_helpers.h"

#include <catch2/catch.hpp>

#include <QAction>
#include <QCheckBox>
#include <QDialog>
#include <QFile>
#include <QPushButton>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QSettings>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QTest>

#include <algorithm>
#include <cmath>

#include <vtkRenderer.h>

using namespace voxlab;
using namespace voxlab::testing;

namespace {
const QString kSource = "generated:marschner-lobb:48";

bool allBlack(const std::vector<std::uint8_t>& rgb) {
  return std::all_of(rgb.begin(), rgb.end(), [](std::uint8_t v) { return v == 0; });
}

void showDock(MainWindow& window) {
  ComparisonDock* dock = window.comparisonDock();
  dock->toggleViewAction()->setChecked(false);
  dock->toggleViewAction()->trigger(); // as Ctrl+8 does
  dock->raise();
  QTest::qWait(50);
}
} // namespace

TEST_CASE("comparison dock: identical sides are identical, a changed side is not", "[ui][gl][comparison]") {
  app();
  MainWindow window(cpuWindowOptions());
  REQUIRE(showAndLoad(window, {1100, 700}, kSource));
  ComparisonDock* dock = window.comparisonDock();
  REQUIRE(dock != nullptr);
  CHECK(dock->toggleViewAction()->shortcut().toString().toStdString() == "Ctrl+8");
  showDock(window);
  REQUIRE(dock->isVisible());
  dock->setTarget(ComparisonDock::Target::LeftVsRight);
  dock->findChild<QComboBox*>("comparisonDisplay")->setCurrentIndex(0); // the heat map
  dock->findChild<QComboBox*>("comparisonDiffMode")->setCurrentIndex(0);

  REQUIRE(dock->compare());
  CHECK(std::isinf(dock->metrics().psnr));
  CHECK(dock->metrics().ssim == 1.0);
  CHECK(dock->metrics().maxAbsError == 0);
  CHECK(dock->metrics().meanDeltaE == 0.0);
  CHECK(allBlack(dock->result().heat));
  const QImage heat = dock->imageWidget()->heat();
  REQUIRE(!heat.isNull());
  CHECK(heat.size() == QSize(dock->sides().image[0].width, dock->sides().image[0].height));
  CHECK(qGray(heat.pixel(heat.width() / 2, heat.height() / 2)) == 0);
  // The rendered sides are the view's: not a blank image.
  CHECK(stddevOfLuma(dock->imageWidget()->shownImage()) == 0.0); // the heat map
  dock->imageWidget()->setDisplay(ComparisonImageWidget::Display::Flicker);
  CHECK(stddevOfLuma(dock->imageWidget()->shownImage()) > 5.0);

  // Another mode on the right: a finite, lower PSNR and a heat map that is not black.
  window.view()->setMode(Side::Right, core::RenderMode::Mip);
  REQUIRE(dock->compare());
  const double psnr = dock->metrics().psnr;
  CHECK(std::isfinite(psnr));
  CHECK(psnr < 60.0);
  CHECK(dock->metrics().ssim < 1.0);
  CHECK(dock->metrics().maxAbsError > 0);
  CHECK_FALSE(allBlack(dock->result().heat));
  // dE76 gives its own map of the same images.
  dock->findChild<QComboBox*>("comparisonDiffMode")->setCurrentIndex(1);
  CHECK(dock->hasResult());
  CHECK_FALSE(allBlack(dock->result().heat));

  // Swipe: the first image left of the divider, the second right of it.
  ComparisonImageWidget* image = dock->imageWidget();
  dock->findChild<QSlider*>("comparisonSwipe")->setValue(40);
  CHECK(image->display() == ComparisonImageWidget::Display::Swipe);
  image->setDisplay(ComparisonImageWidget::Display::Flicker);
  const QImage a = image->shownImage();
  image->setDisplay(ComparisonImageWidget::Display::Swipe);
  const QImage swiped = image->shownImage();
  REQUIRE(swiped.size() == a.size());
  CHECK(swiped.pixel(2, a.height() / 2) == a.pixel(2, a.height() / 2));
  // Flicker alternates the two on a timer.
  image->setFlickerInterval(60);
  image->setDisplay(ComparisonImageWidget::Display::Flicker);
  const bool first = image->showingB();
  QTest::qWait(200);
  CHECK((image->showingB() != first || QTest::qWaitFor([&] { return image->showingB() != first; }, 500)));

  // Frame times: the median of N frames after a warm-up, for each side.
  dock->findChild<QSpinBox*>("comparisonFrames")->setValue(2);
  REQUIRE(dock->measure());
  CHECK(dock->sides().timedFrames == 2);
  CHECK(dock->sides().medianFrameMs[0] > 0.0);
  CHECK(dock->sides().medianFrameMs[1] > 0.0);
  CHECK(dock->findChild<QLabel*>("comparisonTiming")->text().contains("median of 2 frames"));

  // A view change compares again by itself, shortly after the view has rendered.
  QSignalSpy compared(dock, &ComparisonDock::compared);
  window.view()->orbit(25.0, 0.0);
  CHECK(compared.wait(10000));

  // The dock's layout is kept with the others.
  QByteArray utf16be;
  for (const char* c = "ComparisonDock"; *c; ++c) utf16be.append('\0').append(*c);
  CHECK(window.saveState().contains(utf16be));
}

TEST_CASE("comparison dock: the reference renders, and its cancel changes nothing", "[ui][gl][comparison]") {
  app();
  MainWindow window(cpuWindowOptions());
  REQUIRE(showAndLoad(window, {900, 600}, kSource));
  ComparisonDock* dock = window.comparisonDock();
  showDock(window);
  dock->findChild<QSpinBox*>("comparisonSupersample")->setValue(1);
  dock->setTarget(ComparisonDock::Target::LeftVsRight);
  REQUIRE(dock->compare());

  // Cancelled at the first progress report: no reference, the target unchanged.
  auto cancel = QObject::connect(dock, &ComparisonDock::referenceProgress, dock, [dock] { dock->cancelReference(); });
  CHECK_FALSE(dock->renderReferenceNow());
  CHECK_FALSE(dock->hasReference());
  CHECK(dock->target() == ComparisonDock::Target::LeftVsRight);
  CHECK(std::isinf(dock->metrics().psnr));
  QObject::disconnect(cancel);

  QSignalSpy progress(dock, &ComparisonDock::referenceProgress);
  REQUIRE(dock->renderReferenceNow());
  CHECK(progress.count() > 1);
  REQUIRE(dock->hasReference());
  const RgbImage reference = dock->referenceImage();
  CHECK(reference.width == dock->sides().image[0].width);
  CHECK(reference.height == dock->sides().image[0].height);
  CHECK(dock->target() == ComparisonDock::Target::LeftVsReference);
  REQUIRE(dock->hasResult());
  const double psnr = dock->metrics().psnr;
  CHECK(std::isfinite(psnr));
  CHECK(psnr > 20.0); // our fast image is close to its converged reference
  CHECK(dock->metrics().ssim > 0.5);

  // A second reference cancelled midway keeps the first one and the numbers.
  cancel = QObject::connect(dock, &ComparisonDock::referenceProgress, dock, [dock](double f) {
    if (f > 0.2) dock->cancelReference();
  });
  CHECK_FALSE(dock->renderReferenceNow());
  QObject::disconnect(cancel);
  REQUIRE(dock->hasReference());
  CHECK(dock->referenceImage().pixels == reference.pixels);
  CHECK(dock->metrics().psnr == psnr);
  CHECK(dock->target() == ComparisonDock::Target::LeftVsReference);
  // The view renders again after the reference.
  CHECK(stddevOfLuma(window.view()->grab(ScreenshotScope::LeftSide)) > 5.0);
}

TEST_CASE("comparison dock: error vs time of the current scene", "[ui][gl][comparison]") {
  app();
  MainWindow window(cpuWindowOptions());
  REQUIRE(showAndLoad(window, {900, 600}, "generated:marschner-lobb:24"));
  ComparisonDock* dock = window.comparisonDock();
  showDock(window);
  dock->findChild<QSpinBox*>("comparisonSupersample")->setValue(1);
  dock->findChild<QSpinBox*>("comparisonFrames")->setValue(1);
  dock->findChild<QCheckBox*>("comparisonAccuracyFull")->setChecked(false);
  REQUIRE(dock->findChild<QPushButton*>("comparisonAccuracy") != nullptr);

  // Cancelled at the first progress report: no plot.
  auto cancel = QObject::connect(dock, &ComparisonDock::accuracyProgress, dock, [dock] { dock->cancelAccuracyStudy(); });
  CHECK_FALSE(dock->runAccuracyStudy());
  QObject::disconnect(cancel);
  CHECK(dock->accuracyPoints().empty());
  CHECK(dock->accuracyPlot().isNull());
  CHECK(dock->accuracyPlotDialog() == nullptr);

  QSignalSpy progress(dock, &ComparisonDock::accuracyProgress);
  REQUIRE(dock->runAccuracyStudy());
  CHECK(progress.count() > 2);
  const std::vector<AccuracyPoint> points = dock->accuracyPoints();
  REQUIRE(points.size() > 5);
  CHECK(std::any_of(points.begin(), points.end(), [](const AccuracyPoint& p) { return p.pareto; }));
  for (const AccuracyPoint& p : points) CHECK(std::isfinite(p.meanDeltaE));
  CHECK(points.front().mode == "composite");
  CHECK(dock->accuracyPlot().size() == QSize(kAccuracyPlotWidth, kAccuracyPlotHeight));
  REQUIRE(dock->accuracyPlotDialog() != nullptr);
  CHECK(dock->accuracyPlotDialog()->isVisible());
  const QString csv = QString::fromUtf8(VOXLAB_TEST_OUTPUT) + "/dock-accuracy.csv";
  REQUIRE(dock->saveAccuracyCsv(csv));
  QFile f(csv);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
  CHECK(lines.front().startsWith("dataset,mode,mapper"));
  CHECK(lines.size() == static_cast<int>(points.size()) + 1);

  // A second study cancelled midway keeps the first.
  cancel = QObject::connect(dock, &ComparisonDock::accuracyProgress, dock, [dock](double fraction) {
    if (fraction > 0.5) dock->cancelAccuracyStudy();
  });
  CHECK_FALSE(dock->runAccuracyStudy());
  QObject::disconnect(cancel);
  CHECK(dock->accuracyPoints().size() == points.size());
  CHECK(dock->accuracyPlot().size() == QSize(kAccuracyPlotWidth, kAccuracyPlotHeight));
  // The view renders again after the study.
  CHECK(stddevOfLuma(window.view()->grab(ScreenshotScope::LeftSide)) > 5.0);
}

TEST_CASE("comparison dock: the ray probe plots our mapper's samples", "[ui][gl][comparison]") {
  app();
  WindowOptions options = cpuWindowOptions();
  options.rightMapper = "fixedpoint";
  MainWindow window(options);
  REQUIRE(showAndLoad(window, {1000, 640}, kSource));
  showDock(window);
  window.view()->grab(ScreenshotScope::WholeView); // a frame to probe
  RayProbePanel* probe = window.comparisonDock()->probePanel();
  vtkRenderer* left = window.view()->scene().renderer(Side::Left);
  const int w = left->GetSize()[0], h = left->GetSize()[1];
  probe->probe(w / 2, h / 2);
  const ProbeResult& ours = probe->plot(Side::Left)->result();
  REQUIRE(ours.available);
  REQUIRE(ours.samples.size() > 2);
  for (std::size_t i = 1; i < ours.samples.size(); ++i) {
    INFO("sample " << i);
    CHECK(ours.samples[i].a >= ours.samples[i - 1].a);
    CHECK(ours.samples[i].t > ours.samples[i - 1].t);
  }
  CHECK(ours.samples.back().a > 0.0f);
  const ProbeResult& theirs = probe->plot(Side::Right)->result();
  CHECK_FALSE(theirs.available);
  CHECK(QString::fromStdString(theirs.why).contains("not available"));

  // With Probe on, a click in the view probes that pixel instead of turning the camera.
  probe->setProbing(true);
  QSignalSpy probed(probe, &RayProbePanel::probed);
  VtkViewport* vp = window.view()->viewport();
  const QPoint centreOfLeft(vp->width() / 4, vp->height() / 2);
  QTest::mouseClick(vp, Qt::LeftButton, {}, centreOfLeft);
  REQUIRE(probed.count() == 1);
  CHECK(std::abs(probed.at(0).at(0).toInt() - w / 2) <= 2);
  CHECK(probe->plot(Side::Left)->result().available);
  probe->setProbing(false);
}

// Not a test: the screenshot of the comparison dock in docs/ui.md (hidden from ctest; run as
// docs/ui.md says). The default head CT, ours on the left against VTK's fixed-point mapper.
TEST_CASE("docs/ui.md comparison dock screenshot", "[.comparison-docs]") {
  app();
  const QByteArray env = qgetenv("VOXLAB_DOCS_OUT");
  const QString dir = env.isEmpty() ? QString::fromUtf8(VOXLAB_TEST_OUTPUT) + "/docs" : QString::fromUtf8(env);
  QDir().mkpath(dir);
  QSettings().clear();
  WindowOptions options = cpuWindowOptions();
  options.rightMapper = "fixedpoint";
  MainWindow window(options);
  REQUIRE(showAndLoad(window, {1280, 800}, {}));
  ComparisonDock* dock = window.comparisonDock();
  showDock(window);
  dock->setFloating(true);
  dock->resize(560, 980);
  QTest::qWait(200);
  window.view()->grab(ScreenshotScope::WholeView);
  dock->findChild<QComboBox*>("comparisonDiffMode")->setCurrentIndex(1); // dE76
  REQUIRE(dock->compare());
  REQUIRE(dock->measure());
  vtkRenderer* left = window.view()->scene().renderer(Side::Left);
  dock->probePanel()->probe(left->GetSize()[0] / 2, left->GetSize()[1] / 2);
  QTest::qWait(200);
  const QString path = dir + "/comparison-dock.png";
  REQUIRE(dock->grab().save(path, "PNG", 9));
  std::printf("wrote %s\n", qPrintable(path));
}
