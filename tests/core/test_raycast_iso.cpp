// Ray-box clipping, pixel rays and isosurface crossings against analytic answers.
#include "core/Integrators.h"
#include "core/Ray.h"
#include "core/RayCaster.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

// ---------------------------------------------------------------------------------------------
// Ray-box clipping. Box [0, 4] x [0, 3] x [0, 2]. Directions are unit (t is index distance);
// tolerances 1e-12 cover the divisions in the slab test.

TEST_CASE("clipToBox: rays through the box, along faces, edges and corners", "[core][ray]") {
  const int dims[3] = {5, 4, 3};
  const double s2 = std::sqrt(2.0), s3 = std::sqrt(3.0);

  SECTION("straight through") {
    const Ray r = makeRay({-2, 1.5, 1}, {1, 0, 0}, dims);
    REQUIRE(r.hit());
    CHECK_THAT(r.tNear, WithinAbs(2.0, 1e-12));
    CHECK_THAT(r.tFar, WithinAbs(6.0, 1e-12));
  }
  SECTION("grazing: along the face y == 0 is inside (boundary included)") {
    const Ray r = makeRay({-2, 0, 1}, {1, 0, 0}, dims);
    REQUIRE(r.hit());
    CHECK_THAT(r.tNear, WithinAbs(2.0, 1e-12));
    CHECK_THAT(r.tFar, WithinAbs(6.0, 1e-12));
    const Ray top = makeRay({-2, 3, 2}, {1, 0, 0}, dims); // along the upper edge y = 3, z = 2
    REQUIRE(top.hit());
    CHECK_THAT(top.tFar - top.tNear, WithinAbs(4.0, 1e-12));
  }
  SECTION("parallel to a face but outside it misses") {
    CHECK_FALSE(makeRay({-2, -1e-9, 1}, {1, 0, 0}, dims).hit());
    CHECK_FALSE(makeRay({-2, 3 + 1e-9, 1}, {1, 0, 0}, dims).hit());
    CHECK_FALSE(makeRay({2, 1, -0.5}, {0, 1, 0}, dims).hit());
  }
  SECTION("through a corner exactly") {
    const Ray r = makeRay({-1, -1, -1}, {1, 1, 1}, dims); // enters at (0,0,0), leaves at z = 2
    REQUIRE(r.hit());
    CHECK_THAT(r.tNear, WithinAbs(s3, 1e-12));
    CHECK_THAT(r.tFar, WithinAbs(3 * s3, 1e-12));
  }
  SECTION("through an edge exactly") {
    const Ray r = makeRay({-1, -1, 1}, {1, 1, 0}, dims); // enters on the edge x = y = 0
    REQUIRE(r.hit());
    CHECK_THAT(r.tNear, WithinAbs(s2, 1e-12));
    CHECK_THAT(r.tFar, WithinAbs(4 * s2, 1e-12)); // leaves through y = 3
  }
  SECTION("touching a corner only: entry == exit") {
    const Ray r = makeRay({-1, 1, 0}, {1, -1, 0}, dims); // touches (0, 0, 0) at t = sqrt 2
    REQUIRE(r.hit());
    CHECK(r.tNear == r.tFar);
    CHECK_THAT(r.tNear, WithinAbs(s2, 1e-12));
  }
  SECTION("starting inside: the interval starts at t0 = 0") {
    Ray r = makeRay({2, 1.5, 1}, {1, 0, 0}, dims, 0.0, 100.0);
    REQUIRE(r.hit());
    CHECK(r.tNear == 0.0);
    CHECK_THAT(r.tFar, WithinAbs(2.0, 1e-12));
    // And the caller's t1 is respected when it ends inside.
    CHECK(clipToBox(r, dims, 0.0, 1.25));
    CHECK(r.tFar == 1.25);
  }
  SECTION("missing entirely") {
    Ray r = makeRay({-2, -2, 1}, {1, -1, 0}, dims);
    CHECK_FALSE(r.hit());
    CHECK(r.tNear > r.tFar);
    r = makeRay({-2, 1, 1}, {-1, 0, 0}, dims, 0.0, 1e6); // box behind the origin
    CHECK_FALSE(r.hit());
  }
  SECTION("NaN in the direction or origin misses") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (Vec3 d : {Vec3{nan, 0, 0}, Vec3{1, nan, 0}, Vec3{nan, nan, nan}}) {
      Ray r;
      r.origin = {2, 1, 1};
      r.direction = d;
      CHECK_FALSE(clipToBox(r, dims, 0.0, 10.0));
      CHECK_FALSE(r.hit());
    }
    Ray r;
    r.origin = {nan, 1, 1};
    r.direction = {0, 0, 1};
    CHECK_FALSE(clipToBox(r, dims, 0.0, 10.0));
    CHECK_FALSE(r.hit());
  }
}

