#include "core/AnalyticField.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace voxlab::core;
using Catch::Matchers::WithinAbs;

TEST_CASE("Marschner-Lobb matches its closed form at known points", "[core][analytic]") {
  // At the origin r = 0: rho_r = cos(2 pi 6 cos 0) = 1, sin 0 = 0 -> (1 + 0.25 * 2) / 2.5 = 0.6
  CHECK_THAT(evaluateField(AnalyticFieldKind::MarschnerLobb, 0, 0, 0), WithinAbs(0.6, 1e-12));
  // At z = 1, r = 1: cos(pi/2) = 0 -> rho_r = 1, sin(pi/2) = 1 -> (0 + 0.5) / 2.5 = 0.2
  CHECK_THAT(evaluateField(AnalyticFieldKind::MarschnerLobb, 1, 0, 1), WithinAbs(0.2, 1e-12));
  // At z = -1, r = 0: (1 + 1 + 0.5) / 2.5 = 1
  CHECK_THAT(evaluateField(AnalyticFieldKind::MarschnerLobb, 0, 0, -1), WithinAbs(1.0, 1e-12));
}

TEST_CASE("Marschner-Lobb stays within [0, 1]", "[core][analytic]") {
  std::vector<float> v;
  sampleField(AnalyticFieldKind::MarschnerLobb, 41, 41, 41, v);
  REQUIRE(v.size() == 41u * 41u * 41u);
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  CHECK(*lo >= 0.0f);
  CHECK(*hi <= 1.0f + 1e-6f);
}

TEST_CASE("sampled grids put the corners exactly on the cube", "[core][analytic]") {
  std::vector<float> ramp;
  sampleField(AnalyticFieldKind::LinearRamp, 5, 3, 2, ramp);
  REQUIRE(ramp.size() == 30);
  CHECK(ramp[0] == 0.0f);  // x = -1
  CHECK(ramp[4] == 1.0f);  // x = +1
  CHECK(ramp[2] == 0.5f);  // x = 0
  std::vector<float> sphere;
  sampleField(AnalyticFieldKind::SphereDistance, 3, 3, 3, sphere);
  CHECK(sphere[13] == 0.0f); // centre voxel
  CHECK_THAT(sphere[0], WithinAbs(std::sqrt(3.0), 1e-6));
  CHECK(nodeCoordinate(0, 1) == 0.0); // a one-voxel axis sits at the centre
}

TEST_CASE("fields are found by their command-line id", "[core][analytic]") {
  REQUIRE(findAnalyticField("marschner-lobb") != nullptr);
  CHECK(findAnalyticField("marschner-lobb")->kind == AnalyticFieldKind::MarschnerLobb);
  CHECK(findAnalyticField("nope") == nullptr);
}
