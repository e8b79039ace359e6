// Hard cases at the edges of float and of geometry (issue 12, item 6), each on the packet path
// (SIMD kernels) and the scalar path: floats near +-3e38 and denormals, a constant volume equal
// to the iso value, a zero-width opacity step to exactly 1, spacing 1:100, the camera inside the
// volume, steps of 1e-4 voxel.
#include "core/RayCaster.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

namespace {

constexpr int kW = 40, kH = 36;


int maxDiff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  int m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(int(a[i]) - int(b[i])));
  return m;
}


const RenderMode kModes[] = {RenderMode::Composite, RenderMode::Mip, RenderMode::MinIp, RenderMode::Isosurface,
                             RenderMode::Levoy};

// A radial profile: `peak` at the centre of a 20 x 18 x 16 grid falling linearly to `edge` at
// distance 9 and beyond, so iso and Levoy see a sphere from any direction.
Grid<float> radial(float peak, float edge) {
  return makeGrid<float>(20, 18, 16, [&](int x, int y, int z) {
    const double r = std::sqrt((x - 9.5) * (x - 9.5) + (y - 8.5) * (y - 8.5) + (z - 7.5) * (z - 7.5));
    const double u = std::min(1.0, r / 9.0);
    return static_cast<float>(peak * (1.0 - u) + edge * u);
  });
}

// Every mode, shaded where it can be, on both paths: colours finite and within [0, 1], something
// seen, and the packet image within 2 of the scalar one (8-bit channels).
void everyModeRenders(const Grid<float>& g, const TransferTable& t, float iso, float levoyBase, float levoyRadius,
                      bool levoy = true) {
  const FrameGeometry view = rotatedView(g.dims, kW, kH);
  for (RenderMode m : kModes) {
    if (m == RenderMode::Levoy && !levoy) continue;
    RenderParams p;
    p.front.mode = m;
    p.front.transfer = t;
    p.front.iso.value = iso;
    p.front.levoy.baseIntensity = levoyBase;
    p.front.levoy.radius = levoyRadius;
    p.front.lighting.shade = m != RenderMode::Mip && m != RenderMode::MinIp;
    p.step = 0.5;
    INFO(modeName(m));
    RayCaster rc;
    bind(rc, g);
    p.simdKernels = false;
    rc.prepare(p, view);
    int bad = 0, seen = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const Rgba c = rc.castRay(rc.pixel(x, y));
        bad += !allFinite(c) || c.a < 0.0f || c.a > 1.0f;
        seen += c.a > 0.0f;
      }
    CHECK(bad == 0);
    CHECK(seen > 40); // the iso sphere covers about 80 pixels
    CHECK(maxDiff(renderImage(g, p, true, view), renderImage(g, p, false, view)) <= 2);
  }
}

} // namespace

TEST_CASE("floats near +-3e38: the table, MIP and MinIP reach the extremes, every mode stays finite",
          "[core][hard][extremes]") {
  // The table spans [-3.4e38, 3.4e38], wider than float can subtract: v - lo alone overflows.
  const TransferTable t = makeTable(-3.4e38, 3.4e38, 1024, [](double v) {
    return Rgba{static_cast<float>(0.5 + 0.5 * v / 3.4e38), 0.2f, 0.4f, 0.25f};
  });
  auto entryR = [](double v) { // r of the entry nearest v, premultiplied by its opacity 0.25
    const double e = std::round((v + 3.4e38) / 6.8e38 * 1023.0);
    return 0.25 * (0.5 + 0.5 * (-3.4e38 + e / 1023.0 * 6.8e38) / 3.4e38);
  };
  for (bool simd : {true, false}) {
    INFO((simd ? "packets" : "scalar"));
    // Plateaus: 3.3e38 in one corner, -3.3e38 in another, 0 elsewhere.
    const Grid<float> g = makeGrid<float>(20, 18, 16, [](int x, int y, int z) {
      if (x >= 14 && y >= 12 && z >= 10) return 3.3e38f;
      if (x <= 5 && y <= 5) return -3.3e38f;
      return 0.0f;
    });
    RayCaster rc;
    bind(rc, g);
    RenderParams p;
    p.front.transfer = t;
    p.simdKernels = simd;
    p.front.mode = RenderMode::Mip;
    rc.prepare(p, FrameGeometry{});
    CHECK_THAT(rc.castRay(makeRay({17.0, 15.0, -1}, {0, 0, 1}, g.dims)).r, WithinAbs(entryR(3.3e38), 1e-6));
    p.front.mode = RenderMode::MinIp;
    rc.prepare(p, FrameGeometry{});
    CHECK_THAT(rc.castRay(makeRay({2.0, 2.0, -1}, {0, 0, 1}, g.dims)).r, WithinAbs(entryR(-3.3e38), 1e-6));
    CHECK_THAT(rc.castRay(makeRay({9.0, 9.0, -1}, {0, 0, 1}, g.dims)).r, WithinAbs(entryR(0.0), 1e-6));
  }
  // From +3e38 at the centre to -3e38 at the rim: iso 0 and Levoy at 0 see a sphere.
  everyModeRenders(radial(3e38f, -3e38f), t, 0.0f, 0.0f, 1e38f);
}