TEST_CASE("pixelRay of the orthographic test camera", "[core][ray]") {
  // 9 x 7 x 5 voxels with spacing (1, 1, 2): the world box is [0,8] x [0,6] x [0,8]; the camera
  // covers it with 1 unit of padding, so a pixel ray starts 1 unit above z = 8 and runs down.
  const int dims[3] = {9, 7, 5};
  const double spacing[3] = {1, 1, 2};
  const FrameGeometry g = orthoDownZ(dims, spacing, 10, 8);
  const Ray r = pixelRay(g, 5, 4, dims); // ndc (0.1, 0.125): world x = 4 + 0.5, y = 3 + 0.5
  REQUIRE(r.hit());
  CHECK_THAT(r.worldDirection.z, WithinAbs(-1.0, 1e-12));
  CHECK_THAT(r.direction.z, WithinAbs(-0.5, 1e-12)); // index change per world unit: 1 / 2
  CHECK_THAT(r.tNear, WithinAbs(1.0, 1e-12));
  CHECK_THAT(r.tFar, WithinAbs(9.0, 1e-12));
  CHECK_THAT(r.at(r.tNear).x, WithinAbs(4.5, 1e-12));
  CHECK_THAT(r.at(r.tNear).y, WithinAbs(3.5, 1e-12));
  CHECK_THAT(r.at(r.tFar).z, WithinAbs(0.0, 1e-12));
}

// ---------------------------------------------------------------------------------------------
// Isosurfaces on the ramp f = x + 2y + 3z (17^3 voxels, values 0..96, exact in float).

namespace {
// findIsoCrossing with a side that only sets the iso value, step and refinement (no skipping).
struct IsoProbe {
  SideParams side;
  FrameContext frame;
  SideContext ctx;
  IsoProbe(float iso, double step, bool refine) {
    side.mode = RenderMode::Isosurface;
    side.iso.value = iso;
    side.iso.refineHit = refine;
    frame.step = step;
    ctx.params = &side;
  }
  template <class S> bool hit(const S& s, const Ray& r, double& t) const {
    return findIsoCrossing(s, frame, ctx, r, r.tNear, r.tFar, t);
  }
};
} // namespace

