#pragma once
// A copy of the volume in 16^3-cell bricks stored with a one-voxel apron (17^3 voxels each), so
// the eight corners of any trilinear cell sit in one brick, whatever the view direction.
// Marching along z in the linear layout touches a new page per sample; here a ray stays inside
// 4913 voxels for up to 16 cells. Costs (17/16)^3 = 1.20 times the memory (8^3 bricks cost 1.42).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/Sampler.h"
#include "core/Volume.h"

namespace voxlab::core {

template <typename T> class BrickedVolume {
public:
  static constexpr int kShift = 4;  // log2 of the cells per brick edge
  static constexpr int kCells = 1 << kShift;
  static constexpr int kEdge = kCells + 1; // stored voxels per brick edge (cells + apron)
  static constexpr std::int64_t kVoxels = kEdge * kEdge * kEdge;
  static constexpr std::size_t kPad = 4;

  void build(const VolumeView<T>& v) {
    build(v, [](T x) { return x; });
  }
  // The same bricks from a volume of another type, each voxel through `convert`.
  template <typename S, class Convert> void build(const VolumeView<S>& v, Convert&& convert) {
    nx_ = v.nx;
    ny_ = v.ny;
    nz_ = v.nz;
    auto bricks = [](int n) { return std::max(1, (n - 1 + kCells - 1) / kCells); };
    bx_ = bricks(nx_);
    by_ = bricks(ny_);
    bz_ = bricks(nz_);
    for (int a = 0; a < 3; ++a) {
      const int n = a == 0 ? nx_ : (a == 1 ? ny_ : nz_);
      hi4_[a] = static_cast<float>(n - 1);
      lastCell4_[a] = n > 1 ? n - 2 : 0;
    }
    strideY_ = bx_;
    strideZ_ = static_cast<std::int64_t>(bx_) * by_;
    // Four spare elements: the SIMD kernels read corner pairs as 4-byte gathers.
    data_.assign(static_cast<std::size_t>(bx_) * by_ * bz_ * kVoxels + kPad, T{});
    T* out = data_.data();
    for (int bk = 0; bk < bz_; ++bk)
      for (int bj = 0; bj < by_; ++bj)
        for (int bi = 0; bi < bx_; ++bi)
          for (int z = 0; z < kEdge; ++z)
            for (int y = 0; y < kEdge; ++y) {
              // The apron and any part past the volume repeat the border voxel.
              const int sz = std::min(bk * kCells + z, nz_ - 1), sy = std::min(bj * kCells + y, ny_ - 1);
              const S* row = v.data + v.offset(0, sy, sz);
              for (int x = 0; x < kEdge; ++x) *out++ = convert(row[std::min(bi * kCells + x, nx_ - 1)]);
            }
  }
  bool empty() const { return data_.empty(); }
  std::size_t bytes() const { return data_.size() * sizeof(T); }
  // First corner of the cell whose lowest voxel is (i, j, k).
  // Indices are never negative here (the samplers clamp), so shifts and masks do the division.
  [[gnu::always_inline]] inline const T* cell(int i, int j, int k) const {
    const auto ui = static_cast<unsigned>(i), uj = static_cast<unsigned>(j), uk = static_cast<unsigned>(k);
    constexpr unsigned mask = kCells - 1;
    const std::int64_t brick = static_cast<std::int64_t>(uk >> kShift) * strideZ_ +
                               static_cast<std::int64_t>(uj >> kShift) * strideY_ + (ui >> kShift);
    return data_.data() + brick * kVoxels + ((uk & mask) * kEdge + (uj & mask)) * kEdge + (ui & mask);
  }
  // Per axis (x, y, z, unused): the largest position and the last cell, for the vector locate.
  const float* hi4() const { return hi4_; }
  const std::int32_t* lastCell4() const { return lastCell4_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  const T* data() const { return data_.data(); }
  std::int64_t strideY() const { return strideY_; } // in bricks
  std::int64_t strideZ() const { return strideZ_; }
  std::size_t elements() const { return data_.empty() ? 0 : data_.size() - kPad; }

private:
  alignas(16) float hi4_[4] = {0, 0, 0, 0};
  alignas(16) std::int32_t lastCell4_[4] = {0, 0, 0, 0};
  std::vector<T> data_;
  int nx_ = 0, ny_ = 0, nz_ = 0, bx_ = 0, by_ = 0, bz_ = 0;
  std::int64_t strideY_ = 0, strideZ_ = 0;
};

// Trilinear sampling from the bricked copy: the same values as TrilinearSampler, bit for bit.
template <typename T> struct BrickedSampler {
  using Scalar = T;
  static constexpr bool kMayBeNaN = std::is_floating_point_v<T>;
  const BrickedVolume<T>* b = nullptr;

  [[gnu::always_inline]] inline Cell locate(double x, double y, double z) const {
    Cell c;
    cellOf(x, b->nx(), c.i, c.fx);
    cellOf(y, b->ny(), c.j, c.fy);
    cellOf(z, b->nz(), c.k, c.fz);
    return c;
  }
  [[gnu::always_inline]] inline Cell locate(float x, float y, float z) const {
    Cell c;
#if defined(__SSE2__)
    // cellOf on all three axes at once, with the same results: clamp to [0, n-1] (NaN to 0),
    // truncate, keep the last cell for p == n-1, fraction p - i.
    const __m128 p = _mm_min_ps(_mm_max_ps(_mm_set_ps(0.0f, z, y, x), _mm_setzero_ps()), _mm_load_ps(b->hi4()));
    __m128i i = _mm_cvttps_epi32(p);
    const __m128i last = _mm_load_si128(reinterpret_cast<const __m128i*>(b->lastCell4()));
    const __m128i over = _mm_cmpgt_epi32(i, last);
    i = _mm_or_si128(_mm_and_si128(over, last), _mm_andnot_si128(over, i));
    alignas(16) std::int32_t iv[4];
    alignas(16) float fv[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(iv), i);
    _mm_store_ps(fv, _mm_sub_ps(p, _mm_cvtepi32_ps(i)));
    c.i = iv[0], c.j = iv[1], c.k = iv[2];
    c.fx = fv[0], c.fy = fv[1], c.fz = fv[2];
#else
    cellOf(x, b->nx(), c.i, c.fx);
    cellOf(y, b->ny(), c.j, c.fy);
    cellOf(z, b->nz(), c.k, c.fz);
#endif
    return c;
  }
  [[gnu::always_inline]] inline float operator()(double x, double y, double z) const {
    return value(locate(x, y, z));
  }
  // The gradient of value() at the cell's fractions (GradientFilter::FilterDerivative).
  Gradient derivative(const Cell& c) const {
    constexpr int dy = BrickedVolume<T>::kEdge, dz = dy * dy;
    const T* p = b->cell(c.i, c.j, c.k);
    const float k[8] = {static_cast<float>(p[0]),       static_cast<float>(p[1]),
                        static_cast<float>(p[dy]),      static_cast<float>(p[dy + 1]),
                        static_cast<float>(p[dz]),      static_cast<float>(p[dz + 1]),
                        static_cast<float>(p[dz + dy]), static_cast<float>(p[dz + dy + 1])};
    return trilinearDerivative(k, c.fx, c.fy, c.fz);
  }
  [[gnu::always_inline]] inline float value(const Cell& c) const {
    constexpr int dy = BrickedVolume<T>::kEdge, dz = dy * dy;
    const T* p = b->cell(c.i, c.j, c.k);
    const float fx = c.fx, fy = c.fy, fz = c.fz;
#if defined(__SSE2__)
    if constexpr (sizeof(T) == 2) {
      // 16-bit data: the four x-pairs of corners are four 32-bit loads; one shift pair splits
      // them into the x = 0 and x = 1 corners and the four x-lerps run as one vector lerp. The
      // same operations in the same order as below, so the same bits.
      // lanes: (y, z) = (0,0), (1,0), (0,1), (1,1)
      const __m128i w = _mm_set_epi32(pair32(p + dz + dy), pair32(p + dz), pair32(p + dy), pair32(p));
      alignas(16) float x[4];
      _mm_store_ps(x, xLerpPairs(w, _mm_set1_ps(fx)));
      const float c0 = x[0] + fy * (x[1] - x[0]), c1 = x[2] + fy * (x[3] - x[2]);
      return c0 + fz * (c1 - c0);
    }
#endif
    return valueScalar(p, fx, fy, fz);
  }

#if defined(__SSE2__)
  // 16-bit data: two x-neighbouring voxels as one 32-bit load.
  [[gnu::always_inline]] static inline std::int32_t pair32(const T* q) {
    std::int32_t v;
    std::memcpy(&v, q, sizeof v);
    return v;
  }
  // Four packed x-pairs (x = 0 in the low half) split into their two corners, lerped at fx:
  // a + fx (b - a) per lane, as the scalar path does.
  [[gnu::always_inline]] static inline __m128 xLerpPairs(__m128i w, __m128 fx) {
    __m128i lo, hi;
    if constexpr (std::is_signed_v<T>) {
      lo = _mm_srai_epi32(_mm_slli_epi32(w, 16), 16);
      hi = _mm_srai_epi32(w, 16);
    } else {
      lo = _mm_and_si128(w, _mm_set1_epi32(0xFFFF));
      hi = _mm_srli_epi32(w, 16);
    }
    const __m128 a = _mm_cvtepi32_ps(lo), d = _mm_sub_ps(_mm_cvtepi32_ps(hi), a);
    return _mm_add_ps(a, _mm_mul_ps(fx, d));
  }

  // Four cells at once for the projections, lanes in structure-of-arrays form: Cells4 holds
  // what locate gives per lane, and locate4 / value4 give lane by lane the same bits as
  // locate(float, float, float) / value (the same operations in the same order).
  struct Cells4 {
    alignas(16) std::int32_t i[4], j[4], k[4];
    __m128 fx, fy, fz;
  };
  [[gnu::always_inline]] inline void locate4(__m128 x, __m128 y, __m128 z, Cells4& c) const {
    const float* hi = b->hi4();
    const std::int32_t* last = b->lastCell4();
    auto axis = [](__m128 p, float h, std::int32_t l, std::int32_t* out, __m128& f) __attribute__((always_inline)) {
      p = _mm_min_ps(_mm_max_ps(p, _mm_setzero_ps()), _mm_set1_ps(h));
      __m128i i = _mm_cvttps_epi32(p);
      const __m128i lv = _mm_set1_epi32(l);
      const __m128i over = _mm_cmpgt_epi32(i, lv);
      i = _mm_or_si128(_mm_and_si128(over, lv), _mm_andnot_si128(over, i));
      _mm_store_si128(reinterpret_cast<__m128i*>(out), i);
      f = _mm_sub_ps(p, _mm_cvtepi32_ps(i));
    };
    axis(x, hi[0], last[0], c.i, c.fx);
    axis(y, hi[1], last[1], c.j, c.fy);
    axis(z, hi[2], last[2], c.k, c.fz);
  }
  // 16-bit data only (the x-pairs of corners as 32-bit loads, as in value).
  [[gnu::always_inline]] inline __m128 value4(const Cells4& c) const {
    static_assert(sizeof(T) == 2, "value4 is for 16-bit data");
    constexpr int dy = BrickedVolume<T>::kEdge, dz = dy * dy;
    const T* p0 = b->cell(c.i[0], c.j[0], c.k[0]);
    const T* p1 = b->cell(c.i[1], c.j[1], c.k[1]);
    const T* p2 = b->cell(c.i[2], c.j[2], c.k[2]);
    const T* p3 = b->cell(c.i[3], c.j[3], c.k[3]);
    auto corner = [&](int off) __attribute__((always_inline)) { // lanes: the four cells
      return _mm_set_epi32(pair32(p3 + off), pair32(p2 + off), pair32(p1 + off), pair32(p0 + off));
    };
    const __m128 x00 = xLerpPairs(corner(0), c.fx), x10 = xLerpPairs(corner(dy), c.fx);
    const __m128 x01 = xLerpPairs(corner(dz), c.fx), x11 = xLerpPairs(corner(dz + dy), c.fx);
    const __m128 c0 = _mm_add_ps(x00, _mm_mul_ps(c.fy, _mm_sub_ps(x10, x00)));
    const __m128 c1 = _mm_add_ps(x01, _mm_mul_ps(c.fy, _mm_sub_ps(x11, x01)));
    return _mm_add_ps(c0, _mm_mul_ps(c.fz, _mm_sub_ps(c1, c0)));
  }
#endif

private:
  [[gnu::always_inline]] static inline float valueScalar(const T* p, float fx, float fy, float fz) {
    constexpr int dy = BrickedVolume<T>::kEdge, dz = dy * dy;
    const float c000 = static_cast<float>(p[0]), c100 = static_cast<float>(p[1]);
    const float c010 = static_cast<float>(p[dy]), c110 = static_cast<float>(p[dy + 1]);
    const float c001 = static_cast<float>(p[dz]), c101 = static_cast<float>(p[dz + 1]);
    const float c011 = static_cast<float>(p[dz + dy]), c111 = static_cast<float>(p[dz + dy + 1]);
    const float c00 = c000 + fx * (c100 - c000), c10 = c010 + fx * (c110 - c010);
    const float c01 = c001 + fx * (c101 - c001), c11 = c011 + fx * (c111 - c011);
    const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
    return c0 + fz * (c1 - c0);
  }
};

} // namespace voxlab::core
