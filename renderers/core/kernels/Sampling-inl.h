// Per-target building blocks of the packet kernels (Highway's per-target include pattern: this
// header is compiled once for each SIMD target of the file that includes it). One ray per lane:
// locate the cell of each lane's sample, read the block tables, reconstruct the value and the
// gradient trilinearly from the bricked copies, shade, composite. Each step uses the same
// operations in the same order as the scalar samplers (BrickedSampler, GradientVolume,
// HeadlightShader), so a lane computes the same bits as the scalar code for the same position.
#if defined(VOXLAB_CORE_KERNELS_SAMPLING_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef VOXLAB_CORE_KERNELS_SAMPLING_INL_H_
#undef VOXLAB_CORE_KERNELS_SAMPLING_INL_H_
#else
#define VOXLAB_CORE_KERNELS_SAMPLING_INL_H_
#endif

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/kernels/Packet.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace voxlab::core::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

// BrickedVolume's storage: 16^3 cells per brick stored as 17^3 voxels. The block tables' coarse
// level (BrickGrid) has 8^3-cell bricks and its fine level 4^3-cell blocks.
constexpr int kStorageShift = 4, kEdge = (1 << kStorageShift) + 1, kBrickVoxels = kEdge * kEdge * kEdge;
constexpr int kCoarseShift = 3, kFineShift = 2, kMacroShift = 5, kMicroShift = 1;

struct Cells {
  VI i, j, k;
  VF fx, fy, fz;
};

// A packet's rays as vectors, and the position of its sample k.
struct Rays {
  VF ox, oy, oz, dx, dy, dz;
  VI steps;
  VF px, py, pz; // the current sample's position (set by at())
  HWY_INLINE void load(DF df, DI di, const RayPacket& p) {
    ox = hn::Load(df, p.ox), oy = hn::Load(df, p.oy), oz = hn::Load(df, p.oz);
    dx = hn::Load(df, p.dx), dy = hn::Load(df, p.dy), dz = hn::Load(df, p.dz);
    steps = hn::Load(di, p.steps);
  }
  HWY_INLINE void at(VF kf) { // o + k d, as the scalar march computes it
    px = hn::Add(ox, hn::Mul(kf, dx));
    py = hn::Add(oy, hn::Mul(kf, dy));
    pz = hn::Add(oz, hn::Mul(kf, dz));
  }
  HWY_INLINE void positionsAt(VF kf, VF& x, VF& y, VF& z) const { // the same without moving
    x = hn::Add(ox, hn::Mul(kf, dx));
    y = hn::Add(oy, hn::Mul(kf, dy));
    z = hn::Add(oz, hn::Mul(kf, dz));
  }
};

HWY_INLINE void locateAxis(DF df, DI di, VF p, float hi, std::int32_t last, VI& i, VF& f) {
  p = hn::Min(hn::Max(p, hn::Zero(df)), hn::Set(df, hi)); // clamp to [0, n-1], NaN to 0
  i = hn::Min(hn::ConvertTo(di, p), hn::Set(di, last));  // truncate; the last cell for n-1
  f = hn::Sub(p, hn::ConvertTo(df, i));
}

HWY_INLINE Cells locateAt(DF df, DI di, const VolumeLayout& v, VF x, VF y, VF z) {
  Cells c;
  locateAxis(df, di, x, v.hi[0], v.last[0], c.i, c.fx);
  locateAxis(df, di, y, v.hi[1], v.last[1], c.j, c.fy);
  locateAxis(df, di, z, v.hi[2], v.last[2], c.k, c.fz);
  return c;
}
HWY_INLINE Cells locate(DF df, DI di, const VolumeLayout& v, const Rays& r) { return locateAt(df, di, v, r.px, r.py, r.pz); }