TEST_CASE("iso hits on a ramp lie within 1e-3 voxel of the analytic crossing", "[core][iso]") {
  const Grid<float> g = rampGrid();
  const TrilinearSampler<float> s{g.view()};
  const Vec3 origins[] = {{-2, 3.3, 4.1}, {20, 1.7, 2.2}, {5.5, -3, 18}, {-1, -1, -1}};
  const Vec3 dirs[] = {{1, 0.31, 0.17}, {-1, 0.4, 0.45}, {0.2, 0.9, -0.6}, {1, 0.8, 0.9}};
  int tested = 0;
  for (int i = 0; i < 4; ++i) {
    const Ray r = makeRay(origins[i], dirs[i], g.dims);
    REQUIRE(r.hit());
    const double f0 = ramp(r.at(r.tNear)), rate = dot(kRampGrad, r.direction); // df/dt
    for (float iso : {10.3f, 25.0f, 33.77f, 51.5f}) {
      const double tStar = r.tNear + (iso - f0) / rate;
      if (!(tStar > r.tNear && tStar < r.tFar)) continue; // this ray does not reach that value
      for (double step : {0.5, 1.0}) {
        INFO("ray " << i << " iso " << iso << " step " << step << " analytic t " << tStar);
        ++tested;
        double t = -1;
        REQUIRE(IsoProbe(iso, step, true).hit(s, r, t));
        // |direction| = 1 in index space, so t errors are voxel distances. Tolerance 1e-3 voxel.
        CHECK_THAT(t, WithinAbs(tStar, 1e-3));

        // Refinement off returns the first sample at or past the crossing: t0 + k dt with
        // k = ceil((t* - t0) / dt), or t1 when that lies past the last whole step.
        double tc = -1;
        REQUIRE(IsoProbe(iso, step, false).hit(s, r, tc));
        const long long n = static_cast<long long>(std::floor((r.tFar - r.tNear) / step));
        const long long k = static_cast<long long>(std::ceil((tStar - r.tNear) / step));
        CHECK(tc == (k <= n ? r.tNear + static_cast<double>(k) * step : r.tFar));
        CHECK(tc >= tStar);
        CHECK(std::fabs(t - tStar) <= std::fabs(tc - tStar));
      }
    }
  }
  CHECK(tested >= 16); // the rays above reach most of the iso values (setup check)

  SECTION("the ray caster paints a hit in the iso colour, opaque") {
    RayCaster rc;
    bind(rc, g);
    RenderParams p;
    p.front.mode = RenderMode::Isosurface;
    p.front.iso.value = 25.0f;
    p.front.iso.r = 0.25f;
    p.front.iso.g = 0.5f;
    p.front.iso.b = 0.75f;
    p.step = 0.5;
    rc.prepare(p, FrameGeometry{});
    const Rgba c = rc.castRay(makeRay(origins[0], dirs[0], g.dims));
    CHECK(c.r == 0.25f); // unshaded, alpha 1 over nothing: exact
    CHECK(c.g == 0.5f);
    CHECK(c.b == 0.75f);
    CHECK(c.a == 1.0f);
  }
}

TEST_CASE("iso hits on a curved field match a brute-force root of the same sampler", "[core][iso]") {
  // The trilinear interpolant of a distance field is curved along an oblique ray, so one
  // secant step is not enough: the refinement must converge. Reference: the first sign change
  // on a 1e-4 scan, bisected 60 times on the same sampler. Tolerance 1e-3 voxel.
  const Vec3 c{8.2, 7.9, 8.1};
  const Grid<float> g = makeGrid<float>(17, 17, 17, [&](int x, int y, int z) { return length(Vec3{double(x), double(y), double(z)} - c); });
  const TrilinearSampler<float> s{g.view()};
  for (float iso : {3.5f, 5.0f, 6.25f}) {
    for (Vec3 d : {Vec3{1, 0.37, 0.21}, Vec3{-0.4, 1, 0.3}, Vec3{0.2, -0.5, -1}}) {
      const Ray r = makeRay(c - normalized(d) * 20.0 + Vec3{0.0, 1.3, -0.7}, d, g.dims);
      REQUIRE(r.hit());
      auto f = [&](double t) { const Vec3 p = r.at(t); return static_cast<double>(s(p.x, p.y, p.z)) - iso; };
      double lo = r.tNear, hi = -1;
      for (double t = r.tNear; t <= r.tFar; t += 1e-4) {
        if (f(t) <= 0) { hi = t; break; }
        lo = t;
      }
      REQUIRE(hi > lo); // the ray enters the iso sphere (setup check)
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi);
        if (f(m) > 0) lo = m;
        else hi = m;
      }
      for (double step : {0.5, 1.0, 1.7}) {
        double t = -1;
        REQUIRE(IsoProbe(iso, step, true).hit(s, r, t));
        INFO("iso " << iso << " step " << step);
        CHECK_THAT(t, WithinAbs(0.5 * (lo + hi), 1e-3));
      }
    }
  }
}

