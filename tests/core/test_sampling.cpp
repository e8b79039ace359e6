// Reconstruction of the scalar field (nearest and trilinear samplers), 64-bit voxel offsets and
// the central-difference gradient volume.
#include "core/GradientVolume.h"
#include "core/Sampler.h"
#include "core/Volume.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// f = a x + b y + c z + d with dyadic coefficients, so every voxel value is exact in float.
struct Ramp {
  double a, b, c, d;
  double operator()(double x, double y, double z) const { return a * x + b * y + c * z + d; }
  // Largest |f| over the box of `dims`: the scale the float error is relative to.
  double magnitude(const int dims[3]) const {
    return std::fabs(a) * (dims[0] - 1) + std::fabs(b) * (dims[1] - 1) +
           std::fabs(c) * (dims[2] - 1) + std::fabs(d);
  }
};

template <typename T> void checkTrilinearOnRamp(const Ramp& f) {
  const Grid<T> g = makeGrid<T>(9, 7, 5, f);
  const TrilinearSampler<T> s{g.view()};
  // Trilinear interpolation reproduces a linear function exactly; what is left is float
  // rounding of the fractions and of the three lerps: a few ulps of the largest value.
  // Tolerance: 1e-5 of the field's magnitude over the box (~80 float ulps).
  const double tol = 1e-5 * f.magnitude(g.dims);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ux(0.0, 8.0), uy(0.0, 6.0), uz(0.0, 4.0);
  for (int i = 0; i < 500; ++i) {
    const double x = ux(rng), y = uy(rng), z = uz(rng);
    INFO("at (" << x << ", " << y << ", " << z << ")");
    CHECK_THAT(s(x, y, z), WithinAbs(f(x, y, z), tol));
  }
  // At the nodes every weight is 0 or 1 and the integer-valued data is exact: no tolerance,
  // including the last node of each axis (reached as fraction 1 of the last cell).
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 9; ++x) REQUIRE(s(x, y, z) == static_cast<float>(f(x, y, z)));
}

} // namespace

TEST_CASE("trilinear sampling reproduces a linear ramp exactly", "[core][sampling]") {
  SECTION("float") { checkTrilinearOnRamp<float>(Ramp{1.5, -2.25, 0.75, 10.0}); }
  SECTION("int16 with negative values") { checkTrilinearOnRamp<std::int16_t>(Ramp{-7, 3, 11, -40}); }
  SECTION("uint8") { checkTrilinearOnRamp<std::uint8_t>(Ramp{3, 5, 7, 2}); }
}

TEST_CASE("nearest sampling rounds half up and clamps to the box", "[core][sampling]") {
  // Every voxel holds a unique code x + 10 y + 100 z, so the sample names the voxel read.
  const Grid<float> g = makeGrid<float>(4, 5, 6, [](int x, int y, int z) { return x + 10 * y + 100 * z; });
  const NearestSampler<float> s{g.view()};
  CHECK(s(1.49, 0, 0) == 1.0f);
  CHECK(s(1.5, 0, 0) == 2.0f);  // floor(p + 0.5): halves round up
  CHECK(s(0.5, 0, 0) == 1.0f);
  CHECK(s(2.51, 3.49, 4.5) == 3 + 30 + 500.0f);
  CHECK(s(-0.49, 0, 0) == 0.0f); // rounds to 0
  CHECK(s(-0.51, 0, 0) == 0.0f); // rounds to -1, clamps to 0
  CHECK(s(-7.0, -7.0, -7.0) == 0.0f);
  CHECK(s(3.49, 4.49, 5.49) == 3 + 40 + 500.0f);
  CHECK(s(1e6, 1e6, 1e6) == 3 + 40 + 500.0f); // far outside clamps to the last voxel
}

