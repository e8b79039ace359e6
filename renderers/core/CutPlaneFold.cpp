#include "core/CutPlaneFold.h"

#include <cmath>

namespace voxlab::core {

bool sideShowsNothing(const SideParams& side) {
  switch (side.mode) {
  case RenderMode::Composite: return !side.transfer.anyOpacity(static_cast<float>(side.transfer.lo()),
                                                               static_cast<float>(side.transfer.hi()));
  case RenderMode::Levoy: return !(side.levoy.color.a > 0.0f);
  default: return false; // the projections, iso and the slicer always show their samples
  }
}

bool foldCutPlane(RenderParams& params, FrameGeometry& geometry) {
  if (!params.plane.enabled) return false;
  const bool backEmpty = sideShowsNothing(params.back);
  if (!backEmpty && !sideShowsNothing(params.front)) return false;
  ClipRegion& clip = geometry.clip;
  const double* I = geometry.indexFromWorld.m; // index = L world + t, row-major
  if (clip.planeCount >= ClipRegion::kMaxPlanes || I[12] != 0.0 || I[13] != 0.0 || I[14] != 0.0 || I[15] != 1.0) {
    return false;
  }
  // W = L^-1 by cofactors (world = W (index - t)).
  const double a = I[0], b = I[1], c = I[2], d = I[4], e = I[5], f = I[6], g = I[8], h = I[9], k = I[10];
  const double det = a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g);
  if (!(std::fabs(det) > 0.0) || !std::isfinite(det)) return false;
  const double W[9] = {(e * k - f * h) / det, (c * h - b * k) / det, (b * f - c * e) / det,
                       (f * g - d * k) / det, (a * k - c * g) / det, (c * d - a * f) / det,
                       (d * h - e * g) / det, (b * g - a * h) / det, (a * e - b * d) / det};
  // Keep n.(x - p) >= 0 (the side the normal points to is the front's): with x = W i + o,
  // o = -W t, that is (W^T n).i + n.(o - p) >= 0.
  const double nl = length(params.plane.normal);
  if (!(nl > 0.0)) return false;
  Vec3 n = params.plane.normal * (1.0 / nl);
  if (!backEmpty) n = n * -1.0; // the front shows nothing: keep the back's half
  const Vec3 t{I[3], I[7], I[11]};
  const Vec3 o{-(W[0] * t.x + W[1] * t.y + W[2] * t.z), -(W[3] * t.x + W[4] * t.y + W[5] * t.z),
               -(W[6] * t.x + W[7] * t.y + W[8] * t.z)};
  double* q = clip.planes[clip.planeCount];
  q[0] = W[0] * n.x + W[3] * n.y + W[6] * n.z;
  q[1] = W[1] * n.x + W[4] * n.y + W[7] * n.z;
  q[2] = W[2] * n.x + W[5] * n.y + W[8] * n.z;
  q[3] = dot(n, o - params.plane.point);
  if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]) || !std::isfinite(q[3])) return false;
  ++clip.planeCount;
  if (!backEmpty) params.front = params.back;
  params.plane.enabled = false;
  return true;
}

} // namespace voxlab::core
