#include "core/ReferenceRender.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "core/RenderPlan.h"
#include "core/Shading.h"

namespace voxlab::core {
namespace {

struct AccumD {
  double r = 0, g = 0, b = 0, a = 0;
  void under(double cr, double cg, double cb, double ca) {
    const double w = 1.0 - a;
    r += w * cr;
    g += w * cg;
    b += w * cb;
    a += w * ca;
  }
};
constexpr double kOpaque = 1.0 - 1e-6;

// Catmull-Rom in double over the voxels, border voxels repeated.
template <typename T> struct CatmullRomD {
  const VolumeView<T>* v;
  static void weights(double t, double w[4]) {
    const double t2 = t * t, t3 = t2 * t;
    w[0] = 0.5 * (-t3 + 2 * t2 - t);
    w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
    w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
    w[3] = 0.5 * (t3 - t2);
  }
  static void split(double p, int n, int& i, double& f) {
    const double hi = n - 1;
    p = p > 0 ? (p < hi ? p : hi) : 0; // NaN -> 0
    i = std::min(static_cast<int>(p), std::max(0, n - 2));
    f = n > 1 ? p - i : 0.0;
  }
  double operator()(double x, double y, double z) const {
    int i, j, k;
    double fx, fy, fz, wx[4], wy[4], wz[4];
    split(x, v->nx, i, fx);
    split(y, v->ny, j, fy);
    split(z, v->nz, k, fz);
    weights(fx, wx);
    weights(fy, wy);
    weights(fz, wz);
    auto c = [](int q, int n) { return q < 0 ? 0 : (q >= n ? n - 1 : q); };
    double sum = 0;
    for (int c2 = 0; c2 < 4; ++c2) {
      double plane = 0;
      for (int b = 0; b < 4; ++b) {
        const T* row = v->data + v->offset(0, c(j - 1 + b, v->ny), c(k - 1 + c2, v->nz));
        double line = 0;
        for (int a = 0; a < 4; ++a) line += wx[a] * static_cast<double>(row[c(i - 1 + a, v->nx)]);
        plane += wy[b] * line;
      }
      sum += wz[c2] * plane;
    }
    return sum;
  }
};

struct RgbaD {
  double r, g, b, a;
};

// The transfer table as a piecewise-linear function of the value.
RgbaD transferAt(const TransferTable& t, double v) {
  const auto& e = t.entries();
  if (e.size() < 2 || !(t.hi() > t.lo())) return {e[0].r, e[0].g, e[0].b, e[0].a};
  double x = (v - t.lo()) / (t.hi() - t.lo()) * static_cast<double>(e.size() - 1);
  x = x > 0 ? (x < static_cast<double>(e.size() - 1) ? x : static_cast<double>(e.size() - 1)) : 0;
  const std::size_t i = std::min(static_cast<std::size_t>(x), e.size() - 2);
  const double f = x - static_cast<double>(i);
  const Rgba& a = e[i];
  const Rgba& b = e[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), a.a + f * (b.a - a.a)};
}

template <class F> struct Integrator {
  const F& field;
  const RenderParams& p;
  const FrameGeometry& g;
  Vec3 lightDir; // unit, towards the light: the camera axis reversed (a directional headlight)
  double step;
  double levoyMax;

  double at(const Ray& r, double t) const {
    const Vec3 q = r.at(t);
    return field(q.x, q.y, q.z);
  }
  Vec3 worldGradient(Vec3 q) const { // derivative of the reconstructed field, index -> world
    const double h = 1e-3;
    const Vec3 gi{(field(q.x + h, q.y, q.z) - field(q.x - h, q.y, q.z)) / (2 * h),
                  (field(q.x, q.y + h, q.z) - field(q.x, q.y - h, q.z)) / (2 * h),
                  (field(q.x, q.y, q.z + h) - field(q.x, q.y, q.z - h)) / (2 * h)};
    return g.normalFromIndex * gi;
  }
  void shade(const SideParams& s, const Ray& r, Vec3 q, double& cr, double& cg, double& cb) const {
    if (!(s.lighting.shade && modeCanShade(s.mode))) return;
    const Rgb c = shadeBlinnPhong(s.lighting, worldGradient(q), lightDir, r.worldDirection * -1.0,
                                  Rgb{static_cast<float>(cr), static_cast<float>(cg), static_cast<float>(cb)});
    cr = c.r, cg = c.g, cb = c.b;
  }

  void segment(const SideParams& s, const Ray& r, double t0, double t1, AccumD& acc) const {
    if (!(t1 > t0)) {
      if (s.mode != RenderMode::Slicer) return;
    }
    switch (s.mode) {
    case RenderMode::Slicer: slicer(s, r, t0, t1, acc); return;
    case RenderMode::Mip:
    case RenderMode::MinIp: projection(s, r, t0, t1, acc); return;
    case RenderMode::Isosurface: iso(s, r, t0, t1, acc); return;
    case RenderMode::Composite:
    case RenderMode::Levoy: composite(s, r, t0, t1, acc); return;
    }
  }

  void composite(const SideParams& s, const Ray& r, double t0, double t1, AccumD& acc) const {
    const long long n = static_cast<long long>(std::ceil((t1 - t0) / step));
    const double h = (t1 - t0) / static_cast<double>(std::max(1LL, n)); // equal steps ending at t1
    const double exponent = h / p.unitDistance;
    for (long long k = 0; k < n && acc.a < kOpaque; ++k) {
      const double t = t0 + (static_cast<double>(k) + 0.5) * h;
      const Vec3 q = r.at(t);
      const double v = field(q.x, q.y, q.z);
      if (std::isnan(v)) continue;
      double cr, cg, cb, a;
      if (s.mode == RenderMode::Composite) {
        const RgbaD e = transferAt(s.transfer, v);
        cr = e.r, cg = e.g, cb = e.b, a = e.a;
      } else {
        a = levoyOpacity(s.levoy, static_cast<float>(v), static_cast<float>(length(worldGradient(q))),
                         static_cast<float>(levoyMax));
        cr = s.levoy.color.r, cg = s.levoy.color.g, cb = s.levoy.color.b;
      }
      if (!(a > 0)) continue;
      const double alpha = a >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - a, exponent);
      shade(s, r, q, cr, cg, cb);
      acc.under(cr * alpha, cg * alpha, cb * alpha, alpha);
    }
  }

