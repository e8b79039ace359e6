// Front-to-back compositing with a 1D transfer function, one ray per lane: the packet form of
// compositeSegment (integrators/Composite.h) for trilinear samples of the bricked copy, on the
// march Levoy's weighting shares (CompositeMarch-inl.h): the transfer function's opacity and
// colour per lane, Phong shading where a lane contributes.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/kernels/CompositeKernel.cpp"
#include "hwy/foreach_target.h" // IWYU pragma: keep

#include "core/kernels/CompositeMarch-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {

template <typename T, bool Shade> void composite(const KernelFrame& f, RayPacket& p) {
  const DF df;
  const DI di;
  const TransferLanes& tf = f.transfer;
  compositeMarch<T>(f, p, [&](VF v, VI offset, const Cells& c, VI /*micro*/, MF look, MF& contributes, VF& alpha, VF& r, VF& g,
                              VF& b) HWY_ATTR __attribute__((always_inline)) {
    const VI e = transferIndex(df, di, tf, v);
    VI a, rgb; // the entry's opacity and colour words, one 64-bit gather
    gatherPairLanes(di, tf.aRgb, hn::ShiftLeft<1>(e), look, a, rgb);
    alpha = hn::BitCast(df, a);
    contributes = hn::And(look, hn::Gt(alpha, hn::Zero(df)));
    if constexpr (std::is_floating_point_v<T>) contributes = hn::And(contributes, hn::Eq(v, v)); // NaN: transparent
    if (hn::AllFalse(df, contributes)) return false;
    const VI ten = hn::Set(di, 1023);
    const VF unit = hn::Set(df, 1.0f / 1023.0f);
    r = hn::Mul(hn::ConvertTo(df, hn::And(rgb, ten)), unit);
    g = hn::Mul(hn::ConvertTo(df, hn::And(hn::ShiftRight<10>(rgb), ten)), unit);
    b = hn::Mul(hn::ConvertTo(df, hn::And(hn::ShiftRight<20>(rgb), ten)), unit);
    if constexpr (Shade) { // only where something contributes
      if (f.shadeAtVoxels) {
        shadeAtCorners(df, di, f.gradients, f.shading, offset, c, contributes, r, g, b);
      } else {
        VF gx, gy, gz, nx, ny, nz;
        gradient(df, di, f.gradients, offset, c, contributes, gx, gy, gz);
        toWorld(df, f.shading.normalFromIndex, gx, gy, gz, nx, ny, nz);
        shade(df, di, f.shading, nx, ny, nz, contributes, r, g, b);
      }
    }
    return true;
  });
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
