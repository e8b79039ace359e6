// Per-target: the front-to-back march that the 1D transfer function (CompositeKernel) and
// Levoy's weighting (LevoyKernel) share, as the scalar integrators share compositeMarch. Each
// lane takes the scalar march's samples at its positions, skips what its 4^3 block cannot show,
// jumps with the packet through empty space, composites under what it has accumulated and stops
// at the early-termination opacity. classify(v, offset, cells, micro, look, contributes, alpha,
// r, g, b), with micro the lanes' words of the 2^3 level (0 without it), gives the lanes' opacity and colour for one step and returns false when none contributes.
#if defined(VOXLAB_CORE_KERNELS_COMPOSITE_MARCH_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VOXLAB_CORE_KERNELS_COMPOSITE_MARCH_INL_H_
#undef VOXLAB_CORE_KERNELS_COMPOSITE_MARCH_INL_H_
#else
#define VOXLAB_CORE_KERNELS_COMPOSITE_MARCH_INL_H_
#endif

#include "core/kernels/Sampling-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {

template <typename T, class Classify> HWY_INLINE void compositeMarch(const KernelFrame& f, RayPacket& p, Classify&& classify) {
  const DF df;
  const DI di;
  Rays rays;
  rays.load(df, di, p);
  BrickExit exit;
  exit.init(df, rays);
  const BlockTables& bt = f.blocks;
  VF R = hn::Load(df, p.r), G = hn::Load(df, p.g), B = hn::Load(df, p.b), A = hn::Load(df, p.a);
  const VF threshold = hn::Set(df, f.earlyTerminationAlpha), one = hn::Set(df, 1.0f);
  std::int32_t kEnd = 0;
  maxSteps(di, rays, kEnd);
  RenderStats& st = p.stats;
  MF alive = hn::Lt(A, threshold);
  // acc.under(colour * alpha, alpha) on the lanes that contribute, and early termination.
  auto under = [&](MF contributes, VF alpha, VF r, VF g, VF b) HWY_ATTR __attribute__((always_inline)) {
    st.samplesContributing += count(df, contributes);
    alpha = hn::IfThenElseZero(contributes, alpha);
    const VF w = hn::Sub(one, A);
    R = hn::Add(R, hn::Mul(w, hn::Mul(r, alpha)));
    G = hn::Add(G, hn::Mul(w, hn::Mul(g, alpha)));
    B = hn::Add(B, hn::Mul(w, hn::Mul(b, alpha)));
    A = hn::Add(A, hn::Mul(w, alpha));
    const MF opaque = hn::And(contributes, hn::Ge(A, threshold));
    st.raysEndedEarly += count(df, opaque);
    alive = hn::AndNot(opaque, alive);
  };
  // Two samples in one go: both located, interpolated and classified before either is
  // composited, so the second's gathers overlap the first's work instead of waiting behind it
  // (on the sampler's own loop, the ceiling's kernel, this measured 4.03 -> 3.48 ns a sample on
  // AMD Zen 3). `look1` are the lanes the second would interpolate with every lane of the first
  // still alive (`active1` those still marching); the second composites only where the first
  // left its lane alive, so each lane takes exactly the samples of the one-at-a-time march.
  auto pair = [&](const Cells& c0, MF look0, VI micro0, const Cells& c1, MF active1, MF look1, VI micro1)
                  HWY_ATTR __attribute__((always_inline)) {
    const VI offset0 = cellOffset(di, f.volume, c0), offset1 = cellOffset(di, f.volume, c1);
    const VF v0 = sampleValue<T>(df, di, f.volume, offset0, c0, look0);
    const VF v1 = sampleValue<T>(df, di, f.volume, offset1, c1, look1);
    MF contributes0 = look0, contributes1 = look1;
    VF alpha0, r0, g0, b0, alpha1, r1, g1, b1;
    const bool some0 = classify(v0, offset0, c0, micro0, look0, contributes0, alpha0, r0, g0, b0);
    const bool some1 = !hn::AllFalse(df, look1) && classify(v1, offset1, c1, micro1, look1, contributes1, alpha1, r1, g1, b1);
    st.samplesInterpolated += count(df, look0);
    if (some0) under(contributes0, alpha0, r0, g0, b0);
    st.samplesInterpolated += count(df, hn::And(look1, alive));
    st.samplesSkipped += count(df, hn::And(hn::AndNot(look1, active1), alive));
    if (some1) under(hn::And(contributes1, alive), alpha1, r1, g1, b1);
  };
  auto cellsAt = [&](std::int32_t k) HWY_ATTR __attribute__((always_inline)) {
    VF x, y, z;
    rays.positionsAt(hn::Set(df, static_cast<float>(k)), x, y, z);
    return locateAt(df, di, f.volume, x, y, z);
  };
  auto marching = [&](std::int32_t k) HWY_ATTR __attribute__((always_inline)) {
    return hn::And(alive, hn::RebindMask(df, hn::Lt(hn::Set(di, k), rays.steps)));
  };
  if (!bt.microVisible && !bt.fineVisible) { // nothing to skip (a dense volume): always in pairs
    for (std::int32_t k = 0; k < kEnd; k += 2) {
      const MF look0 = marching(k);
      if (hn::AllFalse(df, look0)) break;
      const MF look1 = marching(k + 1);
      pair(cellsAt(k), look0, hn::Zero(di), cellsAt(k + 1), look1, look1, hn::Zero(di));
    }
    kEnd = 0; // done
  }
  // Each lane's octant table (BlockTables::octantCubes): its direction's signs.
  VI octant = hn::Zero(di);
  if (bt.octantCubes) {
    const VF zero = hn::Zero(df);
    auto falls = [&](VF d, std::int32_t bit) HWY_ATTR { return hn::IfThenElseZero(hn::RebindMask(di, hn::Lt(d, zero)), hn::Set(di, bit)); };
    octant = hn::Mul(hn::Or(hn::Or(falls(rays.dx, 1), falls(rays.dy, 2)), falls(rays.dz, 4)), hn::Set(di, bt.octantBlocks));
  }
  for (std::int32_t k = 0; k < kEnd;) {
    const MF active = hn::And(alive, hn::RebindMask(df, hn::Lt(hn::Set(di, k), rays.steps)));
    if (hn::AllFalse(df, active)) break;
    rays.at(hn::Set(df, static_cast<float>(k)));
    const Cells c = locate(df, di, f.volume, rays);
    MF look = active;
    VI micro = hn::Zero(di);
    if (bt.microVisible) {
      // The lanes' 2^3 blocks' words: bit 0 says whether the block can be seen, bits 8-15
      // which of its cells; bits 2-7, for a block that cannot, how many blocks around it cannot
      // either (RayCaster::buildMicroLevel). Where no lane can see its block, the packet jumps
      // to the nearest face of those empty cubes, or of the empty cube ahead of each lane's 4^3
      // block in its direction where that reaches farther (both hold nothing to see).
      const VI w = gatherLanes<2>(di, bt.microVisible, blockIndex<kMicroShift>(di, c, bt.microX, bt.microY), active);
      micro = w;
      look = hn::And(active, hn::RebindMask(df, hn::Ne(hn::And(w, hn::Set(di, 1)), hn::Zero(di))));
      if (hn::AllFalse(df, look)) {
        const VI reach = hn::And(hn::ShiftRight<2>(w), hn::Set(di, 63));
        VF toExit = exit.template boxSteps<kMicroShift>(df, di, rays, c, reach);
        if (bt.octantCubes) {
          const VI at = hn::Add(octant, blockIndex<kFineShift>(di, c, bt.fineX, bt.fineY));
          const VI side = hn::And(hn::GatherOffset(di, reinterpret_cast<const std::int32_t*>(bt.octantCubes), at), hn::Set(di, 0xFF));
          // A cube of `side` 4^3 blocks from the lane's own: boxSteps' faces at reach = side - 1
          // (side 0, a block with something to see: behind the lane, so no farther).
          toExit = hn::Max(toExit, exit.template boxSteps<kFineShift>(df, di, rays, c, hn::Sub(side, hn::Set(di, 1))));
        }
        k += jumpSteps(df, di, toExit, rays, active, k, st.samplesSkipped);
        st.samplesSkipped += count(df, active);
        continue;
      }
      look = hn::And(look, cellFlag(df, di, w, c));
      st.samplesSkipped += count(df, hn::AndNot(look, active));
      if (hn::AllFalse(df, look)) {
        ++k;
        continue;
      }
    } else if (bt.fineVisible) {
      look = hn::And(active, gatherFlag(df, di, bt.fineVisible, blockIndex<kFineShift>(di, c, bt.fineX, bt.fineY)));
      if (hn::AllFalse(df, look)) {
        k += jumpInvisible(df, di, bt, exit, rays, c, active, k, st.samplesSkipped,
                           [&](VI i) HWY_ATTR { return gatherFlag(df, di, bt.coarseVisible, i); },
                           [&](VI i) HWY_ATTR { return gatherFlag(df, di, bt.macroVisible, i); });
        st.samplesSkipped += count(df, active);
        continue;
      }
      st.samplesSkipped += count(df, hn::AndNot(look, active));
    }
    if (bt.microVisible && k + 1 < kEnd) { // in pairs where the next sample is seen as well
      const MF active1 = marching(k + 1);
      const Cells c1 = cellsAt(k + 1);
      const VI w1 = gatherLanes<2>(di, bt.microVisible, blockIndex<kMicroShift>(di, c1, bt.microX, bt.microY), active1);
      const MF look1 = hn::And(hn::And(active1, hn::RebindMask(df, hn::Ne(hn::And(w1, hn::Set(di, 1)), hn::Zero(di)))),
                               cellFlag(df, di, w1, c1));
      if (!hn::AllFalse(df, look1)) {
        pair(c, look, micro, c1, active1, look1, w1);
        k += 2;
        continue;
      }
    }
    const VI offset = cellOffset(di, f.volume, c);
    const VF v = sampleValue<T>(df, di, f.volume, offset, c, look);
    st.samplesInterpolated += count(df, look);
    MF contributes = look;
    VF alpha, r, g, b;
    if (classify(v, offset, c, micro, look, contributes, alpha, r, g, b)) under(contributes, alpha, r, g, b);
    ++k;
  }
  hn::Store(R, df, p.r);
  hn::Store(G, df, p.g);
  hn::Store(B, df, p.b);
  hn::Store(A, df, p.a);
}

} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif // include guard
