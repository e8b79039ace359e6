// The convergence plot's layout and drawing (app/ConvergePlot): frames on a log2 axis across the
// plot area, error upwards, every point where the layout says and drawn there.
#include "ConvergePlot.h"

#include <catch2/catch.hpp>

#include <QColor>
#include <QCoreApplication>
#include <QGuiApplication>

using namespace voxlab;
using Catch::Matchers::WithinAbs;

namespace {
void ensureGuiApplication() {
  if (QCoreApplication::instance()) return;
  qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "voxlab_app_tests";
  static char* argv[] = {name, nullptr};
  static QGuiApplication app(argc, argv);
}

// The samples of docs/accuracy.md's CT run: the error falls, then levels off.
const std::vector<ConvergeSample> kSamples = {{1, 0.02, 0.915}, {2, 0.06, 0.917}, {4, 0.12, 0.886},
                                              {8, 0.25, 0.870}, {16, 0.47, 0.862}, {32, 0.97, 0.858}};
} // namespace

TEST_CASE("the convergence plot puts frames on a log2 axis and the error upwards", "[app][plot][converge]") {
  const ConvergePlotLayout l = layoutConvergePlot(kSamples);
  REQUIRE(l.points.size() == kSamples.size());
  CHECK_THAT(l.points.front().x, WithinAbs(l.left, 1e-9));  // 1 frame: the left edge
  CHECK_THAT(l.points.back().x, WithinAbs(l.right, 1e-9));  // 32 frames: the right edge
  for (std::size_t i = 1; i < l.points.size(); ++i) {
    // Equal steps per doubling: 1, 2, 4 ... 32 are five equal intervals.
    CHECK_THAT(l.points[i].x - l.points[i - 1].x, WithinAbs((l.right - l.left) / 5.0, 1e-9));
  }
  // Larger error higher up (smaller y), linear in dE, inside the plot area.
  CHECK(l.points[1].y < l.points[0].y); // 0.917 above 0.915
  CHECK(l.points[5].y > l.points[4].y);
  const double perDe = (l.bottom - l.top) / (l.yHi - l.yLo);
  CHECK_THAT(l.points[0].y - l.points[3].y, WithinAbs((0.870 - 0.915) * perDe, 1e-9));
  for (const auto& p : l.points) {
    CHECK(p.y >= l.top);
    CHECK(p.y <= l.bottom);
  }
  CHECK(l.yLo < 0.858);
  CHECK(l.yHi > 0.917);
  CHECK(layoutConvergePlot({}).points.empty());
}

TEST_CASE("the convergence plot draws its points where the layout puts them", "[app][plot][converge]") {
  ensureGuiApplication();
  const QImage img = drawConvergePlot(kSamples, "head CT, shaded composite");
  REQUIRE_FALSE(img.isNull());
  CHECK(img.width() == kConvergePlotWidth);
  CHECK(img.height() == kConvergePlotHeight);
  const ConvergePlotLayout l = layoutConvergePlot(kSamples);
  for (const auto& p : l.points) {
    const QColor c = img.pixelColor(static_cast<int>(p.x + 0.5), static_cast<int>(p.y + 0.5));
    INFO("point at " << p.x << ", " << p.y << ": " << c.red() << " " << c.green() << " " << c.blue());
    CHECK(c.blue() > c.red() + 60); // the curve's blue, not the white background or grey grid
  }
  CHECK(drawConvergePlot({}, "nothing").isNull());
}