// Element offset of each lane's cell corner (0, 0, 0) in the bricked copy.
HWY_INLINE VI cellOffset(DI di, const VolumeLayout& v, const Cells& c) {
  const VI mask = hn::Set(di, (1 << kStorageShift) - 1), edge = hn::Set(di, kEdge);
  const VI brick = hn::Add(hn::Add(hn::Mul(hn::ShiftRight<kStorageShift>(c.k), hn::Set(di, v.strideZ)),
                                   hn::Mul(hn::ShiftRight<kStorageShift>(c.j), hn::Set(di, v.strideY))),
                           hn::ShiftRight<kStorageShift>(c.i));
  const VI local = hn::Add(hn::Mul(hn::Add(hn::Mul(hn::And(c.k, mask), edge), hn::And(c.j, mask)), edge),
                           hn::And(c.i, mask));
  return hn::Add(hn::Mul(brick, hn::Set(di, kBrickVoxels)), local);
}

// Index of each lane's block in a level of `shift`-cell blocks with `nx` x `ny` blocks a slice.
template <int Shift> HWY_INLINE VI blockIndex(DI di, const Cells& c, std::int32_t nx, std::int32_t ny) {
  const VI row = hn::Add(hn::Mul(hn::ShiftRight<Shift>(c.k), hn::Set(di, ny)), hn::ShiftRight<Shift>(c.j));
  return hn::Add(hn::Mul(row, hn::Set(di, nx)), hn::ShiftRight<Shift>(c.i));
}

// One byte per lane from a table padded by three bytes.
HWY_INLINE MF gatherFlag(DF df, DI di, const std::uint8_t* table, VI index) {
  const VI w = hn::GatherOffset(di, reinterpret_cast<const std::int32_t*>(table), index);
  return hn::RebindMask(df, hn::Ne(hn::And(w, hn::Set(di, 0xFF)), hn::Zero(di)));
}

// Each lane's cell bit in its 2^3 block's word (BlockTables::microVisible, bits 8-15).
HWY_INLINE MF cellFlag(DF df, DI di, VI word, const Cells& c) {
  const VI one = hn::Set(di, 1);
  const VI bit = hn::Add(hn::Add(hn::And(c.i, one), hn::ShiftLeft<1>(hn::And(c.j, one))), hn::ShiftLeft<2>(hn::And(c.k, one)));
  return hn::RebindMask(df, hn::Ne(hn::And(hn::operator>>(word, hn::Add(bit, hn::Set(di, 8))), one), hn::Zero(di)));
}

HWY_INLINE VF lerp(VF a, VF b, VF t) { return hn::Add(a, hn::Mul(t, hn::Sub(b, a))); }

// The 4-byte words at `index` and `index + 1` of every lane (two x-neighbouring corners) with
// 64-bit gathers: half the gathered elements of two 32-bit gathers.
HWY_INLINE void gatherPair(DI di, const std::int32_t* base, VI index, VI& first, VI& second) {
#if HWY_TARGET == HWY_SCALAR
  first = hn::GatherIndex(di, base, index);
  second = hn::GatherIndex(di, base, hn::Add(index, hn::Set(di, 1)));
#elif HWY_TARGET == HWY_AVX2
  // vpgatherdq takes the 32-bit indices as they are; Highway's 64-bit gather wants 64-bit
  // offsets (vpgatherqq), which cost 10-20 % more on AMD Zen 3 in a microbenchmark.
  const auto* words = reinterpret_cast<const long long*>(base);
  const VI lo{_mm256_i32gather_epi64(words, _mm256_castsi256_si128(index.raw), 4)};
  const VI hi{_mm256_i32gather_epi64(words, _mm256_extracti128_si256(index.raw, 1), 4)};
  first = hn::ConcatEven(di, hi, lo); // little-endian: low word first
  second = hn::ConcatOdd(di, hi, lo);
#else
  const hn::Half<DI> dh;
  const hn::Rebind<std::int64_t, decltype(dh)> d64;
  const auto* words = reinterpret_cast<const std::int64_t*>(base);
  const auto lo = hn::GatherOffset(d64, words, hn::ShiftLeft<2>(hn::PromoteTo(d64, hn::LowerHalf(dh, index))));
  const auto hi = hn::GatherOffset(d64, words, hn::ShiftLeft<2>(hn::PromoteTo(d64, hn::UpperHalf(dh, index))));
  first = hn::ConcatEven(di, hn::BitCast(di, hi), hn::BitCast(di, lo)); // little-endian: low word first
  second = hn::ConcatOdd(di, hn::BitCast(di, hi), hn::BitCast(di, lo));
#endif
}

