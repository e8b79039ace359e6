#pragma once
// One integrator per mode, each integrating one segment [t0, t1] of a ray and compositing its
// result under what the ray has accumulated so far (front to back, premultiplied colour). The
// mode, the sampler and the shading choice are template parameters: the ray caster picks one
// instantiation per side before any ray is cast, so the sample loops hold no mode switch.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/BrickGrid.h"
#include "core/BrickedVolume.h"
#include "core/GradientVolume.h"
#include "core/Ray.h"
#include "core/RenderParams.h"
#include "core/Sampler.h"
#include "core/Shading.h"

namespace voxlab::core {

struct Accum {
  float r = 0, g = 0, b = 0, a = 0; // premultiplied
  void under(float cr, float cg, float cb, float ca) { // add a premultiplied colour behind
    const float w = 1.0f - a;
    r += w * cr;
    g += w * cg;
    b += w * cb;
    a += w * ca;
  }
};

struct FrameContext {
  const GradientVolume* gradients = nullptr;
  const BrickGrid* bricks = nullptr;
  Mat3 normalFromIndex;
  float normalFromIndexF[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}; // the same in float, for the sample loop
  void setNormalFromIndex(const Mat3& m) {
    normalFromIndex = m;
    for (int i = 0; i < 9; ++i) normalFromIndexF[i] = static_cast<float>(m.m[i]);
  }
  double step = 1.0;
  double unitDistance = 1.0;
  bool opacityCorrection = true;
  // Towards the light: VTK's default light is a directional headlight, so one direction for
  // the frame, the camera axis reversed (the view direction is taken as the same, H = L).
  float toLight[3] = {0, 0, 1};
  Vec3 sliceCenter;     // world: the volume centre
  Vec3 sliceNormal;     // world: the view direction
  int dims[3] = {1, 1, 1};
};

struct SideContext {
  const SideParams* params = nullptr;
  TransferTable stepTable;           // opacity per sample step
  std::vector<std::uint8_t> visible; // per brick: can this side see anything in it
  std::vector<std::uint8_t> fineVisible; // the same per 4^3-cell block of BrickGrid's fine level
  bool skip = false;
  // The opacity at which this side's rays stop: the plan's earlyTermination decides whether
  // there is one (otherwise above any opacity a ray can reach).
  float terminationAlpha = 2.0f;
  float maxGradient = 0.0f;
  std::vector<float> levoyStepAlpha; // opacity-per-unit -> opacity-per-step, 0..1 in kLevoyLut
  HeadlightShader shader;            // set up only when the side shades
  static constexpr int kLevoyLut = 1024;
  // stepTable as planes for the SIMD kernels (one gather per channel).
  std::vector<float> planeR, planeG, planeB, planeA;
};

using SegmentFn = void (*)(const void* sampler, const FrameContext&, const SideContext&,
                           const Ray&, double t0, double t1, Accum&);

namespace detail {

// Trilinearly interpolated gradients for every filter but nearest (the cubic filters too: the
// accuracy study varies the gradient estimator separately).
template <class S>
[[gnu::always_inline]] inline Gradient gradientAt(const GradientVolume& g, const S&, const Cell& c) {
  return g.sampleCell(c);
}
template <typename T>
[[gnu::always_inline]] inline Gradient gradientAt(const GradientVolume& g, const NearestSampler<T>&, const Cell& c) {
  return g.at(c.i, c.j, c.k);
}

template <class S, bool Shade>
[[gnu::always_inline]] inline Rgb shaded(const S& s, const FrameContext& f, const SideContext& sc,
                                         const Ray& ray, const Cell& cell, Rgb c) {
  if constexpr (Shade) {
    const Gradient gi = gradientAt(*f.gradients, s, cell);
    const float* m = f.normalFromIndexF;
    const float n[3] = {m[0] * gi.x + m[1] * gi.y + m[2] * gi.z, m[3] * gi.x + m[4] * gi.y + m[5] * gi.z,
                        m[6] * gi.x + m[7] * gi.y + m[8] * gi.z};
    (void)ray;
    return sc.shader.shade(n, f.toLight, c); // directional headlight along the camera axis
  } else {
    (void)s, (void)f, (void)sc, (void)ray, (void)cell;
    return c;
  }
}

template <class S> float worldGradient(const S& s, const FrameContext& f, const Cell& cell) {
  const Gradient gi = gradientAt(*f.gradients, s, cell);
  const float* m = f.normalFromIndexF;
  const float x = m[0] * gi.x + m[1] * gi.y + m[2] * gi.z, y = m[3] * gi.x + m[4] * gi.y + m[5] * gi.z;
  const float z = m[6] * gi.x + m[7] * gi.y + m[8] * gi.z;
  return std::sqrt(x * x + y * y + z * z);
}

// 1 / direction per axis, infinite where the ray does not move: computed once per segment so
// brick walks multiply instead of divide.
inline Vec3 inverse(Vec3 d) {
  return {d.x != 0.0 ? 1.0 / d.x : INFINITY, d.y != 0.0 ? 1.0 / d.y : INFINITY,
          d.z != 0.0 ? 1.0 / d.z : INFINITY};
}

// The t at which the ray leaves the brick holding position p (index space).
inline double brickExit(const Ray& ray, Vec3 p, const BrickGrid& b, double t, Vec3 inv) {
  const int nb[3] = {b.bx(), b.by(), b.bz()};
  double exit = 1e300;
  for (int a = 0; a < 3; ++a) {
    const double d = ray.direction[a];
    if (d == 0.0) continue;
    const int i = BrickGrid::brickOf(p[a], nb[a]);
    const double face = static_cast<double>((d > 0 ? i + 1 : i) * BrickGrid::kBrick);
    exit = std::min(exit, t + (face - p[a]) * inv[a]);
  }
  return exit;
}

// Brick of a located cell (cells 8b..8b+7 belong to brick b; the clamp covers nearest
// sampling's last voxel).
inline std::size_t brickOfCell(const BrickGrid& b, const Cell& c) {
  return b.index(std::min(c.i / BrickGrid::kBrick, b.bx() - 1), std::min(c.j / BrickGrid::kBrick, b.by() - 1),
                 std::min(c.k / BrickGrid::kBrick, b.bz() - 1));
}

inline std::size_t brickAt(const BrickGrid& b, Vec3 p) {
  return b.index(BrickGrid::brickOf(p.x, b.bx()), BrickGrid::brickOf(p.y, b.by()),
                 BrickGrid::brickOf(p.z, b.bz()));
}

// Visits the bricks a ray crosses within [t0, t1] in order (3D DDA over the brick grid):
// visit(brick, ta, tb) for consecutive intervals that partition [t0, t1]; stops when visit
// returns false.
template <class F> void walkBricks(const BrickGrid& g, const Ray& ray, double t0, double t1, F&& visit) {
  const int nb[3] = {g.bx(), g.by(), g.bz()};
  const Vec3 p = ray.at(t0);
  int b[3], step[3];
  double tMax[3], tDelta[3];
  for (int a = 0; a < 3; ++a) {
    b[a] = BrickGrid::brickOf(p[a], nb[a]);
    const double d = ray.direction[a];
    if (d > 0.0) {
      step[a] = 1;
      tMax[a] = t0 + ((b[a] + 1) * BrickGrid::kBrick - p[a]) / d;
      tDelta[a] = BrickGrid::kBrick / d;
    } else if (d < 0.0) {
      step[a] = -1;
      tMax[a] = t0 + (b[a] * BrickGrid::kBrick - p[a]) / d;
      tDelta[a] = -BrickGrid::kBrick / d;
    } else {
      step[a] = 0;
      tMax[a] = tDelta[a] = INFINITY;
    }
  }
  double t = t0;
  while (t < t1) {
    const int a = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
    const double tb = std::min(std::max(tMax[a], t), t1);
    if (!visit(g.index(b[0], b[1], b[2]), t, tb)) return;
    t = tb;
    b[a] += step[a];
    tMax[a] += tDelta[a];
    if (b[a] < 0 || b[a] >= nb[a]) { // rounding at the box face: stay in the last brick
      b[a] -= step[a];
      tMax[a] = INFINITY;
      if (!(tMax[0] < INFINITY || tMax[1] < INFINITY || tMax[2] < INFINITY)) {
        if (t < t1) visit(g.index(b[0], b[1], b[2]), t, t1);
        return;
      }
    }
  }
}

// Midpoint-rule sample positions over [t0, t1]: sample k < n stands for the full step
// [t0 + k dt, t0 + (k+1) dt]; when a remainder is left, sample n sits in its middle.
// With a sample offset other than 0.5 (jitter) sample k < n sits at t0 + (k + offset) dt.
struct MidpointGrid {
  double t0, dt, rest, offset;
  long long n;
  bool tail;
  MidpointGrid(double a, double b, double step, double sampleOffset = 0.5)
      : t0(a), dt(step), rest(0), offset(sampleOffset), n(0), tail(false) {
    const double q = std::floor((b - a) / step);
    n = q > 0 ? static_cast<long long>(q) : 0;
    rest = (b - a) - static_cast<double>(n) * step;
    tail = rest > 1e-9 * step;
  }
  long long count() const { return tail ? n + 1 : n; }
  double at(long long k) const {
    return k < n ? t0 + (static_cast<double>(k) + offset) * dt : t0 + static_cast<double>(n) * dt + 0.5 * rest;
  }
  long long firstAtOrAfter(double t) const { // smallest k with at(k) >= t
    long long k = static_cast<long long>(std::ceil((t - t0) / dt - offset));
    k = std::clamp(k, 0LL, count());
    while (k > 0 && at(k - 1) >= t) --k;
    while (k < count() && at(k) < t) ++k;
    return k;
  }
};

// Samplers whose cells the projections test against the fine block ranges first.
template <class S> struct IsBricked : std::false_type {};
template <typename T> struct IsBricked<BrickedSampler<T>> : std::true_type {};

// Number of whole steps in [t0, t1] (at least 0).
inline long long stepsIn(double t0, double t1, double dt) {
  const double n = std::floor((t1 - t0) / dt);
  return n > 0 ? static_cast<long long>(n) : 0;
}

} // namespace detail

// Front-to-back compositing along the midpoint grid of [t0, t1], shared by the 1D transfer
// function and Levoy's weighting: classify(v, cell, last, colour, alpha) gives a sample's
// colour and its opacity for its interval (the shorter last one included) and returns false
// when it contributes nothing. Invisible bricks are stepped over; the samples taken are the
// same as without skipping, so is the image.
template <class S, bool Shade, class Classify>
[[gnu::always_inline]] inline void compositeMarch(const S& s, const FrameContext& f, const SideContext& sc,
                                                  const Ray& ray, const detail::MidpointGrid& grid,
                                                  double t0, double t1, Accum& acc, Classify&& classify) {
  const std::uint8_t* fineVisible = sc.skip && !sc.fineVisible.empty() ? sc.fineVisible.data() : nullptr;
  // Sample k < n sits at o + k d: float is plenty (1e-5 voxel at 500 voxels) and saves the
  // conversions; the shorter last interval's sample is placed in double.
  const Vec3 o = ray.at(grid.at(0)), d = ray.direction * grid.dt;
  const float ox = static_cast<float>(o.x), oy = static_cast<float>(o.y), oz = static_cast<float>(o.z);
  const float dx = static_cast<float>(d.x), dy = static_cast<float>(d.y), dz = static_cast<float>(d.z);
  auto march = [&](long long kb, long long ke) __attribute__((always_inline)) {
    for (long long k = kb; k < ke; ++k) {
      Cell cell;
      if (k < grid.n) {
        const float kf = static_cast<float>(k);
        cell = s.locate(ox + kf * dx, oy + kf * dy, oz + kf * dz);
      } else {
        const Vec3 p = ray.at(grid.at(k));
        cell = s.locate(p.x, p.y, p.z);
      }
      if constexpr (detail::IsBricked<S>::value) { // a cell in an invisible 4^3 block adds nothing
        if (fineVisible && !fineVisible[f.bricks->fineIndex(cell.i, cell.j, cell.k)]) continue;
      }
      const float v = s.value(cell);
      if constexpr (S::kMayBeNaN) {
        if (std::isnan(v)) continue; // NaN voxels are transparent
      }
      Rgb c;
      float alpha = 0.0f;
      if (!classify(v, cell, k == grid.n, c, alpha)) continue; // shading only where it counts
      c = detail::shaded<S, Shade>(s, f, sc, ray, cell, c);
      acc.under(c.r * alpha, c.g * alpha, c.b * alpha, alpha);
      if (acc.a >= sc.terminationAlpha) return false;
    }
    return true;
  };
  if (!sc.skip) {
    march(0, grid.count());
    return;
  }
  detail::walkBricks(*f.bricks, ray, t0, t1, [&](std::size_t b, double ta, double tb) {
    return !sc.visible[b] || march(grid.firstAtOrAfter(ta), grid.firstAtOrAfter(tb));
  });
}

// Opacity of a shorter last interval: per-unit opacity a over `exponent` = length / unit.
inline float intervalOpacity(float a, double exponent) {
  return static_cast<float>(1.0 - std::pow(1.0 - std::min(1.0f, a), exponent));
}

// Compositing with a 1D transfer function.
template <class S, bool Shade>
void compositeSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                      double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const SideParams& side = *sc.params;
  const detail::MidpointGrid grid(t0, t1, f.step, ray.sampleOffset);
  const double restExponent = f.opacityCorrection ? grid.rest / f.unitDistance : 1.0;
  compositeMarch<S, Shade>(s, f, sc, ray, grid, t0, t1, acc,
                           [&](float v, const Cell&, bool last, Rgb& c, float& alpha) {
                             const Rgba& e = sc.stepTable.lookup(v);
                             alpha = last ? intervalOpacity(side.transfer.lookup(v).a, restExponent) : e.a;
                             c = {e.r, e.g, e.b};
                             return alpha > 0.0f;
                           });
}

