// A packet's rays set up in double-precision vectors: PixelRays::at (the near and far points,
// linear in the pixel, then one divide each), the clip to the volume box (clipToRegion) and the
// first sample and sample count of the ray's grid (SampleGrid.h), for every lane at once. The
// operations and their order are the scalar code's and this file is built without FMA
// contraction, so every lane gets the scalar code's bits: the scalar path and the tests' oracle
// see the same rays. Per ray this replaced about a hundred nanoseconds of scalar set-up.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/RaySetup.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include <algorithm>
#include <cstdint>
#include <limits>

#include "core/Ray.h"
#include "core/kernels/Packet.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void SetupPacket(const PixelPlanes& pl, const PacketPixels& in, RayLanes& out, RayPacket& pk) {
  const hn::ScalableTag<double> dd;
  const hn::Rebind<float, decltype(dd)> df;
  const hn::Rebind<std::int32_t, decltype(dd)> di;
  using VD = hn::Vec<decltype(dd)>;
  using MD = hn::Mask<decltype(dd)>;
  const std::size_t N = hn::Lanes(dd);
  const VD zero = hn::Zero(dd), one = hn::Set(dd, 1.0);
  const VD inf = hn::Set(dd, std::numeric_limits<double>::infinity());
  const VD dt = hn::Set(dd, in.step);
  for (std::size_t i = 0; i < static_cast<std::size_t>(in.count); i += N) {
    const VD px = hn::LoadU(dd, in.px + i), py = hn::LoadU(dd, in.py + i);
    VD world[2][3], index[2][3];
    for (int p = 0; p < 2; ++p) { // near, far: h = base + px dx + py dy, then / w
      VD h[7];
      for (int c = 0; c < 7; ++c) {
        h[c] = hn::Add(hn::Add(hn::Set(dd, pl.base[p][c]), hn::Mul(px, hn::Set(dd, pl.dx[p][c]))),
                       hn::Mul(py, hn::Set(dd, pl.dy[p][c])));
      }
      const VD w = hn::Div(one, h[3]);
      for (int a = 0; a < 3; ++a) {
        world[p][a] = hn::Mul(h[a], w);
        index[p][a] = hn::Mul(h[4 + a], w);
      }
    }
    VD dW[3], dir[3], wdir[3];
    for (int a = 0; a < 3; ++a) dW[a] = hn::Sub(world[1][a], world[0][a]);
    const VD len = hn::Sqrt(hn::Add(hn::Add(hn::Mul(dW[0], dW[0]), hn::Mul(dW[1], dW[1])), hn::Mul(dW[2], dW[2])));
    const MD ok = hn::And(hn::Gt(len, zero), hn::Lt(len, inf)); // NaN fails both
    const VD inv = hn::Div(one, len);
    for (int a = 0; a < 3; ++a) {
      wdir[a] = hn::Mul(dW[a], inv);
      dir[a] = hn::Mul(hn::Sub(index[1][a], index[0][a]), inv);
    }
    // clipToRegion over [0, min(len, limit)].
    const VD limit = hn::LoadU(dd, in.limit + i);
    VD t0 = zero, t1 = hn::IfThenElse(hn::Lt(limit, len), limit, len);
    MD dead = hn::Not(ok);
    for (int a = 0; a < 3; ++a) {
      const VD o = index[0][a], d = dir[a], lo = hn::Set(dd, pl.lo[a]), hi = hn::Set(dd, pl.hi[a]);
      dead = hn::Or(dead, hn::Or(hn::IsNaN(o), hn::IsNaN(d)));
      const MD still = hn::Eq(d, zero);
      dead = hn::Or(dead, hn::And(still, hn::Or(hn::Lt(o, lo), hn::Gt(o, hi))));
      const VD ta = hn::Div(hn::Sub(lo, o), d), tb = hn::Div(hn::Sub(hi, o), d);
      const MD swap = hn::Gt(ta, tb);
      const VD first = hn::IfThenElse(swap, tb, ta), up = hn::IfThenElse(swap, ta, tb);
      t0 = hn::IfThenElse(hn::AndNot(still, hn::Lt(t0, first)), first, t0);
      t1 = hn::IfThenElse(hn::AndNot(still, hn::Lt(up, t1)), up, t1);
    }
    for (int p = 0; p < pl.planeCount; ++p) { // clipToRegion's planes: keep x.n + d >= 0
      const double* q = pl.planes[p];
      const VD s0 = hn::Add(hn::Add(hn::Add(hn::Mul(hn::Set(dd, q[0]), index[0][0]), hn::Mul(hn::Set(dd, q[1]), index[0][1])),
                                    hn::Mul(hn::Set(dd, q[2]), index[0][2])), hn::Set(dd, q[3]));
      const VD rate = hn::Add(hn::Add(hn::Mul(hn::Set(dd, q[0]), dir[0]), hn::Mul(hn::Set(dd, q[1]), dir[1])),
                              hn::Mul(hn::Set(dd, q[2]), dir[2]));
      const MD flat = hn::Eq(rate, zero);
      dead = hn::Or(dead, hn::AndNot(hn::Ge(s0, zero), flat));
      const VD tp = hn::Div(hn::Neg(s0), rate);
      t0 = hn::IfThenElse(hn::And(hn::Gt(rate, zero), hn::Lt(t0, tp)), tp, t0);
      t1 = hn::IfThenElse(hn::And(hn::Lt(rate, zero), hn::Lt(tp, t1)), tp, t1);
    }
    const MD empty = hn::Or(dead, hn::Not(hn::Le(t0, t1)));
    // A ray with no length is PixelRays::at's default Ray (0, -1); a clipped-away one (1, 0).
    const VD tNear = hn::IfThenElse(ok, hn::IfThenElse(empty, one, t0), zero);
    const VD tFar = hn::IfThenElse(ok, hn::IfThenElse(empty, zero, t1), hn::Set(dd, -1.0));
    auto keep = [&](VD v) HWY_ATTR { return hn::IfThenElseZero(ok, v); };
    double* const outs[12] = {out.ox, out.oy, out.oz, out.dx, out.dy, out.dz,
                              out.wox, out.woy, out.woz, out.wdx, out.wdy, out.wdz};
    for (int a = 0; a < 3; ++a) {
      hn::StoreU(keep(index[0][a]), dd, outs[a] + i);
      hn::StoreU(keep(dir[a]), dd, outs[3 + a] + i);
      hn::StoreU(keep(world[0][a]), dd, outs[6 + a] + i);
      hn::StoreU(keep(wdir[a]), dd, outs[9 + a] + i);
    }
    hn::StoreU(tNear, dd, out.tNear + i);
    hn::StoreU(tFar, dd, out.tFar + i);
    // The grid (stepsIn, MidpointGrid::at(0) or the near end) and the packet's lane.
    const MD hit = hn::Le(tNear, tFar);
    VD n = hn::Floor(hn::Div(hn::Sub(tFar, tNear), dt));
    n = hn::IfThenElseZero(hn::Gt(n, zero), n);
    VD t = tNear;
    if (in.midpoint) {
      t = hn::Add(tNear, hn::Mul(hn::LoadU(dd, in.offset + i), dt));
    } else {
      n = hn::Add(n, one);
    }
    n = hn::IfThenElseZero(hit, hn::Min(n, hn::Set(dd, static_cast<double>(1 << 30))));
    float* const pos[3] = {pk.ox, pk.oy, pk.oz};
    float* const step[3] = {pk.dx, pk.dy, pk.dz};
    for (int a = 0; a < 3; ++a) {
      const VD o = hn::IfThenElseZero(hit, hn::Add(index[0][a], hn::Mul(dir[a], t)));
      hn::StoreU(hn::DemoteTo(df, o), df, pos[a] + i);
      hn::StoreU(hn::DemoteTo(df, hn::IfThenElseZero(hit, hn::Mul(dir[a], dt))), df, step[a] + i);
    }
    hn::StoreU(hn::DemoteTo(di, n), di, pk.steps + i);
  }
}

} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxlab::core::kernels {
HWY_EXPORT(SetupPacket);
void setupPacket(const PixelPlanes& planes, const PacketPixels& pixels, RayLanes& rays, RayPacket& packet) {
  HWY_DYNAMIC_DISPATCH(SetupPacket)(planes, pixels, rays, packet);
}

bool setClipRegion(PixelPlanes& planes, const ClipRegion& region, const int dims[3]) {
  static_assert(ClipRegion::kMaxPlanes == sizeof planes.planes / sizeof planes.planes[0]);
  bool ok = true;
  for (int a = 0; a < 3; ++a) {
    planes.lo[a] = std::max(0.0, region.lo[a]);
    planes.hi[a] = std::min(static_cast<double>(dims[a] - 1), region.hi[a]);
    ok = ok && planes.lo[a] <= planes.hi[a];
  }
  planes.planeCount = std::min(region.planeCount, ClipRegion::kMaxPlanes);
  for (int p = 0; p < planes.planeCount; ++p)
    for (int c = 0; c < 4; ++c) planes.planes[p][c] = region.planes[p][c];
  return ok;
}
} // namespace voxlab::core::kernels
#endif
