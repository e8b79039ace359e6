// The ray caster as a whole: render plans and the gradient cache, and images that do not
// depend on tiling, tile order, threads or empty-space skipping.
#include "core/RayCaster.h"
#include "core/RenderPlan.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace voxlab::core;
using namespace voxlab::core::testing;

// ---------------------------------------------------------------------------------------------
// Render plans and the gradient cache.

TEST_CASE("render plans: derived data only where a mode needs it", "[core][plan]") {
  RenderParams p;
  SECTION("MIP with shading requested: no shading, no gradients, no early termination") {
    p.front.mode = RenderMode::Mip;
    p.front.lighting.shade = true;
    const RenderPlan plan = makePlan(p);
    CHECK_FALSE(plan.front.shading);
    CHECK_FALSE(plan.front.gradients);
    CHECK_FALSE(plan.gradientVolume);
    CHECK_FALSE(plan.front.earlyTermination);
    CHECK(plan.describe().find("gradient volume: not built") != std::string::npos);
  }
  SECTION("shaded composite: gradients and early termination") {
    p.front.mode = RenderMode::Composite;
    p.front.lighting.shade = true;
    const RenderPlan plan = makePlan(p);
    CHECK(plan.front.shading);
    CHECK(plan.front.gradients);
    CHECK(plan.gradientVolume);
    CHECK(plan.front.earlyTermination);
  }
  SECTION("unshaded composite and iso need no gradients") {
    for (RenderMode m : {RenderMode::Composite, RenderMode::Isosurface}) {
      p.front.mode = m;
      CHECK_FALSE(makePlan(p).gradientVolume);
    }
  }
  SECTION("Levoy without shading still reads gradient magnitudes") {
    p.front.mode = RenderMode::Levoy;
    p.front.lighting.shade = false;
    const RenderPlan plan = makePlan(p);
    CHECK_FALSE(plan.front.shading);
    CHECK(plan.front.gradients);
    CHECK(plan.gradientVolume);
  }
  SECTION("the back side counts only when the plane is on") {
    p.front.mode = RenderMode::Mip;
    p.back.mode = RenderMode::Levoy;
    CHECK_FALSE(makePlan(p).gradientVolume);
    CHECK(makePlan(p).describe().find("no plane test") != std::string::npos);
    p.plane.enabled = true;
    const RenderPlan plan = makePlan(p);
    CHECK(plan.cutPlane);
    CHECK(plan.gradientVolume);
    CHECK(plan.describe().find("no plane test") == std::string::npos);
    CHECK(plan.describe().find("behind plane: levoy") != std::string::npos);
  }
}

TEST_CASE("the gradient volume is built once per volume version", "[core][plan]") {
  const Grid<float>& g = blobs();
  RenderParams shaded;
  shaded.front.mode = RenderMode::Composite;
  shaded.front.lighting.shade = true;
  RenderParams mip;
  mip.front.mode = RenderMode::Mip;
  mip.front.lighting.shade = true;
  const FrameGeometry geo;

  SECTION("cached across frames, rebuilt for a new version") {
    RayCaster rc;
    bind(rc, g, 1);
    for (int i = 0; i < 4; ++i) rc.prepare(shaded, geo);
    CHECK(rc.gradientBuilds() == 1);
    rc.prepare(mip, geo);
    rc.prepare(shaded, geo);
    CHECK(rc.gradientBuilds() == 1);
    bind(rc, g, 1); // re-binding the same version keeps the cache
    rc.prepare(shaded, geo);
    CHECK(rc.gradientBuilds() == 1);
    bind(rc, g, 2);
    rc.prepare(shaded, geo);
    rc.prepare(shaded, geo);
    CHECK(rc.gradientBuilds() == 2);
  }
  SECTION("MIP-only frames never build gradients") {
    RayCaster rc;
    bind(rc, g, 1);
    for (int i = 0; i < 3; ++i) rc.prepare(mip, geo);
    bind(rc, g, 2);
    rc.prepare(mip, geo);
    CHECK(rc.gradientBuilds() == 0);
    CHECK_FALSE(rc.plan().gradientVolume);
  }
  SECTION("a volume with other dimensions under the same version is not served stale data") {
    // The header promises a rebuild when the version or the geometry changes. Rendering the
    // new volume must match a fresh caster bit for bit (and not read the old gradients/bricks).
    const Grid<float> small = makeGrid<float>(9, 9, 9, [](int x, int y, int z) { return 0.05 * (x + y + z); });
    const int w = 24, h = 20;
    RayCaster rc;
    bind(rc, g, 7);
    rc.prepare(busyScene(), rotatedView(g.dims, w, h));
    REQUIRE(rc.gradientBuilds() == 1);
    bind(rc, small, 7);
    const FrameGeometry view = rotatedView(small.dims, w, h);
    rc.prepare(busyScene(), view);
    CHECK(rc.gradientBuilds() == 2);
    RayCaster fresh;
    bind(fresh, small, 7);
    fresh.prepare(busyScene(), view);
    CHECK(renderWhole(rc, w, h) == renderWhole(fresh, w, h));
  }
}