  void projection(const SideParams& s, const Ray& r, double t0, double t1, AccumD& acc) const {
    const bool max = s.mode == RenderMode::Mip;
    const long long n = static_cast<long long>(std::ceil((t1 - t0) / step));
    double best = max ? -INFINITY : INFINITY;
    for (long long k = 0; k <= n; ++k) {
      const double v = at(r, k == n ? t1 : t0 + static_cast<double>(k) * step);
      if (max ? v > best : v < best) best = v;
    }
    if (!std::isfinite(best)) return;
    const RgbaD e = transferAt(s.transfer, best);
    acc.under(e.r * e.a, e.g * e.a, e.b * e.a, e.a);
  }

  void iso(const SideParams& s, const Ray& r, double t0, double t1, AccumD& acc) const {
    const double iv = s.iso.value;
    const long long n = static_cast<long long>(std::ceil((t1 - t0) / step));
    double ta = t0, fa = at(r, t0) - iv;
    for (long long k = 1; k <= n; ++k) {
      const double tb = k == n ? t1 : t0 + static_cast<double>(k) * step;
      const double fb = at(r, tb) - iv;
      double tHit = NAN;
      if (fa == 0.0) {
        tHit = ta;
      } else if (!std::isnan(fa) && !std::isnan(fb) && (fa < 0) != (fb < 0) && fb != 0.0) {
        double a = ta, b = tb, fa2 = fa;
        for (int it = 0; it < 60 && b - a > 1e-12; ++it) {
          const double m = 0.5 * (a + b), fm = at(r, m) - iv;
          if ((fm < 0) == (fa2 < 0)) {
            a = m;
            fa2 = fm;
          } else {
            b = m;
          }
        }
        tHit = 0.5 * (a + b);
      } else if (fb == 0.0 && !std::isnan(fa)) {
        tHit = tb;
      }
      if (!std::isnan(tHit)) {
        double cr = s.iso.r, cg = s.iso.g, cb = s.iso.b;
        shade(s, r, r.at(tHit), cr, cg, cb);
        acc.under(cr, cg, cb, 1.0);
        return;
      }
      ta = tb;
      fa = fb;
    }
  }

  void slicer(const SideParams& s, const Ray& r, double t0, double t1, AccumD& acc) const {
    const Ray centre = subpixelRay(g, 0.5 * g.viewportWidth - g.originX, 0.5 * g.viewportHeight - g.originY,
                                   dimsOf());
    const Vec3 n = centre.worldDirection;
    const double denom = dot(r.worldDirection, n);
    if (denom == 0.0) return;
    const double t = dot(g.worldCenter - r.worldOrigin, n) / denom;
    if (!(t >= t0 && t <= t1)) return;
    const double v = at(r, t);
    if (std::isnan(v)) return;
    const RgbaD e = transferAt(s.transfer, v);
    acc.under(e.r * e.a, e.g * e.a, e.b * e.a, e.a);
  }
  int dims[3] = {1, 1, 1};
  const int* dimsOf() const { return dims; }