TEST_CASE("denormal voxels: the table resolves a range of 1e-38", "[core][hard][extremes]") {
  // Values 0 .. 1e-38 (most of them denormal: below 1.18e-38) as a ramp in x; the table spans
  // exactly that range with r = v / 1e-38, so its scale (1023 / 1e-38) is beyond float.
  const Grid<float> g = makeGrid<float>(20, 8, 8, [](int x, int, int) { return static_cast<float>(1e-38 * x / 19.0); });
  const TransferTable t = makeTable(0.0, 1e-38, 1024, [](double v) { return Rgba{static_cast<float>(v / 1e-38), 0, 0, 1}; });
  for (bool simd : {true, false}) {
    INFO((simd ? "packets" : "scalar"));
    RenderParams p;
    p.front.transfer = t;
    p.front.mode = RenderMode::Mip;
    p.simdKernels = simd;
    RayCaster rc;
    bind(rc, g);
    rc.prepare(p, FrameGeometry{});
    // Along x the largest value, 1e-38 -> r = 1; down z at x = 5 the entry nearest 5/19 of it.
    CHECK_THAT(rc.castRay(makeRay({-1, 3.5, 3.5}, {1, 0, 0}, g.dims)).r, WithinAbs(1.0, 1e-6));
    CHECK_THAT(rc.castRay(makeRay({5, 3.5, -1}, {0, 0, 1}, g.dims)).r, WithinAbs(std::round(5.0 / 19.0 * 1023.0) / 1023.0, 1e-6));
  }
  const TransferTable soft = makeTable(0.0, 1e-38, 1024, [](double v) { return Rgba{static_cast<float>(v / 1e-38), 0.5f, 0.5f, 0.2f}; });
  // Levoy is left out here: gradients of about 1e-39 per voxel are below what float can
  // square, so they pack as flat (shading lights them as facing the light) and Levoy, which
  // needs a gradient, sees nothing; the image stays finite (checked by the modes above).
  everyModeRenders(radial(1e-38f, 0.0f), soft, 0.5e-38f, 0.5e-38f, 0.3e-38f, false);
}

namespace {
// Every pixel's colour on the packet path (renderTile) and the scalar one (castRay).
struct TwoPaths {
  std::vector<std::uint8_t> packets;
  std::vector<Rgba> scalar;
};
template <typename T> TwoPaths renderTwoPaths(const Grid<T>& g, RenderParams p, const FrameGeometry& view) {
  TwoPaths out;
  out.packets = renderImage(g, p, true, view);
  RayCaster rc;
  bind(rc, g);
  p.simdKernels = false;
  rc.prepare(p, view);
  for (int y = 0; y < view.viewportHeight; ++y)
    for (int x = 0; x < view.viewportWidth; ++x) out.scalar.push_back(rc.castRay(rc.pixel(x, y)));
  return out;
}
int byteOf(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }
} // namespace