// ---------------------------------------------------------------------------------------------
// Images do not depend on tiling, order, threads or empty-space skipping.

TEST_CASE("one tile, shuffled 7x5 tiles and two threads give identical images", "[core][raycast]") {
  const Grid<float>& g = blobs();
  const int w = 64, h = 48;
  RayCaster rc;
  bind(rc, g);
  rc.prepare(busyScene(), rotatedView(g.dims, w, h));
  const std::vector<std::uint8_t> whole = renderWhole(rc, w, h);
  REQUIRE(coveredPixels(whole) > static_cast<std::size_t>(w * h / 16)); // the scene is not empty

  struct Tile {
    int x0, y0, x1, y1;
  };
  std::vector<Tile> tiles;
  for (int y = 0; y < h; y += 5)
    for (int x = 0; x < w; x += 7) tiles.push_back({x, y, std::min(w, x + 7), std::min(h, y + 5)});
  std::shuffle(tiles.begin(), tiles.end(), std::mt19937(99));

  std::vector<std::uint8_t> tiled(whole.size(), 0xCD);
  for (const Tile& t : tiles) rc.renderTile(t.x0, t.y0, t.x1, t.y1, tiled.data(), w);
  CHECK(std::memcmp(whole.data(), tiled.data(), whole.size()) == 0);

  std::vector<std::uint8_t> threaded(whole.size(), 0xCD);
  auto worker = [&](std::size_t first) {
    for (std::size_t i = first; i < tiles.size(); i += 2)
      rc.renderTile(tiles[i].x0, tiles[i].y0, tiles[i].x1, tiles[i].y1, threaded.data(), w);
  };
  std::thread a(worker, 0), b(worker, 1);
  a.join();
  b.join();
  CHECK(std::memcmp(whole.data(), threaded.data(), whole.size()) == 0);
}

TEST_CASE("empty-space skipping does not change the image", "[core][raycast]") {
  // Skipping only passes over samples that cannot contribute: MIP/MinIP/composite images are
  // identical with and without it; iso covers exactly the same pixels (its refined hits may
  // start from a different bracket, so shading may differ in the last bits).
  const Grid<float>& g = blobs();
  const int w = 48, h = 40;
  const FrameGeometry view = rotatedView(g.dims, w, h);
  RayCaster rc;
  bind(rc, g);
  auto render = [&](RenderParams p, bool skip) {
    p.skipEmptySpace = skip;
    rc.prepare(p, view);
    REQUIRE(rc.plan().brickGrid == skip);
    return renderWhole(rc, w, h);
  };
  // Composite: transparent below 0.5, so whole bricks are skipped; projections: opaque, the
  // colour naming the value.
  const TransferTable ramp = makeTable(-0.1, 1.1, 200, [](double v) {
    return Rgba{static_cast<float>(std::clamp(v, 0.0, 1.0)), 0.2f, 0.1f, v > 0.5 ? 0.3f : 0.0f};
  });
  const TransferTable opaque = makeTable(-0.1, 1.1, 200, [](double v) {
    return Rgba{static_cast<float>(std::clamp(v, 0.0, 1.0)), 0.2f, 0.1f, 1.0f};
  });
  for (RenderMode m : {RenderMode::Mip, RenderMode::MinIp, RenderMode::Composite}) {
    RenderParams p;
    p.front.mode = m;
    p.front.transfer = m == RenderMode::Composite ? ramp : opaque;
    p.step = 0.7;
    INFO(modeName(m));
    const auto on = render(p, true), off = render(p, false);
    CHECK(coveredPixels(on) > 0);
    CHECK(on == off);
  }
  for (float iso : {0.35f, 0.7f}) {
    RenderParams p;
    p.front.mode = RenderMode::Isosurface;
    p.front.iso.value = iso;
    p.step = 1.0;
    const auto on = render(p, true), off = render(p, false);
    INFO("iso " << iso);
    CHECK(coveredPixels(off) > 0);
    int differences = 0;
    for (std::size_t i = 3; i < on.size(); i += 4) differences += on[i] != off[i];
    CHECK(differences == 0);
  }
}
