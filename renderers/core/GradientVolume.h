#pragma once
// Per-voxel gradients by central differences (Levoy 1988), one-sided at the borders, or the 3D
// Sobel operator, in index units (value change per voxel step) so one volume serves any spacing
// and prop matrix: the frame turns them into world-space normals with its normal matrix. Built
// only when the render plan asks for it and cached by the ray caster.
//
// Stored packed, four bytes per voxel in BrickedVolume's bricks (so a cell's corners are one
// gather each): the gradient's direction as three signed bytes (x 127) and its magnitude as a
// byte m with |g| = (m / 255)^2 * max|g| (the square root spends the byte's resolution on small
// gradients, where Levoy's weighting and the flat-region test look). Direction error: at most
// 0.45 degrees per voxel, measured in the tests; VTK's fixed-point mapper spends three bytes.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/BrickedVolume.h"
#include "core/Math.h"
#include "core/RenderParams.h"
#include "core/Sampler.h"
#include "core/Volume.h"

namespace voxlab::core {

class GradientVolume {
public:
  static constexpr int kShift = BrickedVolume<std::uint8_t>::kShift; // the same bricks
  static constexpr int kCells = 1 << kShift, kEdge = kCells + 1;
  static constexpr std::int64_t kVoxels = kEdge * kEdge * kEdge; // per brick

  template <typename T> void build(const VolumeView<T>& v, GradientFilter filter = GradientFilter::Central);
  // The estimator itself at voxel (x, y, z), before packing: what build() stores, to within
  // the packing's error.
  template <typename T> static Gradient estimate(const VolumeView<T>& v, GradientFilter filter, int x, int y, int z);
  GradientFilter filter() const { return filter_; }

  bool empty() const { return b_.empty(); }
  std::size_t bytes() const { return b_.size() * sizeof(std::uint32_t); }
  const std::uint32_t* data() const { return b_.data(); } // bricked as BrickedVolume
  // Decoding: component = signed byte * (m * m * decodeScale()).
  float decodeScale() const { return decodeScale_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }

  static std::uint32_t encode(float x, float y, float z, float maxMagnitude);
  static Gradient decode(std::uint32_t w, float scale) {
    const float m = static_cast<float>(w >> 24), s = m * m * scale;
    return {static_cast<float>(static_cast<std::int8_t>(w & 0xFF)) * s,
            static_cast<float>(static_cast<std::int8_t>((w >> 8) & 0xFF)) * s,
            static_cast<float>(static_cast<std::int8_t>((w >> 16) & 0xFF)) * s};
  }

  Gradient at(int x, int y, int z) const {
    auto local = [](int i, int bricks, int& b) { // the brick holding voxel i, and i within it
      b = std::min(static_cast<int>(static_cast<unsigned>(i) >> kShift), bricks - 1);
      return i - b * kCells;
    };
    int bi, bj, bk;
    const int lx = local(x, bx_, bi), ly = local(y, by_, bj), lz = local(z, bz_, bk);
    return decode(*voxel(bi, bj, bk, lx, ly, lz), decodeScale_);
  }
  // Largest world-space gradient magnitude (index gradient divided by spacing) before packing;
  // 0 for a constant volume.
  float maxWorldMagnitude() const { return maxMagnitude_; }
  // Largest magnitude of normalFromIndex * g over all (packed) voxels: the maximum under a
  // camera or prop transform that also scales or shears (one pass over the volume).
  float maxMagnitude(const Mat3& normalFromIndex) const;

