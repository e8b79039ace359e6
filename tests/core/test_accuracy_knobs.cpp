// The accuracy knobs of issue 5 against theory: what the cubic filters reproduce, the Sobel
// gradient's noise, opacity correction, jitter, and the reference render converging.
#include <catch2/catch.hpp>

#include "core/AnalyticField.h"
#include "core/CubicSampler.h"
#include "core/GradientVolume.h"
#include "core/ImageMetrics.h"
#include "core/ReferenceRender.h"
#include "core_test_helpers.h"

#include <random>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

namespace {
// Random interior positions at least 2 voxels from the border of an n^3 grid.
std::vector<Vec3> interiorPoints(int n, int count, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(2.0, n - 3.0);
  std::vector<Vec3> p;
  for (int i = 0; i < count; ++i) p.push_back({u(rng), u(rng), u(rng)});
  return p;
}
} // namespace

TEST_CASE("the cubic B-spline reproduces linear functions and blurs x^2 by exactly 1/3", "[core][filters]") {
  // The uniform cubic B-spline has unit-sum weights, first moment = the position and second
  // central moment 1/3 per axis: linear functions are reproduced, x^2 comes out as x^2 + 1/3.
  // Tolerance 1e-4 (float weights, values below 200).
  const Grid<float> lin = makeGrid<float>(12, 12, 12, [](int x, int y, int z) { return 2 * x + 3 * y - z + 5; });
  const Grid<float> sq = makeGrid<float>(12, 12, 12, [](int x, int, int) { return x * x; });
  const CubicSampler<float, CubicKernel::BSpline> a{lin.view()}, b{sq.view()};
  for (const Vec3& p : interiorPoints(12, 50)) {
    CHECK_THAT(a(p.x, p.y, p.z), WithinAbs(2 * p.x + 3 * p.y - p.z + 5, 1e-4));
    CHECK_THAT(b(p.x, p.y, p.z), WithinAbs(p.x * p.x + 1.0 / 3.0, 1e-4));
  }
}

TEST_CASE("Catmull-Rom interpolates the voxels and reproduces quadratics, not cubics", "[core][filters]") {
  // Catmull-Rom reproduces polynomials up to degree 2 (Keys 1981). Tolerance 1e-3 on values up
  // to ~250 (float). x^3 is not reproduced: at a quarter cell the error is 3/32 x... well
  // above 0.01 (at a half cell symmetry makes it exact, so test a quarter).
  auto quad = [](double x, double y, double z) { return x * x + 2 * y * y - y * z + 3; };
  const Grid<float> q = makeGrid<float>(12, 12, 12, [&](int x, int y, int z) { return quad(x, y, z); });
  const Grid<float> c = makeGrid<float>(12, 12, 12, [](int x, int, int) { return x * x * x; });
  const CubicSampler<float, CubicKernel::CatmullRom> sq{q.view()}, sc{c.view()};
  for (const Vec3& p : interiorPoints(12, 50)) CHECK_THAT(sq(p.x, p.y, p.z), WithinAbs(quad(p.x, p.y, p.z), 1e-3));
  CHECK_THAT(sq(4, 5, 6), WithinAbs(quad(4, 5, 6), 1e-4)); // at a voxel: the voxel
  CHECK(std::fabs(sc(5.25, 5, 5) - 5.25 * 5.25 * 5.25) > 0.01);
}

TEST_CASE("Sobel gradients are exact on quadratics and cut the noise variance to 9/64", "[core][filters]") {
  const Grid<float> q = makeGrid<float>(10, 10, 10, [](int x, int y, int z) { return x * x + 2 * x * y + 3 * z; });
  GradientVolume sobel;
  sobel.build(q.view(), GradientFilter::Sobel);
  for (int z = 2; z < 8; ++z)
    for (int y = 2; y < 8; ++y)
      for (int x = 2; x < 8; ++x) {
        const Gradient g = GradientVolume::estimate(q.view(), GradientFilter::Sobel, x, y, z);
        CHECK_THAT(g.x, WithinAbs(2.0 * x + 2.0 * y, 1e-4));
        CHECK_THAT(g.y, WithinAbs(2.0 * x, 1e-4));
        CHECK_THAT(g.z, WithinAbs(3.0, 1e-4));
      }
  // White noise of variance 1: a central difference has variance 1/2; Sobel averages nine
  // independent ones with weights whose squares sum to (3/8)^2 = 9/64.
  std::mt19937 rng(11);
  std::normal_distribution<float> n01(0.0f, 1.0f);
  const Grid<float> noise = makeGrid<float>(40, 40, 40, [&](int, int, int) { return n01(rng); });
  double vc = 0, vs = 0;
  int count = 0;
  for (int z = 1; z < 39; ++z)
    for (int y = 1; y < 39; ++y)
      for (int x = 1; x < 39; ++x, ++count) {
        const float c = GradientVolume::estimate(noise.view(), GradientFilter::Central, x, y, z).x;
        const float s = GradientVolume::estimate(noise.view(), GradientFilter::Sobel, x, y, z).x;
        vc += c * c;
        vs += s * s;
      }
  INFO("central variance " << vc / count << ", Sobel " << vs / count);
  CHECK_THAT(vc / count, WithinAbs(0.5, 0.03));
  CHECK_THAT(vs / vc, WithinAbs(9.0 / 64.0, 0.02));
}

