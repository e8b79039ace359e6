// The first crossing of the iso value, one ray per lane: the packet form of findIsoCrossing's
// search (integrators/Iso.h) over the samples t0 + k dt. A lane stops at the first sample that
// lies on the value or on the other side of it from the previous sample; the scalar code then
// refines the hit between the two and shades it. A brick whose range excludes the value lies
// on one side of it, so when no active lane's brick holds the value the packet jumps to the
// nearest brick face: the last sample before the jump still brackets a crossing after it.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/IsoKernel.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "core/kernels/Sampling-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {

template <typename T> void iso(const KernelFrame& f, RayPacket& p) {
  const DF df;
  const DI di;
  Rays rays;
  rays.load(df, di, p);
  BrickExit exit;
  exit.init(df, rays);
  const BlockTables& bt = f.blocks;
  const VF value = hn::Set(df, f.isoValue), zero = hn::Zero(df);
  VF previous = zero;
  MF havePrevious = hn::RebindMask(df, hn::Lt(hn::Zero(di), hn::Zero(di))); // none
  VI hit = hn::Set(di, -1), before = hn::Set(di, -1), previousK = hn::Set(di, -1);
  MF searching = hn::RebindMask(df, hn::Gt(rays.steps, hn::Zero(di)));
  std::int32_t kEnd = 0;
  maxSteps(di, rays, kEnd);
  RenderStats& st = p.stats;
  for (std::int32_t k = 0; k < kEnd;) {
    const VI kv = hn::Set(di, k);
    const MF active = hn::And(searching, hn::RebindMask(df, hn::Lt(kv, rays.steps)));
    if (hn::AllFalse(df, active)) break;
    rays.at(hn::Set(df, static_cast<float>(k)));
    const Cells c = locate(df, di, f.volume, rays);
    const VF fv = hn::Sub(sampleValue<T>(df, di, f.volume, cellOffset(di, f.volume, c), c, active), value);
    st.samplesInterpolated += count(df, active);
    const MF crossed = hn::And(havePrevious, hn::Or(hn::And(hn::Lt(previous, zero), hn::Gt(fv, zero)),
                                                    hn::And(hn::Gt(previous, zero), hn::Lt(fv, zero))));
    const MF found = hn::And(active, hn::Or(crossed, hn::Eq(fv, zero)));
    if (!hn::AllFalse(df, found)) {
      st.samplesContributing += count(df, found);
      const auto foundI = hn::RebindMask(di, found);
      hit = hn::IfThenElse(foundI, kv, hit);
      // An exact zero is the hit itself: no bracket to refine.
      before = hn::IfThenElse(foundI, hn::IfThenElse(hn::RebindMask(di, hn::Eq(fv, zero)), kv, previousK), before);
      searching = hn::AndNot(found, searching);
    }
    previous = hn::IfThenElse(active, fv, previous);
    havePrevious = hn::Or(hn::AndNot(active, havePrevious), hn::And(active, hn::Eq(fv, fv))); // no crossing through NaN
    previousK = hn::IfThenElse(hn::RebindMask(di, active), kv, previousK);
    if (bt.coarseVisible) {
      const MF still = hn::AndNot(found, active);
      const MF holds = hn::And(still, gatherFlag(df, di, bt.coarseVisible, blockIndex<kCoarseShift>(di, c, bt.coarseX, bt.coarseY)));
      if (!hn::AllFalse(df, still) && hn::AllFalse(df, holds)) {
        const bool macroEmpty = hn::AllFalse(
            df, hn::And(still, gatherFlag(df, di, bt.macroVisible, blockIndex<kMacroShift>(di, c, bt.macroX, bt.macroY))));
        k += macroEmpty ? jumpSteps<kMacroShift>(df, di, exit, rays, c, still, k, st.samplesSkipped)
                        : jumpSteps<kCoarseShift>(df, di, exit, rays, c, still, k, st.samplesSkipped);
        continue;
      }
    }
    ++k;
  }
  hn::Store(hit, di, p.hit);
  hn::Store(before, di, p.before);
}

void IsoPacket(const KernelFrame& f, RayPacket& p) {
  switch (f.volume.kind) {
  case ScalarKind::UInt8: return iso<std::uint8_t>(f, p);
  case ScalarKind::Int16: return iso<std::int16_t>(f, p);
  case ScalarKind::UInt16: return iso<std::uint16_t>(f, p);
  case ScalarKind::Float32: return iso<float>(f, p);
  }
}

} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxlab::core::kernels {
HWY_EXPORT(IsoPacket);
void isoPacket(const KernelFrame& frame, RayPacket& packet) { HWY_DYNAMIC_DISPATCH(IsoPacket)(frame, packet); }
} // namespace voxlab::core::kernels
#endif