  // The ray as RayCaster::castRay splits it at the cutting plane.
  RgbaD cast(const Ray& ray) const {
    AccumD acc;
    if (!ray.hit()) return {0, 0, 0, 0};
    if (!p.plane.enabled) {
      segment(p.front, ray, ray.tNear, ray.tFar, acc);
      return {acc.r, acc.g, acc.b, acc.a};
    }
    const PlaneSplit split = splitAtPlane(ray, p.plane);
    for (int i = 0; i < split.count; ++i) {
      if (split.t1[i] < split.t0[i] || acc.a >= kOpaque) continue;
      segment(split.front[i] ? p.front : p.back, ray, split.t0[i], split.t1[i], acc);
    }
    return {acc.r, acc.g, acc.b, acc.a};
  }
};

std::uint8_t toByte(double v) {
  const double c = v > 0 ? (v < 1 ? v : 1) : 0;
  return static_cast<std::uint8_t>(c * 255.0 + 0.5);
}

template <class F>
bool run(const F& field, const int dims[3], const RenderParams& params, const FrameGeometry& geometry,
         float levoyMax, int x0, int y0, int x1, int y1, const ReferenceOptions& o, std::uint8_t* image,
         int stride) {
  Integrator<F> in{field, params, geometry, {}, 0, levoyMax};
  for (int a = 0; a < 3; ++a) in.dims[a] = dims[a];
  const Ray centre = subpixelRay(geometry, 0.5 * geometry.viewportWidth - geometry.originX,
                                 0.5 * geometry.viewportHeight - geometry.originY, dims);
  in.lightDir = centre.worldDirection * -1.0;
  in.step = (params.step > 0 ? params.step : 1.0) * (o.stepScale > 0 ? o.stepScale : 0.125);
  const int s = std::max(1, o.supersample);
  std::atomic<int> nextRow{y0}, doneRows{0};
  std::atomic<bool> cancelled{false};
  auto doRow = [&](int y) {
    const double w = 1.0 / (s * s);
    for (int x = x0; x < x1; ++x) {
      double r = 0, g = 0, b = 0, a = 0;
      for (int sy = 0; sy < s; ++sy)
        for (int sx = 0; sx < s; ++sx) {
          const RgbaD c = in.cast(subpixelRay(geometry, x + (sx + 0.5) / s, y + (sy + 0.5) / s, dims));
          r += c.r, g += c.g, b += c.b, a += c.a;
        }
      std::uint8_t* px = image + (static_cast<std::size_t>(y) * stride + x) * 4;
      px[0] = toByte(r * w), px[1] = toByte(g * w), px[2] = toByte(b * w), px[3] = toByte(a * w);
    }
    ++doneRows;
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(hw);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back([&]() {
      for (int y; (y = nextRow++) < y1 && !cancelled;) doRow(y);
    });
  }
  // The calling thread works too, and reports progress between its rows.
  const int total = std::max(1, y1 - y0);
  for (int y; (y = nextRow++) < y1 && !cancelled;) {
    doRow(y);
    if (o.progress && !o.progress(static_cast<double>(doneRows) / total)) cancelled = true;
  }
  for (std::thread& t : pool) t.join();
  if (!cancelled && o.progress) o.progress(1.0);
  return !cancelled;
}

} // namespace

template <typename T>
bool renderReference(const VolumeView<T>& volume, const RenderParams& params, const FrameGeometry& geometry,
                     float levoyMaxGradient, int x0, int y0, int x1, int y1, const ReferenceOptions& options,
                     std::uint8_t* image, int stride) {
  const int dims[3] = {volume.nx, volume.ny, volume.nz};
  if (options.field) {
    return run(options.field, dims, params, geometry, levoyMaxGradient, x0, y0, x1, y1, options, image, stride);
  }
  const CatmullRomD<T> cr{&volume};
  return run(cr, dims, params, geometry, levoyMaxGradient, x0, y0, x1, y1, options, image, stride);
}

template bool renderReference<std::uint8_t>(const VolumeView<std::uint8_t>&, const RenderParams&, const FrameGeometry&,
                                            float, int, int, int, int, const ReferenceOptions&, std::uint8_t*, int);
template bool renderReference<std::int16_t>(const VolumeView<std::int16_t>&, const RenderParams&, const FrameGeometry&,
                                            float, int, int, int, int, const ReferenceOptions&, std::uint8_t*, int);
template bool renderReference<std::uint16_t>(const VolumeView<std::uint16_t>&, const RenderParams&,
                                             const FrameGeometry&, float, int, int, int, int,
                                             const ReferenceOptions&, std::uint8_t*, int);
template bool renderReference<float>(const VolumeView<float>&, const RenderParams&, const FrameGeometry&, float, int,
                                     int, int, int, const ReferenceOptions&, std::uint8_t*, int);

} // namespace voxlab::core
