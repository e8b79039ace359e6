// What a gather costs on this CPU, against reading the lanes one by one: the choice that
// kernels/Sampling-inl.h makes per SIMD target (gatherWords, gatherPair). Each step reads the
// four x-pair rows of a trilinear cell (four 4-byte words a lane) from a table that stays in L1,
// as the 16-bit trilinear sample does; the pair rows read two words a lane, as float cells and
// packed gradients do. Prints a Markdown table of ns per step; never asserts.
//   build/release/bin/voxlab_bench_gathers [--steps N]
#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

alignas(64) std::int32_t table[1 << 13]; // 32 KiB; the steps read its first 18 KiB (L1)
constexpr int kRows[4] = {0, 17, 289, 306}; // a 17^3 brick's x-pair rows
long long steps = 1 << 22;
unsigned sink = 0; // every result feeds it, so nothing is optimised away

double nsPerStep(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / static_cast<double>(steps);
}

__attribute__((target("avx2"))) __m256i offsets8(long long s) {
  return _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>((s * 7) & 4095)), _mm256_setr_epi32(0, 1, 2, 3, 17, 18, 19, 20));
}

__attribute__((target("avx2"))) double avx2Hardware() {
  __m256i acc = _mm256_setzero_si256();
  const auto t0 = std::chrono::steady_clock::now();
  for (long long s = 0; s < steps; ++s) {
    const __m256i o = offsets8(s);
    for (int r : kRows) acc = _mm256_add_epi32(acc, _mm256_i32gather_epi32(table, _mm256_add_epi32(o, _mm256_set1_epi32(r)), 4));
  }
  const double ns = nsPerStep(t0);
  sink += static_cast<unsigned>(_mm256_extract_epi32(acc, 0));
  return ns;
}

// The lanes of `mask` one by one: scalar loads into a vector's worth of words.
__attribute__((target("avx2"))) double avx2Lanes(unsigned mask) {
  __m256i acc = _mm256_setzero_si256();
  const auto t0 = std::chrono::steady_clock::now();
  for (long long s = 0; s < steps; ++s) {
    alignas(32) std::int32_t o[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(o), offsets8(s));
    alignas(32) std::int32_t w[4][8] = {};
    for (unsigned m = mask; m != 0; m &= m - 1) {
      const int lane = __builtin_ctz(m);
      for (int r = 0; r < 4; ++r) w[r][lane] = table[o[lane] + kRows[r]];
    }
    for (auto& row : w) acc = _mm256_add_epi32(acc, _mm256_load_si256(reinterpret_cast<const __m256i*>(row)));
  }
  const double ns = nsPerStep(t0);
  sink += static_cast<unsigned>(_mm256_extract_epi32(acc, 0));
  return ns;
}

// Two words a lane: 64-bit gathers with 64-bit offsets (vpgatherqq) or 32-bit indices (vpgatherdq).
__attribute__((target("avx2"))) double avx2Pairs(bool indices32) {
  __m256i acc = _mm256_setzero_si256();
  const auto* words = reinterpret_cast<const long long*>(table);
  const auto t0 = std::chrono::steady_clock::now();
  for (long long s = 0; s < steps; ++s) {
    const __m256i o = offsets8(s);
    for (int r : kRows) {
      const __m256i i = _mm256_add_epi32(o, _mm256_set1_epi32(r));
      __m256i lo, hi;
      if (indices32) {
        lo = _mm256_i32gather_epi64(words, _mm256_castsi256_si128(i), 4);
        hi = _mm256_i32gather_epi64(words, _mm256_extracti128_si256(i, 1), 4);
      } else {
        lo = _mm256_i64gather_epi64(words, _mm256_slli_epi64(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(i)), 2), 1);
        hi = _mm256_i64gather_epi64(words, _mm256_slli_epi64(_mm256_cvtepi32_epi64(_mm256_extracti128_si256(i, 1)), 2), 1);
      }
      acc = _mm256_add_epi32(acc, _mm256_xor_si256(lo, hi));
    }
  }
  const double ns = nsPerStep(t0);
  sink += static_cast<unsigned>(_mm256_extract_epi32(acc, 0));
  return ns;
}

