#pragma once
// Per-voxel gradients by central differences (Levoy 1988), one-sided at the borders, stored in
// index units (value change per voxel step) so one volume serves any spacing and prop matrix:
// the frame turns them into world-space normals with its normal matrix. Built only when the
// render plan asks for it and cached by the ray caster.
#include <cstdint>
#include <vector>

#include "core/Math.h"
#include "core/RenderParams.h"
#include "core/Sampler.h"
#include "core/Volume.h"

namespace voxlab::core {

struct Gradient {
  float x = 0, y = 0, z = 0;
};

class GradientVolume {
public:
  template <typename T> void build(const VolumeView<T>& v, GradientFilter filter = GradientFilter::Central);
  GradientFilter filter() const { return filter_; }

  bool empty() const { return g_.empty(); }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  const Gradient& at(int x, int y, int z) const {
    return g_[static_cast<std::size_t>(static_cast<std::int64_t>(z) * nx_ * ny_ +
                                       static_cast<std::int64_t>(y) * nx_ + x)];
  }
  // Largest world-space gradient magnitude (index gradient divided by spacing); 0 for a
  // constant volume.
  float maxWorldMagnitude() const { return maxMagnitude_; }
  // Largest magnitude of normalFromIndex * g over all voxels: the maximum under a camera or
  // prop transform that also scales or shears (one pass over the volume).
  float maxMagnitude(const Mat3& normalFromIndex) const;

  // Trilinear interpolation of the stored gradients at an index-space position.
  [[gnu::always_inline]] inline Gradient sampleLinear(double x, double y, double z) const {
    Cell c;
    cellOf(x, nx_, c.i, c.fx);
    cellOf(y, ny_, c.j, c.fy);
    cellOf(z, nz_, c.k, c.fz);
    return sampleCell(c);
  }
  // Trilinear interpolation within a cell located by the scalar sampler (same grid).
  [[gnu::always_inline]] inline Gradient sampleCell(const Cell& c) const {
    const int i = c.i, j = c.j, k = c.k;
    const float fx = c.fx, fy = c.fy, fz = c.fz;
    const std::int64_t dx = nx_ > 1 ? 1 : 0, dy = ny_ > 1 ? nx_ : 0;
    const std::int64_t dz = nz_ > 1 ? static_cast<std::int64_t>(nx_) * ny_ : 0;
    const Gradient* p = &at(i, j, k);
    auto lerp = [](const Gradient& a, const Gradient& b, float t) {
      return Gradient{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
    };
    const Gradient c00 = lerp(p[0], p[dx], fx), c10 = lerp(p[dy], p[dy + dx], fx);
    const Gradient c01 = lerp(p[dz], p[dz + dx], fx), c11 = lerp(p[dz + dy], p[dz + dy + dx], fx);
    return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
  }
  Gradient sampleNearest(double x, double y, double z) const;

private:
  std::vector<Gradient> g_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  float maxMagnitude_ = 0.0f;
  GradientFilter filter_ = GradientFilter::Central;
};

} // namespace voxlab::core
