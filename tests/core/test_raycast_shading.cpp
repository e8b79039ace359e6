// Levoy's gradient-magnitude opacity, Blinn-Phong shading and the cutting plane, against
// hand-computed values.
#include "core/RayCaster.h"
#include "core/Shading.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

// ---------------------------------------------------------------------------------------------
// Levoy. Parameters chosen dyadic so the expected values are exact in float.

TEST_CASE("levoyOpacity at the corners of its triangle", "[core][levoy]") {
  LevoyParams p;
  p.baseIntensity = 0.5f;
  p.radius = 0.25f;
  p.color.a = 0.8f;
  // Gradient 2 of at most 4: half-width 0.25 * 2 / 4 = 0.125.
  CHECK(levoyOpacity(p, 0.5f, 2.0f, 4.0f) == 0.8f);          // apex
  CHECK(levoyOpacity(p, 0.625f, 2.0f, 4.0f) == 0.0f);        // at the half-width edge
  CHECK(levoyOpacity(p, 0.375f, 2.0f, 4.0f) == 0.0f);        // other edge
  CHECK(levoyOpacity(p, 0.75f, 2.0f, 4.0f) == 0.0f);         // outside
  CHECK(levoyOpacity(p, 0.5625f, 2.0f, 4.0f) == 0.8f * 0.5f); // halfway: a / 2
  CHECK(levoyOpacity(p, 0.4375f, 2.0f, 4.0f) == 0.8f * 0.5f);
  // At the largest gradient the half-width is the full radius.
  CHECK(levoyOpacity(p, 0.625f, 4.0f, 4.0f) == 0.8f * 0.5f);
  SECTION("zero gradient keeps the apex only at the exact base value") {
    CHECK(levoyOpacity(p, 0.5f, 0.0f, 4.0f) == 0.8f);
    CHECK(levoyOpacity(p, 0.5001f, 0.0f, 4.0f) == 0.0f);
  }
  SECTION("a constant volume (largest gradient 0) gives no NaN") {
    CHECK(levoyOpacity(p, 0.5f, 0.0f, 0.0f) == 0.8f);
    CHECK(levoyOpacity(p, 0.7f, 0.0f, 0.0f) == 0.0f);
    CHECK(levoyOpacity(p, 0.5f, 3.0f, 0.0f) == 0.8f);
  }
  SECTION("radius 0 gives no NaN") {
    p.radius = 0.0f;
    CHECK(levoyOpacity(p, 0.5f, 2.0f, 4.0f) == 0.8f);
    CHECK(levoyOpacity(p, 0.51f, 2.0f, 4.0f) == 0.0f);
  }
}

namespace {
// Levoy's per-unit opacity goes through a 1024-entry table to the per-step opacity, so a
// per-unit opacity a is used as some value within half an entry, 0.5 / 1023, of a. The expected
// opacity of a path of length d therefore lies in [A(a - delta), A(a + delta)].
void checkLevoyAlpha(float got, double a, double d, double aLo = -1, double aHi = -1) {
  const double delta = 0.5 / 1023 + 1e-6;
  if (aLo < 0) aLo = aHi = a;
  INFO("alpha " << got << " per-unit " << a << " in [" << aLo << ", " << aHi << "] path " << d);
  CHECK(got >= beerLambert(std::max(0.0, aLo - delta), d) - 1e-6);
  CHECK(got <= beerLambert(std::min(1.0, aHi + delta), d) + 1e-6);
}
RenderParams levoyParams(float base, float radius, Rgba color, double step, bool shade) {
  RenderParams p;
  p.front.mode = RenderMode::Levoy;
  p.front.levoy.baseIntensity = base;
  p.front.levoy.radius = radius;
  p.front.levoy.color = color;
  p.front.lighting.shade = shade;
  p.step = step;
  p.earlyTerminationAlpha = 1.0f;
  return p;
}
} // namespace

