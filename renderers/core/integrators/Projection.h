#pragma once
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/BrickWalk.h"
#include "core/SampleGrid.h"
#include "core/integrators/FrameContext.h"

namespace voxlab::core {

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
  const detail::EndpointGrid grid(t0, t1, dt);
  const long long n = grid.n, kLast = grid.last();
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

} // namespace voxlab::core
