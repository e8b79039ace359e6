#pragma once
// Levoy's weighting with pre-integration (core/LevoyIntegral.h): samples at the ends of each
// step, as the pre-integrated composite does, and each segment's opacity integrated exactly
// over the values between them, the triangle's half-width set by the mean of the two ends'
// gradient magnitudes. The shorter last segment integrates over its own length. No empty-space
// skipping (a segment's values sweep past what either end's block bounds). Shading uses the
// normal at the segment's back end.
#include "core/LevoyIntegral.h"
#include "core/SampleGrid.h"
#include "core/Shading.h"
#include "core/integrators/FrameContext.h"

#include <cmath>

namespace voxlab::core {

template <class S, bool Shade>
void preIntegratedLevoySegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray, double t0,
                               double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const LevoyParams& lp = sc.params->levoy;
  const double dt = f.step;
  if (!(t1 > t0) || !(lp.color.a > 0.0f) || !(lp.radius > 0.0f) || !(sc.maxGradient > 0.0f)) return;
  const long long n = detail::stepsIn(t0, t1, dt);
  const double rest = (t1 - t0) - static_cast<double>(n) * dt;
  const double unit = f.unitDistance > 0.0 ? f.unitDistance : 1.0;
  const double stepExponent = f.opacityCorrection ? dt / unit : 1.0;
  const double restExponent = f.opacityCorrection ? rest / unit : 1.0;
  Cell cell;
  auto sample = [&](double t, float& gradient) {
    const Vec3 p = ray.at(t);
    cell = s.locate(p.x, p.y, p.z);
    gradient = detail::worldGradient(s, f, cell);
    return s.value(cell);
  };
  float frontGradient = 0.0f;
  float front = sample(t0, frontGradient);
  const long long segments = n + (detail::leavesRemainder(rest, dt) ? 1 : 0);
  const Rgb colour{lp.color.r, lp.color.g, lp.color.b};
  for (long long k = 1; k <= segments; ++k) {
    const bool last = k > n;
    float backGradient = 0.0f;
    const float back = sample(last ? t1 : t0 + static_cast<double>(k) * dt, backGradient);
    const float meanGradient = 0.5f * frontGradient + 0.5f * backGradient;
    const float v0 = front;
    front = back;
    frontGradient = backGradient;
    if constexpr (S::kMayBeNaN) {
      if (std::isnan(v0) || std::isnan(back)) continue; // NaN voxels are transparent
    }
    const float half = lp.radius * (meanGradient / sc.maxGradient); // the ratio first, as levoyOpacity
    const float alpha = LevoyIntegral::segmentOpacity(v0, back, lp.baseIntensity, half, lp.color.a,
                                                      last ? restExponent : stepExponent);
    if (!(alpha > 0.0f)) continue;
    const Rgb c = detail::shaded<S, Shade>(s, f, sc, ray, cell, colour);
    acc.under(c.r * alpha, c.g * alpha, c.b * alpha, alpha);
    if (acc.a >= sc.terminationAlpha) return;
  }
}

} // namespace voxlab::core
