// The SIMD packet kernels (core/kernels) against the scalar integrators they replace, which stay
// as the oracle: every packet mode on every scalar type at 45 dB or more, every SIMD target this
// machine supports within one LSB of each other, tiles and threads bit-identical, and the frame
// statistics consistent with the render plan.
#include <catch2/catch.hpp>

#include "core/ImageMetrics.h"
#include "core/kernels/Packet.h"
#include "core_test_helpers.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>

using namespace voxlab::core;
using namespace voxlab::core::testing;

namespace {

constexpr int kW = 56, kH = 48;

struct Case {
  const char* name;
  RenderMode mode;
  bool shade;
  bool atVoxels = false; // lit at the voxels (RenderParams::shadeAtVoxels)
};
const Case kCases[] = {{"composite", RenderMode::Composite, false}, {"shaded composite", RenderMode::Composite, true},
                       {"mip", RenderMode::Mip, false},             {"minip", RenderMode::MinIp, false},
                       {"shaded iso", RenderMode::Isosurface, true}, {"shaded levoy", RenderMode::Levoy, true},
                       {"levoy", RenderMode::Levoy, false},
                       {"composite lit at voxels", RenderMode::Composite, true, true},
                       {"levoy lit at voxels", RenderMode::Levoy, true, true}};

// The blobs volume (values about 0..1) mapped to [lo, lo + scale * 1] in type T.
template <typename T> Grid<T> blobsAs(double lo, double scale) {
  const Grid<float>& b = blobs();
  Grid<T> g(b.dims[0], b.dims[1], b.dims[2]);
  for (std::size_t i = 0; i < g.data.size(); ++i) g.data[i] = static_cast<T>(lo + scale * b.data[i]);
  return g;
}

RenderParams paramsFor(const Case& c, double lo, double scale) {
  RenderParams p;
  p.front.mode = c.mode;
  p.front.lighting.shade = c.shade;
  p.shadeAtVoxels = c.atVoxels;
  // Compositing sees only values above 0.35 (so there is empty space to skip); the projections
  // colour every extreme.
  const bool projection = c.mode == RenderMode::Mip || c.mode == RenderMode::MinIp;
  p.front.transfer = makeTable(lo - 0.1 * scale, lo + 1.1 * scale, 512, [&](double v) {
    const double u = (v - lo) / scale;
    const double a = projection ? 0.3 + 0.5 * std::clamp(u, 0.0, 1.0) : (u > 0.35 ? std::min(1.0, 0.5 * u) : 0.0);
    return Rgba{static_cast<float>(std::clamp(u, 0.0, 1.0)), 0.6f, static_cast<float>(std::clamp(1.0 - u, 0.0, 1.0)),
                static_cast<float>(a)};
  });
  p.front.iso.value = static_cast<float>(lo + 0.5 * scale);
  p.front.levoy.baseIntensity = static_cast<float>(lo + 0.6 * scale);
  p.front.levoy.radius = static_cast<float>(0.3 * scale);
  p.front.levoy.color = {0.9f, 0.8f, 0.6f, 0.8f};
  p.step = 0.37;
  return p;
}

template <typename T>
std::vector<std::uint8_t> render(const Grid<T>& g, RenderParams p, bool simd, bool* usedPackets = nullptr,
                                 RenderStats* stats = nullptr) {
  RayCaster rc;
  bind(rc, g);
  p.simdKernels = simd;
  rc.prepare(p, rotatedView(g.dims, kW, kH));
  if (usedPackets) *usedPackets = rc.usesPackets();
  std::vector<std::uint8_t> img(static_cast<std::size_t>(kW) * kH * 4, 0);
  rc.renderTile(0, 0, kW, kH, img.data(), kW, stats);
  return img;
}

ImageDifference difference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  return compareImages(a.data(), b.data(), static_cast<std::size_t>(kW) * kH, 4, 4);
}

int maxChannelDifference(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  return difference(a, b).maxAbsError;
}

template <typename T> void checkAgainstScalar(double lo, double scale) {
  const Grid<T> g = blobsAs<T>(lo, scale);
  for (const Case& c : kCases) {
    INFO(c.name);
    const RenderParams p = paramsFor(c, lo, scale);
    bool packets = false, scalarPackets = true;
    const auto simd = render(g, p, true, &packets);
    const auto scalar = render(g, p, false, &scalarPackets);
    REQUIRE(packets);
    REQUIRE_FALSE(scalarPackets);
    REQUIRE(coveredPixels(scalar) > 200); // a real image, not an empty one
    const ImageDifference d = difference(simd, scalar);
    INFO("PSNR " << d.psnr << " dB, max channel difference " << d.maxAbsError);
    CHECK(d.psnr >= 45.0);
  }
}

} // namespace

