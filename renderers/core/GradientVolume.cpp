#include "core/GradientVolume.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>

namespace voxlab::core {
namespace {
// Central difference along one axis at index i of n, one-sided at the ends, 0 for n == 1.
template <typename F> float difference(int i, int n, F valueAt) {
  if (n < 2) {
    return 0.0f;
  }
  if (i == 0) {
    return valueAt(1) - valueAt(0);
  }
  if (i == n - 1) {
    return valueAt(n - 1) - valueAt(n - 2);
  }
  return 0.5f * (valueAt(i + 1) - valueAt(i - 1));
}
int clampTo(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }
} // namespace

template <typename T> void GradientVolume::build(const VolumeView<T>& v, GradientFilter filter) {
  filter_ = filter;
  nx_ = v.nx;
  ny_ = v.ny;
  nz_ = v.nz;
  std::vector<Gradient> g_(static_cast<std::size_t>(v.voxelCount())); // linear, bricked below
  float maxSq = 0.0f;
  const float sx = static_cast<float>(1.0 / v.spacing[0]);
  const float sy = static_cast<float>(1.0 / v.spacing[1]);
  const float sz = static_cast<float>(1.0 / v.spacing[2]);
  std::size_t k = 0;
  for (int z = 0; z < nz_; ++z) {
    for (int y = 0; y < ny_; ++y) {
      for (int x = 0; x < nx_; ++x, ++k) {
        Gradient& g = g_[k];
        if (filter == GradientFilter::Central) {
          g.x = difference(x, nx_, [&](int i) { return static_cast<float>(v.at(i, y, z)); });
          g.y = difference(y, ny_, [&](int j) { return static_cast<float>(v.at(x, j, z)); });
          g.z = difference(z, nz_, [&](int l) { return static_cast<float>(v.at(x, y, l)); });
        } else {
          // Sobel: the central difference averaged over the 3x3 neighbours across the axis
          // with weights [1 2 1]/4 x [1 2 1]/4 (border neighbours repeat).
          float sxg = 0, syg = 0, szg = 0;
          for (int a = -1; a <= 1; ++a) {
            for (int b = -1; b <= 1; ++b) {
              const float w = (a == 0 ? 0.5f : 0.25f) * (b == 0 ? 0.5f : 0.25f);
              const int ya = clampTo(y + a, ny_), zb = clampTo(z + b, nz_), xa = clampTo(x + a, nx_);
              const int zb2 = clampTo(z + b, nz_), yb = clampTo(y + b, ny_);
              sxg += w * difference(x, nx_, [&](int i) { return static_cast<float>(v.at(i, ya, zb)); });
              syg += w * difference(y, ny_, [&](int j) { return static_cast<float>(v.at(xa, j, zb2)); });
              szg += w * difference(z, nz_, [&](int l) { return static_cast<float>(v.at(xa, yb, l)); });
            }
          }
          g.x = sxg;
          g.y = syg;
          g.z = szg;
        }
        const float wx = g.x * sx, wy = g.y * sy, wz = g.z * sz;
        const float m = wx * wx + wy * wy + wz * wz;
        if (m > maxSq && m <= FLT_MAX) { // skips NaN and Inf (next to non-finite voxels)
          maxSq = m;
        }
      }
    }
  }
  maxMagnitude_ = std::isfinite(maxSq) ? std::sqrt(maxSq) : 0.0f;
  // Into 8^3-cell bricks with a one-voxel apron, four floats per voxel (x, y, z, 0): a cell's
  // eight corners are two 32-byte pairs per row in one brick, and one vector load each.
  auto bricks = [](int n) { return std::max(1, (n - 1 + kCells - 1) / kCells); };
  bx_ = bricks(nx_);
  by_ = bricks(ny_);
  bz_ = bricks(nz_);
  b_.assign(static_cast<std::size_t>(bx_) * by_ * bz_ * kVoxels * 4, 0.0f);
  float* out = b_.data();
  for (int bk = 0; bk < bz_; ++bk)
    for (int bj = 0; bj < by_; ++bj)
      for (int bi = 0; bi < bx_; ++bi)
        for (int z = 0; z < kEdge; ++z)
          for (int y = 0; y < kEdge; ++y)
            for (int x = 0; x < kEdge; ++x, out += 4) {
              const int sx2 = std::min(bi * kCells + x, nx_ - 1), sy2 = std::min(bj * kCells + y, ny_ - 1);
              const int sz2 = std::min(bk * kCells + z, nz_ - 1);
              const Gradient& g = g_[static_cast<std::size_t>(static_cast<std::int64_t>(sz2) * nx_ * ny_ +
                                                              static_cast<std::int64_t>(sy2) * nx_ + sx2)];
              out[0] = g.x, out[1] = g.y, out[2] = g.z, out[3] = 0.0f;
            }
}

Gradient GradientVolume::sampleNearest(double x, double y, double z) const {
  auto idx = [](double p, int n) { return std::clamp(static_cast<int>(std::floor(p + 0.5)), 0, n - 1); };
  return at(idx(x, nx_), idx(y, ny_), idx(z, nz_));
}

float GradientVolume::maxMagnitude(const Mat3& n) const {
  double maxSq = 0.0;
  for (int z = 0; z < nz_; ++z)
    for (int y = 0; y < ny_; ++y)
      for (int x = 0; x < nx_; ++x) {
        const Gradient g = at(x, y, z);
        const Vec3 w = n * Vec3{g.x, g.y, g.z};
        const double m = dot(w, w);
        if (m > maxSq && m <= DBL_MAX) maxSq = m; // skips NaN and Inf
      }
  return static_cast<float>(std::sqrt(maxSq));
}

template void GradientVolume::build<std::uint8_t>(const VolumeView<std::uint8_t>&, GradientFilter);
template void GradientVolume::build<std::int16_t>(const VolumeView<std::int16_t>&, GradientFilter);
template void GradientVolume::build<std::uint16_t>(const VolumeView<std::uint16_t>&, GradientFilter);
template void GradientVolume::build<float>(const VolumeView<float>&, GradientFilter);

} // namespace voxlab::core
