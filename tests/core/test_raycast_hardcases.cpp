// Hard inputs for the ray caster: tiny steps, NaN and Inf voxels, negative CT values,
// anisotropic spacing, one-voxel-thick volumes, non-uniform scaling in the camera.
#include "core/GradientVolume.h"
#include "core/RayCaster.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

// ---------------------------------------------------------------------------------------------
// Hard cases.

TEST_CASE("very small steps on a short ray match the analytic opacity", "[core][hard]") {
  // 2 voxels of a constant medium at 0.1 per unit: 1 - 0.9^2 = 0.19, with 1000..2000 steps.
  // Tolerance 3e-5: 2000 float additions to an accumulator below 0.2 (half-ulp 7.5e-9 each).
  const Grid<float> g = makeGrid<float>(6, 6, 6, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  for (double step : {1e-3, 2e-3, 1.7e-3}) {
    rc.prepare(compositeParams(constantTable({1, 1, 1, 0.1f}), step), FrameGeometry{});
    Ray r = makeRay({2.5, 2.5, 1.0}, {0.2, 0.1, 1}, g.dims, 0.0, 1e6);
    r.tFar = 2.0;
    const Rgba c = rc.castRay(r);
    INFO("step " << step);
    CHECK_THAT(c.a, WithinAbs(0.19, 3e-5));
  }
}

TEST_CASE("NaN voxels are transparent and never reach the image", "[core][hard]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  SECTION("a NaN slice removes exactly the samples whose cells touch it") {
    // Constant 1.0 at 0.1 per unit, the slice z = 10 NaN; a ray along +z from 0 to 20, step 1,
    // samples at 0.5 .. 19.5. Trilinear: the samples at 9.5 and 10.5 interpolate a NaN corner
    // and drop out -> 18 samples: 1 - 0.9^18. Nearest: only 9.5 rounds to z = 10 -> 1 - 0.9^19.
    Grid<float> g = makeGrid<float>(8, 8, 21, [](int, int, int) { return 1.0f; });
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) g.at(x, y, 10) = nan;
    RayCaster rc;
    bind(rc, g);
    for (auto [interp, samples] : {std::pair{Interpolation::Trilinear, 18}, std::pair{Interpolation::Nearest, 19}}) {
      RenderParams p = compositeParams(constantTable({1, 1, 1, 0.1f}), 1.0);
      p.interpolation = interp;
      rc.prepare(p, FrameGeometry{});
      const Rgba c = rc.castRay(makeRay({3.5, 3.5, 0}, {0, 0, 1}, g.dims, 0.0, 1e6));
      CHECK_THAT(c.a, WithinAbs(beerLambert(0.1, samples), 1e-6)); // float rounding, 20 steps
      CHECK(allFinite(c));
    }
  }
  SECTION("scattered NaN and Inf voxels: every mode gives finite colours") {
    Grid<float> g = blobs();
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> pick(0, 31);
    const float inf = std::numeric_limits<float>::infinity();
    for (int i = 0; i < 600; ++i) g.at(pick(rng), pick(rng), pick(rng)) = i % 3 == 0 ? nan : (i % 3 == 1 ? inf : -inf);
    const int w = 24, h = 20;
    const FrameGeometry view = rotatedView(g.dims, w, h);
    RayCaster rc;
    bind(rc, g);
    for (RenderMode m : {RenderMode::Composite, RenderMode::Mip, RenderMode::MinIp, RenderMode::Isosurface,
                         RenderMode::Levoy, RenderMode::Slicer}) {
      for (bool shade : {false, true}) {
        RenderParams p = busyScene();
        p.plane.enabled = false;
        p.front.mode = m;
        p.front.lighting.shade = shade;
        p.front.iso.value = 0.5f;
        p.front.transfer = makeTable(0.0, 1.0, 64, [](double v) { // never fully transparent
          return Rgba{static_cast<float>(v), 0.5f, 0.5f, static_cast<float>(0.05 + 0.3 * v)};
        });
        rc.prepare(p, view);
        int bad = 0, opaque = 0;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const Rgba c = rc.castRay(rc.pixel(x, y));
            bad += !allFinite(c) || c.a < 0.0f || c.a > 1.0f;
            opaque += c.a > 0.0f;
          }
        INFO(modeName(m) << " shade " << shade);
        CHECK(bad == 0);
        CHECK(opaque > 0);
      }
    }
  }
}