// One hardware gather per row: the 4-byte words at byte `rows[r]` past element `offset` (of
// Size bytes) from `base`, on every lane.
template <int Size, int N> HWY_INLINE void gatherRows(DI di, const void* base, VI offset, const std::int32_t (&rows)[N], VI (&out)[N]) {
  const auto* words = static_cast<const std::int32_t*>(base);
  if constexpr (Size == 4) { // element indices: no byte offset to overflow
    for (int r = 0; r < N; ++r) out[r] = hn::GatherIndex(di, words, hn::Add(offset, hn::Set(di, rows[r] / 4)));
  } else {
    const VI bytes = hn::Mul(offset, hn::Set(di, Size));
    for (int r = 0; r < N; ++r) out[r] = hn::GatherOffset(di, words, hn::Add(bytes, hn::Set(di, rows[r])));
  }
}

// gatherRows for the lanes of `lanes` (others may read as 0). On AVX-512, where few lanes are
// on, the words are read lane by lane with masked broadcasts: on the VM of docs/performance.md a
// vpgatherdd costs about 22 cycles whatever its mask, a lane's broadcast about one, and a step
// usually needs few lanes. Elsewhere, or with many lanes on, one hardware gather per row.
template <int Size, int N>
HWY_INLINE void gatherWords(DI di, const void* base, VI offset, const std::int32_t (&rows)[N], MF lanes, VI (&out)[N]) {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
  // A lane costs about N + 2 cycles (its offset, N loads and N broadcasts), a gather about 22.
  if (__builtin_popcount(static_cast<unsigned>(lanes.raw)) * (N + 2) > 22 * N) {
    gatherRows<Size>(di, base, offset, rows, out);
    return;
  }
  alignas(64) std::int32_t o[16];
  hn::Store(offset, di, o);
  __m512i w[N];
  for (int r = 0; r < N; ++r) w[r] = _mm512_setzero_si512();
  const char* b = static_cast<const char*>(base);
  for (unsigned m = static_cast<unsigned>(lanes.raw); m != 0; m &= m - 1) {
    const __mmask16 bit = static_cast<__mmask16>(m & (0u - m));
    const char* at = b + static_cast<std::ptrdiff_t>(o[__builtin_ctz(m)]) * Size;
    for (int r = 0; r < N; ++r) {
      std::int32_t word;
      std::memcpy(&word, at + rows[r], sizeof word);
      w[r] = _mm512_mask_set1_epi32(w[r], bit, word);
    }
  }
  for (int r = 0; r < N; ++r) out[r] = VI{w[r]};
#else
  (void)lanes;
  gatherRows<Size>(di, base, offset, rows, out);
#endif
}

// The 4-byte word at element `index` of `table`, of Size-byte elements (a table of 2-byte
// elements is padded by two bytes), for the lanes of `lanes` (others may read 0).
template <int Size = 4> HWY_INLINE VI gatherLanes(DI di, const void* table, VI index, MF lanes) {
  constexpr std::int32_t rows[1] = {0};
  VI w[1];
  gatherWords<Size>(di, table, index, rows, lanes, w);
  return w[0];
}
// gatherPair for the lanes of `lanes` only.
HWY_INLINE void gatherPairLanes(DI di, const void* table, VI index, MF lanes, VI& first, VI& second) {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
  constexpr std::int32_t rows[2] = {0, 4};
  VI w[2];
  gatherWords<4>(di, table, index, rows, lanes, w);
  first = w[0], second = w[1];
#else
  (void)lanes;
  gatherPair(di, static_cast<const std::int32_t*>(table), index, first, second);
#endif
}

