#include "Slab.h"

#include "VolumeInfo.h"
#include "WindowLevel.h"

#include <algorithm>
#include <cmath>

namespace voxlab {

double maxSlabThickness(const VolumeInfo& info) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double e = std::max(0, info.dims[a] - 1) * std::fabs(info.spacing[a]);
    d2 += e * e;
  }
  return std::max(kMinSlabThickness, std::sqrt(d2));
}

double clampSlabThickness(double thickness, const VolumeInfo& info) {
  if (!std::isfinite(thickness)) thickness = kDefaultCtSlabThickness;
  return std::clamp(thickness, kMinSlabThickness, maxSlabThickness(info));
}

double defaultSlabThickness(const VolumeInfo& info) {
  if (isCtLike(info)) return clampSlabThickness(kDefaultCtSlabThickness, info);
  double smallest = 0;
  for (int a = 0; a < 3; ++a) {
    const double e = std::max(0, info.dims[a] - 1) * std::fabs(info.spacing[a]);
    if (e > 0 && (smallest == 0 || e < smallest)) smallest = e;
  }
  return clampSlabThickness(kDefaultSlabShare * smallest, info);
}

std::array<double, 3> planePoint(const CutPlaneSettings& plane, const VolumeInfo& info) {
  std::array<double, 3> p{};
  for (int a = 0; a < 3; ++a) {
    const double centre = info.origin[a] + 0.5 * (info.dims[a] - 1) * info.spacing[a];
    p[static_cast<std::size_t>(a)] = centre + plane.offset * plane.normal[a];
  }
  return p;
}

std::vector<ClipPlane> slabPlanes(const CutPlaneSettings& plane, const SlabSettings& slab, const VolumeInfo& info) {
  if (!slab.enabled) return {};
  const double half = 0.5 * clampSlabThickness(slab.thickness, info);
  const std::array<double, 3> c = planePoint(plane, info);
  const double* n = plane.normal;
  ClipPlane below{}, above{};
  for (int a = 0; a < 3; ++a) {
    const std::size_t i = static_cast<std::size_t>(a);
    below[i] = c[i] - half * n[a]; // keeps what lies above it: normal along n
    below[i + 3] = n[a];
    above[i] = c[i] + half * n[a]; // keeps what lies below it: normal against n
    above[i + 3] = -n[a];
  }
  return {below, above};
}

} // namespace voxlab
