// The accuracy study's Pareto front on hand-made points, and one scene's study.
#include <catch2/catch.hpp>

#include "AccuracyStudy.h"
#include "TransferPreset.h"
#include "VolumeLoader.h"

#include <vtkNew.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

using voxlab::AccuracyPoint;

namespace {
AccuracyPoint point(const char* dataset, const char* mode, double ms, double dE) {
  AccuracyPoint p;
  p.dataset = dataset;
  p.mode = mode;
  p.ms = ms;
  p.meanDeltaE = dE;
  return p;
}
} // namespace

TEST_CASE("the Pareto front keeps exactly the points nothing beats on both time and error", "[app][accuracy]") {
  std::vector<AccuracyPoint> pts{point("a", "composite", 10, 5),  // front: fastest
                                 point("a", "composite", 20, 2),  // front
                                 point("a", "composite", 25, 3),  // beaten by (20, 2)
                                 point("a", "composite", 40, 1),  // front: most accurate
                                 point("a", "composite", 40, 1.5), // beaten by (40, 1): same time, worse
                                 point("a", "iso", 30, 9),        // another mode: alone, so on its front
                                 point("b", "composite", 50, 4)}; // another data set: alone
  voxlab::markParetoFront(pts);
  const bool expected[] = {true, true, false, true, false, true, true};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    INFO("point " << i);
    CHECK(pts[i].pareto == expected[i]);
  }
  // Two identical points do not dominate each other.
  std::vector<AccuracyPoint> same{point("a", "iso", 5, 1), point("a", "iso", 5, 1)};
  voxlab::markParetoFront(same);
  CHECK(same[0].pareto);
  CHECK(same[1].pareto);
}

// The per-scene study on a tiny Marschner-Lobb volume (needs a display: GL for VTK's mappers).
TEST_CASE("studyScene on a small Marschner-Lobb volume gives finite errors and a front", "[app][accuracy][gl]") {
  if (!std::getenv("DISPLAY")) {
    WARN("no DISPLAY: skipped (run under xvfb-run)");
    return;
  }
  const voxlab::LoadResult loaded = voxlab::loadVolume("generated:marschner-lobb:16");
  REQUIRE(loaded.ok);
  const voxlab::LoadedVolume& vol = loaded.volume;
  vtkNew<vtkVolumeProperty> property;
  voxlab::applyPreset(voxlab::defaultPresetFor(vol.info.modality, vol.info.range[0]), vol.info.range[0],
                      vol.info.range[1], property);
  voxlab::StudyOptions o;
  o.width = o.height = 32;
  o.frames = 1;
  o.refSupersample = 1;
  o.quick = true;
  std::vector<double> fractions;
  std::string error;
  const std::vector<AccuracyPoint> points = voxlab::studyScene(
      vol, property, nullptr, "composite", o,
      [&](double f, const std::string&) {
        fractions.push_back(f);
        return true;
      },
      nullptr, error);
  INFO(error);
  REQUIRE(error.empty());
  REQUIRE(points.size() > 5);
  bool front = false;
  for (const AccuracyPoint& p : points) {
    INFO(p.variant);
    CHECK(p.mode == "composite");
    CHECK(std::isfinite(p.meanDeltaE));
    CHECK(p.meanDeltaE >= 0.0);
    CHECK(p.ms > 0.0);
    front = front || p.pareto;
  }
  CHECK(front);
  REQUIRE(fractions.size() > 2);
  CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  CHECK(fractions.back() == 1.0);

  // Cancelled at the first report: nothing, and says so.
  const std::vector<AccuracyPoint> none = voxlab::studyScene(
      vol, property, nullptr, "composite", o, [](double, const std::string&) { return false; }, nullptr, error);
  CHECK(none.empty());
  CHECK(error == "cancelled");
}