TEST_CASE("one-voxel-thick axes are sampled without reading past the data", "[core][sampling]") {
  // The voxels sit in the middle of a buffer filled with NaN: any read outside them (even with
  // weight 0) would turn the sample into NaN.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto guarded = [&](int nx, int ny, int nz, std::vector<float>& buf) {
    const std::size_t n = static_cast<std::size_t>(nx) * ny * nz, pad = 64;
    buf.assign(n + 2 * pad, nan);
    VolumeView<float> v;
    v.data = buf.data() + pad;
    v.nx = nx;
    v.ny = ny;
    v.nz = nz;
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) buf[pad + v.offset(x, y, z)] = 2.0f * x + 3.0f * y + 5.0f * z + 1.0f;
    return v;
  };
  std::vector<float> buf;
  SECTION("nz == 1: bilinear in the slice, any z reads the slice") {
    const TrilinearSampler<float> s{guarded(4, 3, 1, buf)};
    for (double z : {0.0, 0.4, -2.0, 5.0}) {
      // 2 x + 3 y + 1 is reproduced exactly by the bilinear part; tolerance 1e-5 (float ulps of ~12).
      CHECK_THAT(s(1.25, 0.5, z), WithinAbs(2.0 * 1.25 + 3.0 * 0.5 + 1.0, 1e-5));
      CHECK_THAT(s(3.0, 2.0, z), WithinAbs(2.0 * 3 + 3.0 * 2 + 1.0, 1e-5));
    }
    std::vector<float> buf2;
    const NearestSampler<float> ns{guarded(4, 3, 1, buf2)};
    CHECK(ns(2.6, 1.2, 0.7) == 2.0f * 3 + 3.0f * 1 + 1.0f);
  }
  SECTION("nx == 1 and ny == 1") {
    const TrilinearSampler<float> s{guarded(1, 1, 6, buf)};
    CHECK_THAT(s(0.7, -3.0, 2.5), WithinAbs(5.0 * 2.5 + 1.0, 1e-5)); // tolerance: float ulps of ~14
    CHECK(s(0.0, 0.0, 5.0) == 26.0f);                             // the last node, exact
  }
  SECTION("a single voxel") {
    const TrilinearSampler<float> s{guarded(1, 1, 1, buf)};
    CHECK(s(0.3, 0.9, -4.0) == 1.0f);
    CHECK(s(0.0, 0.0, 0.0) == 1.0f);
  }
}

TEST_CASE("trilinear positions outside the box clamp to the border", "[core][sampling]") {
  const Ramp f{1.5, -2.25, 0.75, 10.0};
  const Grid<float> g = makeGrid<float>(9, 7, 5, f);
  const TrilinearSampler<float> s{g.view()};
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // The clamped coordinate goes through the same arithmetic: identical floats.
  CHECK(s(-3.0, 2.5, 1.25) == s(0.0, 2.5, 1.25));
  CHECK(s(20.0, 2.5, 1.25) == s(8.0, 2.5, 1.25));
  CHECK(s(3.5, -1e9, 1e9) == s(3.5, 0.0, 4.0));
  CHECK(s(-inf, inf, 2.0) == s(0.0, 6.0, 2.0));
  CHECK(s(nan, 3.0, 2.0) == s(0.0, 3.0, 2.0)); // NaN is treated as 0
  // And the clamped value is the ramp at the border point (tolerance 1e-5 * magnitude, as above).
  CHECK_THAT(s(20.0, 2.5, 1.25), WithinAbs(f(8.0, 2.5, 1.25), 1e-5 * f.magnitude(g.dims)));
}

TEST_CASE("voxel offsets are 64-bit past 2^31 voxels", "[core][sampling]") {
  VolumeView<std::uint8_t> v; // no data: offsets only
  v.nx = 2048;
  v.ny = 2048;
  v.nz = 1024;
  const std::int64_t expected = std::int64_t{2048} * 2048 * 1023 + std::int64_t{2047} * 2048 + 2047;
  CHECK(v.offset(2047, 2047, 1023) == expected);
  CHECK(expected > (std::int64_t{1} << 31));
  CHECK(v.voxelCount() == std::int64_t{1} << 32);
  CHECK(v.strideZ() == std::int64_t{2048} * 2048);
}