// The trilinear value at each lane's cell, for 16-bit, 8-bit and float voxels.
// Only the lanes of `lanes` are sure to be reconstructed; others may read as 0.
template <typename T> HWY_INLINE VF trilinear(DF df, DI di, const void* data, VI offset, const Cells& c, MF lanes) {
  if constexpr (std::is_same_v<T, float>) {
    auto row = [&](int o) HWY_ATTR { // the corners at o and o + 1 as one pair, lerped in x
      VI a, b;
      gatherPairLanes(di, data, hn::Add(offset, hn::Set(di, o)), lanes, a, b);
      return lerp(hn::BitCast(df, a), hn::BitCast(df, b), c.fx);
    };
    constexpr int dy = kEdge, dz = kEdge * kEdge;
    const VF c00 = row(0), c10 = row(dy), c01 = row(dz), c11 = row(dz + dy);
    return lerp(lerp(c00, c10, c.fy), lerp(c01, c11, c.fy), c.fz);
  } else {
    // The x-neighbouring corners of a row as one 4-byte word, split into its two voxels.
    constexpr int dy = kEdge, dz = kEdge * kEdge, size = static_cast<int>(sizeof(T));
    constexpr std::int32_t rows[4] = {0, dy * size, dz * size, (dz + dy) * size};
    VI words[4];
    gatherWords<size>(di, data, offset, rows, lanes, words);
    auto pairLerp = [&](VI w) HWY_ATTR {
      VI lo, hi;
      if constexpr (std::is_same_v<T, std::int16_t>) {
        lo = hn::ShiftRight<16>(hn::ShiftLeft<16>(w));
        hi = hn::ShiftRight<16>(w);
      } else if constexpr (std::is_same_v<T, std::uint16_t>) {
        lo = hn::And(w, hn::Set(di, 0xFFFF));
        hi = hn::BitCast(di, hn::ShiftRight<16>(hn::BitCast(DU(), w)));
      } else {
        lo = hn::And(w, hn::Set(di, 0xFF));
        hi = hn::And(hn::ShiftRight<8>(w), hn::Set(di, 0xFF));
      }
      const VF a = hn::ConvertTo(df, lo);
      return hn::Add(a, hn::Mul(c.fx, hn::Sub(hn::ConvertTo(df, hi), a)));
    };
    const VF x00 = pairLerp(words[0]), x10 = pairLerp(words[1]), x01 = pairLerp(words[2]), x11 = pairLerp(words[3]);
    return lerp(lerp(x00, x10, c.fy), lerp(x01, x11, c.fy), c.fz);
  }
}

// The trilinear value in the volume's units: the stored value scaled back where the layout is a
// float volume's 16-bit copy (for any other 16-bit volume the scale is 1 and the offset 0, so
// the value is exactly trilinear's).
template <typename T> HWY_INLINE VF sampleValue(DF df, DI di, const VolumeLayout& v, VI offset, const Cells& c, MF lanes) {
  const VF t = trilinear<T>(df, di, v.data, offset, c, lanes);
  if constexpr (std::is_same_v<T, std::uint16_t>) return hn::MulAdd(t, hn::Set(df, v.valueScale), hn::Set(df, v.valueOffset));
  return t;
}

