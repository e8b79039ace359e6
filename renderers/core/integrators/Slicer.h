#pragma once
#include "core/integrators/FrameContext.h"

namespace voxlab::core {

// The course's slicer: the plane through the volume centre facing the camera, coloured by the
// transfer function.
template <class S>
void slicerSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                   double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const double denom = dot(ray.worldDirection, f.sliceNormal);
  if (denom == 0.0) return;
  const double t = dot(f.sliceCenter - ray.worldOrigin, f.sliceNormal) / denom;
  if (!(t >= t0 && t <= t1)) return;
  const Vec3 p = ray.at(t);
  const float v = s(p.x, p.y, p.z);
  if constexpr (S::kMayBeNaN) {
    if (std::isnan(v)) return;
  }
  const Rgba& e = sc.params->transfer.lookup(v);
  acc.under(e.r * e.a, e.g * e.a, e.b * e.a, e.a);
}

} // namespace voxlab::core
