// Front-to-back compositing with a 1D transfer function, one ray per lane: the packet form of
// compositeSegment (Integrators.h) for trilinear samples of the bricked copy. Each lane takes
// the samples the scalar march takes, at the same positions, and composites them the same way;
// a lane stops at the early-termination opacity, the packet when every lane has. Empty space:
// when no active lane's brick can be seen the packet jumps to the nearest brick face; a lane
// whose 4^3 block cannot be seen is not interpolated.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/CompositeKernel.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "core/kernels/Sampling-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {

template <typename T, bool Shade> void composite(const KernelFrame& f, RayPacket& p) {
  const DF df;
  const DI di;
  Rays rays;
  rays.load(df, di, p);
  BrickExit exit;
  exit.init(df, rays);
  const BlockTables& bt = f.blocks;
  const TransferLanes& tf = f.transfer;
  VF R = hn::Load(df, p.r), G = hn::Load(df, p.g), B = hn::Load(df, p.b), A = hn::Load(df, p.a);
  const VF threshold = hn::Set(df, f.earlyTerminationAlpha), one = hn::Set(df, 1.0f);
  std::int32_t kEnd = 0;
  maxSteps(di, rays, kEnd);
  RenderStats& st = p.stats;
  MF alive = hn::Lt(A, threshold);
  for (std::int32_t k = 0; k < kEnd;) {
    const MF active = hn::And(alive, hn::RebindMask(df, hn::Lt(hn::Set(di, k), rays.steps)));
    if (hn::AllFalse(df, active)) break;
    rays.at(hn::Set(df, static_cast<float>(k)));
    const Cells c = locate(df, di, f.volume, rays);
    MF look = active;
    if (bt.fineVisible) {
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
    const VI offset = cellOffset(di, f.volume, c);
    const VF v = trilinear<T>(df, di, f.volume.data, offset, c);
    st.samplesInterpolated += count(df, look);
    const VI e = transferIndex(df, di, tf, v);
    VF alpha = hn::GatherIndex(df, tf.a, e);
    MF contributes = hn::And(look, hn::Gt(alpha, hn::Zero(df)));
    if constexpr (std::is_floating_point_v<T>) contributes = hn::And(contributes, hn::Eq(v, v)); // NaN: transparent
    if (!hn::AllFalse(df, contributes)) {
      st.samplesContributing += count(df, contributes);
      alpha = hn::IfThenElseZero(contributes, alpha);
      VF r = hn::GatherIndex(df, tf.r, e), g = hn::GatherIndex(df, tf.g, e), b = hn::GatherIndex(df, tf.b, e);
      if constexpr (Shade) {
        VF gx, gy, gz, nx, ny, nz;
        gradient(df, di, f.gradients, offset, c, gx, gy, gz);
        toWorld(df, f.shading.normalFromIndex, gx, gy, gz, nx, ny, nz);
        shade(df, di, f.shading, nx, ny, nz, r, g, b);
      }
      const VF w = hn::Sub(one, A); // acc.under(c * alpha, alpha)
      R = hn::Add(R, hn::Mul(w, hn::Mul(r, alpha)));
      G = hn::Add(G, hn::Mul(w, hn::Mul(g, alpha)));
      B = hn::Add(B, hn::Mul(w, hn::Mul(b, alpha)));
      A = hn::Add(A, hn::Mul(w, alpha));
      const MF opaque = hn::And(contributes, hn::Ge(A, threshold));
      st.raysEndedEarly += count(df, opaque);
      alive = hn::AndNot(opaque, alive);
    }
    ++k;
  }
  hn::Store(R, df, p.r);
  hn::Store(G, df, p.g);
  hn::Store(B, df, p.b);
  hn::Store(A, df, p.a);
}

void CompositePacket(const KernelFrame& f, RayPacket& p) {
  switch (f.volume.kind) {
  case ScalarKind::UInt8: return f.shade ? composite<std::uint8_t, true>(f, p) : composite<std::uint8_t, false>(f, p);
  case ScalarKind::Int16: return f.shade ? composite<std::int16_t, true>(f, p) : composite<std::int16_t, false>(f, p);
  case ScalarKind::UInt16: return f.shade ? composite<std::uint16_t, true>(f, p) : composite<std::uint16_t, false>(f, p);
  case ScalarKind::Float32: return f.shade ? composite<float, true>(f, p) : composite<float, false>(f, p);
  }
}

} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxlab::core::kernels {
HWY_EXPORT(CompositePacket);
void compositePacket(const KernelFrame& frame, RayPacket& packet) { HWY_DYNAMIC_DISPATCH(CompositePacket)(frame, packet); }
} // namespace voxlab::core::kernels
#endif