TEST_CASE("a constant volume equal to the iso value is hit where the rays enter it", "[core][hard][extremes]") {
  // f == iso everywhere: the first sample already lies on the surface. It is flat (no
  // gradient), so it is lit as facing the light: iso colour x (ambient + diffuse), no highlight.
  const Grid<float> g = makeGrid<float>(12, 10, 9, [](int, int, int) { return 0.25f; });
  RenderParams p;
  p.front.mode = RenderMode::Isosurface;
  p.front.iso.value = 0.25f;
  p.front.iso.r = 0.8f, p.front.iso.g = 0.4f, p.front.iso.b = 0.2f;
  p.front.lighting.shade = true;
  const float f = p.front.lighting.ambient + p.front.lighting.diffuse;
  const FrameGeometry view = rotatedView(g.dims, kW, kH);
  const TwoPaths both = renderTwoPaths(g, p, view);
  RayCaster rc;
  bind(rc, g);
  p.simdKernels = false;
  rc.prepare(p, view);
  int hits = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const Ray r = rc.pixel(x, y);
      const Rgba& c = both.scalar[static_cast<std::size_t>(y) * kW + x];
      const std::uint8_t* q = &both.packets[(static_cast<std::size_t>(y) * kW + x) * 4];
      INFO("pixel " << x << "," << y);
      if (!r.hit() || r.tFar - r.tNear < 1e-6) continue;
      ++hits;
      CHECK(c.a == 1.0f);
      CHECK_THAT(c.r, WithinAbs(std::min(1.0f, 0.8f * f), 1e-6));
      CHECK_THAT(c.b, WithinAbs(0.2f * f, 1e-6));
      CHECK(q[3] == 255);
      CHECK(std::abs(q[0] - byteOf(c.r)) <= 1);
    }
  CHECK(hits > 300);
}

TEST_CASE("a zero-width opacity step to exactly 1 stops the ray on the first opaque sample", "[core][hard][extremes]") {
  // f = x on 20 voxels; one table entry per integer, transparent below 10 and opacity exactly 1
  // from 10 on, r = entry / 19. Along +x with step 1 the midpoint samples are 0.5, 1.5, ...; the
  // sample at 9.5 rounds to entry 10: the pixel is that entry's colour at opacity exactly 1.
  const Grid<float> g = makeGrid<float>(20, 6, 6, [](int x, int, int) { return static_cast<float>(x); });
  const TransferTable t = makeTable(0.0, 19.0, 20, [](double v) {
    return Rgba{static_cast<float>(v / 19.0), 0.5f, 0.25f, v >= 9.999 ? 1.0f : 0.0f};
  });
  for (double step : {1.0, 0.5, 0.01}) {
    for (bool simd : {true, false}) {
      RenderParams p = compositeParams(t, step);
      p.simdKernels = simd;
      p.earlyTerminationAlpha = 0.99f;
      RayCaster rc;
      bind(rc, g);
      rc.prepare(p, FrameGeometry{});
      INFO("step " << step << (simd ? " packets" : " scalar"));
      const Rgba c = rc.castRay(makeRay({-1, 2.5, 2.5}, {1, 0, 0}, g.dims));
      CHECK(c.a == 1.0f);
      CHECK_THAT(c.r, WithinAbs(10.0 / 19.0, 1e-6));
      CHECK_THAT(c.g, WithinAbs(0.5, 1e-6));
    }
  }
  // A whole image down z: every ray sees one value (x of its column, interpolated) and is
  // either fully transparent or fully opaque; both paths agree.
  const double spacing[3] = {1, 1, 1};
  const FrameGeometry view = orthoDownZ(g.dims, spacing, kW, kH);
  RenderParams p = compositeParams(t, 0.5);
  const TwoPaths both = renderTwoPaths(g, p, view);
  int opaque = 0;
  for (std::size_t i = 0; i < both.scalar.size(); ++i) {
    const float a = both.scalar[i].a;
    CHECK((a == 0.0f || a == 1.0f));
    CHECK(both.packets[i * 4 + 3] == byteOf(a));
    opaque += a == 1.0f;
  }
  CHECK(opaque > 100);
}

