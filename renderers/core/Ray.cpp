#include "core/Ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voxlab::core {

bool clipToBox(Ray& ray, const int dims[3], double t0, double t1) {

  for (int a = 0; a < 3; ++a) {
    const double o = ray.origin[a];
    const double d = ray.direction[a];
    const double hi = static_cast<double>(dims[a] - 1);
    if (std::isnan(o) || std::isnan(d)) { // std::max/min below would silently drop a NaN
      t0 = 1.0;
      t1 = 0.0;
      break;
    }
    if (d == 0.0) {
      if (o < 0.0 || o > hi) {
        t0 = 1.0;
        t1 = 0.0;
        break;
      }
      continue;
    }
    double ta = (0.0 - o) / d;
    double tb = (hi - o) / d;
    if (ta > tb) {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  ray.tNear = t0;
  ray.tFar = t1;
  if (!(t0 <= t1)) { // also catches NaN from a degenerate camera
    ray.tNear = 1.0;
    ray.tFar = 0.0;
    return false;
  }
  return true;
}

Ray pixelRay(const FrameGeometry& g, int px, int py, const int dims[3], double maxDistance) {
  return subpixelRay(g, px + 0.5, py + 0.5, dims, maxDistance);
}

Ray subpixelRay(const FrameGeometry& g, double px, double py, const int dims[3], double maxDistance) {
  const double nx = 2.0 * (g.originX + px) / g.viewportWidth - 1.0;
  const double ny = 2.0 * (g.originY + py) / g.viewportHeight - 1.0;
  const Vec3 nearW = g.worldFromNdc.transformPoint({nx, ny, -1.0});
  const Vec3 farW = g.worldFromNdc.transformPoint({nx, ny, 1.0});
  Ray r;
  const Vec3 dW = farW - nearW;
  const double len = length(dW);
  if (!(len > 0.0) || !std::isfinite(len)) {
    return r; // empty
  }
  r.worldOrigin = nearW;
  r.worldDirection = dW * (1.0 / len);
  r.origin = g.indexFromWorld.transformPoint(nearW);
  const Vec3 farI = g.indexFromWorld.transformPoint(farW);
  r.direction = (farI - r.origin) * (1.0 / len);
  clipToBox(r, dims, 0.0, std::min(len, maxDistance));
  return r;
}

PlaneSplit splitAtPlane(const Ray& ray, const CutPlane& plane) {
  PlaneSplit out;
  if (!ray.hit()) return out;
  // Signed distance to the plane along the ray: offset + t * rate (world units).
  const double nl = length(plane.normal);
  const Vec3 un = nl > 0 ? plane.normal * (1.0 / nl) : Vec3{0, 0, 1};
  const double offset = dot(ray.worldOrigin - plane.point, un);
  const double rate = dot(ray.worldDirection, un);
  auto sideAt = [&](double t) { return offset + t * rate >= 0.0; };
  const double tPlane = rate != 0.0 ? -offset / rate : -1.0;
  if (rate == 0.0 || !(tPlane > ray.tNear && tPlane < ray.tFar)) {
    out.count = 1;
    out.front[0] = sideAt(0.5 * (ray.tNear + ray.tFar));
    out.t0[0] = ray.tNear, out.t1[0] = ray.tFar;
  } else {
    out.count = 2;
    out.front[0] = sideAt(ray.tNear), out.t0[0] = ray.tNear, out.t1[0] = tPlane;
    out.front[1] = sideAt(ray.tFar), out.t0[1] = tPlane, out.t1[1] = ray.tFar;
  }
  return out;
}

} // namespace voxlab::core