TEST_CASE("Levoy render of a constant volume is finite and uniform", "[core][levoy]") {
  // All gradients are 0 and so is the largest: a sample is opaque (0.5 per unit) exactly when
  // its value is the base value, as in a plain composite.
  const Grid<float> g = makeGrid<float>(8, 8, 12, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  for (bool shade : {false, true}) {
    for (double step : {1.0, 0.3}) {
      rc.prepare(levoyParams(0.5f, 0.1f, {0.6f, 0.8f, 1.0f, 0.5f}, step, shade), FrameGeometry{});
      Ray r = makeRay({3.5, 3.5, 0}, {0, 0, 1}, g.dims, 0.0, 1e6);
      r.tFar = 7.5;
      const Rgba c = rc.castRay(r);
      REQUIRE(allFinite(c));
      checkLevoyAlpha(c.a, 0.5, 7.5);
      // A flat sample is lit as if facing the light, without highlight: (ka + kd) = 0.8.
      const double light = shade ? 0.8 : 1.0;
      CHECK_THAT(c.r, WithinAbs(0.6 * light * c.a, 1e-6)); // float rounding
      CHECK_THAT(c.b, WithinAbs(1.0 * light * c.a, 1e-6));

      rc.prepare(levoyParams(0.6f, 0.1f, {0.6f, 0.8f, 1.0f, 0.5f}, step, shade), FrameGeometry{});
      const Rgba off = rc.castRay(r);
      CHECK(off.a == 0.0f); // value != base and no gradient: transparent, no NaN
      CHECK(off.r == 0.0f);
    }
  }
}

TEST_CASE("Levoy render weights opacity by distance from the base value", "[core][levoy]") {
  // f = x: every gradient is (1, 0, 0), so the largest is 1 and the half-width is the radius, 2.
  // Base 7, apex opacity 0.6: per-unit opacity 0.6 at x = 7, 0.3 at x = 6 and 8, 0 from 9 on.
  // Rays along y at fixed x see one value over 7 units of path.
  const Grid<float> g = makeGrid<float>(16, 8, 8, [](int x, int, int) { return x; });
  RayCaster rc;
  bind(rc, g);
  for (double step : {1.0, 0.5}) {
    for (bool skip : {false, true}) {
      RenderParams p = levoyParams(7.0f, 2.0f, {1, 1, 1, 0.6f}, step, false);
      p.skipEmptySpace = skip;
      rc.prepare(p, FrameGeometry{});
      auto alphaAt = [&](double x) { return rc.castRay(makeRay({x, -1, 3.5}, {0, 1, 0}, g.dims)).a; };
      checkLevoyAlpha(alphaAt(7.0), 0.6, 7.0);
      checkLevoyAlpha(alphaAt(8.0), 0.3, 7.0);
      checkLevoyAlpha(alphaAt(6.0), 0.3, 7.0);
      checkLevoyAlpha(alphaAt(7.5), 0.45, 7.0);
      CHECK(alphaAt(9.5) == 0.0f);
      CHECK(alphaAt(2.0) == 0.0f);
    }
  }
}

TEST_CASE("Levoy render: equal values, different gradients, different opacity", "[core][levoy]") {
  // f = x y on 9 x 9 x 6: the gradient (y, x, 0) is linear in each coordinate, so central and
  // one-sided differences and their interpolation are exact, and the largest magnitude is
  // |(8, 8)| = sqrt(128). Rays along z at fixed (x, y) see one value and one gradient g.
  // Base 12, radius 4: half-width 4 g / sqrt(128); per-unit opacity 0.5 (1 - |v - 12| / hw).
  const Grid<float> g = makeGrid<float>(9, 9, 6, [](int x, int y, int) { return x * y; });
  RayCaster rc;
  bind(rc, g);
  rc.prepare(levoyParams(12.0f, 4.0f, {1, 1, 1, 0.5f}, 0.5, false), FrameGeometry{});
  const double maxG = std::sqrt(128.0);
  auto expected = [&](double x, double y, double gradient) {
    const double hw = 4.0 * gradient / maxG;
    return std::max(0.0, 0.5 * (1.0 - std::fabs(x * y - 12.0) / hw));
  };
  for (auto [x, y] : {std::pair{3.0, 4.0}, std::pair{8.0, 1.625}, std::pair{2.6, 5.0}, std::pair{2.0, 5.0}}) {
    const float a = rc.castRay(makeRay({x, y, -1}, {0, 0, 1}, g.dims)).a; // 5 units of path
    // The packed gradient's magnitude is within maxG (sqrt(r) / 255 + 1 / 255^2) + 0.7% of the
    // true one (GradientVolume.h); the opacity grows with the magnitude.
    const double gt = std::sqrt(x * x + y * y), err = maxG * (std::sqrt(gt / maxG) / 255.0 + 1.0 / 65025.0) + 0.007 * gt;
    checkLevoyAlpha(a, expected(x, y, gt), 5.0, expected(x, y, gt - err), expected(x, y, gt + err));
  }
  // The two value-13 rays: (8, 1.625) has g = 8.16 -> 0.327 per unit, (2.6, 5) has g = 5.64 ->
  // 0.249 per unit; (2, 5) with value 10 lies outside its half-width 1.90 -> transparent.
  CHECK(rc.castRay(makeRay({2.0, 5.0, -1}, {0, 0, 1}, g.dims)).a == 0.0f);
}

// ---------------------------------------------------------------------------------------------
// Blinn-Phong: C (ka + kd N.L) + ks (N.H)^p, clamped to 1; defaults ka 0.1, kd 0.7, ks 0.2,
// p 10. Tolerance 1e-6 for float rounding.

TEST_CASE("shadeBlinnPhong against hand-computed values", "[core][shading]") {
  Lighting l; // 0.1, 0.7, 0.2, 10
  const Rgb grey{0.5f, 0.5f, 0.5f};
  const Vec3 z{0, 0, 1};
  const double s60 = std::sqrt(3.0) / 2.0;
  const Vec3 at60{s60, 0, 0.5}; // 60 degrees from z

  SECTION("normal along the light: ka + kd + ks") {
    const Rgb c = shadeBlinnPhong(l, z, z, z, grey);
    CHECK_THAT(c.r, WithinAbs(0.5 * 0.8 + 0.2, 1e-6));
  }
  SECTION("light at 60 degrees, eye along the normal") {
    // N.L = 1/2; H halves the 60 degrees: N.H = cos 30 = sqrt(3)/2, (N.H)^10 = (3/4)^5.
    const Rgb c = shadeBlinnPhong(l, z, at60, z, grey);
    CHECK_THAT(c.g, WithinAbs(0.5 * (0.1 + 0.7 * 0.5) + 0.2 * std::pow(0.75, 5), 1e-6));
  }
  SECTION("headlight at 60 degrees (as the renderer lights)") {
    // L = E: H = L, N.H = N.L = 1/2: 0.5 (0.1 + 0.35) + 0.2 / 1024.
    const Rgb c = shadeBlinnPhong(l, z, at60, at60, grey);
    CHECK_THAT(c.b, WithinAbs(0.5 * 0.45 + 0.2 / 1024.0, 1e-6));
  }
  SECTION("a normal pointing away from the eye is flipped (two-sided), length does not matter") {
    const Rgb c = shadeBlinnPhong(l, Vec3{0, 0, -3}, z, z, grey);
    CHECK_THAT(c.r, WithinAbs(0.6, 1e-6));
  }
  SECTION("zero normal: ka + kd, no highlight, no NaN") {
    for (Vec3 n : {Vec3{0, 0, 0}, Vec3{1e-8, 0, 0}}) {
      const Rgb c = shadeBlinnPhong(l, n, at60, z, grey);
      CHECK_THAT(c.r, WithinAbs(0.5 * 0.8, 1e-6));
    }
  }
  SECTION("N.H near 0 with a large exponent: no highlight, no NaN") {
    l.specularPower = 1000.0f;
    const Rgb c = shadeBlinnPhong(l, Vec3{1, 0, 1e-4}, z, z, grey); // N.L = N.H = 1e-4
    CHECK_THAT(c.r, WithinAbs(0.5 * (0.1 + 0.7 * 1e-4), 1e-6));
    const Rgb edge = shadeBlinnPhong(l, Vec3{1, 0, 0}, z, z, grey); // exactly perpendicular
    CHECK_THAT(edge.r, WithinAbs(0.5 * 0.1, 1e-6));
  }
  SECTION("exponent 0: the highlight is ks everywhere") {
    l.specularPower = 0.0f;
    const Rgb c = shadeBlinnPhong(l, z, at60, at60, grey);
    CHECK_THAT(c.r, WithinAbs(0.5 * 0.45 + 0.2, 1e-6));
  }
  SECTION("each channel clamps to 1") {
    l.ambient = 0.5f;
    l.diffuse = 0.7f;
    l.specular = 0.5f;
    const Rgb c = shadeBlinnPhong(l, z, z, z, Rgb{1.0f, 0.2f, 0.0f});
    CHECK(c.r == 1.0f); // 1.2 + 0.5
    CHECK_THAT(c.g, WithinAbs(0.2 * 1.2 + 0.5, 1e-6));
    CHECK_THAT(c.b, WithinAbs(0.5, 1e-6));
  }
}

TEST_CASE("the integrators' headlight shader equals Blinn-Phong with light at the eye", "[core][shading]") {
  // HeadlightShader reads (N.H)^p from a 2048-entry table, linearly interpolated: its error is
  // at most ks h^2 / 8 max|(x^p)''| = ks p (p - 1) / (8 2048^2) (h = 1/2048), plus float
  // rounding (tolerance adds 1e-6).
  std::mt19937 rng(5);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Rgb c{0.9f, 0.5f, 0.2f};
  for (float p : {0.0f, 1.0f, 10.0f, 50.0f}) {
    Lighting l;
    l.specularPower = p;
    HeadlightShader hs;
    hs.setup(l);
    const double tol = l.specular * p * std::max(0.0f, p - 1.0f) / (8.0 * 2048.0 * 2048.0) + 1e-6;
    for (int i = 0; i < 300; ++i) {
      const Vec3 e = normalized({n01(rng), n01(rng), n01(rng)});
      const Vec3 n = i == 0 ? Vec3{0, 0, 0} : Vec3{n01(rng), n01(rng), n01(rng)} * (i % 7 + 0.1);
      const Rgb a = hs.shade(n, e, c), b = shadeBlinnPhong(l, n, e, e, c);
      INFO("power " << p << " sample " << i);
      REQUIRE_THAT(a.r, WithinAbs(b.r, tol));
      REQUIRE_THAT(a.g, WithinAbs(b.g, tol));
      REQUIRE_THAT(a.b, WithinAbs(b.b, tol));
    }
  }
}

TEST_CASE("shaded compositing lights samples by the world-space gradient", "[core][shading]") {
  // f = z, gradient (0, 0, 1). The light is a directional headlight along the camera axis
  // (FrameGeometry{} looks along +z), as VTK's default light: every sample faces it, whatever
  // the ray, and is lit by ka + kd + ks: colour 0.5 * 0.8 + 0.2 = 0.6 premultiplied by alpha.
  // With the camera axis tilted 60 degrees from the normal: 0.5 (0.1 + 0.35) + 0.2 / 1024, for
  // any ray. Tolerance 1e-6.
  const Grid<float> g = makeGrid<float>(12, 12, 12, [](int, int, int z) { return z; });
  RayCaster rc;
  bind(rc, g);
  RenderParams p = compositeParams(constantTable({0.5f, 0.5f, 0.5f, 0.2f}, 0.0, 11.0), 0.5);
  p.front.lighting.shade = true;
  rc.prepare(p, FrameGeometry{});
  REQUIRE(rc.plan().front.shading);
  const Rgba down = rc.castRay(makeRay({5.5, 5.5, 20}, {0, 0, -1}, g.dims));
  CHECK_THAT(down.a, WithinAbs(beerLambert(0.2, 11.0), 2e-6));
  CHECK_THAT(down.r, WithinAbs(0.6 * down.a, 1e-6));
  const double s60 = std::sqrt(3.0) / 2.0;
  const Rgba tiltedRay = rc.castRay(makeRay({2.0, 5.5, 11}, {s60, 0, -0.5}, g.dims));
  CHECK_THAT(tiltedRay.r, WithinAbs(0.6 * tiltedRay.a, 1e-6)); // the light does not follow the ray
  FrameGeometry tiltedCamera; // camera axis rotated 60 degrees about y: ndc z -> (s60, 0, 0.5)
  const double rot[16] = {0.5, 0, s60, 0, 0, 1, 0, 0, -s60, 0, 0.5, 0, 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) tiltedCamera.worldFromNdc.m[i] = rot[i];
  rc.prepare(p, tiltedCamera);
  for (const Ray& r : {makeRay({5.5, 5.5, 20}, {0, 0, -1}, g.dims), makeRay({2.0, 5.5, 11}, {s60, 0, -0.5}, g.dims)}) {
    const Rgba c = rc.castRay(r);
    CHECK_THAT(c.r, WithinAbs((0.5 * 0.45 + 0.2 / 1024.0) * c.a, 1e-6));
  }
}

// ---------------------------------------------------------------------------------------------
// Cutting plane. f = z on 8 x 8 x 33 voxels (values 0..32); world == index.

namespace {
const Grid<float>& zRamp() {
  static const Grid<float> g = makeGrid<float>(8, 8, 33, [](int, int, int z) { return z; });
  return g;
}
// Opaque-or-half tables with r = v / 32 on 129 entries (0.25 apart, dyadic: exact lookups).
TransferTable zTable(float alpha) {
  return makeTable(0.0, 32.0, 129, [=](double v) { return Rgba{static_cast<float>(v / 32.0), 0, 0, alpha}; });
}
} // namespace

TEST_CASE("the cutting plane splits a ray exactly at the plane", "[core][plane]") {
  // Plane z = z0 with normal +z: the front side (z >= z0) is a MinIP (half opaque), behind it a
  // green composite at 0.1 per unit. A ray down -z from above: the front part runs from z = 32
  // down to the plane, its minimum is the value at the plane, z0; the back part composites z0
  // units of green under it:
  //   r = 0.5 z0 / 32,  g = 0.5 (1 - 0.9^z0),  a = 0.5 + 0.5 (1 - 0.9^z0).
  // Tolerance 2e-6 (float accumulation over <= 70 steps).
  const Grid<float>& g = zRamp();
  RayCaster rc;
  bind(rc, g);
  for (double step : {1.0, 0.3}) {
    for (double z0 : {20.5, 10.25, 3.0}) {
      RenderParams p;
      p.plane.enabled = true;
      p.plane.point = {0, 0, z0};
      p.plane.normal = {0, 0, 2}; // need not be unit
      p.front.mode = RenderMode::MinIp;
      p.front.transfer = zTable(0.5f);
      p.back.mode = RenderMode::Composite;
      p.back.transfer = constantTable({0, 1, 0, 0.1f}, 0.0, 32.0);
      p.step = step;
      p.earlyTerminationAlpha = 1.0f;
      rc.prepare(p, FrameGeometry{});
      const Rgba c = rc.castRay(makeRay({3.5, 3.5, 40}, {0, 0, -1}, g.dims));
      const double back = beerLambert(0.1, z0);
      INFO("step " << step << " plane z " << z0);
      CHECK_THAT(c.r, WithinAbs(0.5 * z0 / 32.0, 2e-6));
      CHECK_THAT(c.g, WithinAbs(0.5 * back, 2e-6));
      CHECK_THAT(c.a, WithinAbs(0.5 + 0.5 * back, 2e-6));

      // A plane above the box: the whole ray is behind it, all green over 32 units.
      p.plane.point = {0, 0, 50};
      rc.prepare(p, FrameGeometry{});
      const Rgba all = rc.castRay(makeRay({3.5, 3.5, 40}, {0, 0, -1}, g.dims));
      CHECK(all.r == 0.0f);
      CHECK_THAT(all.a, WithinAbs(beerLambert(0.1, 32.0), 2e-6));
    }
  }
  SECTION("an oblique plane: the front part ends where each ray meets it") {
    // Normal (1, 0, 1) through (3.5, 3.5, 16): front is x + z >= 19.5. Front MinIP is the value
    // at the plane, z = 19.5 - x; behind it nothing (transparent composite).
    RenderParams p;
    p.plane.enabled = true;
    p.plane.point = {3.5, 3.5, 16};
    p.plane.normal = {1, 0, 1};
    p.front.mode = RenderMode::MinIp;
    p.front.transfer = zTable(1.0f);
    p.back.mode = RenderMode::Composite;
    p.back.transfer = constantTable({1, 1, 1, 0});
    rc.prepare(p, FrameGeometry{});
    for (double x : {0.0, 2.0, 5.25, 7.0}) {
      const Rgba c = rc.castRay(makeRay({x, 3.5, 40}, {0, 0, -1}, g.dims));
      INFO("x " << x);
      CHECK_THAT(c.r, WithinAbs((19.5 - x) / 32.0, 1e-6)); // exact table entries; float rounding
      CHECK(c.a == 1.0f);
    }
  }
}

TEST_CASE("the cutting plane switches modes exactly at the plane for parallel rays", "[core][plane]") {
  // Plane x = 3.5, normal +x. Front: MIP (the ray's maximum, 32 -> r = 1); back: MinIP (0 ->
  // r = 0). Rays along -z never cross the plane; the side is decided by where they run. The
  // plane itself belongs to the front (signed distance >= 0).
  const Grid<float>& g = zRamp();
  RayCaster rc;
  bind(rc, g);
  RenderParams p;
  p.plane.enabled = true;
  p.plane.point = {3.5, 0, 0};
  p.plane.normal = {1, 0, 0};
  p.front.mode = RenderMode::Mip;
  p.front.transfer = zTable(1.0f);
  p.back.mode = RenderMode::MinIp;
  p.back.transfer = zTable(1.0f);
  rc.prepare(p, FrameGeometry{});
  auto redAt = [&](double x) { return rc.castRay(makeRay({x, 2.0, 40}, {0, 0, -1}, g.dims)).r; };
  CHECK(redAt(3.5 + 1e-9) == 1.0f);
  CHECK(redAt(3.5 - 1e-9) == 0.0f);
  CHECK(redAt(3.5) == 1.0f);
  CHECK(redAt(7.0) == 1.0f);
  CHECK(redAt(0.0) == 0.0f);

  SECTION("in a rendered image the switch falls between the pixels either side of the plane") {
    const double spacing[3] = {1, 1, 1};
    const FrameGeometry geo = orthoDownZ(g.dims, spacing, 18, 4); // 9 world units over 18 px
    rc.prepare(p, geo);
    std::vector<std::uint8_t> img(18 * 4 * 4);
    rc.renderTile(0, 0, 18, 4, img.data(), 18);
    for (int x = 0; x < 18; ++x) {
      const double wx = -1.0 + (x + 0.5) * 0.5; // pixel centre in world x
      const bool inside = wx >= 0.0 && wx <= 7.0;
      const int expected = !inside ? 0 : (wx >= 3.5 ? 255 : 0);
      INFO("pixel " << x << " world x " << wx);
      CHECK(img[(1 * 18 + x) * 4 + 0] == expected);
      CHECK(img[(1 * 18 + x) * 4 + 3] == (inside ? 255 : 0));
    }
  }
}

TEST_CASE("Levoy weighting is invariant under a normal matrix that scales gradients", "[core][levoy]") {
  // f = x seen through a frame whose normal matrix doubles x gradients (a prop scaled by 1/2
  // along x): every world gradient is 2 and so is the largest, so the triangle's half-width
  // is still the radius and the opacities are those of the unscaled case, with and without
  // empty-space skipping.
  const Grid<float> g = makeGrid<float>(16, 8, 8, [](int x, int, int) { return x; });
  RayCaster rc;
  bind(rc, g);
  FrameGeometry scaled;
  scaled.normalFromIndex.m[0] = 2.0;
  for (bool skip : {false, true}) {
    RenderParams p = levoyParams(7.0f, 2.0f, {1, 1, 1, 0.6f}, 0.5, false);
    p.skipEmptySpace = skip;
    rc.prepare(p, scaled);
    auto alphaAt = [&](double x) { return rc.castRay(makeRay({x, -1, 3.5}, {0, 1, 0}, g.dims)).a; };
    INFO("skip " << skip);
    checkLevoyAlpha(alphaAt(7.0), 0.6, 7.0);
    checkLevoyAlpha(alphaAt(8.0), 0.3, 7.0);
    CHECK(alphaAt(9.5) == 0.0f);
  }
}