// Levoy's gradient-magnitude weighted opacity.
template <class S, bool Shade>
void levoySegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                  double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const LevoyParams& lp = sc.params->levoy;
  const detail::MidpointGrid grid(t0, t1, f.step, ray.sampleOffset);
  const double restExponent = f.opacityCorrection ? grid.rest / f.unitDistance : 1.0;
  const float lutScale = static_cast<float>(SideContext::kLevoyLut - 1);
  compositeMarch<S, Shade>(
      s, f, sc, ray, grid, t0, t1, acc, [&](float v, const Cell& cell, bool last, Rgb& c, float& alpha) {
        const float unit = levoyOpacity(lp, v, detail::worldGradient(s, f, cell), sc.maxGradient);
        if (unit <= 0.0f) return false;
        alpha = last ? intervalOpacity(unit, restExponent)
                     : sc.levoyStepAlpha[static_cast<std::size_t>(std::min(1.0f, unit) * lutScale + 0.5f)];
        c = {lp.color.r, lp.color.g, lp.color.b};
        return true;
      });
}

// Maximum (Max = true) or minimum intensity projection: samples at t0 + k dt and at t1, the
// extreme value is coloured by the transfer function. Never terminates early. With empty-space
// skipping the bricks the segment crosses are visited most promising first (MIP is order-free),
// and the walk stops once no remaining brick's range can beat the running extreme; the sample
// positions are the same as without skipping, so is the result.
template <class S, bool Max>
void projectionSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                       double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const double dt = f.step;
  const long long n = detail::stepsIn(t0, t1, dt);
  const long long kLast = t1 - (t0 + static_cast<double>(n) * dt) > 1e-9 * dt ? n + 1 : n;
  float best = Max ? -INFINITY : INFINITY;
  bool any = false;
  const double invDt = 1.0 / dt;
  const Vec3 base = ray.at(t0), stride = ray.direction * dt;
  const BrickGrid* fine = sc.skip ? f.bricks : nullptr;
  auto take = [&](long long k) __attribute__((always_inline)) {
    const double kd = static_cast<double>(k);
    const Vec3 p = k <= n ? Vec3{base.x + kd * stride.x, base.y + kd * stride.y, base.z + kd * stride.z}
                          : ray.at(t1);
    float v;
    if constexpr (detail::IsBricked<S>::value) {
      const Cell c = s.locate(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
      if (fine) { // the cell's 4^3 block cannot win: no voxel load at all
        const std::size_t blk = fine->fineIndex(c.i, c.j, c.k);
        if (Max ? !(fine->fineMaximum(blk) > best) : !(fine->fineMinimum(blk) < best)) return;
      }
      v = s.value(c); // measured: a corner-range test here costs more than the lerps it saves
    } else {
      v = s(p.x, p.y, p.z);
    }
    if (Max ? v > best : v < best) { // NaN never wins
      best = v;
      any = true;
    }
  };
  // The samples k0..k1 of one span. 16-bit bricked data takes them four at a time: positions
  // in double as in take(), the fine block test on all four lanes, and the four lanes
  // interpolated together only when one of them can win. Interpolating the others as well
  // changes nothing: a trilinear value never leaves its block's range, so a lane that fails the
  // test cannot beat the running extreme. The last group repeats its last sample.
  auto span = [&](long long k0, long long k1) __attribute__((always_inline)) {
#if defined(__SSE2__)
    if constexpr (detail::IsBricked<S>::value && sizeof(typename S::Scalar) == 2 &&
                  std::is_integral_v<typename S::Scalar>) {
      const long long kHi = std::min(k1, n);
      if (k0 <= kHi) {
        const __m128d bx = _mm_set1_pd(base.x), by = _mm_set1_pd(base.y), bz = _mm_set1_pd(base.z);
        const __m128d sx = _mm_set1_pd(stride.x), sy = _mm_set1_pd(stride.y), sz = _mm_set1_pd(stride.z);
        const BrickGrid& g = *fine;
        typename S::Cells4 c;
        for (long long k = k0; k <= kHi; k += 4) {
          const __m128d ka = _mm_set_pd(static_cast<double>(std::min(k + 1, kHi)), static_cast<double>(k));
          const __m128d kb = _mm_set_pd(static_cast<double>(std::min(k + 3, kHi)),
                                        static_cast<double>(std::min(k + 2, kHi)));
          auto axis = [&](__m128d b0, __m128d s0) __attribute__((always_inline)) {
            return _mm_movelh_ps(_mm_cvtpd_ps(_mm_add_pd(b0, _mm_mul_pd(ka, s0))),
                                 _mm_cvtpd_ps(_mm_add_pd(b0, _mm_mul_pd(kb, s0))));
          };
          s.locate4(axis(bx, sx), axis(by, sy), axis(bz, sz), c);
          auto bound = [&](int l) __attribute__((always_inline)) {
            const std::size_t blk = g.fineIndex(c.i[l], c.j[l], c.k[l]);
            return Max ? g.fineMaximum(blk) : g.fineMinimum(blk);
          };
          const __m128 fb = _mm_set_ps(bound(3), bound(2), bound(1), bound(0));
          const __m128 b4 = _mm_set1_ps(best);
          if (!_mm_movemask_ps(Max ? _mm_cmpgt_ps(fb, b4) : _mm_cmplt_ps(fb, b4))) continue;
          __m128 v = s.value4(c);
          v = Max ? _mm_max_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 3, 0, 1)))
                  : _mm_min_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 3, 0, 1)));
          v = Max ? _mm_max_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 0, 3, 2)))
                  : _mm_min_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 0, 3, 2)));
          const float e = _mm_cvtss_f32(v);
          if (Max ? e > best : e < best) {
            best = e;
            any = true;
          }
        }
      }
      if (k1 > n) take(k1); // the sample at t1
      return;
    }