TEST_CASE("on Marschner-Lobb the reconstruction error falls from nearest to trilinear to Catmull-Rom",
          "[core][filters]") {
  // RMS error against the analytic signal at random interior points of a 41^3 sampling. The
  // B-spline (no prefilter) smooths the signal's 6-cycle ripples, so theory puts it behind
  // trilinear here; Catmull-Rom's higher order wins.
  const int n = 41;
  std::vector<float> data;
  sampleField(AnalyticFieldKind::MarschnerLobb, n, n, n, data);
  VolumeView<float> v;
  v.data = data.data();
  v.nx = v.ny = v.nz = n;
  const NearestSampler<float> nearest{v};
  const TrilinearSampler<float> linear(v);
  const CubicSampler<float, CubicKernel::CatmullRom> cr{v};
  const CubicSampler<float, CubicKernel::BSpline> bs{v};
  double e[4] = {0, 0, 0, 0};
  const auto pts = interiorPoints(n, 4000);
  for (const Vec3& p : pts) {
    const double truth = evaluateField(AnalyticFieldKind::MarschnerLobb, nodeCoordinate(0, n) + 2.0 * p.x / (n - 1),
                                       -1.0 + 2.0 * p.y / (n - 1), -1.0 + 2.0 * p.z / (n - 1));
    const double got[4] = {nearest(p.x, p.y, p.z), linear(p.x, p.y, p.z), cr(p.x, p.y, p.z), bs(p.x, p.y, p.z)};
    for (int i = 0; i < 4; ++i) e[i] += (got[i] - truth) * (got[i] - truth);
  }
  for (double& x : e) x = std::sqrt(x / static_cast<double>(pts.size()));
  INFO("RMS nearest " << e[0] << ", trilinear " << e[1] << ", Catmull-Rom " << e[2] << ", B-spline " << e[3]);
  CHECK(e[0] > 1.2 * e[1]);
  CHECK(e[1] > 1.2 * e[2]);
  CHECK(e[3] > e[1]);
}

TEST_CASE("opacity correction keeps a constant medium's opacity independent of the step", "[core][knobs]") {
  // 16 units of a medium with opacity 0.1 per unit: 1 - 0.9^16 with correction at any step;
  // without it every sample takes 0.1, so quartering the step makes it far more opaque.
  const Grid<float> g = makeGrid<float>(8, 8, 17, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, g);
  auto alphaAt = [&](double step, bool correct) {
    RenderParams p = compositeParams(constantTable({1, 1, 1, 0.1f}), step);
    p.opacityCorrection = correct;
    rc.prepare(p, FrameGeometry{});
    return rc.castRay(makeRay({3.5, 3.5, 30}, {0, 0, -1}, g.dims)).a;
  };
  const double exact = beerLambert(0.1, 16.0);
  for (double step : {1.0, 0.5, 0.25}) CHECK_THAT(alphaAt(step, true), WithinAbs(exact, 1e-5));
  CHECK_THAT(alphaAt(1.0, false), WithinAbs(exact, 1e-5)); // step == unit distance: nothing to correct
  CHECK_THAT(alphaAt(0.25, false), WithinAbs(1.0 - std::pow(0.9, 64.0), 1e-5));
}