// The decoded index-space gradients at a cell's 8 corners (GradientVolume's packed bricks),
// in the order 000, 100, 010, 110, 001, 101, 011, 111: each x-neighbour pair is one gather,
// decoded as GradientVolume::decode does.
struct GradientCorner {
  VF x, y, z;
};
HWY_INLINE void gradientCorners(DF df, DI di, const GradientLayout& g, VI offset, MF lanes, GradientCorner k[8]) {
  const VF scale = hn::Set(df, g.scale);
  const auto* base = reinterpret_cast<const std::int32_t*>(g.data);
  auto decode = [&](VI w) HWY_ATTR {
    const VF m = hn::ConvertTo(df, hn::BitCast(di, hn::ShiftRight<24>(hn::BitCast(DU(), w))));
    const VF s = hn::Mul(hn::Mul(m, m), scale);
    return GradientCorner{hn::Mul(hn::ConvertTo(df, hn::ShiftRight<24>(hn::ShiftLeft<24>(w))), s),
                          hn::Mul(hn::ConvertTo(df, hn::ShiftRight<24>(hn::ShiftLeft<16>(w))), s),
                          hn::Mul(hn::ConvertTo(df, hn::ShiftRight<24>(hn::ShiftLeft<8>(w))), s)};
  };
  constexpr int dy = kEdge, dz = kEdge * kEdge;
  VI w[8];
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
  (void)base;
  constexpr std::int32_t rows[8] = {0, 4, 4 * dy, 4 * dy + 4, 4 * dz, 4 * dz + 4, 4 * (dz + dy), 4 * (dz + dy) + 4};
  gatherWords<4>(di, g.data, offset, rows, lanes, w);
#else
  (void)lanes;
  gatherPair(di, base, offset, w[0], w[1]);
  gatherPair(di, base, hn::Add(offset, hn::Set(di, dy)), w[2], w[3]);
  gatherPair(di, base, hn::Add(offset, hn::Set(di, dz)), w[4], w[5]);
  gatherPair(di, base, hn::Add(offset, hn::Set(di, dz + dy)), w[6], w[7]);
#endif
  for (int i = 0; i < 8; ++i) k[i] = decode(w[i]);
}

// The interpolated index-space gradient: the corners lerped as GradientVolume::sampleCell does.
HWY_INLINE void gradient(DF df, DI di, const GradientLayout& g, VI offset, const Cells& c, MF lanes, VF& gx, VF& gy, VF& gz) {
  GradientCorner k[8];
  gradientCorners(df, di, g, offset, lanes, k);
  auto axis = [&](VF GradientCorner::*a) HWY_ATTR {
    const VF c00 = lerp(k[0].*a, k[1].*a, c.fx), c10 = lerp(k[2].*a, k[3].*a, c.fx);
    const VF c01 = lerp(k[4].*a, k[5].*a, c.fx), c11 = lerp(k[6].*a, k[7].*a, c.fx);
    return lerp(lerp(c00, c10, c.fy), lerp(c01, c11, c.fy), c.fz);
  };
  gx = axis(&GradientCorner::x);
  gy = axis(&GradientCorner::y);
  gz = axis(&GradientCorner::z);
}

// World-space normal from an index-space gradient (FrameContext::normalFromIndexF).
HWY_INLINE void toWorld(DF df, const float* m, VF gx, VF gy, VF gz, VF& nx, VF& ny, VF& nz) {
  auto row = [&](int r) HWY_ATTR {
    return hn::Add(hn::Add(hn::Mul(hn::Set(df, m[3 * r]), gx), hn::Mul(hn::Set(df, m[3 * r + 1]), gy)),
                   hn::Mul(hn::Set(df, m[3 * r + 2]), gz));
  };
  nx = row(0);
  ny = row(1);
  nz = row(2);
}

HWY_INLINE VF squaredLength(VF x, VF y, VF z) { return hn::Add(hn::Add(hn::Mul(x, x), hn::Mul(y, y)), hn::Mul(z, z)); }

// |(x, y, z)| from its square `len2`, or (where the squares overflow float, as gradients of
// values near 3e38 do) scaled by the largest component first: safeLength in Math.h, lane-wise.
HWY_INLINE VF lengthFrom(DF df, VF len2, VF x, VF y, VF z) {
  const MF over = hn::Not(hn::Le(len2, hn::Set(df, std::numeric_limits<float>::max()))); // Inf, NaN
  if (HWY_LIKELY(hn::AllFalse(df, over))) return hn::Sqrt(len2);
  const VF big = hn::Max(hn::Abs(x), hn::Max(hn::Abs(y), hn::Abs(z)));
  const VF inv = hn::Div(hn::Set(df, 1.0f), big);
  const VF scaled = hn::Mul(big, hn::Sqrt(squaredLength(hn::Mul(x, inv), hn::Mul(y, inv), hn::Mul(z, inv))));
  return hn::IfThenElse(over, scaled, hn::Sqrt(len2));
}