TEST_CASE("int16 CT values from -1024 with a table over [-1024, 3071]", "[core][hard]") {
  // Air -1024, a bone block of 1000 in z 8..15, x and y 4..11. Table: one entry per integer,
  // r = (v + 1024) / 4095, opacity 0.5 per unit above 500.
  Grid<std::int16_t> g = makeGrid<std::int16_t>(16, 16, 24, [](int x, int y, int z) {
    const bool bone = x >= 4 && x <= 11 && y >= 4 && y <= 11 && z >= 8 && z <= 15;
    return bone ? 1000 : -1024;
  });
  const TransferTable t = makeTable(-1024.0, 3071.0, 4096, [](double v) {
    return Rgba{static_cast<float>((v + 1024.0) / 4095.0), 0, 0, v > 500 ? 0.5f : 0.0f};
  });
  RayCaster rc;
  bind(rc, g);
  const Ray through = makeRay({7.5, 7.5, -1}, {0, 0, 1}, g.dims);
  const Ray air = makeRay({1.5, 7.5, -1}, {0, 0, 1}, g.dims);
  RenderParams p;
  p.front.transfer = t;
  p.front.mode = RenderMode::Mip;
  rc.prepare(p, FrameGeometry{});
  // The entry of 1000, r = 2024 / 4095 at opacity 0.5, premultiplied. Tolerance: float.
  CHECK_THAT(rc.castRay(through).r, WithinAbs(0.5 * 2024.0 / 4095.0, 1e-7));
  CHECK(rc.castRay(through).a == 0.5f);
  CHECK(rc.castRay(air).a == 0.0f); // -1024: the first entry, transparent
  p.front.mode = RenderMode::MinIp;
  rc.prepare(p, FrameGeometry{});
  CHECK(rc.castRay(through).a == 0.0f); // the minimum is air
  // Composite, step 1 from z = 0: midpoints k + 0.5. Trilinear between -1024 and 1000 passes 500
  // at 0.753 of a voxel, so exactly the midpoints 8.5 .. 14.5 are opaque: 1 - 0.5^7.
  RenderParams c = compositeParams(t, 1.0);
  rc.prepare(c, FrameGeometry{});
  const Rgba comp = rc.castRay(through);
  CHECK_THAT(comp.a, WithinAbs(1.0 - std::pow(0.5, 7), 1e-6));
  CHECK(rc.castRay(air).a == 0.0f);
}

TEST_CASE("anisotropic spacing: steps and opacity are in world units", "[core][hard]") {
  // 6 x 6 x 10 voxels with spacing (1, 1, 3): a pixel ray down z crosses 9 cells = 27 world
  // units. Opacity 0.1 per unit distance: 1 - 0.9^27; with unitDistance 3: 1 - 0.9^9.
  // Tolerance 2e-6 (float accumulation over <= 54 steps).
  Grid<float> g = makeGrid<float>(6, 6, 10, [](int, int, int) { return 0.5f; });
  g.spacing[2] = 3.0;
  const FrameGeometry view = orthoDownZ(g.dims, g.spacing, 8, 8);
  RayCaster rc;
  bind(rc, g);
  for (double step : {1.0, 0.5, 0.8}) {
    for (double unit : {1.0, 3.0}) {
      RenderParams p = compositeParams(constantTable({1, 1, 1, 0.1f}), step);
      p.unitDistance = unit;
      rc.prepare(p, view);
      const Ray r = rc.pixel(4, 3);
      REQUIRE(r.hit());
      CHECK_THAT(r.tFar - r.tNear, WithinAbs(27.0, 1e-9));
      INFO("step " << step << " unit distance " << unit);
      CHECK_THAT(rc.castRay(r).a, WithinAbs(beerLambert(0.1, 27.0, unit), 2e-6));
    }
  }
  SECTION("gradients and shading see world-space normals") {
    // f = 3 z per voxel = 1 per world unit along z: the largest world gradient magnitude is 1.
    Grid<float> rz = makeGrid<float>(6, 6, 10, [](int, int, int z) { return 3.0f * z; });
    rz.spacing[2] = 3.0;
    GradientVolume gv;
    gv.build(rz.view());
    CHECK_THAT(gv.maxWorldMagnitude(), WithinAbs(1.0, 1e-6));
    // Shaded composite looking down the gradient: ka + kd + ks = 1 on a white table.
    RayCaster shaded;
    bind(shaded, rz);
    RenderParams p = compositeParams(constantTable({0.5f, 0.5f, 0.5f, 0.1f}, 0.0, 27.0), 1.0);
    p.front.lighting.shade = true;
    shaded.prepare(p, view);
    const Rgba c = shaded.castRay(shaded.pixel(4, 3));
    CHECK_THAT(c.r, WithinAbs(0.6 * c.a, 1e-6)); // 0.5 (0.1 + 0.7) + 0.2
    CHECK_THAT(c.a, WithinAbs(beerLambert(0.1, 27.0), 2e-6));
  }
}