TEST_CASE("packet kernels match the scalar integrators on every scalar type", "[core][packets]") {
  INFO("SIMD target " << kernels::targetName() << ", " << kernels::lanes() << " lanes");
  SECTION("int16") { checkAgainstScalar<std::int16_t>(-1000.0, 3000.0); }
  SECTION("uint16") { checkAgainstScalar<std::uint16_t>(100.0, 50000.0); }
  SECTION("uint8") { checkAgainstScalar<std::uint8_t>(10.0, 200.0); }
  SECTION("float") { checkAgainstScalar<float>(0.0, 1.0); }
}

TEST_CASE("every SIMD target the CPU supports renders within one LSB of the others", "[core][packets]") {
  const Grid<std::int16_t> g = blobsAs<std::int16_t>(-1000.0, 3000.0);
  const std::int64_t targets = kernels::compiledTargets();
  int tried = 0;
  for (const Case& c : kCases) {
    const RenderParams p = paramsFor(c, -1000.0, 3000.0);
    kernels::forceTarget(0);
    const auto best = render(g, p, true);
    for (std::int64_t rest = targets; rest != 0; rest &= rest - 1) {
      const std::int64_t target = rest & -rest;
      kernels::forceTarget(target);
      INFO(c.name << " on " << kernels::targetName());
      CHECK(maxChannelDifference(render(g, p, true), best) <= 1);
      ++tried;
    }
  }
  kernels::forceTarget(0);
  CHECK(tried >= 2 * static_cast<int>(std::size(kCases))); // at least the fallback and one SIMD target
}

TEST_CASE("packet images do not depend on tiles or threads", "[core][packets]") {
  const Grid<std::int16_t> g = blobsAs<std::int16_t>(-1000.0, 3000.0);
  for (const Case& c : kCases) {
    INFO(c.name);
    RayCaster rc;
    bind(rc, g);
    rc.prepare(paramsFor(c, -1000.0, 3000.0), rotatedView(g.dims, kW, kH));
    REQUIRE(rc.usesPackets());
    std::vector<std::uint8_t> whole(static_cast<std::size_t>(kW) * kH * 4), tiled(whole.size());
    rc.renderTile(0, 0, kW, kH, whole.data(), kW);
    // Odd tile edges, so packets straddle them, in two threads.
    std::thread a([&] { rc.renderTile(0, 0, 23, kH, tiled.data(), kW); });
    std::thread b([&] { rc.renderTile(23, 0, kW, 17, tiled.data(), kW); rc.renderTile(23, 17, kW, kH, tiled.data(), kW); });
    a.join();
    b.join();
    CHECK(whole == tiled);
  }
}

TEST_CASE("frame statistics follow the render plan", "[core][packets]") {
  const Grid<std::int16_t> g = blobsAs<std::int16_t>(-1000.0, 3000.0);
  for (const Case& c : kCases) {
    INFO(c.name);
    RenderParams p = paramsFor(c, -1000.0, 3000.0);
    RenderStats skipping, plain, scalar;
    const auto a = render(g, p, true, nullptr, &skipping);
    render(g, p, false, nullptr, &scalar);
    p.skipEmptySpace = false;
    const auto b = render(g, p, true, nullptr, &plain);
    const RenderPlan plan = makePlan(p);
    CHECK(skipping.rays == scalar.rays); // every ray that hits the volume, counted once
    CHECK(skipping.rays > static_cast<std::uint64_t>(kW * kH / 2));
    CHECK(skipping.samplesStepped == plain.samplesStepped);
    // Every sample is skipped, interpolated or left after the ray ended; the projections'
    // seeding pass interpolates at most every sixteenth sample once more (and here that bound
    // also covers the few lanes a wrong guess makes start again).
    const bool projection = c.mode == RenderMode::Mip || c.mode == RenderMode::MinIp;
    const std::uint64_t reread = projection ? skipping.samplesStepped / 16 + skipping.rays : 0;
    CHECK(skipping.samplesInterpolated + skipping.samplesSkipped <= skipping.samplesStepped + reread);
    CHECK(skipping.samplesContributing <= skipping.samplesInterpolated);
    CHECK(skipping.samplesContributing > 0);
    // Skipping changes what is interpolated, never the image.
    CHECK(skipping.samplesSkipped > 0);
    CHECK(plain.samplesSkipped == 0);
    CHECK(skipping.samplesInterpolated < plain.samplesInterpolated);
    CHECK(maxChannelDifference(a, b) <= 1);
    // Early termination happens exactly where the plan says it may.
    if (!plan.front.earlyTermination) CHECK(plain.raysEndedEarly == 0);
  }
  // An opaque transfer function ends every compositing ray at its first sample, except the
  // few corner rays too short for a full step.
  RenderParams p = paramsFor(kCases[0], -1000.0, 3000.0);
  p.front.transfer = constantTable(Rgba{1, 1, 1, 1}, -1000.0, 2000.0);
  RenderStats s;
  render(g, p, true, nullptr, &s);
  CHECK(s.raysEndedEarly > 0);
  CHECK(s.raysEndedEarly >= s.rays * 98 / 100);
  CHECK(s.samplesInterpolated == s.raysEndedEarly);
}

