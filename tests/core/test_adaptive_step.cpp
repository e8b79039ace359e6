// The adaptive step (RenderParams::adaptiveStep, integrators/AdaptiveComposite.h): finer only
// where the classified opacity changes fast. Against the exact opacity of a thin slab of the
// transfer function, and against the fixed step it refines.
#include "core/RayCaster.h"
#include "core/RenderPlan.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

TEST_CASE("the adaptive step integrates a thin slab that the fixed step over- or under-counts", "[core][adaptive]") {
  // f = 0.02 z along +z; opacity 0.3 per unit for values in [0.5, 0.526], i.e. z in [25, 26.3]:
  // the ray crosses 1.3 units of it, exact opacity 1 - 0.7^1.3 = 0.371. At step 2 a fixed
  // midpoint sample lands in the slab or not: 0.51 or 0. Where one lands, the adaptive step
  // splits it and its neighbours into 8 and is within a quarter sub-step per edge of exact.
  // Where none lands, nothing tells it the slab is there: it misses it too (its limit).
  const Grid<float> g = makeGrid<float>(8, 8, 51, [](int, int, int z) { return 0.02f * z; });
  const TransferTable slab = makeTable(0.0, 1.0, 4097, [](double v) {
    return Rgba{1, 1, 1, v >= 0.5 && v <= 0.526 ? 0.3f : 0.0f};
  });
  RayCaster rc;
  bind(rc, g);
  const double exact = 1.0 - std::pow(0.7, 1.3);
  int hits = 0;
  for (double start : {0.0, 0.2, 0.5, 0.9, 1.1, 1.4, 1.8}) {
    RenderParams p = compositeParams(slab, 2.0);
    const Ray r = makeRay({3.5, 3.5, start}, {0, 0, 1}, g.dims, 0.0, 1e6);
    p.adaptiveStep = 0.05f;
    rc.prepare(p, FrameGeometry{});
    REQUIRE(rc.plan().front.adaptiveStep);
    CHECK_FALSE(rc.plan().front.emptySpaceSkipping);
    const double adaptive = rc.castRay(r).a;
    p.adaptiveStep = 0.0f;
    rc.prepare(p, FrameGeometry{});
    REQUIRE_FALSE(rc.plan().front.adaptiveStep);
    const double fixed = rc.castRay(r).a;
    INFO("start " << start << ": adaptive " << adaptive << ", fixed " << fixed << ", exact " << exact);
    if (fixed == 0.0) {
      CHECK(adaptive == 0.0);
      continue;
    }
    ++hits;
    CHECK(std::abs(fixed - exact) > 0.1);
    CHECK_THAT(adaptive, WithinAbs(exact, 0.05));
  }
  CHECK(hits >= 3);
}

TEST_CASE("the adaptive step changes nothing where the opacity changes slowly", "[core][adaptive]") {
  // A constant medium: no sample differs from its neighbours, no step is split, so the image is
  // the fixed step's, bit for bit.
  const Grid<float> g = makeGrid<float>(16, 16, 40, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  RenderParams p = compositeParams(constantTable({1.0f, 0.5f, 0.25f, 0.3f}), 0.37);
  p.skipEmptySpace = false;
  const Ray r = makeRay({7.3, 7.6, 0.5}, {0.1, 0, 1}, g.dims, 0.0, 1e6);
  rc.prepare(p, FrameGeometry{});
  const Rgba fixed = rc.castRay(r);
  p.adaptiveStep = 0.01f;
  rc.prepare(p, FrameGeometry{});
  const Rgba adaptive = rc.castRay(r);
  CHECK(fixed.a > 0.5f);
  CHECK(adaptive.a == fixed.a);
  CHECK(adaptive.g == fixed.g);
}

TEST_CASE("the plan states the adaptive step and when it does not apply", "[core][adaptive][plan]") {
  RenderParams p;
  p.front.mode = RenderMode::Composite;
  p.adaptiveStep = 0.05f;
  CHECK(makePlan(p).front.adaptiveStep);
  CHECK(makePlan(p).describe().find("adaptive step: a step is split into up to 8 samples") != std::string::npos);
  p.opacityCorrection = false; // a split needs each sub-sample's opacity for its length
  CHECK_FALSE(makePlan(p).front.adaptiveStep);
  p.opacityCorrection = true;
  p.front.mode = RenderMode::Mip;
  CHECK_FALSE(makePlan(p).front.adaptiveStep);
}
