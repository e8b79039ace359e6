// Cropping and clipping planes (ClipRegion): the clip itself against hand-computed intervals,
// and whole renders through both the packet and the scalar path against the analytic maximum of
// a ramp, so a slab MIP and a crop box show exactly what lies inside them.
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
Ray along(Vec3 o, Vec3 d) {
  Ray r;
  r.origin = r.worldOrigin = o;
  r.direction = r.worldDirection = normalized(d);
  return r;
}

void keep(ClipRegion& c, Vec3 n, double d) { // keeps x.n + d >= 0
  double* q = c.planes[c.planeCount++];
  q[0] = n.x, q[1] = n.y, q[2] = n.z, q[3] = d;
}
} // namespace

TEST_CASE("clipToRegion narrows the box by the crop and by each plane", "[core][ray][clip]") {
  const int dims[3] = {10, 10, 10};
  SECTION("the whole region is clipToBox") {
    Ray a = along({-5, 2, 2}, {1, 0, 0}), b = a;
    REQUIRE(clipToRegion(a, dims, ClipRegion{}, 0.0, 100.0));
    REQUIRE(clipToBox(b, dims, 0.0, 100.0));
    CHECK(a.tNear == 5.0);
    CHECK(a.tFar == 14.0);
    CHECK(b.tNear == a.tNear);
    CHECK(b.tFar == a.tFar);
  }
  SECTION("a crop box inside the volume, and one reaching beyond it") {
    ClipRegion c;
    c.lo[0] = 2.5, c.hi[0] = 6.0;
    c.lo[1] = -3.0, c.hi[1] = 40.0; // beyond the volume: the volume's faces apply
    Ray r = along({-5, 2, 2}, {1, 0, 0});
    REQUIRE(clipToRegion(r, dims, c, 0.0, 100.0));
    CHECK(r.tNear == 7.5);
    CHECK(r.tFar == 11.0);
    Ray up = along({4, -5, 2}, {0, 1, 0});
    REQUIRE(clipToRegion(up, dims, c, 0.0, 100.0));
    CHECK(up.tNear == 5.0);
    CHECK(up.tFar == 14.0);
    Ray outside = along({1, -5, 2}, {0, 1, 0}); // x = 1 is outside the crop, parallel to its face
    CHECK_FALSE(clipToRegion(outside, dims, c, 0.0, 100.0));
  }
  SECTION("planes: facing the ray, against it, and parallel to it") {
    ClipRegion c;
    keep(c, {-1, 0, 0}, 4.0); // x <= 4
    keep(c, {1, 0, 0}, -1.5); // x >= 1.5
    Ray r = along({-5, 2, 2}, {1, 0, 0});
    REQUIRE(clipToRegion(r, dims, c, 0.0, 100.0));
    CHECK(r.tNear == 6.5);
    CHECK(r.tFar == 9.0);
    ClipRegion side = c;
    keep(side, {0, 1, 0}, -3.0); // y >= 3, parallel to the ray at y = 2: nothing left
    Ray s = along({-5, 2, 2}, {1, 0, 0});
    CHECK_FALSE(clipToRegion(s, dims, side, 0.0, 100.0));
    CHECK_FALSE(s.hit());
    ClipRegion open = c;
    keep(open, {0, 1, 0}, -2.0); // y >= 2: the ray lies on the plane, which is kept
    Ray o = along({-5, 2, 2}, {1, 0, 0});
    CHECK(clipToRegion(o, dims, open, 0.0, 100.0));
  }
  SECTION("an empty crop keeps nothing, a NaN bound is no bound") {
    ClipRegion c;
    c.lo[2] = 6.0, c.hi[2] = 5.0;
    Ray r = along({-5, 2, 2}, {1, 0.1, 0.2});
    CHECK_FALSE(clipToRegion(r, dims, c, 0.0, 100.0));
    ClipRegion n;
    n.lo[0] = NAN;
    Ray q = along({-5, 2, 2}, {1, 0, 0});
    REQUIRE(clipToRegion(q, dims, n, 0.0, 100.0));
    CHECK(q.tNear == 5.0);
    CHECK(q.tFar == 14.0);
  }
}