TEST_CASE("gradients of a linear field equal the analytic gradient everywhere", "[core][gradient]") {
  // 1.5 x - 2.25 y + 0.75 z + 10: voxel values and their differences are exact in float, and a
  // one-sided difference of a linear function is exact too, so no tolerance, borders included.
  const Grid<float> g = makeGrid<float>(9, 7, 5, Ramp{1.5, -2.25, 0.75, 10.0});
  GradientVolume gv;
  gv.build(g.view());
  REQUIRE(gv.nx() == 9);
  REQUIRE(gv.ny() == 7);
  REQUIRE(gv.nz() == 5);
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 9; ++x) {
        const Gradient d = GradientVolume::estimate(g.view(), GradientFilter::Central, x, y, z);
        INFO("voxel " << x << " " << y << " " << z);
        REQUIRE(d.x == 1.5f);
        REQUIRE(d.y == -2.25f);
        REQUIRE(d.z == 0.75f);
      }
  // Spacing 1: the world magnitude is |(1.5, -2.25, 0.75)| (tolerance: float rounding, 1e-6).
  CHECK_THAT(gv.maxWorldMagnitude(), WithinAbs(std::sqrt(1.5 * 1.5 + 2.25 * 2.25 + 0.75 * 0.75), 1e-6));
  // Interpolated gradients of a constant field are that constant, up to the packing: each
  // direction byte rounds by at most 0.5 / 127 of the magnitude 2.8 (0.011; tolerance 0.015).
  const Gradient m = gv.sampleLinear(3.3, 0.2, 3.9);
  CHECK_THAT(m.x, WithinAbs(1.5, 0.015));
  CHECK_THAT(m.y, WithinAbs(-2.25, 0.015));
  CHECK_THAT(m.z, WithinAbs(0.75, 0.015));
}

TEST_CASE("central differences are exact for a quadratic field in the interior", "[core][gradient]") {
  // f = x^2 + 2 y^2 - z^2, gradient (2x, 4y, -2z). Central differences of a quadratic are exact;
  // the one-sided borders are off by one second-derivative half step:
  //   x: f(1) - f(0) = 1 (analytic 0), f(8) - f(7) = 15 (analytic 16)
  //   y: 2 (analytic 0), 2 (36 - 25) = 22 (analytic 24)
  //   z: -1 (analytic 0), -(16 - 9) = -7 (analytic -8)
  // All values are small integers: exact in float, so comparisons are exact.
  const int n[3] = {9, 7, 5};
  const Grid<float> g = makeGrid<float>(n[0], n[1], n[2], [](int x, int y, int z) { return x * x + 2 * y * y - z * z; });
  GradientVolume gv;
  gv.build(g.view());
  auto expected = [&](int i, int nn, double coef, double sign) { // coef * d/di (i^2) with borders
    if (i == 0) return sign * coef * 1.0;
    if (i == nn - 1) return sign * coef * (2.0 * i - 1.0);
    return sign * coef * 2.0 * i;
  };
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        const Gradient d = GradientVolume::estimate(g.view(), GradientFilter::Central, x, y, z);
        INFO("voxel " << x << " " << y << " " << z);
        REQUIRE(d.x == static_cast<float>(expected(x, n[0], 1.0, 1.0)));
        REQUIRE(d.y == static_cast<float>(expected(y, n[1], 2.0, 1.0)));
        REQUIRE(d.z == static_cast<float>(expected(z, n[2], 1.0, -1.0)));
        // Against the analytic gradient: an error exactly where the axis is at a border.
        const bool bx = x == 0 || x == n[0] - 1, by = y == 0 || y == n[1] - 1, bz = z == 0 || z == n[2] - 1;
        CHECK((d.x != 2.0f * x) == bx);
        CHECK((d.y != 4.0f * y) == by);
        CHECK((d.z != -2.0f * z) == bz);
      }

  SECTION("sampleLinear interpolates the stored gradients") {
    // Between interior nodes the gradient (2x, 4y, -2z) is linear: trilinear interpolation is
    // exact up to the packing, whose error stays below 1% of the largest magnitude (~30 here;
    // GradientVolume.h): tolerance 0.3.
    for (Vec3 p : {Vec3{1.25, 2.5, 1.75}, Vec3{6.9, 4.1, 2.0}, Vec3{3.0, 1.0, 3.0}}) {
      const Gradient s = gv.sampleLinear(p.x, p.y, p.z);
      CHECK_THAT(s.x, WithinAbs(2.0 * p.x, 0.3));
      CHECK_THAT(s.y, WithinAbs(4.0 * p.y, 0.3));
      CHECK_THAT(s.z, WithinAbs(-2.0 * p.z, 0.3));
    }
    // In the first cell along x it blends the one-sided 1 at x = 0 with 2 at x = 1: 1.5 at 0.5.
    CHECK_THAT(gv.sampleLinear(0.5, 2.0, 2.0).x, WithinAbs(1.5, 0.3));
    // Nearest picks the voxel (2, 4, 2) for (2.4, 3.6, 1.5): (4, 16, -4).
    const Gradient nn = gv.sampleNearest(2.4, 3.6, 1.5);
    CHECK_THAT(nn.x, WithinAbs(4.0, 0.3));
    CHECK_THAT(nn.y, WithinAbs(16.0, 0.3));
    CHECK_THAT(nn.z, WithinAbs(-4.0, 0.3));
  }
  SECTION("maxWorldMagnitude divides by the spacing") {
    // Every axis has its largest |difference| at its upper border (15, 22, -7), all at the
    // corner (8, 6, 4): with spacing (1, 2, 4) the world magnitude there is
    // sqrt(15^2 + 11^2 + 1.75^2) = sqrt(349.0625). Tolerance 1e-4 (float, ~18.7).
    Grid<float> a = g;
    a.spacing[0] = 1;
    a.spacing[1] = 2;
    a.spacing[2] = 4;
    GradientVolume ga;
    ga.build(a.view());
    CHECK_THAT(ga.maxWorldMagnitude(), WithinAbs(std::sqrt(349.0625), 1e-4));
    // Stored gradients stay in index units: 22 at the corner, the largest one (packing error
    // below 1%).
    CHECK(GradientVolume::estimate(a.view(), GradientFilter::Central, 8, 6, 4).y == 22.0f);
    CHECK_THAT(ga.at(8, 6, 4).y, WithinRel(22.0, 0.01));
  }
}

