#pragma once
// Reconstruction of the scalar field at continuous index-space positions. Positions outside
// [0, n-1] clamp to the border (rays are clipped to the box first, so this only absorbs
// rounding). Both samplers are header-only templates so the integrators inline them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "core/Volume.h"

namespace voxlab::core {

// Splits a coordinate into a clamped cell index and the fraction within the cell, handling
// one-voxel axes (n == 1) and NaN positions (treated as 0).
[[gnu::always_inline]] inline void cellOf(double p, int n, int& i, float& f) {
  const double hi = static_cast<double>(n - 1);
  p = p > 0.0 ? (p < hi ? p : hi) : 0.0; // also maps NaN to 0
  i = static_cast<int>(p);
  if (i >= n - 1) {
    i = n > 1 ? n - 2 : 0;
  }
  f = n > 1 ? static_cast<float>(p - i) : 0.0f;
}

// A gradient in index units (value change per voxel step).
struct Gradient {
  float x = 0, y = 0, z = 0;
};

// The exact gradient of trilinear interpolation within a cell from its corners c[x + 2y + 4z]:
// per axis, the corner differences along it, interpolated across the other two.
[[gnu::always_inline]] inline Gradient trilinearDerivative(const float c[8], float fx, float fy, float fz) {
  auto l = [](float a, float b, float t) { return a + t * (b - a); };
  return {l(l(c[1] - c[0], c[3] - c[2], fy), l(c[5] - c[4], c[7] - c[6], fy), fz),
          l(l(c[2] - c[0], c[3] - c[1], fx), l(c[6] - c[4], c[7] - c[5], fx), fz),
          l(l(c[4] - c[0], c[5] - c[1], fx), l(c[6] - c[2], c[7] - c[3], fx), fy)};
}

// Where a position falls: the cell's first voxel and the fractions within it. Integrators
// locate once per sample and reuse the cell for the value, the gradient and the brick test.
struct Cell {
  int i = 0, j = 0, k = 0;
  float fx = 0, fy = 0, fz = 0;
};

// Single-precision variant for the tight projection loops: positions below 2^16 keep a
// resolution finer than 1/128 voxel, far below what trilinear weights can show.
[[gnu::always_inline]] inline void cellOf(float p, int n, int& i, float& f) {
  const float hi = static_cast<float>(n - 1);
  p = p > 0.0f ? (p < hi ? p : hi) : 0.0f;
  i = static_cast<int>(p);
  if (i >= n - 1) {
    i = n > 1 ? n - 2 : 0;
  }
  f = n > 1 ? p - static_cast<float>(i) : 0.0f;
}

template <typename T> struct NearestSampler {
  using Scalar = T;
  static constexpr bool kMayBeNaN = std::is_floating_point_v<T>;
  VolumeView<T> v;

  [[gnu::always_inline]] inline Cell locate(double x, double y, double z) const {
    auto idx = [](double p, int n) {
      const int i = static_cast<int>(std::floor(p + 0.5));
      return std::clamp(i, 0, n - 1);
    };
    return {idx(x, v.nx), idx(y, v.ny), idx(z, v.nz), 0.0f, 0.0f, 0.0f};
  }
  [[gnu::always_inline]] inline float value(const Cell& c) const {
    return static_cast<float>(v.at(c.i, c.j, c.k));
  }

  float operator()(double x, double y, double z) const {
    auto idx = [](double p, int n) {
      const int i = static_cast<int>(std::floor(p + 0.5));
      return std::clamp(i, 0, n - 1);
    };
    return static_cast<float>(v.at(idx(x, v.nx), idx(y, v.ny), idx(z, v.nz)));
  }
};

template <typename T> struct TrilinearSampler {
  using Scalar = T;
  static constexpr bool kMayBeNaN = std::is_floating_point_v<T>;
  VolumeView<T> v;
  // Neighbour offsets, 0 along one-voxel axes so those never read past the data.
  std::int64_t dx = 0, dy = 0, dz = 0;

  TrilinearSampler() = default;
  explicit TrilinearSampler(const VolumeView<T>& view) { bind(view); }
  void bind(const VolumeView<T>& view) {
    v = view;
    dx = v.nx > 1 ? 1 : 0;
    dy = v.ny > 1 ? v.strideY() : 0;
    dz = v.nz > 1 ? v.strideZ() : 0;
  }

  [[gnu::always_inline]] inline Cell locate(double x, double y, double z) const {
    Cell c;
    cellOf(x, v.nx, c.i, c.fx);
    cellOf(y, v.ny, c.j, c.fy);
    cellOf(z, v.nz, c.k, c.fz);
    return c;
  }
  [[gnu::always_inline]] inline float operator()(double x, double y, double z) const {
    return value(locate(x, y, z));
  }
  [[gnu::always_inline]] inline float value(const Cell& c) const {
    const float fx = c.fx, fy = c.fy, fz = c.fz;
    const T* p = v.data + v.offset(c.i, c.j, c.k);
    const float c000 = static_cast<float>(p[0]), c100 = static_cast<float>(p[dx]);
    const float c010 = static_cast<float>(p[dy]), c110 = static_cast<float>(p[dy + dx]);
    const float c001 = static_cast<float>(p[dz]), c101 = static_cast<float>(p[dz + dx]);
    const float c011 = static_cast<float>(p[dz + dy]), c111 = static_cast<float>(p[dz + dy + dx]);
    const float c00 = c000 + fx * (c100 - c000), c10 = c010 + fx * (c110 - c010);
    const float c01 = c001 + fx * (c101 - c001), c11 = c011 + fx * (c111 - c011);
    const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
    return c0 + fz * (c1 - c0);
  }
  // The gradient of value() at the cell's fractions (GradientFilter::FilterDerivative).
  Gradient derivative(const Cell& c) const {
    const T* p = v.data + v.offset(c.i, c.j, c.k);
    const float k[8] = {static_cast<float>(p[0]),       static_cast<float>(p[dx]),
                        static_cast<float>(p[dy]),      static_cast<float>(p[dy + dx]),
                        static_cast<float>(p[dz]),      static_cast<float>(p[dz + dx]),
                        static_cast<float>(p[dz + dy]), static_cast<float>(p[dz + dy + dx])};
    return trilinearDerivative(k, c.fx, c.fy, c.fz);
  }
};

} // namespace voxlab::core