#endif
    for (long long k = k0; k <= k1; ++k) take(k);
  };
  struct Span {
    float bound;
    long long k0, k1;
  };
  constexpr int kMaxSpans = 512;
  Span spans[kMaxSpans];
  int count = 0;
  bool overflow = false;
  if (sc.skip) {
    const BrickGrid& g = *f.bricks;
    detail::walkBricks(g, ray, t0, t1, [&](std::size_t b, double ta, double tb) {
      if (count == kMaxSpans) {
        overflow = true;
        return false;
      }
      // Samples at t0 + k dt within [ta, tb], widened by a millionth of a step so rounding
      // cannot drop one that sits on a face (such a sample lies on both bricks' shared voxels,
      // so either range bounds it).
      // (ta, tb >= t0: ceil and floor of values above -1 by truncation, no libm call.)
      const double x0 = (ta - t0) * invDt - 1e-6, x1 = (tb - t0) * invDt + 1e-6;
      long long k0 = static_cast<long long>(x0);
      k0 += static_cast<double>(k0) < x0 ? 1 : 0;
      k0 = std::max(0LL, k0);
      const long long k1 = tb >= t1 ? kLast : std::min(kLast, static_cast<long long>(x1));
      spans[count++] = {Max ? g.maximum(b) : g.minimum(b), k0, k1};
      return true;
    });
    if (overflow) count = 0; // too many bricks on this ray: fall back to the plain walk
  }
  if (count == 0) {
    for (long long k = 0; k <= kLast; ++k) take(k);
  } else {
    // Most promising first: each round picks the best bound left and drops the spans whose
    // bound can no longer beat the running extreme. After the first span few are left, so
    // this costs less than a heap.
    auto beats = [](float a, float b) { return Max ? a > b : a < b; };
    int left = count;
    int top = 0;
    for (int i = 1; i < left; ++i)
      if (beats(spans[i].bound, spans[top].bound)) top = i;
    while (left > 0) {
      const Span cur = spans[top]; // (the first round's pick is a plain scan above)
      spans[top] = spans[--left];
      span(cur.k0, cur.k1);
      if (!any) { // nothing taken yet (no sample can win only for NaN data): keep them all
        top = 0;
        for (int i = 1; i < left; ++i)
          if (beats(spans[i].bound, spans[top].bound)) top = i;
        continue;
      }
      int kept = 0;
      top = 0;
      float topBound = Max ? -INFINITY : INFINITY; // in a register: no load in the chain
      for (int i = 0; i < left; ++i) {
        const float b = spans[i].bound;
        if (!beats(b, best)) continue;
        if (beats(b, topBound)) {
          top = kept;
          topBound = b;
        }
        spans[kept++] = spans[i];
      }
      left = kept;
    }
  }
  if (!any) return;
  const Rgba& e = sc.params->transfer.lookup(best);
  acc.under(e.r * e.a, e.g * e.a, e.b * e.a, e.a);
}