TEST_CASE("jittered images are deterministic, tile independent and unbiased on a constant medium",
          "[core][knobs]") {
  const Grid<float>& g = blobs();
  const double spacing[3] = {1, 1, 1};
  const FrameGeometry geo = orthoDownZ(g.dims, spacing, 40, 40);
  RayCaster rc;
  bind(rc, g);
  RenderParams p = busyScene();
  p.jitter = true;
  rc.prepare(p, geo);
  std::vector<std::uint8_t> a(40 * 40 * 4), b(40 * 40 * 4), plain(40 * 40 * 4);
  rc.renderTile(0, 0, 40, 40, a.data(), 40);
  for (int t = 0; t < 4; ++t) rc.renderTile((t % 2) * 20, (t / 2) * 20, (t % 2) * 20 + 20, (t / 2) * 20 + 20, b.data(), 40);
  CHECK(a == b);
  p.jitter = false;
  rc.prepare(p, geo);
  rc.renderTile(0, 0, 40, 40, plain.data(), 40);
  CHECK(a != plain); // the samples did move
  // A constant medium looks the same wherever the samples sit in their steps.
  const Grid<float> flat = makeGrid<float>(8, 8, 17, [](int, int, int) { return 0.5f; });
  RayCaster rf;
  bind(rf, flat);
  RenderParams q = compositeParams(constantTable({1, 1, 1, 0.1f}), 0.7);
  const Ray r = makeRay({3.5, 3.5, 30}, {0, 0, -1}, flat.dims);
  rf.prepare(q, FrameGeometry{});
  const float alpha = rf.castRay(r).a;
  q.jitter = true;
  rf.prepare(q, FrameGeometry{});
  Ray jittered = r;
  for (float off : {0.0f, 0.3f, 0.99f}) {
    jittered.sampleOffset = off;
    CHECK_THAT(rf.castRay(jittered).a, WithinAbs(alpha, 1e-6));
  }
}

TEST_CASE("the reference render of a constant medium is Beer-Lambert, and it can be cancelled", "[core][reference]") {
  const Grid<float> flat = makeGrid<float>(8, 8, 17, [](int, int, int) { return 0.5f; });
  const double spacing[3] = {1, 1, 1};
  const FrameGeometry geo = orthoDownZ(flat.dims, spacing, 8, 8, 0.0);
  RenderParams q = compositeParams(constantTable({1, 1, 1, 0.1f}), 1.0);
  std::vector<std::uint8_t> img(8 * 8 * 4);
  ReferenceOptions o;
  o.supersample = 1;
  REQUIRE(renderReference(flat.view(), q, geo, 0.0f, 0, 0, 8, 8, o, img.data(), 8));
  const int expected = static_cast<int>(beerLambert(0.1, 16.0) * 255.0 + 0.5);
  CHECK(static_cast<int>(img[(4 * 8 + 4) * 4 + 3]) == expected);
  int calls = 0;
  o.progress = [&](double) { return ++calls < 2; };
  o.threads = 1;
  CHECK_FALSE(renderReference(flat.view(), q, geo, 0.0f, 0, 0, 8, 8, o, img.data(), 8));
  CHECK(calls == 2);
}