TEST_CASE("iso value equal to a voxel value hits exactly there", "[core][iso]") {
  const Grid<float> g = rampGrid();
  const TrilinearSampler<float> s{g.view()};
  // Along x through y = 3, z = 2 from x = 0: f = x + 12, samples at integer x with step 1.
  const Ray r = makeRay({0, 3, 2}, {1, 0, 0}, g.dims, 0.0, 1e6);
  REQUIRE(r.tNear == 0.0);
  double t = -1;
  REQUIRE(IsoProbe(17.0f, 1.0, true).hit(s, r, t));
  CHECK(t == 5.0); // the sample at x = 5 equals the iso value: no refinement, exact
  REQUIRE(IsoProbe(17.0f, 1.0, false).hit(s, r, t));
  CHECK(t == 5.0);
  // Step 0.75 brackets it by 4.5 and 5.25; regula falsi on a linear field lands on 5.
  // Tolerance 1e-6 voxel (the refinement stops at 1e-7 dt).
  REQUIRE(IsoProbe(17.0f, 0.75, true).hit(s, r, t));
  CHECK_THAT(t, WithinAbs(5.0, 1e-6));
  // Between voxel values: refined at 5.3; unrefined at the next sample, 6 (exact).
  REQUIRE(IsoProbe(17.3f, 1.0, true).hit(s, r, t));
  CHECK_THAT(t, WithinAbs(5.3, 1e-5)); // float iso 17.3f is 17.3 within 1e-6
  REQUIRE(IsoProbe(17.3f, 1.0, false).hit(s, r, t));
  CHECK(t == 6.0);
}

TEST_CASE("iso outside the data range is transparent", "[core][iso]") {
  const Grid<float> g = rampGrid();
  RayCaster rc;
  bind(rc, g);
  for (bool skip : {false, true}) {
    for (float iso : {-0.5f, 96.5f, 1000.0f}) {
      RenderParams p;
      p.front.mode = RenderMode::Isosurface;
      p.front.iso.value = iso;
      p.skipEmptySpace = skip;
      rc.prepare(p, FrameGeometry{});
      const Rgba c = rc.castRay(makeRay({-1, -1, -1}, {1, 0.8, 0.9}, g.dims));
      CHECK(c.a == 0.0f);
      CHECK(c.r == 0.0f);
    }
  }
}

TEST_CASE("iso crossings next to a skipped brick are found", "[core][iso]") {
  // f = x on 32 x 4 x 4: bricks of 8 cells cover x in [0,8], [8,16], ...; the iso value 7.5
  // lies in the first brick only. A ray along +x steps from x = 7 (f < 7.5) to x = 8 (step 1;
  // 7.2 to 8.1 with step 0.9), already in the invisible second brick: the crossing between the
  // two samples must still be found, as it is without empty-space skipping.
  const Grid<float> g = makeGrid<float>(32, 4, 4, [](int x, int, int) { return x; });
  RayCaster rc;
  bind(rc, g);
  for (bool skip : {false, true}) {
    for (double step : {1.0, 0.9}) {
      RenderParams p;
      p.front.mode = RenderMode::Isosurface;
      p.front.iso.value = 7.5f;
      p.skipEmptySpace = skip;
      p.step = step;
      rc.prepare(p, FrameGeometry{});
      INFO("skip " << skip << " step " << step);
      CHECK(rc.castRay(makeRay({0, 1.5, 1.5}, {1, 0, 0}, g.dims, 0.0, 1e6)).a == 1.0f);
      CHECK(rc.castRay(makeRay({31, 1.5, 1.5}, {-1, 0, 0}, g.dims, 0.0, 1e6)).a == 1.0f);
    }
  }
}