TEST_CASE("maxWorldMagnitude of a linear field with anisotropic spacing", "[core][gradient]") {
  // f = x + y + z with spacing (1, 2, 4): world gradient (1, 1/2, 1/4), |.| = sqrt(21) / 4.
  Grid<std::uint8_t> g = makeGrid<std::uint8_t>(6, 6, 6, [](int x, int y, int z) { return x + y + z; });
  g.spacing[1] = 2;
  g.spacing[2] = 4;
  GradientVolume gv;
  gv.build(g.view());
  CHECK_THAT(gv.maxWorldMagnitude(), WithinAbs(std::sqrt(21.0) / 4.0, 1e-6)); // float rounding
  CHECK(GradientVolume::estimate(g.view(), GradientFilter::Central, 0, 5, 3).x == 1.0f);
  CHECK(GradientVolume::estimate(g.view(), GradientFilter::Central, 0, 5, 3).y == 1.0f);
  CHECK_THAT(gv.at(0, 5, 3).x, WithinRel(1.0, 0.01)); // the packing, below 1% at the maximum
}

TEST_CASE("a constant volume has zero gradients and a zero maximum", "[core][gradient]") {
  const Grid<std::int16_t> g = makeGrid<std::int16_t>(5, 4, 3, [](int, int, int) { return -1024; });
  GradientVolume gv;
  gv.build(g.view());
  CHECK(gv.maxWorldMagnitude() == 0.0f);
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 5; ++x) {
        const Gradient& d = gv.at(x, y, z);
        REQUIRE(d.x == 0.0f);
        REQUIRE(d.y == 0.0f);
        REQUIRE(d.z == 0.0f);
      }
  const Gradient s = gv.sampleLinear(2.5, 1.5, 0.5);
  CHECK(s.x == 0.0f);
  CHECK(s.y == 0.0f);
  CHECK(s.z == 0.0f);

  SECTION("a one-voxel axis has a zero gradient along it") {
    const Grid<float> flat = makeGrid<float>(4, 4, 1, [](int x, int, int) { return 3.0 * x; });
    GradientVolume gf;
    gf.build(flat.view());
    CHECK(GradientVolume::estimate(flat.view(), GradientFilter::Central, 2, 1, 0).x == 3.0f);
    CHECK_THAT(gf.at(2, 1, 0).x, WithinRel(3.0, 0.01)); // the packing, below 1% at the maximum
    CHECK(gf.at(2, 1, 0).z == 0.0f);
    CHECK_THAT(gf.maxWorldMagnitude(), WithinAbs(3.0, 1e-6));
  }
}