TEST_CASE("against the exact Marschner-Lobb reference, error falls as the step shrinks and the filter improves",
          "[core][reference]") {
  // Composite of the analytic signal (exact field, step 1/8 of ours, 2x2 supersampling) versus
  // ours from its 41^3 sampling, oblique view. PSNR must rise as the step halves (2 -> 1 ->
  // 0.5 voxels, trilinear; it levels off at the reconstruction error), and at step 0.5
  // Catmull-Rom must beat both lower-order filters. Measured here: 39.3, 39.8, 39.9 dB by
  // step; nearest 41.2, Catmull-Rom 41.9. Nearest beating trilinear is no accident: along a
  // ray its errors have zero mean and average out in the compositing integral, while
  // trilinear's low-pass bias (it flattens the signal's ripples) does not.
  const int n = 41;
  std::vector<float> data;
  sampleField(AnalyticFieldKind::MarschnerLobb, n, n, n, data);
  Grid<float> g(n, n, n);
  g.data = data;
  const FrameGeometry geo = rotatedView(g.dims, 64, 64);
  RenderParams p;
  p.front.mode = RenderMode::Composite;
  p.front.transfer = makeTable(0.0, 1.0, 1024, [](double v) { // smooth, so filters rank as theory says
    return Rgba{static_cast<float>(v), 0.6f, static_cast<float>(1 - v), static_cast<float>(0.4 * v * v)};
  });
  p.earlyTerminationAlpha = 1.0f;
  const double s = 2.0 / (n - 1);
  ReferenceOptions o;
  o.supersample = 2;
  o.field = [s](double x, double y, double z) {
    return evaluateField(AnalyticFieldKind::MarschnerLobb, -1.0 + s * x, -1.0 + s * y, -1.0 + s * z);
  };
  p.step = 0.25; // the reference step: 0.25 / 8 voxels
  std::vector<std::uint8_t> ref(64 * 64 * 4), img(64 * 64 * 4);
  REQUIRE(renderReference(g.view(), p, geo, 0.0f, 0, 0, 64, 64, o, ref.data(), 64));
  RayCaster rc;
  bind(rc, g);
  auto psnr = [&](double step, Interpolation i) {
    RenderParams q = p;
    q.step = step;
    q.interpolation = i;
    rc.prepare(q, geo);
    rc.renderTile(0, 0, 64, 64, img.data(), 64);
    return compareImages(img.data(), ref.data(), 64 * 64, 4, 3).psnr;
  };
  const double s2 = psnr(2.0, Interpolation::Trilinear), s1 = psnr(1.0, Interpolation::Trilinear);
  const double sh = psnr(0.5, Interpolation::Trilinear), nn = psnr(0.5, Interpolation::Nearest);
  const double cr = psnr(0.5, Interpolation::CatmullRom);
  INFO("PSNR step 2: " << s2 << ", 1: " << s1 << ", 0.5: " << sh << "; nearest " << nn << ", Catmull-Rom " << cr);
  CHECK(s1 > s2 + 0.2);
  CHECK(sh > s1 + 0.03);
  CHECK(cr > sh + 1.0);
  CHECK(cr > nn + 0.3);
}

TEST_CASE("anyOpacity answers maxOpacity > 0 for every value range", "[core][transfer]") {
  // The per-frame brick test uses the constant-time prefix count; it must agree with the scan
  // on tables with isolated visible entries, at their edges and for reversed (NaN) ranges.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-10.0f, 110.0f);
  for (int variant = 0; variant < 3; ++variant) {
    const TransferTable t = makeTable(0.0, 100.0, 201, [&](double v) {
      const bool on = variant == 0 ? (v > 40 && v < 41) : (variant == 1 ? v == 100.0 : false);
      return Rgba{1, 1, 1, on ? 0.3f : 0.0f};
    });
    for (const TransferTable& table : {t, t.correctedForStep(0.5, 1.0)}) {
      for (int i = 0; i < 2000; ++i) {
        float a = u(rng), b = u(rng);
        if (a > b) std::swap(a, b);
        INFO("variant " << variant << " range " << a << " .. " << b);
        CHECK(table.anyOpacity(a, b) == (table.maxOpacity(a, b) > 0.0f));
      }
      CHECK(table.anyOpacity(NAN, NAN) == (table.maxOpacity(NAN, NAN) > 0.0f));
    }
  }
}

TEST_CASE("the ray probe lists the samples with their opacity and the running accumulation", "[core][probe]") {
  // A constant medium of 0.1 opacity per unit over 16 units at step 0.5: 32 samples, each with
  // the step opacity 1 - 0.9^0.5, accumulated alpha rising to Beer-Lambert (1e-5).
  const Grid<float> flat = makeGrid<float>(8, 8, 17, [](int, int, int) { return 0.5f; });
  RayCaster rc;
  bind(rc, flat);
  rc.prepare(compositeParams(constantTable({1, 0.5f, 0.25f, 0.1f}), 0.5), FrameGeometry{});
  const Ray r = makeRay({3.5, 3.5, 30}, {0, 0, -1}, flat.dims);
  const auto samples = rc.probe(r);
  REQUIRE(samples.size() == 32);
  float previous = 0.0f;
  for (const auto& s : samples) {
    CHECK(s.value == 0.5f);
    CHECK_THAT(s.opacity, WithinAbs(1.0 - std::sqrt(0.9), 1e-6));
    CHECK(s.a >= previous);
    CHECK_THAT(s.g, WithinAbs(0.5 * s.a, 1e-6)); // colour premultiplied by what was accumulated
    previous = s.a;
  }
  CHECK_THAT(samples.back().a, WithinAbs(beerLambert(0.1, 16.0), 1e-5));
  CHECK(rc.probe(makeRay({30, 30, 30}, {0, 0, -1}, flat.dims)).empty()); // a miss
}
