// Pre-integrated compositing (core/PreIntegration.h, RenderParams::preIntegration) against
// analytic answers: equal front and back values give the 1D table's corrected step, a constant
// medium gives Beer-Lambert, and a thin transfer-function spike that point samples at a
// coarse step hit or miss by luck is integrated to its analytic opacity.
#include "core/PreIntegration.h"
#include "core/RayCaster.h"
#include "core/RenderPlan.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

TEST_CASE("pre-integration with equal front and back values is the corrected 1D step", "[core][preint]") {
  const TransferTable t = makeTable(0.0, 10.0, 4097, [](double v) {
    return Rgba{static_cast<float>(v / 10), 0.5f, 1.0f - static_cast<float>(v / 10), static_cast<float>(0.08 * v)};
  });
  PreIntegrationTable p;
  REQUIRE(p.build(t, 0.7, 2.0, true));
  CHECK_FALSE(p.build(t, 0.7, 2.0, true)); // unchanged: not rebuilt
  CHECK(p.builds() == 1);
  for (int i : {0, 17, 128, 255}) {
    const double v = p.value(i);
    const Rgba e = t.lookup(static_cast<float>(v));
    const double a = 1.0 - std::pow(1.0 - e.a, 0.7 / 2.0);
    const Rgba got = p.lookup(static_cast<float>(v), static_cast<float>(v));
    INFO("value " << v);
    CHECK_THAT(got.a, WithinAbs(a, 1e-6));
    CHECK_THAT(got.r, WithinAbs(e.r * a, 1e-6));
    CHECK_THAT(got.b, WithinAbs(e.b * a, 1e-6));
  }
  CHECK(p.build(t, 0.35, 2.0, true)); // another length: rebuilt
}

TEST_CASE("pre-integrated compositing of a constant medium is Beer-Lambert", "[core][preint]") {
  const Grid<float> g = makeGrid<float>(16, 16, 40, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  RenderParams p = compositeParams(constantTable({1.0f, 0.5f, 0.25f, 0.3f}), 0.37);
  p.preIntegration = true;
  rc.prepare(p, FrameGeometry{});
  CHECK(rc.plan().front.preIntegrated);
  CHECK_FALSE(rc.plan().front.emptySpaceSkipping);
  for (double d : {0.3, 2.5, 7.77, 30.0}) {
    Ray r = makeRay({7.3, 7.6, 0.5}, {0.1, 0, 1}, g.dims, 0.0, 1e6);
    r.tFar = r.tNear + d;
    const Rgba c = rc.castRay(r);
    const double expected = beerLambert(0.3, d);
    INFO("d " << d);
    CHECK_THAT(c.a, WithinAbs(expected, 1e-5));
    CHECK_THAT(c.g, WithinAbs(0.5 * expected, 1e-5));
  }
}

TEST_CASE("a thin spike of the transfer function is integrated, not hit or missed", "[core][preint]") {
  // f = 0.02 z along +z (0 to 1 over 51 voxels). The opacity is 0.5 per unit for values within
  // 0.005 of 0.5 and 0 elsewhere: the ray crosses the spike over 0.5 units, so its opacity is
  // 1 - 0.5^0.5 = 0.293. At step 2 (0.04 in value per step) a point sample lands in the spike
  // or not: 0 or 1 - 0.5^2 = 0.75 depending on the ray's start. Pre-integration gives 0.293
  // within its table's resolution (256 entries over the range, two sub-steps per entry
  // crossed): 0.03 here.
  const Grid<float> g = makeGrid<float>(8, 8, 51, [](int, int, int z) { return 0.02f * z; });
  const TransferTable spike = makeTable(0.0, 1.0, 4097, [](double v) {
    return Rgba{1, 1, 1, std::abs(v - 0.5) < 0.005 ? 0.5f : 0.0f};
  });
  RayCaster rc;
  bind(rc, g);
  const double exact = 1.0 - std::sqrt(0.5);
  for (double start : {0.0, 0.3, 0.9, 1.4}) {
    RenderParams p = compositeParams(spike, 2.0);
    p.skipEmptySpace = false;
    Ray r = makeRay({3.5, 3.5, start}, {0, 0, 1}, g.dims, 0.0, 1e6);
    p.preIntegration = true;
    rc.prepare(p, FrameGeometry{});
    const double pre = rc.castRay(r).a;
    p.preIntegration = false;
    rc.prepare(p, FrameGeometry{});
    const double point = rc.castRay(r).a;
    INFO("start " << start << ": pre-integrated " << pre << ", point samples " << point);
    CHECK_THAT(pre, WithinAbs(exact, 0.03));
    CHECK(std::abs(point - exact) > 0.2); // the 1D path really does hit or miss
  }
}
