#pragma once
#include "core/integrators/CompositeMarch.h"

namespace voxlab::core {

// Compositing with a 1D transfer function.
template <class S, bool Shade>
void compositeSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                      double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const SideParams& side = *sc.params;
  const detail::MidpointGrid grid(t0, t1, f.step, ray.sampleOffset);
  const double restExponent = f.opacityCorrection ? grid.rest / f.unitDistance : 1.0;
  compositeMarch<S, Shade>(s, f, sc, ray, grid, t0, t1, acc,
                           [&](float v, const Cell&, bool last, Rgb& c, float& alpha) {
                             const Rgba& e = sc.stepTable.lookup(v);
                             alpha = last ? intervalOpacity(side.transfer.lookup(v).a, restExponent) : e.a;
                             c = {e.r, e.g, e.b};
                             return alpha > 0.0f;
                           });
}

} // namespace voxlab::core
