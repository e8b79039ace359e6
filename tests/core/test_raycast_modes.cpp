// The compositing and projection integrators against analytic answers: compositing against
// Beer-Lambert, MIP and MinIP against the maximum and minimum of the sampled field.
#include "core/RayCaster.h"
#include "core/Sampler.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

// ---------------------------------------------------------------------------------------------
// Compositing.

TEST_CASE("compositing a constant volume matches Beer-Lambert", "[core][composite]") {
  // Every sample has table opacity a = 0.3 per unit distance and colour (1, 0.5, 0.25): the
  // exact opacity of a path of length d is 1 - (1 - a)^d = 1 - exp(-sigma d). The midpoint rule
  // with the per-step table (and the corrected partial last step) is exact for a constant
  // medium, so the only error is float accumulation: tolerance 1e-7 per step plus 1e-6.
  const Grid<float> g = makeGrid<float>(16, 16, 40, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  const double a = 0.3;
  for (double step : {1.0, 0.5, 0.37, 0.25, 0.1}) {
    rc.prepare(compositeParams(constantTable({1.0f, 0.5f, 0.25f, static_cast<float>(a)}), step), FrameGeometry{});
    for (double d : {0.3, 1.0, 2.5, 7.77, 13.0, 30.0}) {
      for (Vec3 dir : {Vec3{0, 0, 1}, Vec3{0.15, -0.1, 1}}) {
        Ray r = makeRay({7.3, 7.6, 0.5}, dir, g.dims, 0.0, 1e6);
        REQUIRE(r.tFar - r.tNear >= d); // the whole path lies inside the box (setup check)
        r.tFar = r.tNear + d;
        const Rgba c = rc.castRay(r);
        const double expected = beerLambert(a, d), tol = 1e-6 + 1e-7 * (d / step);
        INFO("step " << step << " d " << d);
        CHECK_THAT(c.a, WithinAbs(expected, tol));
        CHECK_THAT(c.r, WithinAbs(expected, tol));       // premultiplied colour = c * alpha
        CHECK_THAT(c.g, WithinAbs(0.5 * expected, tol));
        CHECK_THAT(c.b, WithinAbs(0.25 * expected, tol));
      }
    }
  }
}

TEST_CASE("composite error shrinks quadratically as the step halves", "[core][composite]") {
  // f = z; the table gives sigma(v) = k v^2 (a(v) = 1 - exp(-k v^2) per unit) on 4097 entries
  // over [0, 32], so every midpoint value (k + 1/2) dt, dt = 2^-m, is an exact table entry.
  // Along +z from 0 to L the optical depth is k L^3 / 3; the midpoint rule underestimates it by
  // dt^2 / 24 * integral(sigma'') = dt^2 k L / 12, so the opacity is low by about
  // exp(-tau) dt^2 k L / 12. Checks: that prediction within 10 % for dt = 1, 0.5, 0.25, and the
  // error falling by 4 (within 10 %) per halving.
  const double k = 3e-4, L = 20.0, tau = k * L * L * L / 3.0;
  const Grid<float> g = makeGrid<float>(4, 4, 33, [](int, int, int z) { return z; });
  const TransferTable t = makeTable(0.0, 32.0, 4097, [&](double v) {
    return Rgba{1, 1, 1, static_cast<float>(1.0 - std::exp(-k * v * v))};
  });
  RayCaster rc;
  bind(rc, g);
  std::vector<double> errors;
  for (double step : {1.0, 0.5, 0.25}) {
    rc.prepare(compositeParams(t, step), FrameGeometry{});
    Ray r = makeRay({1.5, 1.5, 0}, {0, 0, 1}, g.dims, 0.0, 1e6);
    r.tFar = L;
    const double err = (1.0 - std::exp(-tau)) - rc.castRay(r).a;
    const double predicted = std::exp(-tau) * step * step * k * L / 12.0;
    INFO("step " << step << " error " << err << " predicted " << predicted);
    CHECK_THAT(err, WithinAbs(predicted, 0.1 * predicted));
    errors.push_back(err);
  }
  CHECK_THAT(errors[0] / errors[1], WithinAbs(4.0, 0.4));
  CHECK_THAT(errors[1] / errors[2], WithinAbs(4.0, 0.4));
}

TEST_CASE("accumulated opacity never decreases with a longer path", "[core][composite]") {
  // Same medium, the path lengthened by 0.05 at a time with a step (0.7) that does not divide
  // it: crossing into a new whole step replaces the partial last sample by a full one and must
  // not lose opacity. Exact comparison: every operation involved is monotone under rounding.
  const Grid<float> g = makeGrid<float>(8, 8, 20, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  rc.prepare(compositeParams(constantTable({1, 1, 1, 0.15f}), 0.7), FrameGeometry{});
  float previous = 0.0f;
  for (int i = 1; i <= 360; ++i) {
    Ray r = makeRay({3.5, 3.5, 0}, {0, 0, 1}, g.dims, 0.0, 1e6);
    r.tFar = 0.05 * i;
    const float a = rc.castRay(r).a;
    INFO("path " << r.tFar);
    REQUIRE(a >= previous);
    previous = a;
  }
  CHECK_THAT(previous, WithinAbs(beerLambert(0.15, 18.0), 1e-5)); // and it ends at the truth
}

TEST_CASE("opacity 1 saturates to exactly 1 without NaN", "[core][composite]") {
  const Grid<float> g = makeGrid<float>(8, 8, 8, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  for (float et : {0.99f, 1.0f}) {
    for (double step : {1.0, 0.3}) {
      RenderParams p = compositeParams(constantTable({0.2f, 0.4f, 0.6f, 1.0f}), step);
      p.earlyTerminationAlpha = et;
      rc.prepare(p, FrameGeometry{});
      for (double d : {0.1, 1.0, 6.5}) {
        Ray r = makeRay({3.5, 3.5, 0}, {0, 0, 1}, g.dims, 0.0, 1e6);
        r.tFar = d;
        const Rgba c = rc.castRay(r);
        CHECK(c.a == 1.0f);  // the first sample is opaque: alpha = 1 exactly
        CHECK(c.r == 0.2f);  // and the colour is its colour, premultiplied by 1
        CHECK(c.b == 0.6f);
        CHECK(allFinite(c));
      }
    }
  }
}

TEST_CASE("early ray termination stops at the first sample past the threshold", "[core][composite]") {
  // Per-unit opacity 0.2 and threshold 0.5. Step 1: alphas 0.2, 0.36, 0.488, 0.5904 -> stops at
  // 1 - 0.8^4. Step 0.5: 1 - 0.8^(k/2) first exceeds 0.5 at k = 7 -> 1 - 0.8^3.5.
  // Tolerance 1e-6 (float accumulation over a few steps).
  const Grid<float> g = makeGrid<float>(8, 8, 30, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  for (auto [step, expected] : {std::pair{1.0, 1.0 - std::pow(0.8, 4)}, std::pair{0.5, 1.0 - std::pow(0.8, 3.5)}}) {
    RenderParams p = compositeParams(constantTable({1, 1, 1, 0.2f}), step);
    p.earlyTerminationAlpha = 0.5f;
    rc.prepare(p, FrameGeometry{});
    const Rgba c = rc.castRay(makeRay({3.5, 3.5, 0}, {0, 0, 1}, g.dims, 0.0, 1e6)); // 29 units
    INFO("step " << step);
    CHECK(c.a >= 0.5f);
    CHECK(c.a < 1.0f);
    CHECK_THAT(c.a, WithinAbs(expected, 1e-6));
  }
}

// ---------------------------------------------------------------------------------------------
// Maximum and minimum intensity projection.

namespace {
// Table over [lo, hi] with r = (v - lo) / (hi - lo), opaque: the colour of a projection
// names the value (to half an entry).
TransferTable valueTable(double lo, double hi, int n) {
  return makeTable(lo, hi, n, [=](double v) { return Rgba{static_cast<float>((v - lo) / (hi - lo)), 0, 0, 1}; });
}
RenderParams projectionParams(RenderMode mode, const TransferTable& t, double step, bool skip) {
  RenderParams p;
  p.front.mode = mode;
  p.front.transfer = t;
  p.step = step;
  p.skipEmptySpace = skip;
  return p;
}
} // namespace

TEST_CASE("MIP of a ramp is the value where the ray leaves the box", "[core][mip]") {
  // f = x + 2y + 3z increases along these rays, so the maximum is at the exit, which the
  // projection samples (t1) even when it is not a whole number of steps from the entry.
  // Tolerance: half a table entry (96 / 4096 / 2 in value) plus float rounding.
  const Grid<float> g = rampGrid();
  const TransferTable t = valueTable(0.0, 96.0, 4097);
  RayCaster rc;
  bind(rc, g);
  const double tol = 0.5 / 4096 + 1e-6;
  for (double step : {1.0, 0.7}) {
    for (bool skip : {false, true}) {
      rc.prepare(projectionParams(RenderMode::Mip, t, step, skip), FrameGeometry{});
      for (auto [o, d] : {std::pair{Vec3{-2, 3.3, 4.1}, Vec3{1, 0.31, 0.17}}, std::pair{Vec3{-1, -1, -1}, Vec3{1, 0.8, 0.9}},
                          std::pair{Vec3{4, 20, -3}, Vec3{0.1, -0.3, 1}}}) {
        const Ray r = makeRay(o, d, g.dims);
        REQUIRE(r.hit());
        const double exitValue = ramp(r.at(r.tFar));
        INFO("step " << step << " skip " << skip << " exit value " << exitValue);
        const Rgba c = rc.castRay(r);
        CHECK_THAT(c.r, WithinAbs(exitValue / 96.0, tol));
        CHECK(c.a == 1.0f);
      }
    }
  }
}

TEST_CASE("MIP and MinIP are the extremes of the samples along the ray", "[core][mip]") {
  // A bumpy field; the projection's colour must be the table colour of the largest (smallest)
  // of the samples the kernel takes: t0 + k dt and t1. Table lookup is monotone, so that is the
  // largest (smallest) colour over those samples; and no finer sample along the ray
  // may exceed it by more than the field can change within half a step (|grad f| dt / 2).
  auto field = [](double x, double y, double z) {
    return 50.0 + 20.0 * std::sin(0.7 * x) * std::cos(0.45 * y) + 15.0 * std::sin(0.33 * z + 0.5 * x);
  };
  const Grid<float> g = makeGrid<float>(24, 20, 18, field);
  const TrilinearSampler<float> s{g.view()};
  const TransferTable t = valueTable(0.0, 100.0, 1001);
  RayCaster rc;
  bind(rc, g);
  for (RenderMode mode : {RenderMode::Mip, RenderMode::MinIp}) {
    const bool isMax = mode == RenderMode::Mip;
    for (double step : {0.5, 1.3}) {
      for (bool skip : {false, true}) {
        rc.prepare(projectionParams(mode, t, step, skip), FrameGeometry{});
        for (Vec3 d : {Vec3{1, 0.2, 0.1}, Vec3{0.3, 1, 0.7}, Vec3{-0.5, 0.4, 1}}) {
          const Ray r = makeRay(Vec3{11.5, 9.5, 8.5} - normalized(d) * 40.0, d, g.dims);
          REQUIRE(r.hit());
          const long long n = static_cast<long long>(std::floor((r.tFar - r.tNear) / step));
          float best = isMax ? -1e30f : 1e30f;
          for (long long k = 0; k <= n + 1; ++k) {
            const Vec3 p = r.at(k <= n ? r.tNear + static_cast<double>(k) * step : r.tFar);
            const float v = s(p.x, p.y, p.z);
            best = isMax ? std::max(best, v) : std::min(best, v);
          }
          const Rgba c = rc.castRay(r);
          INFO(modeName(mode) << " step " << step << " skip " << skip);
          // Tolerance one table entry (1e-3 in r): the kernel may form the same sample
          // positions with different rounding, which can move a value across an entry boundary.
          CHECK_THAT(c.r, WithinAbs(t.lookup(best).r, 1e-3 + 1e-6));
          // Every finer sample stays within the half-step bound (|grad f| <= 20*0.7 + 20*0.45 +
          // 15*0.6 ~ 32 per voxel, trilinear keeps it) plus half a table entry.
          for (double u = r.tNear; u <= r.tFar; u += 0.05) {
            const Vec3 p = r.at(u);
            const float v = s(p.x, p.y, p.z);
            const double slack = (32.0 * step / 2 + 0.05) / 100.0;
            if (isMax) {
              REQUIRE(c.r >= v / 100.0 - slack);
            } else {
              REQUIRE(c.r <= v / 100.0 + slack);
            }
          }
        }
      }
    }
  }
}

TEST_CASE("MinIP of a distance field through its centre is the centre value", "[core][mip]") {
  // f = |p - c|, c = (8, 8, 8), on 17^3 voxels; table over [0, 16], 65 entries (0.25 apart).
  const Grid<float> g = makeGrid<float>(17, 17, 17, [](int x, int y, int z) {
    return std::sqrt(double((x - 8) * (x - 8) + (y - 8) * (y - 8) + (z - 8) * (z - 8)));
  });
  const TransferTable t = valueTable(0.0, 16.0, 65);
  RayCaster rc;
  bind(rc, g);
  for (bool skip : {false, true}) {
    rc.prepare(projectionParams(RenderMode::MinIp, t, 1.0, skip), FrameGeometry{});
    // Along x through the centre with samples on the voxels: the minimum is f(c) = 0, exact.
    CHECK(rc.castRay(makeRay({-1, 8, 8}, {1, 0, 0}, g.dims)).r == 0.0f);
    // Along x through (., 11, 12): the nearest point is the voxel (8, 11, 12), f = 5 exactly,
    // an exact table entry: r = 5 / 16.
    CHECK(rc.castRay(makeRay({-1, 11, 12}, {1, 0, 0}, g.dims)).r == 5.0f / 16.0f);
    // The diagonal through the centre, step sqrt 3: the samples land on (k, k, k); the centre
    // sample is 0 up to the rounding of the position (tolerance 1e-6).
    rc.prepare(projectionParams(RenderMode::MinIp, t, std::sqrt(3.0), skip), FrameGeometry{});
    CHECK_THAT(rc.castRay(makeRay({0, 0, 0}, {1, 1, 1}, g.dims)).r, WithinAbs(0.0, 1e-6));
    // MIP along the x ray through (., 11, 12): the ends, sqrt(64 + 9 + 16) = 9.43, whose
    // nearest entry is 9.5.
    rc.prepare(projectionParams(RenderMode::Mip, t, 1.0, skip), FrameGeometry{});
    CHECK(rc.castRay(makeRay({-1, 11, 12}, {1, 0, 0}, g.dims)).r == 9.5f / 16.0f);
  }
}

TEMPLATE_TEST_CASE("MIP and MinIP of 16-bit data are the same with and without skipping", "[core][mip]",
                   std::int16_t, std::uint16_t) {
  // 16-bit bricked data takes a span's samples four at a time (vector locate, block test and
  // interpolation); without skipping every sample is taken one by one. Both must give the same
  // extreme, so the same table entry (entries 0.1 apart); and that extreme must be the one of
  // the samples t0 + k dt and t1 up to the rounding of the positions (one entry).
  const double off = std::is_signed_v<TestType> ? -1500.0 : 0.0;
  auto field = [&](double x, double y, double z) {
    return off + 2000.0 + 900.0 * std::sin(0.37 * x) * std::cos(0.29 * y) + 700.0 * std::sin(0.21 * z + 0.5 * x) +
           300.0 * std::cos(0.9 * y + 0.4 * z);
  };
  const Grid<TestType> g = makeGrid<TestType>(45, 38, 29, field);
  const TrilinearSampler<TestType> s{g.view()};
  const TransferTable t = valueTable(off, off + 4000.0, 40001);
  RayCaster rc;
  bind(rc, g);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Ray> rays;
  while (rays.size() < 300) {
    const Vec3 d{u(rng), u(rng), u(rng)};
    if (length(d) < 0.1) continue;
    const Vec3 c{22 + 10 * u(rng), 18.5 + 9 * u(rng), 14 + 7 * u(rng)};
    const Ray r = makeRay(c - normalized(d) * 100.0, d, g.dims);
    if (r.hit()) rays.push_back(r);
  }
  int compared = 0;
  for (RenderMode mode : {RenderMode::Mip, RenderMode::MinIp}) {
    const bool isMax = mode == RenderMode::Mip;
    for (double step : {1.0, 0.7, 2.3}) {
      std::vector<Rgba> plain;
      rc.prepare(projectionParams(mode, t, step, false), FrameGeometry{});
      for (const Ray& r : rays) plain.push_back(rc.castRay(r));
      rc.prepare(projectionParams(mode, t, step, true), FrameGeometry{});
      for (std::size_t i = 0; i < rays.size(); ++i) {
        const Ray& r = rays[i];
        const Rgba skipped = rc.castRay(r);
        INFO(modeName(mode) << " step " << step << " ray " << i);
        REQUIRE(skipped.r == plain[i].r);
        REQUIRE(skipped.a == plain[i].a);
        const long long n = static_cast<long long>(std::floor((r.tFar - r.tNear) / step));
        float best = isMax ? -1e30f : 1e30f;
        for (long long k = 0; k <= n + 1; ++k) {
          const Vec3 p = r.at(k <= n ? r.tNear + static_cast<double>(k) * step : r.tFar);
          const float v = s(p.x, p.y, p.z);
          best = isMax ? std::max(best, v) : std::min(best, v);
        }
        CHECK_THAT(plain[i].r, WithinAbs(t.lookup(best).r, 2.5e-5 + 1e-6));
        ++compared;
      }
    }
  }
  CHECK(compared > 1000);
}