__attribute__((target("avx512f"))) __m512i offsets16(long long s) {
  return _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>((s * 7) & 4095)),
                          _mm512_setr_epi32(0, 1, 2, 3, 17, 18, 19, 20, 289, 290, 291, 292, 306, 307, 308, 309));
}

// GCC 12's _mm512_reduce_add_epi32 warns of an uninitialised value in its own header.
__attribute__((target("avx512f"))) unsigned first(__m512i v) {
  alignas(64) std::int32_t lanes[16];
  _mm512_store_si512(lanes, v);
  return static_cast<unsigned>(lanes[0]);
}

__attribute__((target("avx512f"))) double avx512Hardware() {
  __m512i acc = _mm512_setzero_si512();
  const auto t0 = std::chrono::steady_clock::now();
  for (long long s = 0; s < steps; ++s) {
    const __m512i o = offsets16(s);
    for (int r : kRows) acc = _mm512_add_epi32(acc, _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), 0xFFFF, _mm512_add_epi32(o, _mm512_set1_epi32(r)), table, 4));
  }
  const double ns = nsPerStep(t0);
  sink += first(acc);
  return ns;
}

// The lanes of `mask` one by one with masked broadcasts, as gatherWords does on AVX-512.
__attribute__((target("avx512f"))) double avx512Lanes(unsigned mask) {
  __m512i acc = _mm512_setzero_si512();
  const auto t0 = std::chrono::steady_clock::now();
  for (long long s = 0; s < steps; ++s) {
    alignas(64) std::int32_t o[16];
    _mm512_store_si512(o, offsets16(s));
    __m512i w[4] = {_mm512_setzero_si512(), _mm512_setzero_si512(), _mm512_setzero_si512(), _mm512_setzero_si512()};
    for (unsigned m = mask; m != 0; m &= m - 1) {
      const auto bit = static_cast<__mmask16>(m & (0u - m));
      const std::int32_t* at = table + o[__builtin_ctz(m)];
      for (int r = 0; r < 4; ++r) w[r] = _mm512_mask_set1_epi32(w[r], bit, at[kRows[r]]);
    }
    for (const __m512i& row : w) acc = _mm512_add_epi32(acc, row);
  }
  const double ns = nsPerStep(t0);
  sink += first(acc);
  return ns;
}

} // namespace

int main(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--steps") steps = std::max(1LL, std::atoll(argv[i + 1]));
  for (int i = 0; i < (1 << 13); ++i) table[i] = static_cast<std::int32_t>(static_cast<unsigned>(i) * 2654435761u);
  std::printf("One step: the four x-pair rows of a cell for every lane of a vector, table in L1, %lld steps. ns per step.\n\n", steps);
  std::printf("| target | read | lanes on | ns/step |\n|---|---|---|---|\n");
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) {
    std::printf("| AVX2 | 4 x vpgatherdd | 8 | %.2f |\n", avx2Hardware());
    for (unsigned k : {8u, 4u, 2u, 1u}) std::printf("| AVX2 | lane by lane, scalar loads | %u | %.2f |\n", k, avx2Lanes((1u << k) - 1));
    std::printf("| AVX2 | pairs: 8 x vpgatherqq (64-bit offsets) | 8 | %.2f |\n", avx2Pairs(false));
    std::printf("| AVX2 | pairs: 8 x vpgatherdq (32-bit indices) | 8 | %.2f |\n", avx2Pairs(true));
  }
  if (__builtin_cpu_supports("avx512f")) {
    std::printf("| AVX-512 | 4 x vpgatherdd | 16 | %.2f |\n", avx512Hardware());
    for (unsigned k : {16u, 8u, 3u, 1u})
      std::printf("| AVX-512 | lane by lane, masked broadcasts | %u | %.2f |\n", k, avx512Lanes(k == 16 ? 0xFFFFu : (1u << k) - 1));
  }
  std::printf("\n(checksum %u)\n", sink);
}
