#pragma once
// Per-voxel gradients by central differences (Levoy 1988), one-sided at the borders, stored in
// index units (value change per voxel step) so one volume serves any spacing and prop matrix:
// the frame turns them into world-space normals with its normal matrix. Built only when the
// render plan asks for it and cached by the ray caster.
#include <cstdint>
#include <algorithm>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

  bool empty() const { return b_.empty(); }
  std::size_t bytes() const { return b_.size() * sizeof(float); }
  const float* data() const { return b_.data(); } // bricked as BrickedVolume, (x, y, z, 0) per voxel
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  Gradient at(int x, int y, int z) const {
    auto local = [](int i, int bricks, int& b) { // the brick holding voxel i, and i within it
      b = std::min(static_cast<int>(static_cast<unsigned>(i) >> 3), bricks - 1);
      return i - b * kCells;
    };
    int bi, bj, bk;
    const int lx = local(x, bx_, bi), ly = local(y, by_, bj), lz = local(z, bz_, bk);
    const float* p = voxel(bi, bj, bk, lx, ly, lz);
    return {p[0], p[1], p[2]};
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
  // The same per-component lerps in the same order as scalar code would do, four lanes at a
  // time (the fourth is 0), so the same bits. Cells come from cellOf (i <= n-2, or 0 on a
  // one-voxel axis, where the apron repeats the voxel).
  [[gnu::always_inline]] inline Gradient sampleCell(const Cell& c) const {
    const float* p = voxel(static_cast<int>(static_cast<unsigned>(c.i) >> 3), static_cast<int>(static_cast<unsigned>(c.j) >> 3),
                           static_cast<int>(static_cast<unsigned>(c.k) >> 3), c.i & 7, c.j & 7, c.k & 7);
    constexpr int dy = kEdge * 4, dz = kEdge * kEdge * 4;
#if defined(__SSE2__)
    auto lerp = [](__m128 a, __m128 b, __m128 t) { return _mm_add_ps(a, _mm_mul_ps(t, _mm_sub_ps(b, a))); };
    const __m128 fx = _mm_set1_ps(c.fx), fy = _mm_set1_ps(c.fy), fz = _mm_set1_ps(c.fz);
    const __m128 c00 = lerp(_mm_loadu_ps(p), _mm_loadu_ps(p + 4), fx);
    const __m128 c10 = lerp(_mm_loadu_ps(p + dy), _mm_loadu_ps(p + dy + 4), fx);
    const __m128 c01 = lerp(_mm_loadu_ps(p + dz), _mm_loadu_ps(p + dz + 4), fx);
    const __m128 c11 = lerp(_mm_loadu_ps(p + dz + dy), _mm_loadu_ps(p + dz + dy + 4), fx);
    alignas(16) float r[4];
    _mm_store_ps(r, lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz));
    return {r[0], r[1], r[2]};
#else
    Gradient out;
    float* o[3] = {&out.x, &out.y, &out.z};
    for (int a = 0; a < 3; ++a) {
      auto l = [](float u, float w, float t) { return u + t * (w - u); };
      const float c00 = l(p[a], p[4 + a], c.fx), c10 = l(p[dy + a], p[dy + 4 + a], c.fx);
      const float c01 = l(p[dz + a], p[dz + 4 + a], c.fx), c11 = l(p[dz + dy + a], p[dz + dy + 4 + a], c.fx);
      *o[a] = l(l(c00, c10, c.fy), l(c01, c11, c.fy), c.fz);
    }
    return out;
#endif
  }
  Gradient sampleNearest(double x, double y, double z) const;

private:
  static constexpr int kCells = 8, kEdge = 9;                  // as BrickedVolume
  static constexpr std::int64_t kVoxels = kEdge * kEdge * kEdge; // per brick
  const float* voxel(int bi, int bj, int bk, int lx, int ly, int lz) const {
    const std::int64_t brick = (static_cast<std::int64_t>(bk) * by_ + bj) * bx_ + bi;
    return b_.data() + (brick * kVoxels + (static_cast<std::int64_t>(lz) * kEdge + ly) * kEdge + lx) * 4;
  }
  std::vector<float> b_; // bricked, (x, y, z, 0) per voxel
  int nx_ = 0, ny_ = 0, nz_ = 0, bx_ = 0, by_ = 0, bz_ = 0;
  float maxMagnitude_ = 0.0f;
  GradientFilter filter_ = GradientFilter::Central;
};

} // namespace voxlab::core