TEST_CASE("spacing 1:100: opacity follows world distance on both paths", "[core][hard][extremes]") {
  // 8 x 8 x 6 voxels, spacing (1, 1, 100): a ray down z crosses 500 world units, one across x
  // 7. Constant medium, 0.01 per unit: 1 - 0.99^500 and 1 - 0.99^7, step half a unit (1000
  // samples down z). Tolerance: float accumulation over 1000 steps.
  Grid<float> g = makeGrid<float>(8, 8, 6, [](int, int, int) { return 0.5f; });
  g.spacing[2] = 100.0;
  RenderParams p = compositeParams(constantTable({1, 1, 1, 0.01f}), 0.5);
  const FrameGeometry view = orthoDownZ(g.dims, g.spacing, 16, 16, 1.0);
  const TwoPaths both = renderTwoPaths(g, p, view);
  const double down = beerLambert(0.01, 500.0);
  int inside = 0;
  for (std::size_t i = 0; i < both.scalar.size(); ++i) {
    if (both.scalar[i].a == 0.0f) continue;
    ++inside;
    CHECK_THAT(both.scalar[i].a, WithinAbs(down, 2e-5));
    CHECK(std::abs(both.packets[i * 4 + 3] - byteOf(static_cast<float>(down))) <= 1);
  }
  CHECK(inside > 50);
  RayCaster rc;
  bind(rc, g);
  rc.prepare(p, view);
  CHECK_THAT(rc.castRay(makeRay({-1, 3.5, 2.5}, {1, 0, 0}, g.dims)).a, WithinAbs(beerLambert(0.01, 7.0), 1e-6));
}

TEST_CASE("the camera inside the volume: rays start at the near plane, inside", "[core][hard][extremes]") {
  // A 21^3 constant medium (0.05 per unit), the eye at its centre (10, 10, 10) looking down -z:
  // the centre pixel's ray starts on the near plane at z = 9 and leaves the box at z = 0, 9
  // units. Every pixel's ray starts inside: none is empty, none longer than the box allows.
  const Grid<float> g = makeGrid<float>(21, 21, 21, [](int, int, int) { return 0.5f; });
  RenderParams p = compositeParams(constantTable({1, 1, 1, 0.05f}), 0.5);
  const FrameGeometry view = perspectiveView(33, 33, {10, 10, 10}, 50.0);
  const TwoPaths both = renderTwoPaths(g, p, view);
  const std::size_t centre = 16 * 33 + 16;
  CHECK_THAT(both.scalar[centre].a, WithinAbs(beerLambert(0.05, 9.0), 1e-5));
  CHECK(std::abs(both.packets[centre * 4 + 3] - byteOf(static_cast<float>(beerLambert(0.05, 9.0)))) <= 1);
  RayCaster rc;
  bind(rc, g);
  rc.prepare(p, view);
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 33; ++x) {
      const Ray r = rc.pixel(x, y);
      INFO("pixel " << x << "," << y);
      REQUIRE(r.hit());
      CHECK(r.tNear == 0.0); // the near plane is inside the box
      const std::size_t i = static_cast<std::size_t>(y) * 33 + x;
      CHECK_THAT(both.scalar[i].a, WithinAbs(beerLambert(0.05, r.tFar - r.tNear), 1e-5));
      CHECK(std::abs(both.packets[i * 4 + 3] - byteOf(both.scalar[i].a)) <= 1);
    }
}

TEST_CASE("steps of 1e-4 voxel on both paths", "[core][hard][extremes]") {
  // 6 x 6 x 3 voxels: rays down z cross 2 voxels of 0.1 per unit, 1 - 0.9^2 = 0.19, in 20000
  // samples. Tolerance 2e-4: 20000 float additions below 0.2 (half-ulp 7.5e-9 each).
  const Grid<float> g = makeGrid<float>(6, 6, 3, [](int, int, int) { return 0.5f; });
  const double spacing[3] = {1, 1, 1};
  RenderParams p = compositeParams(constantTable({1, 1, 1, 0.1f}), 1e-4);
  const TwoPaths both = renderTwoPaths(g, p, orthoDownZ(g.dims, spacing, 12, 12, 1.0));
  int inside = 0;
  for (std::size_t i = 0; i < both.scalar.size(); ++i) {
    if (both.scalar[i].a == 0.0f) continue;
    ++inside;
    CHECK_THAT(both.scalar[i].a, WithinAbs(0.19, 2e-4));
    CHECK(std::abs(both.packets[i * 4 + 3] - byteOf(0.19f)) <= 1);
  }
  CHECK(inside > 30);
}
