// Hard cases of geometry (issue 12, item 6), on the packet and the scalar path: the camera a
// million units away, and volumes that are a single line of voxels (1x1xN, Nx1x1).
#include "core/RayCaster.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

namespace {


int byteOf(double a) { return static_cast<int>(std::lround(std::clamp(a, 0.0, 1.0) * 255.0)); }

} // namespace

TEST_CASE("the camera a million units away sees the volume as from close by", "[core][hard][extremes]") {
  // A 21^3 constant medium (0.05 per unit), the eye at z = 1e6 + 10 above its centre, a field of
  // view of 24 units at that distance. Each ray's opacity is Beer-Lambert over its own path
  // through the box, to 1e-4 on the scalar path and one LSB on the packet path; the centre ray
  // crosses the whole 20 units of z.
  const Grid<float> g = makeGrid<float>(21, 21, 21, [](int, int, int) { return 0.5f; });
  RenderParams p = compositeParams(constantTable({1, 1, 1, 0.05f}), 0.5);
  const double distance = 1e6;
  const double fov = 2.0 * std::atan(12.0 / distance) * 180.0 / 3.14159265358979323846;
  const FrameGeometry view = perspectiveView(33, 33, {10, 10, 10 + distance}, fov, distance - 100, distance + 100);
  RayCaster rc;
  bind(rc, g);
  rc.prepare(p, view);
  const std::vector<std::uint8_t> packets = renderImage(g, p, true, view);
  int hits = 0;
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 33; ++x) {
      const Ray r = rc.pixel(x, y);
      if (!r.hit()) continue;
      ++hits;
      const double expected = beerLambert(0.05, r.tFar - r.tNear);
      INFO("pixel " << x << "," << y << ", path " << r.tFar - r.tNear);
      CHECK_THAT(rc.castRay(r).a, WithinAbs(expected, 1e-4));
      CHECK(std::abs(packets[(static_cast<std::size_t>(y) * 33 + x) * 4 + 3] - byteOf(expected)) <= 1);
    }
  CHECK(hits > 500); // the box covers most of the 33 x 33 image
  const Ray centre = rc.pixel(16, 16);
  REQUIRE(centre.hit());
  CHECK_THAT(centre.tFar - centre.tNear, WithinAbs(20.0, 1e-3));
}

TEST_CASE("a line of voxels (1x1xN and Nx1x1) is seen along its axis and across it", "[core][hard][extremes]") {
  // f = the index along the line, 0 .. 39; the tables map r = v / 39, opacity 0.1 per unit for
  // compositing and 1 for MIP (so its colour is r itself).
  const TransferTable t = makeTable(0.0, 39.0, 157, [](double v) { return Rgba{static_cast<float>(v / 39.0), 0, 0, 0.1f}; });
  const TransferTable opaque = makeTable(0.0, 39.0, 157, [](double v) { return Rgba{static_cast<float>(v / 39.0), 0, 0, 1}; });
  for (int axis : {2, 0}) {
    INFO("line along axis " << axis);
    const Grid<float> g = axis == 2 ? makeGrid<float>(1, 1, 40, [](int, int, int z) { return static_cast<float>(z); })
                                    : makeGrid<float>(40, 1, 1, [](int x, int, int) { return static_cast<float>(x); });
    RayCaster rc;
    bind(rc, g);
    auto along = [&](double start) { // down the line from before its first voxel
      Vec3 o{0, 0, 0}, d{0, 0, 0};
      (axis == 2 ? o.z : o.x) = start;
      (axis == 2 ? d.z : d.x) = 1;
      return makeRay(o, d, g.dims);
    };
    auto across = [&](double at) { // through the line at `at`, along y
      Vec3 o{0, -3, 0};
      (axis == 2 ? o.z : o.x) = at;
      return makeRay(o, {0, 1, 0}, g.dims);
    };
    RenderParams mip;
    mip.front.mode = RenderMode::Mip;
    mip.front.transfer = opaque;
    rc.prepare(mip, FrameGeometry{});
    REQUIRE(along(-2).hit());
    CHECK_THAT(rc.castRay(along(-2)).r, WithinAbs(1.0, 1e-6)); // the maximum, 39, at the far end
    REQUIRE(across(12.5).hit());
    CHECK(across(12.5).tNear == across(12.5).tFar);
    CHECK_THAT(rc.castRay(across(12.5)).r, WithinAbs(12.5 / 39.0, 1e-6)); // linear between 12 and 13
    RenderParams c = compositeParams(t, 0.5);
    rc.prepare(c, FrameGeometry{});
    CHECK_THAT(rc.castRay(along(-2)).a, WithinAbs(beerLambert(0.1, 39.0), 1e-5));
    // Every mode, shaded where it can be, renders a whole image on both paths: finite, equal.
    const FrameGeometry view = rotatedView(g.dims, 24, 20);
    for (RenderMode m : {RenderMode::Composite, RenderMode::Mip, RenderMode::MinIp, RenderMode::Isosurface,
                         RenderMode::Levoy, RenderMode::Slicer}) {
      RenderParams q;
      q.front.mode = m;
      q.front.transfer = t;
      q.front.iso.value = 20.0f;
      q.front.levoy.baseIntensity = 20.0f;
      q.front.levoy.radius = 5.0f;
      q.front.lighting.shade = m != RenderMode::Mip && m != RenderMode::MinIp && m != RenderMode::Slicer;
      INFO(modeName(m));
      rc.prepare(q, view);
      int bad = 0;
      for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 24; ++x) bad += !allFinite(rc.castRay(rc.pixel(x, y)));
      CHECK(bad == 0);
      const std::vector<std::uint8_t> scalar = renderImage(g, q, false, view), simd = renderImage(g, q, true, view);
      int worst = 0;
      for (std::size_t i = 0; i < scalar.size(); ++i) worst = std::max(worst, std::abs(scalar[i] - simd[i]));
      CHECK(worst <= 2);
    }
  }
}