// HeadlightShader::factors on every lane: two-sided Blinn-Phong with the light at the eye,
// reduced to the colour factor (ambient + diffuse) and the added highlight.
HWY_INLINE void shadeFactors(DF df, DI di, const ShadingParams& s, VF nx, VF ny, VF nz, MF lanes, VF& f, VF& spec) {
  const VF len2 = squaredLength(nx, ny, nz);
  const VF ndote = hn::Add(hn::Add(hn::Mul(nx, hn::Set(df, s.toLight[0])), hn::Mul(ny, hn::Set(df, s.toLight[1]))),
                           hn::Mul(nz, hn::Set(df, s.toLight[2])));
  const VF one = hn::Set(df, 1.0f);
  const VF ndotl = hn::Min(hn::Div(hn::Abs(ndote), lengthFrom(df, len2, nx, ny, nz)), one);
  // The highlight's power, linear between table entries.
  const float size = static_cast<float>(s.highlightSize);
  const VF x = hn::Mul(ndotl, hn::Set(df, size));
  VI i = hn::ConvertTo(di, x);
  const auto top = hn::Gt(i, hn::Set(di, s.highlightSize - 1));
  i = hn::IfThenElse(top, hn::Zero(di), hn::Max(i, hn::Zero(di)));
  VI w0, w1;
  gatherPairLanes(di, s.highlight, i, lanes, w0, w1);
  const VF t0 = hn::BitCast(df, w0), t1 = hn::BitCast(df, w1);
  VF highlight = hn::Add(t0, hn::Mul(hn::Sub(x, hn::ConvertTo(df, i)), hn::Sub(t1, t0)));
  highlight = hn::IfThenElse(hn::RebindMask(df, top), hn::Set(df, s.highlight[s.highlightSize]), highlight);
  const auto lit = hn::Gt(len2, hn::Set(df, s.flat2));
  const VF diffuse = hn::IfThenElse(lit, ndotl, one);
  spec = hn::IfThenElseZero(lit, hn::Mul(hn::Set(df, s.specular), highlight));
  f = hn::Add(hn::Set(df, s.ambient), hn::Mul(hn::Set(df, s.diffuse), diffuse));
}

// HeadlightShader::apply: colour times factor plus highlight, clamped.
HWY_INLINE void applyShade(DF df, VF f, VF spec, VF& r, VF& g, VF& b) {
  const VF one = hn::Set(df, 1.0f);
  r = hn::Min(one, hn::Add(hn::Mul(r, f), spec));
  g = hn::Min(one, hn::Add(hn::Mul(g, f), spec));
  b = hn::Min(one, hn::Add(hn::Mul(b, f), spec));
}

// HeadlightShader::shade on every lane, at the interpolated normal.
HWY_INLINE void shade(DF df, DI di, const ShadingParams& s, VF nx, VF ny, VF nz, MF lanes, VF& r, VF& g, VF& b) {
  VF f, spec;
  shadeFactors(df, di, s, nx, ny, nz, lanes, f, spec);
  applyShade(df, f, spec, r, g, b);
}