TEST_CASE("the plan's early-termination flag drives both paths", "[core][packets][plan]") {
  // With a low threshold, compositing rays stop as soon as they pass it (well below the 0.99
  // default), on the packet path and the scalar one alike; the projections never stop.
  // Without empty-space skipping the compositing kernels take two samples an iteration; a lane
  // that ends at the first must not take the second.
  const Grid<std::int16_t> g = blobsAs<std::int16_t>(-1000.0, 3000.0);
  for (const Case& c : kCases)
    for (const bool skip : {true, false}) {
      INFO(c.name << (skip ? "" : ", no empty-space skipping"));
      RenderParams p = paramsFor(c, -1000.0, 3000.0);
      p.skipEmptySpace = skip;
      p.earlyTerminationAlpha = 0.3f;
      const RenderPlan plan = makePlan(p);
      RenderStats s;
      const auto simd = render(g, p, true, nullptr, &s);
      const auto scalar = render(g, p, false);
      CHECK(difference(simd, scalar).psnr >= 45.0);
      if (plan.front.earlyTermination) {
        CHECK(s.raysEndedEarly > 0);
        int maxAlpha = 0;
        for (std::size_t i = 3; i < simd.size(); i += 4) maxAlpha = std::max(maxAlpha, int(simd[i]));
        CHECK(maxAlpha < 200); // 0.3 plus at most one sample's opacity (< 0.5 here), far from 0.99
      } else {
        CHECK(s.raysEndedEarly == 0);
      }
    }
}

TEST_CASE("the projections' guess from neighbouring pixels never changes the extreme", "[core][packets]") {
  // A slab of high values beside low ones, with a ripple: the MIP image has a sharp edge, so
  // packets just past it get a guess from their bright neighbours that no sample of theirs beats
  // (the kernel starts those lanes again without it), and MinIP the same the other way. Skipping
  // (and so the guess) on or off, in one tile or odd ones, the extremes are the same samples.
  const Grid<std::int16_t> g = makeGrid<std::int16_t>(40, 36, 32, [](int x, int y, int z) {
    const double ripple = 40.0 * std::sin(0.7 * x + 0.3 * y) * std::cos(0.5 * z);
    return static_cast<std::int16_t>((x < 17 ? 1500.0 : 200.0) + ripple);
  });
  for (const RenderMode mode : {RenderMode::Mip, RenderMode::MinIp}) {
    INFO((mode == RenderMode::Mip ? "mip" : "minip"));
    RenderParams p = paramsFor(Case{"projection", mode, false}, 100.0, 1500.0);
    RenderStats guessed, plain;
    const auto a = render(g, p, true, nullptr, &guessed);
    p.skipEmptySpace = false;
    const auto b = render(g, p, true, nullptr, &plain);
    REQUIRE(coveredPixels(a) > 1000);
    CHECK(guessed.samplesSkipped > 0);
    CHECK(plain.samplesSkipped == 0);
    CHECK(guessed.samplesInterpolated < plain.samplesInterpolated);
    CHECK(maxChannelDifference(a, b) == 0);
    // Every sample position is skipped or interpolated in the last pass of its lane; the first
    // passes and the lanes started again interpolate some once more.
    CHECK(guessed.samplesSkipped + guessed.samplesInterpolated >= guessed.samplesStepped - guessed.rays);
    p.skipEmptySpace = true;
    RayCaster rc;
    bind(rc, g);
    rc.prepare(p, rotatedView(g.dims, kW, kH));
    std::vector<std::uint8_t> tiled(a.size());
    rc.renderTile(0, 0, 13, kH, tiled.data(), kW);
    rc.renderTile(13, 0, kW, 29, tiled.data(), kW);
    rc.renderTile(13, 29, kW, kH, tiled.data(), kW);
    CHECK(tiled == a);
  }
}

TEST_CASE("a float volume's 16-bit copy serves only frames that cannot tell it from the floats", "[core][packets]") {
  // One voxel at 1e6 makes a 16-bit step of about 15, far wider than the transfer function's
  // entries over [-0.1, 1.1]: the kernels must keep reading the floats, or every value of the
  // blobs would round to 0 and the image would vanish.
  Grid<float> g = blobsAs<float>(0.0, 1.0);
  g.data[0] = 1e6f;
  for (const Case& c : kCases) {
    if (c.mode == RenderMode::Levoy) continue; // the outlier's gradient leaves Levoy nothing to show
    INFO(c.name);
    const RenderParams p = paramsFor(c, 0.0, 1.0);
    bool packets = false;
    const auto simd = render(g, p, true, &packets);
    const auto scalar = render(g, p, false);
    REQUIRE(packets);
    REQUIRE(coveredPixels(scalar) > 200);
    CHECK(difference(simd, scalar).psnr >= 45.0);
  }
}
