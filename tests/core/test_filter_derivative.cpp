// Normals from the reconstruction filter's own derivative (GradientFilter::FilterDerivative):
// each sampler's derivative() is the gradient of its value(), exact where the filter
// reproduces the field, and the ray caster shades with it when asked.
#include "core/CubicSampler.h"
#include "core/RayCaster.h"
#include "core/RenderPlan.h"
#include "core/Sampler.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

namespace {
// derivative() against central differences of value() with h = 1e-2 voxel at random interior
// points (away from cell faces, where trilinear's derivative jumps): they agree within
// `tol` per component, in value units per voxel.
template <class S> void checkAgainstValue(const S& s, int n, double tol) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(2.0, n - 3.0);
  const double h = 1e-2;
  for (int k = 0; k < 200; ++k) {
    double p[3] = {u(rng), u(rng), u(rng)};
    for (double& c : p) c = std::floor(c) + 0.05 + 0.9 * (c - std::floor(c)); // not within 0.05 of a face
    const Gradient g = s.derivative(s.locate(p[0], p[1], p[2]));
    const double got[3] = {g.x, g.y, g.z};
    for (int a = 0; a < 3; ++a) {
      double lo[3] = {p[0], p[1], p[2]}, hi[3] = {p[0], p[1], p[2]};
      lo[a] -= h, hi[a] += h;
      const double fd = (s(hi[0], hi[1], hi[2]) - s(lo[0], lo[1], lo[2])) / (2 * h);
      INFO("axis " << a << " at " << p[0] << "," << p[1] << "," << p[2]);
      REQUIRE_THAT(got[a], WithinAbs(fd, tol));
    }
  }
}
} // namespace

TEST_CASE("each sampler's derivative is the gradient of its value", "[core][normals][derivative]") {
  const Grid<float>& g = blobs(); // values about 0..1 over 32^3
  VolumeView<float> v{g.data.data(), g.dims[0], g.dims[1], g.dims[2]};
  // Tolerance: the finite difference's own error (h^2 f''' / 6 and float rounding of values
  // near 1 divided by 2h: about 1e-5 / 0.02) stays below 2e-3 here.
  checkAgainstValue(TrilinearSampler<float>(v), 32, 2e-3);
  checkAgainstValue(CubicSampler<float, CubicKernel::BSpline>{v}, 32, 2e-3);
  checkAgainstValue(CubicSampler<float, CubicKernel::CatmullRom>{v}, 32, 2e-3);
}

TEST_CASE("filter derivatives are exact on the fields their filters reproduce", "[core][normals][derivative]") {
  // f = x + 2y + 3z: every filter gives (1, 2, 3). f = x^2: Catmull-Rom reproduces degree 2, so
  // its derivative is 2x in the interior.
  const Grid<float> ramp = rampGrid(); // 17^3
  VolumeView<float> r{ramp.data.data(), 17, 17, 17};
  const Grid<float> square = makeGrid<float>(17, 17, 17, [](int x, int, int) { return static_cast<float>(x * x); });
  VolumeView<float> q{square.data.data(), 17, 17, 17};
  for (Vec3 p : {Vec3{5.3, 7.7, 9.1}, Vec3{3.01, 12.5, 4.99}}) {
    const TrilinearSampler<float> t(r);
    const CubicSampler<float, CubicKernel::BSpline> b{r};
    const CubicSampler<float, CubicKernel::CatmullRom> c{r};
    for (const Gradient& g : {t.derivative(t.locate(p.x, p.y, p.z)), b.derivative(b.locate(p.x, p.y, p.z)),
                              c.derivative(c.locate(p.x, p.y, p.z))}) {
      CHECK_THAT(g.x, WithinAbs(1.0, 1e-4));
      CHECK_THAT(g.y, WithinAbs(2.0, 1e-4));
      CHECK_THAT(g.z, WithinAbs(3.0, 1e-4));
    }
    const CubicSampler<float, CubicKernel::CatmullRom> cq{q};
    CHECK_THAT(cq.derivative(cq.locate(p.x, p.y, p.z)).x, WithinAbs(2.0 * p.x, 1e-3));
  }
}

