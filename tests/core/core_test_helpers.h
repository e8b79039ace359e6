#pragma once
// Small builders shared by the CPU ray-casting tests: volumes filled from a function, rays
// built by hand (index space == world space unless stated), an orthographic camera looking
// down -z over the volume box (and a rotated variant), transfer tables, and a busy scene on a
// two-blob volume for the whole-image tests. Header-only; included by tests/core/test_*.cpp.
#include "core/Math.h"
#include "core/Ray.h"
#include "core/RayCaster.h"
#include "core/RenderParams.h"
#include "core/TransferTable.h"
#include "core/Volume.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace voxlab::core::testing {

// A volume of T held by value, x fastest, with its dims and spacing.
template <typename T> struct Grid {
  int dims[3] = {1, 1, 1};
  double spacing[3] = {1, 1, 1};
  std::vector<T> data;

  Grid(int nx, int ny, int nz) : dims{nx, ny, nz}, data(static_cast<std::size_t>(nx) * ny * nz) {}
  T& at(int x, int y, int z) {
    return data[(static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x];
  }
  VolumeView<T> view() const {
    VolumeView<T> v;
    v.data = data.data();
    v.nx = dims[0];
    v.ny = dims[1];
    v.nz = dims[2];
    for (int i = 0; i < 3; ++i) v.spacing[i] = spacing[i];
    return v;
  }
};

// Fills every voxel with f(x, y, z) evaluated at its index coordinates.
template <typename T, typename F> Grid<T> makeGrid(int nx, int ny, int nz, F f) {
  Grid<T> g(nx, ny, nz);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) g.at(x, y, z) = static_cast<T>(f(x, y, z));
  return g;
}

template <typename T> constexpr ScalarKind kindOf();
template <> constexpr ScalarKind kindOf<std::uint8_t>() { return ScalarKind::UInt8; }
template <> constexpr ScalarKind kindOf<std::int16_t>() { return ScalarKind::Int16; }
template <> constexpr ScalarKind kindOf<std::uint16_t>() { return ScalarKind::UInt16; }
template <> constexpr ScalarKind kindOf<float>() { return ScalarKind::Float32; }

template <typename T> void bind(RayCaster& rc, const Grid<T>& g, std::uint64_t version = 1) {
  rc.setVolume(kindOf<T>(), g.data.data(), g.dims, g.spacing, version);
}

inline Vec3 normalized(Vec3 v) { return v * (1.0 / length(v)); }

// A ray with world == index space (spacing 1, identity placement): origin o, direction d
// (normalised here), clipped to the box of `dims` over t in [t0, t1].
inline Ray makeRay(Vec3 o, Vec3 d, const int dims[3], double t0 = -1e6, double t1 = 1e6) {
  Ray r;
  r.origin = o;
  r.worldOrigin = o;
  r.direction = normalized(d);
  r.worldDirection = r.direction;
  clipToBox(r, dims, t0, t1);
  return r;
}

// Orthographic camera looking down -z at a volume with `dims` and `spacing`, placed with index
// (0,0,0) at the world origin and axis-aligned: world = index * spacing. The view covers the
// box plus `pad` world units on every side; ndc (x, y, z) maps to
// (cx + x hw, cy + y hh, cz - z hd), so ndc z = -1 (near) is above the box.
inline FrameGeometry orthoDownZ(const int dims[3], const double spacing[3], int width, int height,
                                double pad = 1.0) {
  FrameGeometry g;
  double c[3], h[3];
  for (int a = 0; a < 3; ++a) {
    const double extent = (dims[a] - 1) * spacing[a];
    c[a] = 0.5 * extent;
    h[a] = 0.5 * extent + pad;
  }
  const double m[16] = {h[0], 0, 0, c[0], 0, h[1], 0, c[1], 0, 0, -h[2], c[2], 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) g.worldFromNdc.m[i] = m[i];
  g.indexFromWorld = Mat4{};
  g.normalFromIndex = Mat3{};
  for (int a = 0; a < 3; ++a) {
    g.indexFromWorld.m[a * 5] = 1.0 / spacing[a];   // diagonal of the 4x4
    g.normalFromIndex.m[a * 4] = 1.0 / spacing[a]; // (A^-1)^T with A = diag(spacing)
  }
  g.viewportWidth = width;
  g.viewportHeight = height;
  g.worldCenter = {c[0], c[1], c[2]};
  return g;
}

// A table of n entries over [lo, hi] filled with f(value).
template <typename F> TransferTable makeTable(double lo, double hi, int n, F f) {
  std::vector<Rgba> e(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) e[static_cast<std::size_t>(i)] = f(lo + (hi - lo) * i / (n - 1));
  return TransferTable(lo, hi, std::move(e));
}

inline TransferTable constantTable(Rgba c, double lo = 0.0, double hi = 1.0) {
  return TransferTable(lo, hi, {c, c});
}

// Composite parameters with early termination off (an alpha of 1 is the only stop).
inline RenderParams compositeParams(const TransferTable& t, double step) {
  RenderParams p;
  p.front.mode = RenderMode::Composite;
  p.front.transfer = t;
  p.step = step;
  p.earlyTerminationAlpha = 1.0f;
  return p;
}

// Opacity of a path of world length d through a medium whose table opacity is a per unit
// distance u: 1 - (1 - a)^(d / u) = 1 - exp(-sigma d), sigma = -ln(1 - a) / u.
inline double beerLambert(double a, double d, double u = 1.0) {
  const double sigma = -std::log(1.0 - a) / u;
  return 1.0 - std::exp(-sigma * d);
}

