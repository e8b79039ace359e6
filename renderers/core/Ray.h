#pragma once
// Rays in two spaces at once: index space (where the volume is sampled) and world space
// (where steps, opacity and lighting are measured). t is world distance along the ray.
#include <cmath>

#include "core/Math.h"
#include "core/RenderParams.h"

namespace voxlab::core {

struct Ray {
  Vec3 origin;     // index space position at t = 0
  Vec3 direction;  // index space change per unit of world distance
  Vec3 worldOrigin;
  Vec3 worldDirection; // unit length
  double tNear = 0, tFar = -1; // the part inside the volume box; empty when tNear > tFar
  float sampleOffset = 0.5f;   // where compositing samples sit within their step (0.5: midpoints)

  bool hit() const { return tNear <= tFar; }
  Vec3 at(double t) const { return origin + direction * t; }
};

// Clips [t0, t1] of the ray to the box [0, n-1] per axis (the volume's sample points). A
// direction component of 0 keeps the interval when the origin lies within that slab (boundary
// included) and empties it otherwise, so rays parallel to a face and rays through corners and
// edges are handled without 0 * inf. Returns false (and an empty interval) on a miss.
bool clipToBox(Ray& ray, const int dims[3], double t0, double t1);

// Where rays may sample, in index space: the volume box, narrowed by VTK's cropping (a sub-box;
// the mapper's subvolume flags) and by clipping planes (the half-space x.n + d >= 0 is kept,
// as VTK keeps the side a plane's normal points to). The default region is the whole box; a
// NaN bound is no bound, a crop with lo > hi on an axis keeps nothing.
struct ClipRegion {
  static constexpr int kMaxPlanes = 6; // as VTK's GPU mapper
  double lo[3] = {-INFINITY, -INFINITY, -INFINITY};
  double hi[3] = {INFINITY, INFINITY, INFINITY};
  int planeCount = 0;
  double planes[kMaxPlanes][4] = {}; // (nx, ny, nz, d), index space
  bool cropped() const;
};
// clipToBox against the region: the box [max(0, lo), min(n - 1, hi)], then each plane in
// order; the same operations as the packet path's vector set-up, so both get the same bits.
bool clipToRegion(Ray& ray, const int dims[3], const ClipRegion& region, double t0, double t1);

// What the ray caster needs of the camera and the volume placement.
struct FrameGeometry {
  Mat4 worldFromNdc; // inverse of the camera's composite projection (NDC -> world)
  Mat4 indexFromWorld;
  Mat3 normalFromIndex; // world-space normal from an index-space gradient: (A^-1)^T
  int viewportWidth = 1, viewportHeight = 1; // in image pixels (after coarsening)
  int originX = 0, originY = 0;              // first rendered pixel within the viewport
  Vec3 worldCenter; // centre of the volume box in world coordinates (the slicer's plane)
  ClipRegion clip;  // cropping and clipping planes; every ray is clipped to it
  // Where within its pixel each ray passes, in pixels from the pixel's corner: (0.5, 0.5) is
  // the centre; converging frames move it (sub-pixel jitter).
  double pixelX = 0.5, pixelY = 0.5;
};

// The ray through the centre of image pixel (px, py), relative to originX/originY, clipped to
// the box of a volume with `dims` voxels and to g.clip.
// `maxDistance` (world units from the near plane) ends the ray early, e.g. at opaque geometry.
Ray pixelRay(const FrameGeometry& g, int px, int py, const int dims[3],
             double maxDistance = INFINITY);
// How the cutting plane divides a ray's [tNear, tFar]: one or two segments in ray order, each
// on the plane's front side (where the normal points) or behind it. Shared by the ray caster
// and the reference so both split exactly alike.
struct PlaneSplit {
  int count = 0;
  bool front[2] = {true, true};
  double t0[2] = {0, 0}, t1[2] = {0, 0};
};
PlaneSplit splitAtPlane(const Ray& ray, const CutPlane& plane);

// pixelRay for every pixel of one frame, set up once: the near and far points' homogeneous
// world and index coordinates are linear in the pixel, so a ray costs two divides, a square
// root and the box clip instead of four 4x4 transforms. The same rays as pixelRay up to
// rounding; both the packet and the scalar path of the ray caster use it.
class PixelRays {
public:
  PixelRays() = default;
  PixelRays(const FrameGeometry& g, const int dims[3]);
  Ray at(int px, int py, double maxDistance = INFINITY) const;
  // The affine set-up for the packet path's vector set-up (kernels::setupPacket): per plane
  // (near, far) base, d/dpx and d/dpy of (world x, y, z, w, index x, y, z). False when the
  // index transform is projective, where at() falls back to pixelRay.
  bool planes(double base[2][7], double dx[2][7], double dy[2][7]) const;

private:
  struct Plane { // homogeneous world (x, y, z, w) and index (x, y, z) of a pixel's point
    double base[7], dx[7], dy[7];
  };
  Plane near_{}, far_{};
  FrameGeometry g_;
  int dims_[3] = {1, 1, 1};
  bool affine_ = false; // indexFromWorld has no projective part (else: pixelRay)
};

// The same through any point of the image: (px + 0.5, py + 0.5) is pixel (px, py)'s centre.
Ray subpixelRay(const FrameGeometry& g, double px, double py, const int dims[3],
                double maxDistance = INFINITY);

} // namespace voxlab::core
