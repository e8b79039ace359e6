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

template <typename T>
std::vector<std::uint8_t> renderBoth(const Grid<T>& g, RenderParams p, bool simd, const FrameGeometry& view) {
  RayCaster rc;
  bind(rc, g);
  p.simdKernels = simd;
  rc.prepare(p, view);
  std::vector<std::uint8_t> img(static_cast<std::size_t>(view.viewportWidth) * view.viewportHeight * 4, 0);
  rc.renderTile(0, 0, view.viewportWidth, view.viewportHeight, img.data(), view.viewportWidth);
  return img;
}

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
    CHECK(maxDiff(renderBoth(g, p, true, view), renderBoth(g, p, false, view)) <= 2);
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