  // Trilinear interpolation of the decoded gradients at an index-space position.
  [[gnu::always_inline]] inline Gradient sampleLinear(double x, double y, double z) const {
    Cell c;
    cellOf(x, nx_, c.i, c.fx);
    cellOf(y, ny_, c.j, c.fy);
    cellOf(z, nz_, c.k, c.fz);
    return sampleCell(c);
  }
  // Trilinear interpolation within a cell located by the scalar sampler (same grid), in the
  // order the SIMD kernels use (x, then y, then z lerps of the decoded corners).
  [[gnu::always_inline]] inline Gradient sampleCell(const Cell& c) const {
    Gradient g[8];
    corners(c, g);
    auto l = [](float u, float w, float t) { return u + t * (w - u); };
    auto axis = [&](float Gradient::*a) {
      const float c00 = l(g[0].*a, g[1].*a, c.fx), c10 = l(g[2].*a, g[3].*a, c.fx);
      const float c01 = l(g[4].*a, g[5].*a, c.fx), c11 = l(g[6].*a, g[7].*a, c.fx);
      return l(l(c00, c10, c.fy), l(c01, c11, c.fy), c.fz);
    };
    return {axis(&Gradient::x), axis(&Gradient::y), axis(&Gradient::z)};
  }
  Gradient sampleNearest(double x, double y, double z) const;
  // The decoded gradients at the cell's 8 corners, c[x + 2y + 4z] (shading at the voxels).
  [[gnu::always_inline]] inline void corners(const Cell& c, Gradient out[8]) const {
    constexpr unsigned mask = kCells - 1;
    const std::uint32_t* p = voxel(static_cast<int>(static_cast<unsigned>(c.i) >> kShift),
                                   static_cast<int>(static_cast<unsigned>(c.j) >> kShift),
                                   static_cast<int>(static_cast<unsigned>(c.k) >> kShift), static_cast<int>(c.i & mask),
                                   static_cast<int>(c.j & mask), static_cast<int>(c.k & mask));
    constexpr int dy = kEdge, dz = kEdge * kEdge;
    const int off[8] = {0, 1, dy, dy + 1, dz, dz + 1, dz + dy, dz + dy + 1};
    for (int k = 0; k < 8; ++k) out[k] = decode(p[off[k]], decodeScale_);
  }

  // For Levoy's empty-space test: per block of 2^shift cells (shift 2, 3, 5: BrickGrid's fine,
  // brick and macro levels, with their indexing), an upper bound of the packed gradients'
  // index-space magnitude over the block's voxels (its cells' corners).
  std::vector<float> blockMaxima(int shift, int blocksX, int blocksY, int blocksZ) const;
  // The same bound for the cell whose lowest corner is voxel (x, y, z) (its 8 corners).
  float cellBound(int x, int y, int z) const {
    float m = 0.0f;
    for (int c = z >> 2; c <= std::min(qz_ - 1, (z + 1) >> 2); ++c)
      for (int b = y >> 2; b <= std::min(qy_ - 1, (y + 1) >> 2); ++b)
        for (int a = x >> 2; a <= std::min(qx_ - 1, (x + 1) >> 2); ++a)
          m = std::max(m, quadMax_[(static_cast<std::size_t>(c) * qy_ + b) * qx_ + a]);
    return m;
  }

private:
  const std::uint32_t* voxel(int bi, int bj, int bk, int lx, int ly, int lz) const {
    const std::int64_t brick = (static_cast<std::int64_t>(bk) * by_ + bj) * bx_ + bi;
    return b_.data() + brick * kVoxels + (static_cast<std::int64_t>(lz) * kEdge + ly) * kEdge + lx;
  }
  std::vector<std::uint32_t> b_; // bricked, packed (x, y, z direction bytes, magnitude byte)
  // Largest magnitude per 4^3 voxels [4i, 4i + 4) per axis, rounded up past the packing's error.
  std::vector<float> quadMax_;
  int qx_ = 0, qy_ = 0, qz_ = 0;
  int nx_ = 0, ny_ = 0, nz_ = 0, bx_ = 0, by_ = 0, bz_ = 0;
  float maxMagnitude_ = 0.0f, decodeScale_ = 0.0f;
  GradientFilter filter_ = GradientFilter::Central;
};

} // namespace voxlab::core
