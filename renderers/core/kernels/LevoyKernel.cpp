// Levoy's gradient-magnitude opacity weighting, one ray per lane: the packet form of
// levoySegment (integrators/Levoy.h), on the march the 1D transfer function shares
// (CompositeMarch-inl.h): each sample's opacity from its value and its world-space gradient
// magnitude, the triangle's colour.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/LevoyKernel.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "core/kernels/CompositeMarch-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {

// levoyOpacity (Shading.h) on every lane.
HWY_INLINE VF levoyOpacity(DF df, const LevoyLanes& l, VF v, VF gradient) {
  const VF d = hn::Abs(hn::Sub(v, hn::Set(df, l.base)));
  const VF apex = hn::Set(df, l.apexAlpha), zero = hn::Zero(df);
  const bool scaled = l.maxGradient > 0.0f && l.radius > 0.0f;
  const VF half = scaled ? hn::Mul(hn::Set(df, l.radius), hn::Div(gradient, hn::Set(df, l.maxGradient))) : zero;
  const MF wide = hn::And(hn::Gt(gradient, zero), hn::Gt(half, zero));
  const VF atApex = hn::IfThenElseZero(hn::Eq(d, zero), apex);
  const VF inside = hn::IfThenZeroElse(hn::Gt(d, half), hn::Mul(apex, hn::Sub(hn::Set(df, 1.0f), hn::Div(d, half))));
  return scaled ? hn::IfThenElse(wide, inside, atApex) : atApex;
}

template <typename T, bool Shade> void levoy(const KernelFrame& f, RayPacket& p) {
  const DF df;
  const DI di;
  const LevoyLanes& l = f.levoy;
  const VF one = hn::Set(df, 1.0f), lutScale = hn::Set(df, static_cast<float>(l.lutSize - 1));
  const VF microStep = hn::Set(df, l.radius / 63.0f * (1.0f + 1e-5f));
  compositeMarch<T>(f, p, [&](VF v, VI offset, const Cells& c, VI micro, MF look, MF& contributes, VF& alpha, VF& r, VF& g,
                              VF& b) HWY_ATTR __attribute__((always_inline)) {
    // The half-width never exceeds the radius (no gradient exceeds the largest), so only lanes
    // within the radius of the apex value need their gradient.
    // Tighter where the block tables are: the half-width the lane's 2^3 block allows (in 63rds
    // of the radius, rounded up, in bits 2-7 of its word), else its 4^3 block's.
    VF bound = hn::Set(df, l.radius);
    if (l.microHalf) {
      bound = hn::Min(bound, hn::Mul(hn::ConvertTo(df, hn::And(hn::ShiftRight<2>(micro), hn::Set(di, 63))), microStep));
    } else if (l.fineHalf) {
      bound = hn::Min(bound, hn::GatherIndex(df, l.fineHalf, blockIndex<kFineShift>(di, c, f.blocks.fineX, f.blocks.fineY)));
    }
    const MF near = hn::And(look, hn::Le(hn::Abs(hn::Sub(v, hn::Set(df, l.base))), bound));
    if (hn::AllFalse(df, near)) return false;
    VF gx, gy, gz, nx, ny, nz;
    gradient(df, di, f.gradients, offset, c, near, gx, gy, gz);
    toWorld(df, f.shading.normalFromIndex, gx, gy, gz, nx, ny, nz);
    const VF unit = levoyOpacity(df, l, v, lengthFrom(df, squaredLength(nx, ny, nz), nx, ny, nz));
    contributes = hn::And(near, hn::Gt(unit, hn::Zero(df)));
    if constexpr (std::is_floating_point_v<T>) contributes = hn::And(contributes, hn::Eq(v, v));
    if (hn::AllFalse(df, contributes)) return false;
    // levoyStepAlpha: per-unit opacity to per-step, through its table.
    const VI e = hn::ConvertTo(di, hn::Add(hn::Mul(hn::Min(unit, one), lutScale), hn::Set(df, 0.5f)));
    alpha = hn::BitCast(df, gatherLanes(di, l.stepAlpha, hn::IfThenElseZero(hn::RebindMask(di, contributes), e), contributes));
    r = hn::Set(df, l.r), g = hn::Set(df, l.g), b = hn::Set(df, l.b);
    if constexpr (Shade) {
      if (f.shadeAtVoxels) {
        shadeAtCorners(df, di, f.gradients, f.shading, offset, c, contributes, r, g, b);
      } else {
        shade(df, di, f.shading, nx, ny, nz, contributes, r, g, b);
      }
    }
    return true;
  });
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
