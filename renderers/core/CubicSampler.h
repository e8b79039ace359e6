#pragma once
// Tricubic reconstruction for the accuracy study: 4x4x4 taps, separable weights, border voxels
// repeated past the edges. Two kernels (Mitchell & Netravali's BC family):
//  - uniform cubic B-spline (B = 1, C = 0): C2-smooth, non-negative weights, approximating (it
//    blurs the samples but reproduces every polynomial of degree <= 1 exactly);
//  - Catmull-Rom (B = 0, C = 1/2): interpolating, reproduces polynomials of degree <= 2, can
//    overshoot the voxel range near edges.
// Neither is bounded by a brick's min/max the way trilinear is (the taps reach one voxel past
// the cell, and Catmull-Rom overshoots), so the ray caster does not skip empty space with them.
#include <cmath>
#include <type_traits>

#include "core/Sampler.h"
#include "core/Volume.h"

namespace voxlab::core {

enum class CubicKernel { BSpline, CatmullRom };

// Weights of the taps at offsets -1, 0, 1, 2 for a fraction t in [0, 1].
template <CubicKernel K> inline void cubicWeights(float t, float w[4]) {
  const float t2 = t * t, t3 = t2 * t;
  if constexpr (K == CubicKernel::BSpline) {
    const float s = 1.0f - t;
    w[0] = s * s * s / 6.0f;
    w[1] = (3.0f * t3 - 6.0f * t2 + 4.0f) / 6.0f;
    w[2] = (-3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f) / 6.0f;
    w[3] = t3 / 6.0f;
  } else {
    w[0] = 0.5f * (-t3 + 2.0f * t2 - t);
    w[1] = 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f);
    w[2] = 0.5f * (-3.0f * t3 + 4.0f * t2 + t);
    w[3] = 0.5f * (t3 - t2);
  }
}

// The weights' derivatives with respect to t, for the filter's exact gradient.
template <CubicKernel K> inline void cubicWeightDerivatives(float t, float d[4]) {
  const float t2 = t * t;
  if constexpr (K == CubicKernel::BSpline) {
    const float s = 1.0f - t;
    d[0] = -0.5f * s * s;
    d[1] = 1.5f * t2 - 2.0f * t;
    d[2] = -1.5f * t2 + t + 0.5f;
    d[3] = 0.5f * t2;
  } else {
    d[0] = 0.5f * (-3.0f * t2 + 4.0f * t - 1.0f);
    d[1] = 0.5f * (9.0f * t2 - 10.0f * t);
    d[2] = 0.5f * (-9.0f * t2 + 8.0f * t + 1.0f);
    d[3] = 0.5f * (3.0f * t2 - 2.0f * t);
  }
}

template <typename T, CubicKernel K> struct CubicSampler {
  using Scalar = T;
  static constexpr bool kMayBeNaN = std::is_floating_point_v<T>;
  VolumeView<T> v;

  // The same cell as trilinear sampling (so gradients and brick lookups line up).
  Cell locate(double x, double y, double z) const {
    Cell c;
    cellOf(x, v.nx, c.i, c.fx);
    cellOf(y, v.ny, c.j, c.fy);
    cellOf(z, v.nz, c.k, c.fz);
    return c;
  }
  float operator()(double x, double y, double z) const { return value(locate(x, y, z)); }
  float value(const Cell& c) const {
    float wx[4], wy[4], wz[4];
    cubicWeights<K>(c.fx, wx);
    cubicWeights<K>(c.fy, wy);
    cubicWeights<K>(c.fz, wz);
    int ix[4], iy[4], iz[4];
    for (int t = 0; t < 4; ++t) {
      ix[t] = clampIndex(c.i - 1 + t, v.nx);
      iy[t] = clampIndex(c.j - 1 + t, v.ny);
      iz[t] = clampIndex(c.k - 1 + t, v.nz);
    }
    float sum = 0.0f;
    for (int z = 0; z < 4; ++z) {
      float plane = 0.0f;
      for (int y = 0; y < 4; ++y) {
        const T* row = v.data + v.offset(0, iy[y], iz[z]);
        float line = 0.0f;
        for (int x = 0; x < 4; ++x) line += wx[x] * static_cast<float>(row[ix[x]]);
        plane += wy[y] * line;
      }
      sum += wz[z] * plane;
    }
    return sum;
  }
  // The gradient of value() at the cell's fractions (GradientFilter::FilterDerivative).
  Gradient derivative(const Cell& c) const {
    float wx[4], wy[4], wz[4], dx[4], dy[4], dz[4];
    cubicWeights<K>(c.fx, wx);
    cubicWeights<K>(c.fy, wy);
    cubicWeights<K>(c.fz, wz);
    cubicWeightDerivatives<K>(c.fx, dx);
    cubicWeightDerivatives<K>(c.fy, dy);
    cubicWeightDerivatives<K>(c.fz, dz);
    Gradient g;
    for (int z = 0; z < 4; ++z) {
      const int iz = clampIndex(c.k - 1 + z, v.nz);
      for (int y = 0; y < 4; ++y) {
        const T* row = v.data + v.offset(0, clampIndex(c.j - 1 + y, v.ny), iz);
        float line = 0.0f, lineD = 0.0f;
        for (int x = 0; x < 4; ++x) {
          const float s = static_cast<float>(row[clampIndex(c.i - 1 + x, v.nx)]);
          line += wx[x] * s;
          lineD += dx[x] * s;
        }
        g.x += lineD * wy[y] * wz[z];
        g.y += line * dy[y] * wz[z];
        g.z += line * wy[y] * dz[z];
      }
    }
    return g;
  }

private:
  static int clampIndex(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }
};

} // namespace voxlab::core
