// The packet path's vector ray set-up (kernels::setupPacket) against the scalar set-up it
// replaced: for every pixel of several views (oblique, axis-aligned with rays parallel to faces,
// perspective), with and without depth limits, on every SIMD target this machine supports, the
// lanes' rays carry exactly PixelRays::at's bits, and the packet's first sample, step and sample
// count are the sample grid's (SampleGrid.h) for that ray.
#include <catch2/catch.hpp>

#include "core/Ray.h"
#include "core/SampleGrid.h"
#include "core/kernels/Packet.h"
#include "core_test_helpers.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace voxlab::core;
using namespace voxlab::core::testing;

namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A crop box inside the volume and two oblique clipping planes (a slab), index space.
FrameGeometry clipped(FrameGeometry g) {
  g.clip.lo[0] = 3.25, g.clip.hi[0] = 24.0;
  g.clip.lo[2] = -5.0, g.clip.hi[2] = 17.5; // below 0: the volume's own face applies
  g.clip.planeCount = 2;
  const double n[3] = {0.3, -0.8, 0.52};
  for (int c = 0; c < 3; ++c) g.clip.planes[0][c] = n[c], g.clip.planes[1][c] = -n[c];
  g.clip.planes[0][3] = 2.0;  // keeps n.x >= -2
  g.clip.planes[1][3] = 6.5;  // keeps n.x <= 6.5
  return g;
}

void checkView(const FrameGeometry& g, const int dims[3], bool limits, bool midpoint, double step) {
  const PixelRays rays(g, dims);
  kernels::PixelPlanes planes;
  REQUIRE(rays.planes(planes.base, planes.dx, planes.dy));
  REQUIRE(kernels::setClipRegion(planes, g.clip, dims));
  const int lanes = kernels::lanes();
  int hits = 0, misses = 0;
  for (int y = 0; y < g.viewportHeight; ++y) {
    for (int x0 = 0; x0 < g.viewportWidth; x0 += lanes) {
      kernels::PacketPixels in;
      in.step = step;
      in.midpoint = midpoint;
      in.count = lanes;
      for (int l = 0; l < lanes; ++l) {
        in.px[l] = x0 + l, in.py[l] = y;
        // Depth limits: none, a short one, and a negative one (no ray) on some lanes.
        const int x = x0 + l;
        in.limit[l] = !limits ? INFINITY : (x % 3 == 0 ? 20.0 + x % 7 : (x % 5 == 1 ? -1.0 : INFINITY));
        in.offset[l] = static_cast<float>(0.125 + 0.05 * (x % 16)); // a float, as the ray caster's are
      }
      kernels::RayLanes out;
      kernels::RayPacket packet{};
      kernels::setupPacket(planes, in, out, packet);
      for (int l = 0; l < lanes; ++l) {
        const Ray r = rays.at(x0 + l, y, in.limit[l]);
        INFO("pixel " << x0 + l << "," << y << " lane " << l);
        if (in.limit[l] < 0) {
          CHECK_FALSE(out.tNear[l] <= out.tFar[l]);
          CHECK(packet.steps[l] == 0);
          continue;
        }
        REQUIRE(same(out.tNear[l], r.tNear));
        REQUIRE(same(out.tFar[l], r.tFar));
        if (!r.hit()) {
          ++misses;
          CHECK(packet.steps[l] == 0);
          continue;
        }
        ++hits;
        const double got[12] = {out.ox[l], out.oy[l], out.oz[l], out.dx[l], out.dy[l], out.dz[l],
                                out.wox[l], out.woy[l], out.woz[l], out.wdx[l], out.wdy[l], out.wdz[l]};
        const double want[12] = {r.origin.x, r.origin.y, r.origin.z, r.direction.x, r.direction.y, r.direction.z,
                                 r.worldOrigin.x, r.worldOrigin.y, r.worldOrigin.z, r.worldDirection.x,
                                 r.worldDirection.y, r.worldDirection.z};
        for (int i = 0; i < 12; ++i) REQUIRE(same(got[i], want[i]));
        Vec3 o;
        long long n;
        if (midpoint) {
          const detail::MidpointGrid grid(r.tNear, r.tFar, step, static_cast<float>(in.offset[l]));
          o = r.at(grid.at(0));
          n = grid.n;
        } else {
          o = r.at(r.tNear);
          n = detail::EndpointGrid(r.tNear, r.tFar, step).n + 1;
        }
        const Vec3 d = r.direction * step;
        CHECK(packet.steps[l] == n);
        if (n == 0) continue; // a ray shorter than a step: no sample of the kernel's, no position
        CHECK(packet.ox[l] == static_cast<float>(o.x));
        CHECK(packet.oy[l] == static_cast<float>(o.y));
        CHECK(packet.oz[l] == static_cast<float>(o.z));
        CHECK(packet.dx[l] == static_cast<float>(d.x));
        CHECK(packet.dy[l] == static_cast<float>(d.y));
        CHECK(packet.dz[l] == static_cast<float>(d.z));
      }
    }
  }
  // Each view has rays that hit the box and rays that miss it.
  CHECK(hits > 100);
  CHECK(misses > 10);
}

} // namespace

TEST_CASE("the vector ray set-up gives PixelRays::at's rays and the sample grid's lanes on every target",
          "[kernels][rays]") {
  const int dims[3] = {30, 26, 22};
  const double spacing[3] = {1.0, 1.5, 0.7};
  const std::int64_t targets = kernels::compiledTargets();
  for (std::int64_t rest = targets; rest != 0; rest &= rest - 1) { // each target bit, lowest first
    const std::int64_t bit = rest & -rest;
    kernels::forceTarget(bit);
    INFO("target " << kernels::targetName());
    SECTION(std::string("oblique, midpoint grid, depth limits: ") + kernels::targetName()) {
      checkView(rotatedView(dims, 61, 47), dims, true, true, 0.37);
    }
    SECTION(std::string("axis-aligned (rays parallel to four faces), endpoint grid: ") + kernels::targetName()) {
      checkView(orthoDownZ(dims, spacing, 53, 41, 6.0), dims, false, false, 0.5);
    }
    SECTION(std::string("perspective, midpoint grid: ") + kernels::targetName()) {
      checkView(perspectiveView(64, 48, {14.5, 12.5, 80.0}, 40.0), dims, true, true, 0.29);
    }
    SECTION(std::string("cropped and clipped by a slab: ") + kernels::targetName()) {
      checkView(clipped(rotatedView(dims, 61, 47)), dims, true, true, 0.37);
      checkView(clipped(orthoDownZ(dims, spacing, 53, 41, 6.0)), dims, false, false, 0.5);
    }
  }
  kernels::forceTarget(0);
}