// Where the ray first crosses the iso value within [t0, t1]: samples at t0 + k dt and t1; a
// sign change between two samples (or a sample exactly at the value) brackets the crossing,
// which regula falsi alternated with bisection then refines (when IsoParams::refineHit) to far
// below 1e-3 voxel. Returns false when there is no crossing.
template <class S>
bool findIsoCrossing(const S& s, const FrameContext& f, const SideContext& sc, const Ray& ray,
                     double t0, double t1, double& tHit) {
  const IsoParams& iso = sc.params->iso;
  const double dt = f.step;
  const long long n = detail::stepsIn(t0, t1, dt);
  double tPrev = t0;
  float fPrev = 0.0f;
  bool havePrev = false;
  auto valueAt = [&](double t) {
    const Vec3 p = ray.at(t);
    return s(p.x, p.y, p.z) - iso.value;
  };
  for (long long k = 0; k <= n + 1; ++k) {
    const double t = k <= n ? t0 + static_cast<double>(k) * dt : t1;
    if (k == n + 1 && !(t1 - (t0 + static_cast<double>(n) * dt) > 1e-9 * dt)) break;
    const float fv = valueAt(t);
    const bool crossed = havePrev && ((fPrev < 0.0f && fv > 0.0f) || (fPrev > 0.0f && fv < 0.0f));
    if (!crossed && sc.skip && !sc.visible[detail::brickAt(*f.bricks, ray.at(t))]) {
      // The whole brick lies on one side of the iso value, and so does its exit face: restart
      // the bracket there so a crossing just past the face is not missed. (A crossing between
      // the previous sample and this one, just before the face, is handled below first.)
      const double exit = std::min(t1, detail::brickExit(ray, ray.at(t), *f.bricks, t, detail::inverse(ray.direction)));
      const long long next = static_cast<long long>(std::floor((exit - t0) / dt));
      if (next > k) {
        tPrev = exit;
        fPrev = valueAt(exit);
        havePrev = !std::isnan(fPrev);
        k = next;
        continue;
      }
    }
    if (fv == 0.0f) {
      tHit = t;
      return true;
    }
    if (crossed) {
      if (!iso.refineHit) {
        tHit = t;
        return true;
      }
      double a = tPrev, b = t;
      float fa = fPrev;
      for (int it = 0; it < 40 && (b - a) > 1e-9 * dt; ++it) {
        const float fb = valueAt(b);
        double m = it % 2 == 0 ? a + (b - a) * (fa / (fa - fb)) : 0.5 * (a + b);
        if (!(m > a && m < b)) m = 0.5 * (a + b);
        const float fm = valueAt(m);
        if (fm == 0.0f) {
          a = b = m;
          break;
        }
        if ((fm < 0.0f) == (fa < 0.0f)) {
          a = m;
          fa = fm;
        } else {
          b = m;
        }
      }
      tHit = 0.5 * (a + b);
      return true;
    }
    havePrev = !std::isnan(fv); // no crossing through a NaN
    tPrev = t;
    fPrev = fv;
  }
  return false;
}

