#include "core/NormalError.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/GradientVolume.h"

namespace voxlab::core {

const char* normalEstimatorName(NormalEstimator e) {
  switch (e) {
  case NormalEstimator::Central: return "central differences";
  case NormalEstimator::CentralPacked: return "central differences, packed (as rendered)";
  case NormalEstimator::Sobel: return "Sobel";
  case NormalEstimator::SobelPacked: return "Sobel, packed (as rendered)";
  case NormalEstimator::TrilinearDerivative: return "trilinear's derivative";
  case NormalEstimator::BSplineDerivative: return "cubic B-spline's derivative";
  }
  return "?";
}

Vec3 fieldGradient(AnalyticFieldKind kind, Vec3 p) {
  constexpr double h = 1e-4;
  auto d = [&](Vec3 e) {
    auto f = [&](double s) { return evaluateField(kind, p.x + s * e.x, p.y + s * e.y, p.z + s * e.z); };
    return (8.0 * (f(h) - f(-h)) - (f(2 * h) - f(-2 * h))) / (12.0 * h);
  };
  return {d({1, 0, 0}), d({0, 1, 0}), d({0, 0, 1})};
}

namespace {
struct Grid {
  std::vector<float> v;
  int n = 0;
  VolumeView<float> view() const { return {v.data(), n, n, n}; }
  double at(int x, int y, int z) const {
    auto c = [&](int i) { return std::clamp(i, 0, n - 1); };
    return v[(static_cast<std::size_t>(c(z)) * n + c(y)) * n + c(x)];
  }
};

// Trilinear interpolation of per-voxel vectors g(x, y, z).
template <typename F> Vec3 lerpVoxels(const F& g, double x, double y, double z) {
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y)), k = static_cast<int>(std::floor(z));
  const double fx = x - i, fy = y - j, fz = z - k;
  Vec3 out{0, 0, 0};
  for (int c = 0; c < 8; ++c) {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
    out = out + g(i + dx, j + dy, k + dz) * w;
  }
  return out;
}

void bsplineWeights(double t, double w[4], double dw[4]) {
  const double s = 1.0 - t;
  w[0] = s * s * s / 6.0;
  w[1] = (3.0 * t * t * t - 6.0 * t * t + 4.0) / 6.0;
  w[2] = (-3.0 * t * t * t + 3.0 * t * t + 3.0 * t + 1.0) / 6.0;
  w[3] = t * t * t / 6.0;
  dw[0] = -0.5 * s * s;
  dw[1] = 1.5 * t * t - 2.0 * t;
  dw[2] = -1.5 * t * t + t + 0.5;
  dw[3] = 0.5 * t * t;
}

Vec3 estimate(const Grid& g, const GradientVolume* packed, NormalEstimator e, double x, double y, double z) {
  const VolumeView<float> view = g.view();
  switch (e) {
  case NormalEstimator::Central:
  case NormalEstimator::Sobel: {
    const GradientFilter f = e == NormalEstimator::Central ? GradientFilter::Central : GradientFilter::Sobel;
    return lerpVoxels([&](int i, int j, int k) {
      const Gradient q = GradientVolume::estimate(view, f, i, j, k);
      return Vec3{q.x, q.y, q.z};
    }, x, y, z);
  }
  case NormalEstimator::CentralPacked:
  case NormalEstimator::SobelPacked: {
    const Gradient q = packed->sampleLinear(x, y, z);
    return {q.x, q.y, q.z};
  }
  case NormalEstimator::TrilinearDerivative: {
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y)), k = static_cast<int>(std::floor(z));
    const double fx = x - i, fy = y - j, fz = z - k;
    Vec3 out{0, 0, 0};
    for (int c = 0; c < 8; ++c) {
      const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
      const double v = g.at(i + dx, j + dy, k + dz);
      const double wx = dx ? fx : 1 - fx, wy = dy ? fy : 1 - fy, wz = dz ? fz : 1 - fz;
      out.x += v * (dx ? 1 : -1) * wy * wz;
      out.y += v * wx * (dy ? 1 : -1) * wz;
      out.z += v * wx * wy * (dz ? 1 : -1);
    }
    return out;
  }
  case NormalEstimator::BSplineDerivative: {
    const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y)), k = static_cast<int>(std::floor(z));
    double wx[4], wy[4], wz[4], dx[4], dy[4], dz[4];
    bsplineWeights(x - i, wx, dx);
    bsplineWeights(y - j, wy, dy);
    bsplineWeights(z - k, wz, dz);
    Vec3 out{0, 0, 0};
    for (int c = 0; c < 4; ++c)
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) {
          const double v = g.at(i - 1 + a, j - 1 + b, k - 1 + c);
          out.x += v * dx[a] * wy[b] * wz[c];
          out.y += v * wx[a] * dy[b] * wz[c];
          out.z += v * wx[a] * wy[b] * dz[c];
        }
    return out;
  }
  }
  return {0, 0, 0};
}
} // namespace

NormalErrorStats measureNormalError(AnalyticFieldKind kind, int n, NormalEstimator estimator, int points,
                                    double minFraction, std::uint32_t seed) {
  NormalErrorStats stats;
  if (n < 8 || points < 1) return stats;
  Grid g;
  g.n = n;
  sampleField(kind, n, n, n, g.v);
  GradientVolume packed;
  if (estimator == NormalEstimator::CentralPacked) packed.build(g.view(), GradientFilter::Central);
  if (estimator == NormalEstimator::SobelPacked) packed.build(g.view(), GradientFilter::Sobel);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(2.0, n - 3.0);
  struct Point {
    Vec3 index, truth;
    double magnitude;
  };
  std::vector<Point> sampled(static_cast<std::size_t>(points));
  double strongest = 0.0;
  const double toField = 2.0 / (n - 1); // index -> [-1, 1]
  for (Point& p : sampled) {
    p.index = {u(rng), u(rng), u(rng)};
    p.truth = fieldGradient(kind, {-1 + p.index.x * toField, -1 + p.index.y * toField, -1 + p.index.z * toField});
    p.magnitude = length(p.truth);
    strongest = std::max(strongest, p.magnitude);
  }
  std::vector<double> angles;
  angles.reserve(sampled.size());
  for (const Point& p : sampled) {
    if (!(p.magnitude >= minFraction * strongest) || !(p.magnitude > 0.0)) continue;
    const Vec3 e = estimate(g, &packed, estimator, p.index.x, p.index.y, p.index.z);
    const double le = length(e);
    const double c = le > 0.0 ? std::clamp(dot(e, p.truth) / (le * p.magnitude), -1.0, 1.0) : -1.0;
    angles.push_back(std::acos(c) * 180.0 / M_PI);
  }
  stats.points = static_cast<int>(angles.size());
  if (angles.empty()) return stats;
  double sum = 0.0;
  for (double a : angles) sum += a;
  stats.meanDeg = sum / angles.size();
  std::sort(angles.begin(), angles.end());
  stats.maxDeg = angles.back();
  stats.p95Deg = angles[std::min(angles.size() - 1, static_cast<std::size_t>(0.95 * angles.size()))];
  return stats;
}

} // namespace voxlab::core