TEST_CASE("a one-voxel-thick volume renders and MIP sees the slice", "[core][hard]") {
  // 8 x 8 x 1 with f = x + 10 y; table over [0, 80] with 321 entries (0.25 apart), r = v / 80.
  const Grid<float> g = makeGrid<float>(8, 8, 1, [](int x, int y, int) { return x + 10 * y; });
  const TransferTable t = makeTable(0.0, 80.0, 321, [](double v) { return Rgba{static_cast<float>(v / 80.0), 0, 0, 1}; });
  RayCaster rc;
  bind(rc, g);
  RenderParams p;
  p.front.mode = RenderMode::Mip;
  p.front.transfer = t;
  rc.prepare(p, FrameGeometry{});
  // Down through the slice at (2.25, 3.5): entry == exit, the bilinear value 37.25 (an entry).
  const Ray down = makeRay({2.25, 3.5, 5}, {0, 0, -1}, g.dims);
  REQUIRE(down.hit());
  CHECK(down.tNear == down.tFar);
  CHECK_THAT(rc.castRay(down).r, WithinAbs(37.25 / 80.0, 1e-7));
  // Along the slice at y = 3: the maximum, at x = 7, is 37.
  CHECK_THAT(rc.castRay(makeRay({-1, 3, 0}, {1, 0, 0}, g.dims)).r, WithinAbs(37.0 / 80.0, 1e-7));
  // Composite through a zero-thickness slab accumulates nothing; along it, a path of 7.
  RenderParams c = compositeParams(constantTable({1, 1, 1, 0.25f}, 0.0, 80.0), 1.0);
  rc.prepare(c, FrameGeometry{});
  CHECK(rc.castRay(down).a == 0.0f);
  CHECK_THAT(rc.castRay(makeRay({-1, 3, 0}, {1, 0, 0}, g.dims)).a, WithinAbs(beerLambert(0.25, 7.0), 1e-6));
  // Every mode renders a full image without trouble.
  const double spacing[3] = {1, 1, 1};
  const FrameGeometry view = orthoDownZ(g.dims, spacing, 16, 16);
  for (RenderMode m : {RenderMode::Composite, RenderMode::Mip, RenderMode::MinIp, RenderMode::Isosurface,
                       RenderMode::Levoy, RenderMode::Slicer}) {
    RenderParams q = busyScene();
    q.plane.enabled = false;
    q.front.mode = m;
    q.front.transfer = t;
    rc.prepare(q, view);
    int bad = 0;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) bad += !allFinite(rc.castRay(rc.pixel(x, y)));
    INFO(modeName(m));
    CHECK(bad == 0);
  }
  p.front.mode = RenderMode::Mip;
  rc.prepare(p, view);
  const std::vector<std::uint8_t> img = renderWhole(rc, 16, 16);
  // Pixel (5, 9) looks down at world (-1 + 5.5 * 9/16, -1 + 9.5 * 9/16) = (2.09375, 4.34375):
  // MIP = 2.09375 + 43.4375 = 45.53125, nearest entry 45.5 -> r = 45.5 / 80 -> byte 145.
  CHECK(img[(9 * 16 + 5) * 4] == static_cast<int>(45.5 / 80.0 * 255.0 + 0.5));
  CHECK(img[(9 * 16 + 5) * 4 + 3] == 255);
}

TEST_CASE("a camera with non-uniform scaling", "[core][hard]") {
  // indexFromWorld = diag(2, 1, 1): 17 voxels along x span 8 world units. A world ray along x
  // moves 2 index units per world unit; opacity is per world unit: 1 - 0.8^8.
  const Grid<float> g = makeGrid<float>(17, 9, 9, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  RenderParams p = compositeParams(constantTable({1, 1, 1, 0.2f}), 0.5);
  FrameGeometry geo;
  geo.indexFromWorld.m[0] = 2.0;
  geo.normalFromIndex.m[0] = 2.0; // A = diag(1/2, 1, 1), (A^-1)^T = diag(2, 1, 1)
  rc.prepare(p, geo);
  Ray r;
  r.worldOrigin = {-1, 4, 4};
  r.worldDirection = {1, 0, 0};
  r.origin = geo.indexFromWorld.transformPoint(r.worldOrigin);
  r.direction = geo.indexFromWorld.transformVector(r.worldDirection);
  REQUIRE(clipToBox(r, g.dims, 0.0, 100.0));
  CHECK_THAT(r.tNear, WithinAbs(1.0, 1e-12));
  CHECK_THAT(r.tFar, WithinAbs(9.0, 1e-12));
  CHECK_THAT(rc.castRay(r).a, WithinAbs(beerLambert(0.2, 8.0), 2e-6)); // float, 16 steps

  SECTION("shaded and Levoy renders through a scaled, rotated camera stay finite") {
    const int w = 24, h = 20;
    FrameGeometry view = rotatedView(blobs().dims, w, h);
    Mat4 scale;
    scale.m[0] = 2.0;
    view.indexFromWorld = multiply(view.indexFromWorld, scale);
    // index = M S world: A = (M S)^-1 linear, (A^-1)^T = (R S)^T = S R^T (S diagonal).
    for (int j = 0; j < 3; ++j) view.normalFromIndex.m[j] *= 2.0;
    RayCaster big;
    bind(big, blobs());
    for (RenderMode m : {RenderMode::Composite, RenderMode::Levoy, RenderMode::Isosurface}) {
      RenderParams q = busyScene();
      q.front.mode = m;
      big.prepare(q, view);
      int bad = 0, seen = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const Rgba c = big.castRay(big.pixel(x, y));
          bad += !allFinite(c);
          seen += c.a > 0.0f;
        }
      INFO(modeName(m));
      CHECK(bad == 0);
      CHECK(seen > 0);
    }
  }
}