// Lit at the voxels (RenderParams::shadeAtVoxels): each corner's normal lit, the factors
// weighted trilinearly in the scalar order (detail::shaded: corner k's weight as a product,
// summed k = 0..7), then applied once.
HWY_INLINE void shadeAtCorners(DF df, DI di, const GradientLayout& gl, const ShadingParams& s, VI offset, const Cells& c,
                               MF lanes, VF& r, VF& g, VF& b) {
  GradientCorner k[8];
  gradientCorners(df, di, gl, offset, lanes, k);
  const VF one = hn::Set(df, 1.0f);
  const VF wx[2] = {hn::Sub(one, c.fx), c.fx}, wy[2] = {hn::Sub(one, c.fy), c.fy}, wz[2] = {hn::Sub(one, c.fz), c.fz};
  VF lit = hn::Zero(df), added = hn::Zero(df);
  for (int i = 0; i < 8; ++i) {
    const VF w = hn::Mul(hn::Mul(wx[i & 1], wy[(i >> 1) & 1]), wz[(i >> 2) & 1]);
    VF nx, ny, nz, f, spec;
    toWorld(df, s.normalFromIndex, k[i].x, k[i].y, k[i].z, nx, ny, nz);
    shadeFactors(df, di, s, nx, ny, nz, lanes, f, spec);
    lit = hn::Add(lit, hn::IfThenZeroElse(hn::Eq(w, hn::Zero(df)), hn::Mul(w, f)));
    added = hn::Add(added, hn::IfThenZeroElse(hn::Eq(w, hn::Zero(df)), hn::Mul(w, spec)));
  }
  applyShade(df, lit, added, r, g, b);
}

// TransferTable::lookup's entry index on every lane.
HWY_INLINE VI transferIndex(DF df, DI di, const TransferLanes& t, VF v) {
  VF x = hn::Mul(hn::Sub(hn::Mul(v, hn::Set(df, t.pre)), hn::Set(df, t.lo)), hn::Set(df, t.scale));
  x = hn::Min(hn::Max(x, hn::Zero(df)), hn::Set(df, t.last));
  return hn::ConvertTo(di, hn::Add(x, hn::Set(df, 0.5f)));
}

// Steps from each lane's sample to the face of its block (2^Shift cells) along the ray.
struct BrickExit {
  VF invDx, invDy, invDz; // 1 / step per axis; 0 where the ray does not move on it
  hn::Mask<DF> posX, posY, posZ, moveX, moveY, moveZ;
  HWY_INLINE void init(DF df, const Rays& r) {
    const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    moveX = hn::Ne(r.dx, zero), moveY = hn::Ne(r.dy, zero), moveZ = hn::Ne(r.dz, zero);
    posX = hn::Gt(r.dx, zero), posY = hn::Gt(r.dy, zero), posZ = hn::Gt(r.dz, zero);
    invDx = hn::IfThenElseZero(moveX, hn::Div(one, hn::IfThenElse(moveX, r.dx, one)));
    invDy = hn::IfThenElseZero(moveY, hn::Div(one, hn::IfThenElse(moveY, r.dy, one)));
    invDz = hn::IfThenElseZero(moveZ, hn::Div(one, hn::IfThenElse(moveZ, r.dz, one)));
  }
  template <int Shift> HWY_INLINE VF steps(DF df, DI di, const Rays& r, const Cells& c) const {
    const VF inf = hn::Set(df, std::numeric_limits<float>::infinity());
    auto axis = [&](VI cell, VF p, hn::Mask<DF> pos, hn::Mask<DF> move, VF inv) HWY_ATTR {
      const VI brick = hn::ShiftRight<Shift>(cell);
      const VI face = hn::ShiftLeft<Shift>(hn::Add(brick, hn::IfThenElseZero(hn::RebindMask(di, pos), hn::Set(di, 1))));
      const VF t = hn::Mul(hn::Sub(hn::ConvertTo(df, face), p), inv);
      return hn::IfThenElse(move, hn::Max(t, hn::Zero(df)), inf);
    };
    return hn::Min(hn::Min(axis(c.i, r.px, posX, moveX, invDx), axis(c.j, r.py, posY, moveY, invDy)),
                   axis(c.k, r.pz, posZ, moveZ, invDz));
  }
  // The same to the face of the cube of `reach` more blocks on every side of the lane's block.
  template <int Shift> HWY_INLINE VF boxSteps(DF df, DI di, const Rays& r, const Cells& c, VI reach) const {
    const VF inf = hn::Set(df, std::numeric_limits<float>::infinity());
    const VI up = hn::Add(reach, hn::Set(di, 1)), down = hn::Neg(reach);
    auto axis = [&](VI cell, VF p, hn::Mask<DF> pos, hn::Mask<DF> move, VF inv) HWY_ATTR {
      const VI block = hn::Add(hn::ShiftRight<Shift>(cell), hn::IfThenElse(hn::RebindMask(di, pos), up, down));
      const VF t = hn::Mul(hn::Sub(hn::ConvertTo(df, hn::ShiftLeft<Shift>(block)), p), inv);
      return hn::IfThenElse(move, hn::Max(t, hn::Zero(df)), inf);
    };
    return hn::Min(hn::Min(axis(c.i, r.px, posX, moveX, invDx), axis(c.j, r.py, posY, moveY, invDy)),
                   axis(c.k, r.pz, posZ, moveZ, invDz));
  }
};

