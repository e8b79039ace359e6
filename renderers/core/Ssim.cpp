#include "core/Ssim.h"

#include "core/ColorSpace.h"

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace voxlab::core {

namespace {

// The SSIM of a window is computed from four Gaussian-filtered quantities of the (shifted)
// samples a', b': E[a'], E[b'], E[a'b'] and E[(a-b)^2]. With p = mu_a mu_b and
// s = mu_a - mu_b,
//   mu_a^2 + mu_b^2 = 2p + s^2,   sigma_a^2 + sigma_b^2 = 2 sigma_ab + sigma_(a-b)^2,
//   sigma_(a-b)^2 = E[(a-b)^2] - s^2,
// so SSIM = (2p + C1)(2 sigma_ab + C2) / ((2p + s^2 + C1)(2 sigma_ab + sigma_(a-b)^2 + C2)).
// This form is exactly 1 for identical images (s and sigma_(a-b)^2 are exactly 0 there),
// exactly symmetric in a and b, and loses less to cancellation than E[a^2] - mu_a^2 in float.
constexpr std::size_t kQuantities = 4;

// Horizontal pass: out[x] = sum_k w[k] in[x + k], for x in [0, outWidth).
void filterRow(const float* in, const float* w, int n, std::size_t outWidth, float* out) {
  std::size_t x = 0;
#if defined(__SSE2__)
  // Four independent accumulators per iteration: the sums are add-latency bound otherwise.
  for (; x + 16 <= outWidth; x += 16) {
    const float* src = in + x;
    __m128 wk = _mm_set1_ps(w[0]);
    __m128 acc0 = _mm_mul_ps(wk, _mm_loadu_ps(src));
    __m128 acc1 = _mm_mul_ps(wk, _mm_loadu_ps(src + 4));
    __m128 acc2 = _mm_mul_ps(wk, _mm_loadu_ps(src + 8));
    __m128 acc3 = _mm_mul_ps(wk, _mm_loadu_ps(src + 12));
    for (int k = 1; k < n; ++k) {
      wk = _mm_set1_ps(w[k]);
      const float* sk = src + k;
      acc0 = _mm_add_ps(acc0, _mm_mul_ps(wk, _mm_loadu_ps(sk)));
      acc1 = _mm_add_ps(acc1, _mm_mul_ps(wk, _mm_loadu_ps(sk + 4)));
      acc2 = _mm_add_ps(acc2, _mm_mul_ps(wk, _mm_loadu_ps(sk + 8)));
      acc3 = _mm_add_ps(acc3, _mm_mul_ps(wk, _mm_loadu_ps(sk + 12)));
    }
    _mm_storeu_ps(out + x, acc0);
    _mm_storeu_ps(out + x + 4, acc1);
    _mm_storeu_ps(out + x + 8, acc2);
    _mm_storeu_ps(out + x + 12, acc3);
  }
  for (; x + 4 <= outWidth; x += 4) {
    __m128 acc = _mm_mul_ps(_mm_set1_ps(w[0]), _mm_loadu_ps(in + x));
    for (int k = 1; k < n; ++k) {
      acc = _mm_add_ps(acc, _mm_mul_ps(_mm_set1_ps(w[k]), _mm_loadu_ps(in + x + k)));
    }
    _mm_storeu_ps(out + x, acc);
  }
#endif
  for (; x < outWidth; ++x) {
    float acc = w[0] * in[x];
    for (int k = 1; k < n; ++k) {
      acc += w[k] * in[x + static_cast<std::size_t>(k)];
    }
    out[x] = acc;
  }
}

struct SsimConstants {
  float shift;
  float c1;
  float c2;
};

// One window's SSIM from its filtered moments (see the comment on kQuantities).
inline float ssimFromMoments(float ma, float mb, float mab, float mdd, const SsimConstants& k) {
  const float muA = ma + k.shift;
  const float muB = mb + k.shift;
  const float p2 = 2.0f * (muA * muB);
  const float d = ma - mb;
  const float d2 = d * d;
  const float cov2 = 2.0f * (mab - ma * mb);
  const float varD = std::max(mdd - d2, 0.0f);
  const float v = ((p2 + k.c1) * (cov2 + k.c2)) / ((p2 + d2 + k.c1) * (cov2 + varD + k.c2));
  return std::clamp(v, -1.0f, 1.0f);
}

// Vertical pass over the ring for one output row, fused with the SSIM formula; returns the
// row's sum of SSIM values. rows[q][k] is the filtered row of quantity q, window row k.
double ssimRow(const float* const* rows, const float* w, int n, std::size_t outWidth,
               const SsimConstants& k) {
  std::size_t x = 0;
  double total = 0.0;
#if defined(__SSE2__)
  {
    const __m128 shift = _mm_set1_ps(k.shift);
    const __m128 c1 = _mm_set1_ps(k.c1);
    const __m128 c2 = _mm_set1_ps(k.c2);
    const __m128 two = _mm_set1_ps(2.0f);
    const __m128 zero = _mm_setzero_ps();
    const __m128 one = _mm_set1_ps(1.0f);
    const __m128 minusOne = _mm_set1_ps(-1.0f);
    __m128 sum = _mm_setzero_ps();
    for (; x + 4 <= outWidth; x += 4) {
      // The four quantities' sums are independent chains, which hides the add latency.
      __m128 m[kQuantities];
      const std::size_t ns = static_cast<std::size_t>(n);
      {
        const __m128 w0 = _mm_set1_ps(w[0]);
        for (std::size_t q = 0; q < kQuantities; ++q) {
          m[q] = _mm_mul_ps(w0, _mm_loadu_ps(rows[q * ns] + x));
        }
      }
      for (std::size_t j = 1; j < ns; ++j) {
        const __m128 wj = _mm_set1_ps(w[j]);
        m[0] = _mm_add_ps(m[0], _mm_mul_ps(wj, _mm_loadu_ps(rows[j] + x)));
        m[1] = _mm_add_ps(m[1], _mm_mul_ps(wj, _mm_loadu_ps(rows[ns + j] + x)));
        m[2] = _mm_add_ps(m[2], _mm_mul_ps(wj, _mm_loadu_ps(rows[2 * ns + j] + x)));
        m[3] = _mm_add_ps(m[3], _mm_mul_ps(wj, _mm_loadu_ps(rows[3 * ns + j] + x)));
      }
      const __m128 muA = _mm_add_ps(m[0], shift);
      const __m128 muB = _mm_add_ps(m[1], shift);
      const __m128 p2 = _mm_mul_ps(two, _mm_mul_ps(muA, muB));
      const __m128 d = _mm_sub_ps(m[0], m[1]);
      const __m128 d2 = _mm_mul_ps(d, d);
      const __m128 cov2 = _mm_mul_ps(two, _mm_sub_ps(m[2], _mm_mul_ps(m[0], m[1])));
      const __m128 varD = _mm_max_ps(_mm_sub_ps(m[3], d2), zero);
      const __m128 num = _mm_mul_ps(_mm_add_ps(p2, c1), _mm_add_ps(cov2, c2));
      const __m128 den =
          _mm_mul_ps(_mm_add_ps(_mm_add_ps(p2, d2), c1), _mm_add_ps(_mm_add_ps(cov2, varD), c2));
      const __m128 v = _mm_min_ps(_mm_max_ps(_mm_div_ps(num, den), minusOne), one);
      sum = _mm_add_ps(sum, v);
    }
    alignas(16) float lanes[4];
    _mm_store_ps(lanes, sum);
    total = (static_cast<double>(lanes[0]) + lanes[1]) + (static_cast<double>(lanes[2]) + lanes[3]);
  }
#endif
  for (; x < outWidth; ++x) {
    float m[kQuantities];
    for (std::size_t q = 0; q < kQuantities; ++q) {
      const float* const* r = rows + q * static_cast<std::size_t>(n);
      float acc = w[0] * r[0][x];
      for (int j = 1; j < n; ++j) {
        acc += w[j] * r[j][x];
      }
      m[q] = acc;
    }
    total += static_cast<double>(ssimFromMoments(m[0], m[1], m[2], m[3], k));
  }
  return total;
}

// Mean SSIM per channel of two images streamed row by row: load(y, rowsA, rowsB) writes row y
// of each image as `channels` planar float rows of `width` samples (rowsA + c * width). Each
// row is loaded exactly once, top to bottom. `shifts[c]` is subtracted from channel c before
// the moments are taken (any value near the channel's mean; the result does not depend on it
// in exact arithmetic). Adds each channel's mean SSIM to meanPerChannel[c].
template <class Loader>
void ssimStreamed(int width, int height, int channels, const double* ranges, const float* shifts,
                  const SsimOptions& options, Loader&& load, double* meanPerChannel) {
  constexpr int kMaxWindow = 64;
  const int n = std::max(1, std::min({options.windowSize, kMaxWindow, width, height}));
  const std::size_t W = static_cast<std::size_t>(width);
  const std::size_t OW = static_cast<std::size_t>(width - n + 1);
  const std::size_t OH = static_cast<std::size_t>(height - n + 1);
  const std::size_t N = static_cast<std::size_t>(n);
  const std::size_t C = static_cast<std::size_t>(channels);

  // Normalised 1-D Gaussian; the 2-D window is its outer product and also sums to 1.
  float w[kMaxWindow];
  {
    const double centre = 0.5 * (n - 1);
    const double sigma = options.sigma > 0.0 ? options.sigma : 1.5;
    double g[kMaxWindow];
    double total = 0.0;
    for (std::size_t k = 0; k < N; ++k) {
      const double x = static_cast<double>(k) - centre;
      g[k] = std::exp(-x * x / (2.0 * sigma * sigma));
      total += g[k];
    }
    for (std::size_t k = 0; k < N; ++k) {
      w[k] = static_cast<float>(g[k] / total);
    }
  }

  std::vector<SsimConstants> k(C);
  for (std::size_t c = 0; c < C; ++c) {
    const double L = ranges[c] > 0.0 ? ranges[c] : 1.0;
    k[c] = {shifts[c], static_cast<float>((options.k1 * L) * (options.k1 * L)),
            static_cast<float>((options.k2 * L) * (options.k2 * L))};
  }

  // Scratch: the loaded rows, one row per quantity, and per channel a ring of the last n
  // horizontally filtered rows of each quantity.
  std::vector<float> scratch(2 * C * W + kQuantities * W + C * kQuantities * N * OW);
  float* rowsA = scratch.data();
  float* rowsB = rowsA + C * W;
  float* quant = rowsB + C * W;
  float* ring = quant + kQuantities * W;
  auto ringRow = [&](std::size_t c, std::size_t q, std::size_t slot) {
    return ring + ((c * kQuantities + q) * N + slot) * OW;
  };
  std::vector<double> sums(C, 0.0);
  const float* window[kQuantities * kMaxWindow];

  for (int y = 0; y < height; ++y) {
    load(y, rowsA, rowsB);
    const std::size_t slot = static_cast<std::size_t>(y % n);
    for (std::size_t c = 0; c < C; ++c) {
      const float* ra = rowsA + c * W;
      const float* rb = rowsB + c * W;
      const float shift = k[c].shift;
      float* qa = quant;
      float* qb = qa + W;
      float* qab = qb + W;
      float* qdd = qab + W;
      for (std::size_t x = 0; x < W; ++x) {
        const float sa = ra[x] - shift;
        const float sb = rb[x] - shift;
        const float d = ra[x] - rb[x];
        qa[x] = sa;
        qb[x] = sb;
        qab[x] = sa * sb;
        qdd[x] = d * d;
      }
      for (std::size_t q = 0; q < kQuantities; ++q) {
        filterRow(quant + q * W, w, n, OW, ringRow(c, q, slot));
      }
    }
    if (y < n - 1) {
      continue;
    }
    const int top = y - n + 1; // this output row's window covers input rows top .. y
    for (std::size_t c = 0; c < C; ++c) {
      for (std::size_t q = 0; q < kQuantities; ++q) {
        for (std::size_t j = 0; j < N; ++j) {
          window[q * N + j] = ringRow(c, q, static_cast<std::size_t>(top + static_cast<int>(j)) % N);
        }
      }
      sums[c] += ssimRow(window, w, n, OW, k[c]);
    }
  }
  const double count = static_cast<double>(OW) * static_cast<double>(OH);
  for (std::size_t c = 0; c < C; ++c) {
    meanPerChannel[c] += sums[c] / count;
  }
}

// Loads planar float rows from interleaved samples (8-bit or float), first `channels` channels.
template <class T>
auto interleavedLoader(const T* a, const T* b, int width, int step, int channels) {
  return [=](int y, float* rowsA, float* rowsB) {
    const std::size_t W = static_cast<std::size_t>(width);
    const std::size_t S = static_cast<std::size_t>(step);
    const T* pa = a + static_cast<std::size_t>(y) * W * S;
    const T* pb = b + static_cast<std::size_t>(y) * W * S;
    for (std::size_t c = 0; c < static_cast<std::size_t>(channels); ++c) {
      float* oa = rowsA + c * W;
      float* ob = rowsB + c * W;
      for (std::size_t x = 0; x < W; ++x) {
        oa[x] = static_cast<float>(pa[x * S + c]);
        ob[x] = static_cast<float>(pb[x * S + c]);
      }
    }
  };
}

// Shifts for L*, a*, b*: about the middle of each channel's occupied range.
constexpr float kLabShifts[3] = {50.0f, 0.0f, 0.0f};

} // namespace

double ssim(const float* a, const float* b, int width, int height, int channels,
            const double* ranges, const SsimOptions& options) {
  if (width <= 0 || height <= 0 || channels <= 0) {
    return 1.0;
  }
  // Shift each channel by the mean of both images (symmetric in a and b).
  const std::size_t C = static_cast<std::size_t>(channels);
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<double> sum(C, 0.0);
  for (std::size_t p = 0; p < pixels; ++p) {
    for (std::size_t c = 0; c < C; ++c) {
      sum[c] += static_cast<double>(a[p * C + c]) + static_cast<double>(b[p * C + c]);
    }
  }
  std::vector<float> shifts(C);
  for (std::size_t c = 0; c < C; ++c) {
    shifts[c] = static_cast<float>(sum[c] / (2.0 * static_cast<double>(pixels)));
  }
  std::vector<double> mean(C, 0.0);
  ssimStreamed(width, height, channels, ranges, shifts.data(), options,
               interleavedLoader(a, b, width, channels, channels), mean.data());
  double total = 0.0;
  for (const double m : mean) {
    total += m;
  }
  return total / channels;
}

double ssimLab(const std::uint8_t* a, const std::uint8_t* b, int width, int height, int channels,
               const SsimOptions& options, const LabRanges& ranges) {
  return ssimLab(a, b, width, height, channels, options, ranges, nullptr);
}

double ssimLab(const std::uint8_t* a, const std::uint8_t* b, int width, int height, int channels,
               const SsimOptions& options, const LabRanges& ranges, const LabRowObserver& observe) {
  if (width <= 0 || height <= 0) {
    return 1.0;
  }
  const std::size_t W = static_cast<std::size_t>(width);
  const std::size_t S = static_cast<std::size_t>(channels);
  const double r[3] = {ranges.L, ranges.a, ranges.b};
  double mean[3] = {0.0, 0.0, 0.0};
  ssimStreamed(width, height, 3, r, kLabShifts, options,
               [&](int y, float* rowsA, float* rowsB) {
                 const std::size_t offset = static_cast<std::size_t>(y) * W * S;
                 srgbImageToLab(a + offset, W, channels, rowsA, rowsA + W, rowsA + 2 * W, 1);
                 srgbImageToLab(b + offset, W, channels, rowsB, rowsB + W, rowsB + 2 * W, 1);
                 if (observe) {
                   observe(rowsA, rowsB, W);
                 }
               },
               mean);
  return (mean[0] + mean[1] + mean[2]) / 3.0;
}

double ssimChannels(const std::uint8_t* a, const std::uint8_t* b, int width, int height,
                    int channels, int comparedChannels, const SsimOptions& options) {
  if (width <= 0 || height <= 0 || comparedChannels <= 0) {
    return 1.0;
  }
  const std::size_t C = static_cast<std::size_t>(comparedChannels);
  const std::vector<double> ranges(C, 255.0);
  const std::vector<float> shifts(C, 127.5f);
  std::vector<double> mean(C, 0.0);
  ssimStreamed(width, height, comparedChannels, ranges.data(), shifts.data(), options,
               interleavedLoader(a, b, width, channels, comparedChannels), mean.data());
  double total = 0.0;
  for (const double m : mean) {
    total += m;
  }
  return total / comparedChannels;
}

} // namespace voxlab::core
