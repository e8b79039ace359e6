#pragma once
// Walking a ray through the brick grid of empty-space skipping (BrickGrid): the brick of a
// position or a cell, where the ray leaves a brick, and the bricks a segment crosses in order.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/BrickGrid.h"
#include "core/Ray.h"
#include "core/Sampler.h"

namespace voxlab::core::detail {

// 1 / direction per axis, infinite where the ray does not move: computed once per segment so
// brick walks multiply instead of divide.
inline Vec3 inverse(Vec3 d) {
  return {d.x != 0.0 ? 1.0 / d.x : INFINITY, d.y != 0.0 ? 1.0 / d.y : INFINITY,
          d.z != 0.0 ? 1.0 / d.z : INFINITY};
}

// The t at which the ray leaves the brick holding position p (index space).
inline double brickExit(const Ray& ray, Vec3 p, const BrickGrid& b, double t, Vec3 inv) {
  const int nb[3] = {b.bx(), b.by(), b.bz()};
  double exit = 1e300;
  for (int a = 0; a < 3; ++a) {
    const double d = ray.direction[a];
    if (d == 0.0) continue;
    const int i = BrickGrid::brickOf(p[a], nb[a]);
    const double face = static_cast<double>((d > 0 ? i + 1 : i) * BrickGrid::kBrick);
    exit = std::min(exit, t + (face - p[a]) * inv[a]);
  }
  return exit;
}

// Brick of a located cell (cells 8b..8b+7 belong to brick b; the clamp covers nearest
// sampling's last voxel).
inline std::size_t brickOfCell(const BrickGrid& b, const Cell& c) {
  return b.index(std::min(c.i / BrickGrid::kBrick, b.bx() - 1), std::min(c.j / BrickGrid::kBrick, b.by() - 1),
                 std::min(c.k / BrickGrid::kBrick, b.bz() - 1));
}

inline std::size_t brickAt(const BrickGrid& b, Vec3 p) {
  return b.index(BrickGrid::brickOf(p.x, b.bx()), BrickGrid::brickOf(p.y, b.by()),
                 BrickGrid::brickOf(p.z, b.bz()));
}

// Visits the bricks a ray crosses within [t0, t1] in order (3D DDA over the brick grid):
// visit(brick, ta, tb) for consecutive intervals that partition [t0, t1]; stops when visit
// returns false.
template <class F> void walkBricks(const BrickGrid& g, const Ray& ray, double t0, double t1, F&& visit) {
  const int nb[3] = {g.bx(), g.by(), g.bz()};
  const Vec3 p = ray.at(t0);
  int b[3], step[3];
  double tMax[3], tDelta[3];
  for (int a = 0; a < 3; ++a) {
    b[a] = BrickGrid::brickOf(p[a], nb[a]);
    const double d = ray.direction[a];
    if (d > 0.0) {
      step[a] = 1;
      tMax[a] = t0 + ((b[a] + 1) * BrickGrid::kBrick - p[a]) / d;
      tDelta[a] = BrickGrid::kBrick / d;
    } else if (d < 0.0) {
      step[a] = -1;
      tMax[a] = t0 + (b[a] * BrickGrid::kBrick - p[a]) / d;
      tDelta[a] = -BrickGrid::kBrick / d;
    } else {
      step[a] = 0;
      tMax[a] = tDelta[a] = INFINITY;
    }
  }
  double t = t0;
  while (t < t1) {
    const int a = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
    const double tb = std::min(std::max(tMax[a], t), t1);
    if (!visit(g.index(b[0], b[1], b[2]), t, tb)) return;
    t = tb;
    b[a] += step[a];
    tMax[a] += tDelta[a];
    if (b[a] < 0 || b[a] >= nb[a]) { // rounding at the box face: stay in the last brick
      b[a] -= step[a];
      tMax[a] = INFINITY;
      if (!(tMax[0] < INFINITY || tMax[1] < INFINITY || tMax[2] < INFINITY)) {
        if (t < t1) visit(g.index(b[0], b[1], b[2]), t, t1);
        return;
      }
    }
  }
}

} // namespace voxlab::core::detail
