#pragma once
// Compositing with a pre-integrated transfer function (core/PreIntegration.h): samples at the
// ends of each step, one table lookup per segment between consecutive samples. The shorter last
// segment scales its opacity to its length (1 - (1 - a)^(rest / step)). No empty-space skipping:
// a segment's values sweep between its two samples, which may lie in bricks that see nothing
// while the values in between are visible. Shading uses the normal at the segment's back end.
#include "core/SampleGrid.h"
#include "core/integrators/FrameContext.h"

#include <cmath>

namespace voxlab::core {

template <class S, bool Shade>
void preIntegratedSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray, double t0,
                          double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const PreIntegrationTable& table = sc.preIntegrated;
  const double dt = f.step;
  if (!(t1 > t0) || table.empty()) return;
  const long long n = detail::stepsIn(t0, t1, dt);
  const double rest = (t1 - t0) - static_cast<double>(n) * dt;
  auto sample = [&](double t, Cell& cell) {
    const Vec3 p = ray.at(t);
    cell = s.locate(p.x, p.y, p.z);
    return s.value(cell);
  };
  Cell cell;
  float front = sample(t0, cell);
  const long long segments = n + (detail::leavesRemainder(rest, dt) ? 1 : 0);
  for (long long k = 1; k <= segments; ++k) {
    const bool last = k > n;
    const float back = sample(last ? t1 : t0 + static_cast<double>(k) * dt, cell);
    if constexpr (S::kMayBeNaN) {
      if (std::isnan(front) || std::isnan(back)) { // NaN voxels are transparent
        front = back;
        continue;
      }
    }
    Rgba e = table.lookup(front, back);
    front = back;
    if (last && e.a > 0.0f) { // a shorter segment: its opacity over rest / dt of a step
      const float a = e.a >= 1.0f ? 1.0f : static_cast<float>(1.0 - std::pow(1.0 - e.a, rest / dt));
      const float w = a / e.a;
      e = {e.r * w, e.g * w, e.b * w, a};
    }
    if (!(e.a > 0.0f)) continue;
    Rgb c{e.r / e.a, e.g / e.a, e.b / e.a}; // the segment's mean colour, to be lit
    c = detail::shaded<S, Shade>(s, f, sc, ray, cell, c);
    acc.under(c.r * e.a, c.g * e.a, c.b * e.a, e.a);
    if (acc.a >= sc.terminationAlpha) return;
  }
}

} // namespace voxlab::core