// How far all lanes may jump: every active lane stays within its block of 2^Shift cells for
// the samples it skips (at least one step), and how many samples of active lanes that skips.
// `toExit`: each lane's steps to the face of the empty region it is in.
HWY_INLINE std::int32_t jumpSteps(DF df, DI di, VF toExit, const Rays& r, MF active, std::int32_t k,
                                  std::uint64_t& skipped) {
  const VF inf = hn::Set(df, std::numeric_limits<float>::infinity());
  const VF s = hn::IfThenElse(active, toExit, inf);
  const float m = hn::GetLane(hn::MinOfLanes(df, s));
  const std::int32_t jump = m >= 1.0f ? (m < 1e6f ? static_cast<std::int32_t>(m) : 1000000) : 1;
  if (jump > 1) { // samples k+1 .. k+jump-1 of the active lanes that still have them
    const VI left = hn::Sub(hn::Sub(r.steps, hn::Set(di, k)), hn::Set(di, 1));
    const VI n = hn::IfThenElseZero(hn::RebindMask(di, active), hn::Min(left, hn::Set(di, jump - 1)));
    skipped += static_cast<std::uint64_t>(hn::GetLane(hn::SumOfLanes(di, n)));
  }
  return jump;
}
template <int Shift>
HWY_INLINE std::int32_t jumpSteps(DF df, DI di, const BrickExit& exit, const Rays& r, const Cells& c, MF active,
                                  std::int32_t k, std::uint64_t& skipped) {
  return jumpSteps(df, di, exit.template steps<Shift>(df, di, r, c), r, active, k, skipped);
}

// Where no active lane can see its 4^3 block: the widest empty block around them decides the
// jump: to the nearest macro block face when no lane's 32^3 block can be seen, else to the
// nearest brick face when no lane's brick can, else to the nearest 4^3 block face. `coarse`
// and `macro` tell per lane whether its brick / macro block can be seen (from an index).
template <class Coarse, class Macro>
HWY_INLINE std::int32_t jumpInvisible(DF df, DI di, const BlockTables& bt, const BrickExit& exit, const Rays& r,
                                      const Cells& c, MF active, std::int32_t k, std::uint64_t& skipped,
                                      Coarse&& coarse, Macro&& macro) {
  if (!hn::AllFalse(df, hn::And(active, coarse(blockIndex<kCoarseShift>(di, c, bt.coarseX, bt.coarseY))))) {
    return jumpSteps<kFineShift>(df, di, exit, r, c, active, k, skipped);
  }
  if (hn::AllFalse(df, hn::And(active, macro(blockIndex<kMacroShift>(di, c, bt.macroX, bt.macroY))))) {
    return jumpSteps<kMacroShift>(df, di, exit, r, c, active, k, skipped);
  }
  return jumpSteps<kCoarseShift>(df, di, exit, r, c, active, k, skipped);
}

HWY_INLINE std::uint64_t count(DF df, MF m) { return static_cast<std::uint64_t>(hn::CountTrue(df, m)); }

HWY_INLINE VI maxSteps(DI di, const Rays& r, std::int32_t& out) {
  out = hn::GetLane(hn::MaxOfLanes(di, r.steps));
  return r.steps;
}

} // namespace voxlab::core::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif // include guard