TEST_CASE("the ray caster shades with the filter's derivative when asked", "[core][normals][derivative]") {
  GradientFilter f;
  REQUIRE(parseGradientFilter("derivative", f));
  CHECK(f == GradientFilter::FilterDerivative);
  CHECK(std::string(gradientFilterName(f)) == "derivative");
  RenderParams p = busyScene();
  p.plane.enabled = false;
  p.gradientFilter = GradientFilter::FilterDerivative;
  CHECK(makePlan(p).describe().find("reconstruction filter's derivative") != std::string::npos);
  // On the ramp central differences are exact too: the two shaded images agree within one LSB.
  // On the blobs they differ (trilinear's derivative is not central differences' lerp).
  auto render = [&](const Grid<float>& grid, GradientFilter filter) {
    RayCaster rc;
    bind(rc, grid);
    RenderParams q = p;
    q.gradientFilter = filter;
    q.front.transfer = makeTable(0.0, 100.0, 256, [](double v) { return Rgba{0.9f, 0.8f, 0.7f, v > 20 ? 0.05f : 0.0f}; });
    if (&grid == &blobs()) q.front.transfer = p.front.transfer;
    rc.prepare(q, rotatedView(grid.dims, 48, 40));
    return renderWhole(rc, 48, 40);
  };
  const Grid<float> ramp = rampGrid();
  auto maxDiff = [](const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
  };
  const auto rampCentral = render(ramp, GradientFilter::Central), rampDerivative = render(ramp, GradientFilter::FilterDerivative);
  CHECK(coveredPixels(rampCentral) > 100);
  CHECK(maxDiff(rampCentral, rampDerivative) <= 1);
  CHECK(maxDiff(render(blobs(), GradientFilter::Central), render(blobs(), GradientFilter::FilterDerivative)) > 2);
}

TEST_CASE("lighting at the voxels equals lighting the normal where the normal is constant", "[core][normals][shade-voxels]") {
  // On the ramp every voxel has the normal (1, 2, 3): lighting the 8 corners and interpolating
  // is lighting that normal, so the images agree within one LSB; on the blobs the corners'
  // normals differ and so does the light.
  RenderParams p = busyScene();
  p.plane.enabled = false;
  bool packets = false; // the path the last render took
  auto render = [&](const Grid<float>& grid, bool atVoxels, const TransferTable& t) {
    RayCaster rc;
    bind(rc, grid);
    RenderParams q = p;
    q.shadeAtVoxels = atVoxels;
    q.front.transfer = t;
    rc.prepare(q, rotatedView(grid.dims, 48, 40));
    packets = rc.usesPackets();
    return renderWhole(rc, 48, 40);
  };
  auto maxDiff = [](const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
  };
  const Grid<float> ramp = rampGrid();
  const TransferTable rampTable = makeTable(0.0, 100.0, 256, [](double v) { return Rgba{0.9f, 0.8f, 0.7f, v > 20 ? 0.05f : 0.0f}; });
  const auto a = render(ramp, false, rampTable), b = render(ramp, true, rampTable);
  CHECK(coveredPixels(a) > 100);
  CHECK(maxDiff(a, b) <= 1);
  // Near the centre of a distance field the corners' normals point apart (radially), so
  // their interpolated light differs from the light of their interpolated normal, on the
  // scalar path and on the packet path alike; the two paths light the corners the same way.
  const Grid<float> dist = makeGrid<float>(12, 12, 12, [](int x, int y, int z) {
    return static_cast<float>(std::sqrt((x - 5.5) * (x - 5.5) + (y - 5.5) * (y - 5.5) + (z - 5.5) * (z - 5.5)));
  });
  const TransferTable shell = makeTable(0.0, 10.0, 256, [](double v) { return Rgba{0.9f, 0.9f, 0.9f, v < 4 ? 0.2f : 0.0f}; });
  p.simdKernels = false;
  const auto scalarNormal = render(dist, false, shell), scalarVoxels = render(dist, true, shell);
  p.simdKernels = true;
  const auto packetNormal = render(dist, false, shell), packetVoxels = render(dist, true, shell);
  REQUIRE(packets);
  CHECK(coveredPixels(scalarVoxels) > 100);
  const int apart = maxDiff(scalarNormal, scalarVoxels), packetApart = maxDiff(packetNormal, packetVoxels);
  INFO("largest difference: scalar " << apart << ", packets " << packetApart);
  CHECK(apart > 2);
  CHECK(packetApart > 2);
  CHECK(maxDiff(scalarVoxels, packetVoxels) <= 1);
}
