// Label placement for the accuracy plots (issue 12 item 5): crowded points keep readable,
// non-overlapping labels inside the plot, and the plot numbers its front.
#include <catch2/catch.hpp>

#include "AccuracyPlot.h"
#include "PlotLabels.h"
#include "../test_skip.h"

#include <QColor>
#include <QGuiApplication>

#include <algorithm>
#include <cstdlib>

using voxlab::LabelBox;
using voxlab::LabelPlacement;
using voxlab::LabelRequest;

namespace {
void checkLayout(const std::vector<LabelRequest>& req, const std::vector<LabelPlacement>& got, const LabelBox& bounds,
                 const std::vector<LabelBox>& obstacles) {
  REQUIRE(got.size() == req.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    INFO("label " << i << " at " << got[i].box.x << "," << got[i].box.y);
    CHECK_FALSE(got[i].overlaps);
    CHECK(got[i].box.inside(bounds));
    CHECK(got[i].box.w == req[i].w);
    CHECK(got[i].box.h == req[i].h);
    for (std::size_t j = 0; j < i; ++j) CHECK_FALSE(got[i].box.intersects(got[j].box));
    for (const LabelBox& o : obstacles) CHECK_FALSE(got[i].box.intersects(o));
  }
}
} // namespace

TEST_CASE("twelve points within a few pixels get twelve labels that neither overlap nor leave the plot",
          "[app][accuracy][plot]") {
  const LabelBox bounds{80, 50, 600, 400};
  std::vector<LabelRequest> req;
  std::vector<LabelBox> obstacles;
  for (int i = 0; i < 12; ++i) { // a 4 x 3 cluster, 2 pixels apart
    const double x = 300 + 2 * (i % 4), y = 200 + 2 * (i / 4);
    req.push_back({x, y, i < 9 ? 14.0 : 20.0, 15.0});
    obstacles.push_back(voxlab::markerBox(x, y, 6.5));
  }
  const std::vector<LabelPlacement> got = voxlab::placeLabels(req, bounds, obstacles);
  checkLayout(req, got, bounds, obstacles);
  // Most sit away from their point, so they are drawn with a leader line.
  CHECK(std::count_if(got.begin(), got.end(), [](const LabelPlacement& p) { return p.leader; }) >= 4);

  SECTION("the same cluster in the plot's corner stays inside the bounds") {
    std::vector<LabelRequest> corner = req;
    std::vector<LabelBox> cornerObstacles;
    for (LabelRequest& r : corner) {
      r.x += 600 + 80 - 300 - 10; // next to the right edge
      r.y += 50 - 200 + 4;        // and the top
      cornerObstacles.push_back(voxlab::markerBox(r.x, r.y, 6.5));
    }
    checkLayout(corner, voxlab::placeLabels(corner, bounds, cornerObstacles), bounds, cornerObstacles);
  }
  SECTION("labels too many for the rings are still placed, anywhere free") {
    std::vector<LabelRequest> many;
    for (int i = 0; i < 60; ++i) many.push_back({300, 200, 20, 15});
    voxlab::LabelLayoutOptions o;
    o.rings = 1;
    checkLayout(many, voxlab::placeLabels(many, bounds, {}, {}, o), bounds, {});
  }
}

TEST_CASE("a lone point's label sits at its upper right, without a leader line", "[app][accuracy][plot]") {
  const std::vector<LabelPlacement> got = voxlab::placeLabels({{200, 200, 14, 15}}, {0, 0, 400, 400}, {});
  REQUIRE(got.size() == 1);
  CHECK_FALSE(got[0].leader);
  CHECK(got[0].box.x > 200);           // right of the point
  CHECK(got[0].box.y + got[0].box.h < 200); // above it
  // Avoided markers are kept clear while there is room: the upper right is taken, so it moves.
  const std::vector<LabelPlacement> moved =
      voxlab::placeLabels({{200, 200, 14, 15}}, {0, 0, 400, 400}, {}, {got[0].box});
  CHECK_FALSE(moved[0].box.intersects(got[0].box));
  // A full plot: overlap is unavoidable and reported.
  const std::vector<LabelPlacement> full = voxlab::placeLabels({{5, 5, 14, 15}}, {0, 0, 12, 12}, {});
  CHECK(full[0].overlaps);
}

TEST_CASE("the accuracy plot numbers a crowded front and lists it in the key", "[app][accuracy][plot]") {
  // QPainter's text needs a QGuiApplication (offscreen); another test of this process may have
  // made a plain QCoreApplication first.
  static int argc = 1;
  static char name[] = "voxlab_app_tests";
  static char* argv[] = {name, nullptr};
  if (!QCoreApplication::instance()) {
    setenv("QT_QPA_PLATFORM", "offscreen", 0);
    new QGuiApplication(argc, argv);
  }
  if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
    VOXLAB_SKIP("a QCoreApplication exists in this process (run this test case alone)");
  }
  std::vector<voxlab::AccuracyPoint> pts;
  for (int i = 0; i < 12; ++i) { // a front of 12 within 1 % in time and 0.01 dE of each other
    voxlab::AccuracyPoint p;
    p.dataset = "d";
    p.mode = "composite";
    p.mapper = "voxlab";
    p.variant = "linear step " + std::to_string(i);
    p.ms = 20.0 + 0.02 * i;
    p.meanDeltaE = 1.0 - 0.001 * i;
    p.pareto = true;
    pts.push_back(p);
  }
  const QImage img = voxlab::drawAccuracyPlot(pts, "crowded");
  REQUIRE(img.width() == voxlab::kAccuracyPlotWidth);
  REQUIRE(img.height() == voxlab::kAccuracyPlotHeight);
  // The key on the right has text in it (dark pixels right of the plot frame).
  int dark = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = voxlab::kAccuracyPlotWidth - voxlab::kAccuracyPlotKeyWidth; x < img.width(); ++x)
      if (qGray(img.pixel(x, y)) < 100) ++dark;
  CHECK(dark > 500);
}
