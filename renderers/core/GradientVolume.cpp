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

template <typename T> Gradient gradientOf(const VolumeView<T>& v, GradientFilter filter, int x, int y, int z) {
  Gradient g;
  const int nx = v.nx, ny = v.ny, nz = v.nz;
  if (filter == GradientFilter::Central) {
    g.x = difference(x, nx, [&](int i) { return static_cast<float>(v.at(i, y, z)); });
    g.y = difference(y, ny, [&](int j) { return static_cast<float>(v.at(x, j, z)); });
    g.z = difference(z, nz, [&](int l) { return static_cast<float>(v.at(x, y, l)); });
    return g;
  }
  // Sobel: the central difference averaged over the 3x3 neighbours across the axis with
  // weights [1 2 1]/4 x [1 2 1]/4 (border neighbours repeat).
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b) {
      const float w = (a == 0 ? 0.5f : 0.25f) * (b == 0 ? 0.5f : 0.25f);
      const int ya = clampTo(y + a, ny), zb = clampTo(z + b, nz), xa = clampTo(x + a, nx), yb = clampTo(y + b, ny);
      g.x += w * difference(x, nx, [&](int i) { return static_cast<float>(v.at(i, ya, zb)); });
      g.y += w * difference(y, ny, [&](int j) { return static_cast<float>(v.at(xa, j, zb)); });
      g.z += w * difference(z, nz, [&](int l) { return static_cast<float>(v.at(xa, yb, l)); });
    }
  }
  return g;
}
} // namespace