inline bool allFinite(const Rgba& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

// The ramp f = x + 2y + 3z on 17^3 voxels (values 0..96, exact in float).
inline double ramp(Vec3 p) { return p.x + 2 * p.y + 3 * p.z; }
inline const Vec3 kRampGrad{1, 2, 3};
inline Grid<float> rampGrid() {
  return makeGrid<float>(17, 17, 17, [](int x, int y, int z) { return x + 2 * y + 3 * z; });
}

// Two soft blobs with some deterministic noise, values roughly 0..1, 32^3 voxels.
inline const Grid<float>& blobs() {
  static const Grid<float> g = [] {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> noise(-0.03f, 0.03f);
    return makeGrid<float>(32, 32, 32, [&](int x, int y, int z) {
      auto blob = [&](double cx, double cy, double cz, double r) {
        const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz);
        return std::exp(-d2 / (r * r));
      };
      return blob(12, 14, 15, 7) + 0.8 * blob(22, 19, 12, 5) + noise(rng);
    });
  }();
  return g;
}

inline Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a.m[i * 4 + k] * b.m[k * 4 + j];
      c.m[i * 4 + j] = s;
    }
  return c;
}

// orthoDownZ for spacing 1, with the volume rotated about its centre by 30 degrees around y
// and 20 around x, so rays cross the voxel grid obliquely.
inline FrameGeometry rotatedView(const int dims[3], int w, int h) {
  const double spacing[3] = {1, 1, 1};
  FrameGeometry g = orthoDownZ(dims, spacing, w, h, 8.0);
  const double deg = 3.14159265358979323846 / 180.0, a = 30.0 * deg, b = 20.0 * deg;
  Mat4 ry, rx, toC, fromC;
  const double rym[16] = {std::cos(a), 0, std::sin(a), 0, 0, 1, 0, 0, -std::sin(a), 0, std::cos(a), 0, 0, 0, 0, 1};
  const double rxm[16] = {1, 0, 0, 0, 0, std::cos(b), -std::sin(b), 0, 0, std::sin(b), std::cos(b), 0, 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) {
    ry.m[i] = rym[i];
    rx.m[i] = rxm[i];
  }
  toC.m[3] = g.worldCenter.x, toC.m[7] = g.worldCenter.y, toC.m[11] = g.worldCenter.z;
  fromC.m[3] = -g.worldCenter.x, fromC.m[7] = -g.worldCenter.y, fromC.m[11] = -g.worldCenter.z;
  const Mat4 r = multiply(rx, ry); // index = C + R (world - C)
  g.indexFromWorld = multiply(toC, multiply(r, fromC));
  // Index -> world linear part A = R^T, so (A^-1)^T = R^T as well.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) g.normalFromIndex.m[i * 3 + j] = r.m[j * 4 + i];
  return g;
}

// A perspective camera at `eye` looking down -z with a vertical field of view of `fovDeg`, its
// near and far planes `n` and `far` world units in front of the eye (OpenGL's projection,
// inverted by hand: world = T(eye) P^-1), index = world.
inline FrameGeometry perspectiveView(int w, int h, Vec3 eye, double fovDeg, double n = 1.0, double far = 500.0) {
  FrameGeometry g;
  const double a = static_cast<double>(w) / h, f = 1.0 / std::tan(0.5 * fovDeg * 3.14159265358979323846 / 180.0);
  const double pinv[16] = {a / f, 0, 0, 0, 0, 1 / f, 0, 0, 0, 0, 0, -1, 0, 0, (n - far) / (2 * far * n), (far + n) / (2 * far * n)};
  Mat4 p, t;
  for (int i = 0; i < 16; ++i) p.m[i] = pinv[i];
  t.m[3] = eye.x, t.m[7] = eye.y, t.m[11] = eye.z;
  g.worldFromNdc = multiply(t, p);
  g.viewportWidth = w;
  g.viewportHeight = h;
  return g;
}

// A scene exercising most of the kernels: a cut plane through the middle, shaded composite in
// front and shaded Levoy behind.
inline RenderParams busyScene() {
  RenderParams p;
  p.front.mode = RenderMode::Composite;
  p.front.lighting.shade = true;
  p.front.transfer = makeTable(0.0, 1.0, 256, [](double v) {
    return Rgba{static_cast<float>(v), 0.5f, static_cast<float>(1 - v), v > 0.3 ? static_cast<float>(0.4 * v) : 0.0f};
  });
  p.back.mode = RenderMode::Levoy;
  p.back.lighting.shade = true;
  p.back.levoy.baseIntensity = 0.6f;
  p.back.levoy.radius = 0.3f;
  p.plane.enabled = true;
  p.plane.point = {15.5, 15.5, 15.5};
  p.plane.normal = {0.3, 1.0, 0.2};
  p.step = 0.5;
  return p;
}

// The whole view of `g` under `p`, on the packet path (simd) or the scalar one.
template <typename T>
std::vector<std::uint8_t> renderImage(const Grid<T>& g, RenderParams p, bool simd, const FrameGeometry& view) {
  RayCaster rc;
  bind(rc, g);
  p.simdKernels = simd;
  rc.prepare(p, view);
  std::vector<std::uint8_t> img(static_cast<std::size_t>(view.viewportWidth) * view.viewportHeight * 4, 0);
  rc.renderTile(0, 0, view.viewportWidth, view.viewportHeight, img.data(), view.viewportWidth);
  return img;
}

inline std::vector<std::uint8_t> renderWhole(const RayCaster& rc, int w, int h) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h * 4, 0);
  rc.renderTile(0, 0, w, h, img.data(), w);
  return img;
}

inline std::size_t coveredPixels(const std::vector<std::uint8_t>& img) {
  std::size_t n = 0;
  for (std::size_t i = 3; i < img.size(); i += 4) n += img[i] != 0;
  return n;
}

} // namespace voxlab::core::testing