TEST_CASE("a slab MIP and a cropped MIP of a ramp see only what lies inside", "[core][mip][clip]") {
  // f = z over 32^3, seen straight down z (orthoDownZ: pixel px sits at world x = px - 0.5).
  // The maximum along each ray is f where the ray enters the kept region from above: 31
  // unclipped, 12 with the slab 5 <= z <= 12 or with the crop z <= 12. The grey table spans
  // [0, 31] on 3101 entries, so the tolerance is half an entry plus rounding. The crop's
  // x <= 10 leaves pixels 11.5 and beyond empty.
  const Grid<float> g = makeGrid<float>(32, 32, 32, [](int, int, int z) { return static_cast<float>(z); });
  RayCaster rc;
  bind(rc, g);
  RenderParams p;
  p.front.mode = RenderMode::Mip;
  p.front.transfer = makeTable(0.0, 31.0, 3101, [](double v) { return Rgba{static_cast<float>(v / 31.0), 0, 0, 1}; });
  p.step = 0.5;
  const double spacing[3] = {1, 1, 1};
  const int W = 33, H = 33;
  for (bool simd : {true, false}) {
    p.simdKernels = simd;
    INFO("simd " << simd);
    FrameGeometry plain = orthoDownZ(g.dims, spacing, W, H);
    FrameGeometry slab = plain, crop = plain;
    keep(slab.clip, {0, 0, 1}, -5.0);  // z >= 5
    keep(slab.clip, {0, 0, -1}, 12.0); // z <= 12
    crop.clip.hi[2] = 12.0;
    crop.clip.hi[0] = 10.0;
    auto render = [&](const FrameGeometry& geo) {
      rc.prepare(p, geo);
      return renderWhole(rc, W, H);
    };
    const std::vector<std::uint8_t> a = render(plain), b = render(slab), c = render(crop);
    auto red = [&](const std::vector<std::uint8_t>& img, int x, int y) { return img[(static_cast<std::size_t>(y) * W + x) * 4]; };
    const int want = static_cast<int>(std::lround(255.0 * 12.0 / 31.0));
    for (int y = 2; y < H - 2; ++y) {
      for (int x = 2; x < W - 2; ++x) {
        INFO("pixel " << x << "," << y);
        REQUIRE(red(a, x, y) == 255);
        REQUIRE(std::abs(red(b, x, y) - want) <= 1);
        if (x <= 10) REQUIRE(std::abs(red(c, x, y) - want) <= 1);
        if (x >= 12) REQUIRE(c[(static_cast<std::size_t>(y) * W + x) * 4 + 3] == 0);
      }
    }
  }
}

TEST_CASE("the scalar and the packet path clip alike", "[core][clip]") {
  // The busy composite scene without its cutting plane (which sends everything the scalar way),
  // clipped by an oblique slab and a crop: both paths' images agree within one LSB, and the
  // clipped image covers fewer pixels than the whole one but not none.
  const Grid<float> g = blobs();
  RayCaster rc;
  bind(rc, g);
  RenderParams p = busyScene();
  p.plane.enabled = false;
  FrameGeometry geo = rotatedView(g.dims, 72, 64);
  const std::size_t whole = [&] {
    rc.prepare(p, geo);
    return coveredPixels(renderWhole(rc, 72, 64));
  }();
  geo.clip.lo[1] = 6.0;
  keep(geo.clip, normalized({0.4, 0.2, 1}), -8.0);
  keep(geo.clip, normalized({-0.4, -0.2, -1}), 20.0);
  std::vector<std::uint8_t> img[2];
  for (int s = 0; s < 2; ++s) {
    p.simdKernels = s == 0;
    rc.prepare(p, geo);
    img[s] = renderWhole(rc, 72, 64);
  }
  int worst = 0;
  for (std::size_t i = 0; i < img[0].size(); ++i) worst = std::max(worst, std::abs(img[0][i] - img[1][i]));
  CHECK(worst <= 1);
  const std::size_t clipped = coveredPixels(img[0]);
  CHECK(clipped > whole / 10);
  CHECK(clipped < whole);
}
