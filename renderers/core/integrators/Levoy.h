#pragma once
#include "core/integrators/CompositeMarch.h"

namespace voxlab::core {

// Levoy's gradient-magnitude weighted opacity.
template <class S, bool Shade>
void levoySegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                  double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const LevoyParams& lp = sc.params->levoy;
  const detail::MidpointGrid grid(t0, t1, f.step, ray.sampleOffset);
  const double restExponent = f.opacityCorrection ? grid.rest / f.unitDistance : 1.0;
  const float lutScale = static_cast<float>(SideContext::kLevoyLut - 1);
  compositeMarch<S, Shade>(
      s, f, sc, ray, grid, t0, t1, acc, [&](float v, const Cell& cell, bool last, Rgb& c, float& alpha) {
        const float unit = levoyOpacity(lp, v, detail::worldGradient(s, f, cell), sc.maxGradient);
        if (unit <= 0.0f) return false;
        alpha = last ? intervalOpacity(unit, restExponent)
                     : sc.levoyStepAlpha[static_cast<std::size_t>(std::min(1.0f, unit) * lutScale + 0.5f)];
        c = {lp.color.r, lp.color.g, lp.color.b};
        return true;
      });
}

} // namespace voxlab::core
