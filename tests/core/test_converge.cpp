// Converging frames (core/Converge.h): the offsets' sequence, the running average, and the
// averaged image approaching the reference render as frames accumulate.
#include "core/Converge.h"
#include "core/RayCaster.h"
#include "core/ReferenceRender.h"

#include "core_test_helpers.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace voxlab::core;
using namespace voxlab::core::testing;
using Catch::Matchers::WithinAbs;

TEST_CASE("converging offsets follow the Halton sequence, frame 0 at the centre", "[core][converge]") {
  CHECK(halton(1, 2) == 0.5);
  CHECK(halton(2, 2) == 0.25);
  CHECK(halton(3, 2) == 0.75);
  CHECK(halton(6, 2) == 0.375);
  CHECK_THAT(halton(1, 3), WithinAbs(1.0 / 3.0, 1e-15));
  CHECK_THAT(halton(5, 3), WithinAbs(2.0 / 3.0 + 1.0 / 9.0, 1e-15));
  CHECK_THAT(halton(7, 5), WithinAbs(2.0 / 5.0 + 1.0 / 25.0, 1e-15));
  const ConvergeOffsets zero = convergeOffsets(0);
  CHECK(zero.pixelX == 0.5);
  CHECK(zero.pixelY == 0.5);
  CHECK(zero.sampleShift == 0.0f);
  // The first 64 frames cover the pixel: every quarter of it holds 16 +- 4 of the positions,
  // and every shift lies in [-0.5, 0.5).
  int quarter[4] = {0, 0, 0, 0};
  for (int n = 1; n <= 64; ++n) {
    const ConvergeOffsets o = convergeOffsets(n);
    REQUIRE(o.pixelX >= 0.0);
    REQUIRE(o.pixelX < 1.0);
    REQUIRE(o.sampleShift >= -0.5f);
    REQUIRE(o.sampleShift < 0.5f);
    ++quarter[(o.pixelX >= 0.5) + 2 * (o.pixelY >= 0.5)];
  }
  for (int q : quarter) CHECK(std::abs(q - 16) <= 4);
}

TEST_CASE("the frame average is the mean, and its last change the RMS step of the mean", "[core][converge]") {
  FrameAverage avg;
  avg.reset(2, 1);
  const std::uint8_t a[8] = {10, 20, 30, 40, 0, 0, 0, 0}; // pixel 1 empty in both frames
  const std::uint8_t b[8] = {20, 30, 40, 50, 0, 0, 0, 0};
  REQUIRE(avg.add(a, 2, 1));
  CHECK(std::isinf(avg.lastChange()));
  REQUIRE(avg.add(b, 2, 1));
  CHECK(avg.frames() == 2);
  CHECK_THAT(avg.lastChange(), WithinAbs(5.0, 1e-12)); // every channel moved by (20 - 10) / 2
  std::uint8_t out[8];
  avg.average(out);
  CHECK(out[0] == 15);
  CHECK(out[3] == 45);
  CHECK(out[4] == 0);
  const std::uint8_t wrong[4] = {1, 2, 3, 4};
  CHECK_FALSE(avg.add(wrong, 1, 1));
  CHECK(avg.frames() == 2);
}

namespace {
double meanAbsError(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(a[i] - b[i]);
  return sum / static_cast<double>(a.size());
}
} // namespace

TEST_CASE("converging frames approach the reference render", "[core][converge]") {
  // The busy scene's composite side (shaded) at a coarse step of 2 voxels, 40x40 pixels over
  // a rotated view, against the reference (4x4 rays per pixel, step / 8). Measured here: mean
  // absolute error 0.62, 0.50 and 0.28 (8-bit units) after 1, 4 and 32 frames. The
  // expectation: the error falls from 1 to 4 to 32 frames, and 32 frames have at most 60 % of
  // the single frame's error.
  const Grid<float> g = blobs();
  RayCaster rc;
  bind(rc, g);
  RenderParams p = busyScene();
  p.plane.enabled = false;
  p.step = 2.0;
  const int W = 40, H = 40;
  const FrameGeometry base = rotatedView(g.dims, W, H);
  rc.prepare(p, base);
  std::vector<std::uint8_t> reference(static_cast<std::size_t>(W) * H * 4, 0);
  ReferenceOptions o;
  o.supersample = 4;
  o.stepScale = 0.125;
  REQUIRE(rc.renderReferenceTile(o, 0, 0, W, H, reference.data(), W));
  FrameAverage avg;
  avg.reset(W, H);
  std::vector<std::uint8_t> shown(reference.size());
  double err[33] = {};
  for (int n = 0; n < 32; ++n) {
    const ConvergeOffsets off = convergeOffsets(n);
    FrameGeometry geo = base;
    geo.pixelX = off.pixelX;
    geo.pixelY = off.pixelY;
    RenderParams q = p;
    q.sampleShift = off.sampleShift;
    rc.prepare(q, geo);
    REQUIRE(avg.add(renderWhole(rc, W, H).data(), W, H));
    avg.average(shown.data());
    err[n + 1] = meanAbsError(shown, reference);
  }
  INFO("mean abs error (8-bit) after 1, 4, 32 frames: " << err[1] << ", " << err[4] << ", " << err[32]
                                                       << "; last change " << avg.lastChange());
  CHECK(err[4] < err[1]);
  CHECK(err[32] < err[4]);
  CHECK(err[32] < 0.6 * err[1]);
  CHECK(avg.lastChange() < 1.0);
}
