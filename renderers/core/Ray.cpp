#include "core/Ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voxlab::core {

bool ClipRegion::cropped() const {
  if (planeCount > 0) return true;
  for (int a = 0; a < 3; ++a)
    if (lo[a] != -INFINITY || hi[a] != INFINITY) return true;
  return false;
}

bool clipToBox(Ray& ray, const int dims[3], double t0, double t1) {
  return clipToRegion(ray, dims, ClipRegion{}, t0, t1);
}

bool clipToRegion(Ray& ray, const int dims[3], const ClipRegion& region, double t0, double t1) {
  bool empty = false;
  for (int a = 0; a < 3 && !empty; ++a) {
    const double o = ray.origin[a];
    const double d = ray.direction[a];
    const double lo = std::max(0.0, region.lo[a]);
    const double hi = std::min(static_cast<double>(dims[a] - 1), region.hi[a]);
    if (std::isnan(o) || std::isnan(d) || !(lo <= hi)) { // max/min would silently drop a NaN
      empty = true;
    } else if (d == 0.0) {
      empty = o < lo || o > hi;
    } else {
      double ta = (lo - o) / d;
      double tb = (hi - o) / d;
      if (ta > tb) {
        std::swap(ta, tb);
      }
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
  }
  for (int p = 0; p < std::min(region.planeCount, ClipRegion::kMaxPlanes) && !empty; ++p) {
    const double* q = region.planes[p];
    const double s0 = ((q[0] * ray.origin[0] + q[1] * ray.origin[1]) + q[2] * ray.origin[2]) + q[3];
    const double rate = (q[0] * ray.direction[0] + q[1] * ray.direction[1]) + q[2] * ray.direction[2];
    if (rate == 0.0) {
      empty = !(s0 >= 0.0);
    } else if (rate > 0.0) {
      t0 = std::max(t0, -s0 / rate);
    } else {
      t1 = std::min(t1, -s0 / rate);
    }
  }
  ray.tNear = t0;
  ray.tFar = t1;
  if (empty || !(t0 <= t1)) { // also catches NaN from a degenerate camera
    ray.tNear = 1.0;
    ray.tFar = 0.0;
    return false;
  }
  return true;
}

Ray pixelRay(const FrameGeometry& g, int px, int py, const int dims[3], double maxDistance) {
  return subpixelRay(g, px + g.pixelX, py + g.pixelY, dims, maxDistance);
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
  clipToRegion(r, dims, g.clip, 0.0, std::min(len, maxDistance));
  return r;
}

PixelRays::PixelRays(const FrameGeometry& g, const int dims[3]) : g_(g) {
  for (int a = 0; a < 3; ++a) dims_[a] = dims[a];
  const double* I = g.indexFromWorld.m;
  affine_ = I[12] == 0.0 && I[13] == 0.0 && I[14] == 0.0 && I[15] == 1.0;
  // NDC of pixel (px, py)'s centre: nx = ax + px * bx, ny = ay + py * by.
  const double bx = 2.0 / g.viewportWidth, ax = 2.0 * (g.originX + g.pixelX) / g.viewportWidth - 1.0;
  const double by = 2.0 / g.viewportHeight, ay = 2.0 * (g.originY + g.pixelY) / g.viewportHeight - 1.0;
  const double* M = g.worldFromNdc.m;
  for (Plane* plane : {&near_, &far_}) {
    const double nz = plane == &near_ ? -1.0 : 1.0;
    double world[3][4]; // base, d/dpx, d/dpy of the homogeneous world point
    for (int r = 0; r < 4; ++r) {
      world[0][r] = M[r * 4] * ax + M[r * 4 + 1] * ay + M[r * 4 + 2] * nz + M[r * 4 + 3];
      world[1][r] = M[r * 4] * bx;
      world[2][r] = M[r * 4 + 1] * by;
    }
    double* out[3] = {plane->base, plane->dx, plane->dy};
    for (int k = 0; k < 3; ++k) {
      for (int r = 0; r < 4; ++r) out[k][r] = world[k][r];
      for (int r = 0; r < 3; ++r) // index = I (x, y, z, w) with the same w when I is affine
        out[k][4 + r] = I[r * 4] * world[k][0] + I[r * 4 + 1] * world[k][1] + I[r * 4 + 2] * world[k][2] +
                        I[r * 4 + 3] * world[k][3];
    }
  }
}

bool PixelRays::planes(double base[2][7], double dx[2][7], double dy[2][7]) const {
  if (!affine_) return false;
  const Plane* p[2] = {&near_, &far_};
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 7; ++i) {
      base[k][i] = p[k]->base[i];
      dx[k][i] = p[k]->dx[i];
      dy[k][i] = p[k]->dy[i];
    }
  }
  return true;
}

Ray PixelRays::at(int px, int py, double maxDistance) const {
  if (!affine_) return pixelRay(g_, px, py, dims_, maxDistance);
  auto point = [&](const Plane& p, Vec3& world, Vec3& index) {
    double h[7];
    for (int i = 0; i < 7; ++i) h[i] = p.base[i] + px * p.dx[i] + py * p.dy[i];
    const double w = 1.0 / h[3];
    world = {h[0] * w, h[1] * w, h[2] * w};
    index = {h[4] * w, h[5] * w, h[6] * w};
  };
  Vec3 nearW, nearI, farW, farI;
  point(near_, nearW, nearI);
  point(far_, farW, farI);
  Ray r;
  const Vec3 dW = farW - nearW;
  const double len = length(dW);
  if (!(len > 0.0) || !std::isfinite(len)) return r; // empty
  const double inv = 1.0 / len;
  r.worldOrigin = nearW;
  r.worldDirection = dW * inv;
  r.origin = nearI;
  r.direction = (farI - nearI) * inv;
  clipToRegion(r, dims_, g_.clip, 0.0, std::min(len, maxDistance));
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