// First crossing of the iso value, refined between the two samples that bracket it.
template <class S, bool Shade>
void isoSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const IsoParams& iso = sc.params->iso;
  double tHit = t0;
  if (!findIsoCrossing(s, f, sc, ray, t0, t1, tHit)) return;
  const Vec3 p = ray.at(tHit);
  const Rgb c = detail::shaded<S, Shade>(s, f, sc, ray, s.locate(p.x, p.y, p.z), Rgb{iso.r, iso.g, iso.b});
  acc.under(c.r, c.g, c.b, 1.0f);
}

// The course's slicer: the plane through the volume centre facing the camera, coloured by the
// transfer function.
template <class S>
void slicerSegment(const void* sp, const FrameContext& f, const SideContext& sc, const Ray& ray,
                   double t0, double t1, Accum& acc) {
  const S& s = *static_cast<const S*>(sp);
  const double denom = dot(ray.worldDirection, f.sliceNormal);
  if (denom == 0.0) return;
  const double t = dot(f.sliceCenter - ray.worldOrigin, f.sliceNormal) / denom;
  if (!(t >= t0 && t <= t1)) return;
  const Vec3 p = ray.at(t);
  const float v = s(p.x, p.y, p.z);
  if constexpr (S::kMayBeNaN) {
    if (std::isnan(v)) return;
  }
  const Rgba& e = sc.params->transfer.lookup(v);
  acc.under(e.r * e.a, e.g * e.a, e.b * e.a, e.a);
}

} // namespace voxlab::core
