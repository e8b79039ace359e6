// Maximum (and minimum) intensity projection, one ray per lane: the packet form of
// projectionSegment (Integrators.h) for trilinear samples of the bricked copy. A trilinear
// value never leaves its block's range, so a lane whose block cannot beat its running extreme
// is not interpolated, and when no active lane's brick can, the packet jumps to the nearest
// brick face. Never terminates early.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/ProjectionKernel.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "core/kernels/Sampling-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {

template <typename T, bool Max> void project(const KernelFrame& f, RayPacket& p) {
  const DF df;
  const DI di;
  Rays rays;
  rays.load(df, di, p);
  BrickExit exit;
  exit.init(df, rays);
  const BlockTables& bt = f.blocks;
  VF best = hn::Load(df, p.extreme);
  MF found = hn::RebindMask(df, hn::Ne(hn::Load(di, p.found), hn::Zero(di)));
  auto beats = [](VF a, VF b) HWY_ATTR { return Max ? hn::Gt(a, b) : hn::Lt(a, b); }; // NaN never wins
  std::int32_t kEnd = 0;
  maxSteps(di, rays, kEnd);
  RenderStats& st = p.stats;
  for (std::int32_t k = 0; k < kEnd;) {
    const MF active = hn::RebindMask(df, hn::Lt(hn::Set(di, k), rays.steps));
    rays.at(hn::Set(df, static_cast<float>(k)));
    const Cells c = locate(df, di, f.volume, rays);
    MF look = active;
    if (bt.coarseBound) {
      const VF coarse = hn::GatherIndex(df, bt.coarseBound, blockIndex<kCoarseShift>(di, c, bt.coarseX, bt.coarseY));
      const MF canWin = hn::And(active, beats(coarse, best));
      if (hn::AllFalse(df, canWin)) {
        k += jumpSteps(df, di, exit, rays, c, active, k, st.samplesSkipped);
        st.samplesSkipped += count(df, active);
        continue;
      }
      const VF fine = hn::GatherIndex(df, bt.fineBound, blockIndex<kFineShift>(di, c, bt.fineX, bt.fineY));
      look = hn::And(canWin, beats(fine, best));
      st.samplesSkipped += count(df, hn::AndNot(look, active));
      if (hn::AllFalse(df, look)) {
        ++k;
        continue;
      }
    }
    const VF v = trilinear<T>(df, di, f.volume.data, cellOffset(di, f.volume, c), c);
    st.samplesInterpolated += count(df, look);
    const MF wins = hn::And(look, beats(v, best));
    st.samplesContributing += count(df, wins);
    best = hn::IfThenElse(wins, v, best);
    found = hn::Or(found, wins);
    ++k;
  }
  hn::Store(best, df, p.extreme);
  hn::Store(hn::IfThenElseZero(hn::RebindMask(di, found), hn::Set(di, 1)), di, p.found);
}

void ProjectionPacket(const KernelFrame& f, RayPacket& p, bool maximum) {
  switch (f.volume.kind) {
  case ScalarKind::UInt8: return maximum ? project<std::uint8_t, true>(f, p) : project<std::uint8_t, false>(f, p);
  case ScalarKind::Int16: return maximum ? project<std::int16_t, true>(f, p) : project<std::int16_t, false>(f, p);
  case ScalarKind::UInt16: return maximum ? project<std::uint16_t, true>(f, p) : project<std::uint16_t, false>(f, p);
  case ScalarKind::Float32: return maximum ? project<float, true>(f, p) : project<float, false>(f, p);
  }
}

} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxlab::core::kernels {
HWY_EXPORT(ProjectionPacket);
void projectionPacket(const KernelFrame& frame, RayPacket& packet, bool maximum) {
  HWY_DYNAMIC_DISPATCH(ProjectionPacket)(frame, packet, maximum);
}
} // namespace voxlab::core::kernels
#endif
