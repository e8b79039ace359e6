// Levoy's weighting pre-integrated (core/LevoyIntegral.h, RenderParams::preIntegration in Levoy
// mode) against analytic and numeric answers: the closed-form cumulative against a numeric
// integral of the extinction, equal front and back values giving the point-sampled opacity,
// and a thin boundary that point samples at a coarse step hit or miss integrated to its exact
// opacity whatever the ray's start.
#include "core/LevoyIntegral.h"
#include "core/RayCaster.h"
#include "core/RenderPlan.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
double tau(double x, double a) { return std::fabs(x) < 1.0 ? -std::log(1.0 - a * (1.0 - std::fabs(x))) : 0.0; }

// Midpoint rule with many intervals: the integrand is smooth but for the kinks at -1, 0, 1.
double numericIntegral(double x0, double x1, double a) {
  const int n = 200000;
  const double h = (x1 - x0) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += tau(x0 + (i + 0.5) * h, a);
  return sum * h;
}
} // namespace

TEST_CASE("the triangle's closed-form cumulative equals the numeric integral of its extinction", "[core][preint][levoy]") {
  for (double a : {0.05, 0.5, 0.9}) {
    for (auto [x0, x1] : {std::pair{-3.0, 3.0}, {-0.7, 0.2}, {0.1, 0.95}, {-1.0, -0.4}, {0.5, 2.5}, {-2.0, -1.5}}) {
      const double closed = LevoyIntegral::cumulative(x1, a) - LevoyIntegral::cumulative(x0, a);
      INFO("apex " << a << ", x from " << x0 << " to " << x1);
      CHECK_THAT(closed, WithinAbs(numericIntegral(x0, x1, a), 1e-7));
      CHECK_THAT(LevoyIntegral::meanExtinction(x0, x1, a), WithinAbs(closed / (x1 - x0), 1e-9));
    }
  }
  // The whole triangle at apex 1: 2 * integral_0^1 -ln(1 - s) ds = 2, although tau is infinite
  // at the apex.
  CHECK_THAT(LevoyIntegral::cumulative(5.0, 1.0), WithinAbs(2.0, 1e-12));
  CHECK(LevoyIntegral::cumulative(-1.0, 0.7) == 0.0);
}

TEST_CASE("pre-integrating Levoy with equal front and back values is the point-sampled step", "[core][preint][levoy]") {
  // Base 100, half-width 20, apex 0.6 per unit, a step of 0.7 units of 2.
  for (float v : {100.0f, 90.0f, 113.0f, 119.9f, 125.0f}) {
    const double unit = 0.6 * std::max(0.0, 1.0 - std::fabs(v - 100.0) / 20.0);
    const double expected = 1.0 - std::pow(1.0 - unit, 0.35);
    INFO("value " << v);
    CHECK_THAT(LevoyIntegral::segmentOpacity(v, v, 100.0f, 20.0f, 0.6f, 0.35), WithinAbs(expected, 1e-6));
  }
  CHECK(LevoyIntegral::segmentOpacity(100.0f, 100.0f, 100.0f, 0.0f, 0.6f, 1.0) == 0.0f); // no half-width
  // Ends far apart on either side: the segment crosses the whole triangle, mean over its width.
  const double whole = LevoyIntegral::cumulative(1.0, 0.6);
  const double far = 1.0 - std::exp(-whole * 20.0 / 3000.0 * 1.0); // mean over 150 half-widths
  CHECK_THAT(LevoyIntegral::segmentOpacity(-1400.0f, 1600.0f, 100.0f, 20.0f, 0.6f, 1.0), WithinRel(far, 1e-5));
}

TEST_CASE("a thin Levoy boundary is integrated, not hit or missed", "[core][preint][levoy]") {
  // f = 0.02 z along +z: the gradient is 0.02 everywhere, the largest too, so the half-width is
  // the radius, 0.01, and the triangle spans z = 24.5 .. 25.5. Its exact opacity is
  // 1 - exp(-(0.01 / 0.02) * 2 H(1)) with H(1) = (1 - A) ln(1 - A) / A + 1, A = 0.8: 0.450.
  // At step 2 a point sample lands in the triangle or not, depending on the ray's start.
  const Grid<float> g = makeGrid<float>(8, 8, 51, [](int, int, int z) { return 0.02f * z; });
  RayCaster rc;
  bind(rc, g);
  const double a = 0.8;
  const double h1 = (1.0 - a) * std::log(1.0 - a) / a + 1.0;
  const double exact = 1.0 - std::exp(-0.5 * 2.0 * h1);
  double pointLo = 1.0, pointHi = 0.0;
  for (double start : {0.0, 0.3, 0.9, 1.4, 1.7}) {
    RenderParams p;
    p.front.mode = RenderMode::Levoy;
    p.front.levoy.baseIntensity = 0.5f;
    p.front.levoy.radius = 0.01f;
    p.front.levoy.color = {1.0f, 1.0f, 1.0f, static_cast<float>(a)};
    p.step = 2.0;
    p.earlyTerminationAlpha = 1.0f;
    p.skipEmptySpace = false;
    const Ray r = makeRay({3.5, 3.5, start}, {0, 0, 1}, g.dims, 0.0, 1e6);
    p.preIntegration = true;
    rc.prepare(p, FrameGeometry{});
    REQUIRE(rc.plan().front.preIntegrated);
    CHECK_FALSE(rc.plan().front.emptySpaceSkipping);
    const double pre = rc.castRay(r).a;
    p.preIntegration = false;
    rc.prepare(p, FrameGeometry{});
    REQUIRE_FALSE(rc.plan().front.preIntegrated);
    const double point = rc.castRay(r).a;
    pointLo = std::min(pointLo, point);
    pointHi = std::max(pointHi, point);
    INFO("start " << start << ": pre-integrated " << pre << ", point samples " << point << ", exact " << exact);
    CHECK_THAT(pre, WithinAbs(exact, 2e-4));
  }
  INFO("point samples from " << pointLo << " to " << pointHi);
  CHECK(pointHi - pointLo > 0.3); // the point-sampled path really does hit or miss
}

TEST_CASE("the plan says how Levoy is pre-integrated and where the light is computed", "[core][preint][levoy][plan]") {
  RenderParams p;
  p.front.mode = RenderMode::Levoy;
  p.preIntegration = true;
  const RenderPlan plan = makePlan(p);
  CHECK(plan.front.preIntegrated);
  CHECK(plan.describe().find("pre-integrated triangle (closed form per segment)") != std::string::npos);
  p.front.mode = RenderMode::Mip;
  CHECK_FALSE(makePlan(p).front.preIntegrated);
  // Lighting at the voxels is stated where it happens: on a shaded side with a cell to light.
  p.front.mode = RenderMode::Levoy;
  p.front.lighting.shade = true;
  p.shadeAtVoxels = true;
  CHECK(makePlan(p).front.litAtVoxels);
  CHECK(makePlan(p).describe().find("Phong shading lit at the cell's 8 voxels") != std::string::npos);
  p.interpolation = Interpolation::Nearest; // one voxel: nothing to interpolate
  CHECK_FALSE(makePlan(p).front.litAtVoxels);
  p.interpolation = Interpolation::Trilinear;
  p.front.lighting.shade = false;
  CHECK_FALSE(makePlan(p).front.litAtVoxels);
}
