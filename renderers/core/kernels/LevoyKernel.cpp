// Levoy's gradient-magnitude opacity weighting, one ray per lane: the packet form of
// levoySegment (Integrators.h). The same march as the 1D transfer function (CompositeKernel),
// with each sample's opacity from its value and its world-space gradient magnitude, and the
// triangle's colour.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/LevoyKernel.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "core/kernels/Sampling-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {

// levoyOpacity (Shading.h) on every lane.
HWY_INLINE VF levoyOpacity(DF df, const LevoyLanes& l, VF v, VF gradient) {
  const VF d = hn::Abs(hn::Sub(v, hn::Set(df, l.base)));
  const VF apex = hn::Set(df, l.apexAlpha), zero = hn::Zero(df);
  const bool scaled = l.maxGradient > 0.0f && l.radius > 0.0f;
  const VF half = scaled ? hn::Div(hn::Mul(hn::Set(df, l.radius), gradient), hn::Set(df, l.maxGradient)) : zero;
  const MF wide = hn::And(hn::Gt(gradient, zero), hn::Gt(half, zero));
  const VF atApex = hn::IfThenElseZero(hn::Eq(d, zero), apex);
  const VF inside = hn::IfThenZeroElse(hn::Gt(d, half), hn::Mul(apex, hn::Sub(hn::Set(df, 1.0f), hn::Div(d, half))));
  return scaled ? hn::IfThenElse(wide, inside, atApex) : atApex;
}

template <typename T, bool Shade> void levoy(const KernelFrame& f, RayPacket& p) {
  const DF df;
  const DI di;
  Rays rays;
  rays.load(df, di, p);
  BrickExit exit;
  exit.init(df, rays);
  const BlockTables& bt = f.blocks;
  const LevoyLanes& l = f.levoy;
  VF R = hn::Load(df, p.r), G = hn::Load(df, p.g), B = hn::Load(df, p.b), A = hn::Load(df, p.a);
  const VF threshold = hn::Set(df, f.earlyTerminationAlpha), one = hn::Set(df, 1.0f);
  const VF lutScale = hn::Set(df, static_cast<float>(l.lutSize - 1));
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
    VF gx, gy, gz, nx, ny, nz;
    gradient(df, di, f.gradients, offset, c, gx, gy, gz);
    toWorld(df, f.shading.normalFromIndex, gx, gy, gz, nx, ny, nz);
    const VF unit = levoyOpacity(df, l, v, hn::Sqrt(squaredLength(nx, ny, nz)));
    MF contributes = hn::And(look, hn::Gt(unit, hn::Zero(df)));
    if constexpr (std::is_floating_point_v<T>) contributes = hn::And(contributes, hn::Eq(v, v));
    if (!hn::AllFalse(df, contributes)) {
      st.samplesContributing += count(df, contributes);
      const VI e = hn::ConvertTo(di, hn::Add(hn::Mul(hn::Min(unit, one), lutScale), hn::Set(df, 0.5f)));
      const VF alpha = hn::IfThenElseZero(contributes, hn::GatherIndex(df, l.stepAlpha, hn::IfThenElseZero(hn::RebindMask(di, contributes), e)));
      VF r = hn::Set(df, l.r), g = hn::Set(df, l.g), b = hn::Set(df, l.b);
      if constexpr (Shade) shade(df, di, f.shading, nx, ny, nz, r, g, b);
      const VF w = hn::Sub(one, A);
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

void LevoyPacket(const KernelFrame& f, RayPacket& p) {
  switch (f.volume.kind) {
  case ScalarKind::UInt8: return f.shade ? levoy<std::uint8_t, true>(f, p) : levoy<std::uint8_t, false>(f, p);
  case ScalarKind::Int16: return f.shade ? levoy<std::int16_t, true>(f, p) : levoy<std::int16_t, false>(f, p);
  case ScalarKind::UInt16: return f.shade ? levoy<std::uint16_t, true>(f, p) : levoy<std::uint16_t, false>(f, p);
  case ScalarKind::Float32: return f.shade ? levoy<float, true>(f, p) : levoy<float, false>(f, p);
  }
}

} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace voxlab::core::kernels {
HWY_EXPORT(LevoyPacket);
void levoyPacket(const KernelFrame& frame, RayPacket& packet) { HWY_DYNAMIC_DISPATCH(LevoyPacket)(frame, packet); }
} // namespace voxlab::core::kernels
#endif
