// The accuracy study's Pareto front on hand-made points.
#include <catch2/catch.hpp>

#include "AccuracyStudy.h"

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