TEST_CASE("non-finite voxels do not poison the largest gradient magnitude", "[core][gradient]") {
  // f = 2 x with one NaN and one +Inf voxel: the differences next to them are NaN or Inf, every
  // other voxel has magnitude 2. The maximum is the largest finite magnitude, 2 (exact).
  Grid<float> g = makeGrid<float>(8, 8, 8, [](int x, int, int) { return 2.0 * x; });
  g.at(2, 2, 2) = std::numeric_limits<float>::quiet_NaN();
  g.at(5, 5, 5) = std::numeric_limits<float>::infinity();
  GradientVolume gv;
  gv.build(g.view());
  CHECK(gv.maxWorldMagnitude() == 2.0f);
  CHECK_THAT(gv.at(0, 0, 0).x, WithinRel(2.0, 0.01)); // the packing, below 1% at the maximum
}

TEST_CASE("packed gradients keep direction within 0.5 degrees and magnitude within the code's step", "[core][gradient]") {
  // Marschner-Lobb-like detail plus a wide range of magnitudes. Direction bytes round each
  // component by at most 0.5 / 127: at most atan(sqrt(3) * 0.5 / 127) = 0.39 degrees. The
  // magnitude byte m = round(255 sqrt(|g| / max)) decodes within max (sqrt(r) / 255 + 1 / 255^2)
  // of |g| (r = |g| / max), plus the direction's length error of at most 0.7%.
  const Grid<float> g = makeGrid<float>(24, 20, 18, [](int x, int y, int z) {
    return 100.0 * std::sin(0.7 * x) * std::cos(0.45 * y) + 0.05 * z * z + 3.0 * x;
  });
  GradientVolume gv;
  gv.build(g.view());
  double maxIndex = 0, sumAngle = 0, worstAngle = 0;
  int n = 0;
  for (int z = 0; z < 18; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 24; ++x) {
        const Gradient e = GradientVolume::estimate(g.view(), GradientFilter::Central, x, y, z);
        maxIndex = std::max(maxIndex, std::sqrt(double(e.x) * e.x + double(e.y) * e.y + double(e.z) * e.z));
      }
  for (int z = 0; z < 18; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 24; ++x, ++n) {
        const Gradient e = GradientVolume::estimate(g.view(), GradientFilter::Central, x, y, z);
        const Gradient s = gv.at(x, y, z);
        const Vec3 a{e.x, e.y, e.z}, b{s.x, s.y, s.z};
        const double la = length(a), lb = length(b);
        REQUIRE(la > 0);
        const double angle = std::acos(std::clamp(dot(a, b) / (la * lb), -1.0, 1.0)) * 180.0 / 3.14159265358979;
        sumAngle += angle;
        worstAngle = std::max(worstAngle, angle);
        const double r = la / maxIndex;
        INFO("voxel " << x << " " << y << " " << z << ", |g| " << la << ", packed " << lb);
        REQUIRE(angle <= 0.5);
        REQUIRE(std::fabs(lb - la) <= maxIndex * (std::sqrt(r) / 255.0 + 1.0 / (255.0 * 255.0)) + 0.007 * la + 1e-9);
      }
  INFO("mean angular error " << sumAngle / n << " degrees, worst " << worstAngle);
  CHECK(sumAngle / n < 0.25);
}