namespace {
// |(x, y, z)| in float, or through double where the float squares overflow (values near
// 3e38 have gradients whose squares exceed float though the length does not).
float lengthOf(float x, float y, float z) {
  const float f = std::sqrt(x * x + y * y + z * z);
  if (f <= FLT_MAX || !(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) return f;
  const double d = std::sqrt(static_cast<double>(x) * x + static_cast<double>(y) * y + static_cast<double>(z) * z);
  return static_cast<float>(d); // Inf only if the length itself exceeds float
}
} // namespace

std::uint32_t GradientVolume::encode(float x, float y, float z, float maxMagnitude) {
  const float len = lengthOf(x, y, z);
  if (!(len > 0.0f) || !(len <= FLT_MAX) || !(maxMagnitude > 0.0f)) return 0; // flat, NaN or Inf
  auto q = [&](float c) {
    const long r = std::lround(127.0f * c / len);
    return static_cast<std::uint32_t>(static_cast<std::uint8_t>(static_cast<std::int8_t>(std::clamp(r, -127L, 127L))));
  };
  const long m = std::lround(255.0 * std::sqrt(std::min(1.0, static_cast<double>(len) / maxMagnitude)));
  // Keep a tiny but non-zero gradient non-zero, so it keeps its direction.
  const std::uint32_t mb = static_cast<std::uint32_t>(std::clamp(m, 1L, 255L));
  return q(x) | (q(y) << 8) | (q(z) << 16) | (mb << 24);
}

template <typename T> void GradientVolume::build(const VolumeView<T>& v, GradientFilter filter) {
  filter_ = filter;
  nx_ = v.nx;
  ny_ = v.ny;
  nz_ = v.nz;
  // Pass 1: the largest magnitude, in index and in world units (no float copy of the field).
  const float sx = static_cast<float>(1.0 / v.spacing[0]);
  const float sy = static_cast<float>(1.0 / v.spacing[1]);
  const float sz = static_cast<float>(1.0 / v.spacing[2]);
  float maxSq = 0.0f, maxIndexSq = 0.0f, bigIndex = 0.0f, bigWorld = 0.0f;
  for (int z = 0; z < nz_; ++z)
    for (int y = 0; y < ny_; ++y)
      for (int x = 0; x < nx_; ++x) {
        const Gradient g = gradientOf(v, filter, x, y, z);
        const float wx = g.x * sx, wy = g.y * sy, wz = g.z * sz;
        const float m = wx * wx + wy * wy + wz * wz, mi = g.x * g.x + g.y * g.y + g.z * g.z;
        if (m > maxSq && m <= FLT_MAX) maxSq = m; // skips NaN and Inf (next to non-finite voxels)
        if (mi > maxIndexSq && mi <= FLT_MAX) maxIndexSq = mi;
        if (!(mi <= FLT_MAX) || !(m <= FLT_MAX)) { // squares beyond float: the lengths themselves may still fit
          const float l = lengthOf(g.x, g.y, g.z), lw = lengthOf(wx, wy, wz);
          if (l > bigIndex && l <= FLT_MAX) bigIndex = l;
          if (lw > bigWorld && lw <= FLT_MAX) bigWorld = lw;
        }
      }
  maxMagnitude_ = std::max(std::isfinite(maxSq) ? std::sqrt(maxSq) : 0.0f, bigWorld);
  const float maxIndex = std::max(std::sqrt(maxIndexSq), bigIndex);
  decodeScale_ = maxIndex > 0.0f ? static_cast<float>(static_cast<double>(maxIndex) / (255.0 * 255.0 * 127.0)) : 0.0f;
  // Pass 2: packed into BrickedVolume's bricks; the apron repeats the border voxels.
  auto bricks = [](int n) { return std::max(1, (n - 1 + kCells - 1) / kCells); };
  bx_ = bricks(nx_);
  by_ = bricks(ny_);
  bz_ = bricks(nz_);
  b_.assign(static_cast<std::size_t>(bx_) * by_ * bz_ * kVoxels, 0u);
  qx_ = (nx_ + 3) / 4, qy_ = (ny_ + 3) / 4, qz_ = (nz_ + 3) / 4;
  quadMax_.assign(static_cast<std::size_t>(qx_) * qy_ * qz_, 0.0f);
  // The packed magnitude is within maxIndex (1 / 255 + 1 / 255^2) + 0.7% of the true one.
  const float slack = maxIndex * (1.0f / 255.0f + 1.0f / 65025.0f);
  std::uint32_t* out = b_.data();
  for (int bk = 0; bk < bz_; ++bk)
    for (int bj = 0; bj < by_; ++bj)
      for (int bi = 0; bi < bx_; ++bi)
        for (int z = 0; z < kEdge; ++z)
          for (int y = 0; y < kEdge; ++y)
            for (int x = 0; x < kEdge; ++x, ++out) {
              const int vx = std::min(bi * kCells + x, nx_ - 1), vy = std::min(bj * kCells + y, ny_ - 1);
              const int vz = std::min(bk * kCells + z, nz_ - 1);
              const Gradient g = gradientOf(v, filter, vx, vy, vz);
              *out = encode(g.x, g.y, g.z, maxIndex);
              const float m = lengthOf(g.x, g.y, g.z);
              if (m <= FLT_MAX) { // NaN and Inf gradients are stored as flat
                float& q = quadMax_[(static_cast<std::size_t>(vz >> 2) * qy_ + (vy >> 2)) * qx_ + (vx >> 2)];
                q = std::max(q, 1.007f * m + slack);
              }
            }
}

std::vector<float> GradientVolume::blockMaxima(int shift, int blocksX, int blocksY, int blocksZ) const {
  // Block b of 2^shift cells holds voxels [b 2^s, (b + 1) 2^s] per axis: the 4-voxel groups
  // from the one holding its first voxel up to and including the one holding its last (for
  // blocks smaller than a group, a bound over a little more than the block).
  auto first = [shift](int b) { return (b << shift) >> 2; };
  std::vector<float> out(static_cast<std::size_t>(blocksX) * blocksY * blocksZ, 0.0f);
  for (int k = 0; k < blocksZ; ++k)
    for (int j = 0; j < blocksY; ++j)
      for (int i = 0; i < blocksX; ++i) {
        float m = 0.0f;
        for (int c = first(k); c <= std::min(qz_ - 1, first(k + 1)); ++c)
          for (int b = first(j); b <= std::min(qy_ - 1, first(j + 1)); ++b)
            for (int a = first(i); a <= std::min(qx_ - 1, first(i + 1)); ++a)
              m = std::max(m, quadMax_[(static_cast<std::size_t>(c) * qy_ + b) * qx_ + a]);
        out[(static_cast<std::size_t>(k) * blocksY + j) * blocksX + i] = m;
      }
  return out;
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

template <typename T>
Gradient GradientVolume::estimate(const VolumeView<T>& v, GradientFilter filter, int x, int y, int z) {
  return gradientOf(v, filter, x, y, z);
}

template Gradient GradientVolume::estimate(const VolumeView<std::uint8_t>&, GradientFilter, int, int, int);
template Gradient GradientVolume::estimate(const VolumeView<std::int16_t>&, GradientFilter, int, int, int);
template Gradient GradientVolume::estimate(const VolumeView<std::uint16_t>&, GradientFilter, int, int, int);
template Gradient GradientVolume::estimate(const VolumeView<float>&, GradientFilter, int, int, int);
template void GradientVolume::build<std::uint8_t>(const VolumeView<std::uint8_t>&, GradientFilter);
template void GradientVolume::build<std::int16_t>(const VolumeView<std::int16_t>&, GradientFilter);
template void GradientVolume::build<std::uint16_t>(const VolumeView<std::uint16_t>&, GradientFilter);
template void GradientVolume::build<float>(const VolumeView<float>&, GradientFilter);

} // namespace voxlab::core
