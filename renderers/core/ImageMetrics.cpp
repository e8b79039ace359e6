#include "core/ImageMetrics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace voxlab::core {

ImageDifference compareImages(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels,
                              int channels, int comparedChannels) {
  ImageDifference d;
  double sum = 0.0;
  for (std::size_t p = 0; p < pixels; ++p) {
    for (int c = 0; c < comparedChannels; ++c) {
      const std::size_t i = p * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c);
      const int e = std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
      sum += static_cast<double>(e) * e;
      d.maxAbsError = e > d.maxAbsError ? e : d.maxAbsError;
    }
  }
  const double n = static_cast<double>(pixels) * comparedChannels;
  d.meanSquaredError = n > 0 ? sum / n : 0.0;
  d.psnr = d.meanSquaredError > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / d.meanSquaredError)
                                    : std::numeric_limits<double>::infinity();
  return d;
}

// ---- Per-pixel difference maps --------------------------------------------------------------

namespace {

// dE*ab of two 8-bit sRGB pixel runs, converted in chunks so that no whole-image Lab copy is
// needed; calls sink(firstPixel, dE, count) per chunk.
template <class Sink>
void deltaERun(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, int channels,
               Sink&& sink) {
  constexpr std::size_t kChunk = 2048;
  std::vector<float> buf(7 * kChunk);
  float* la = buf.data();
  float* lb = la + 3 * kChunk;
  float* e = lb + 3 * kChunk;
  const std::size_t step = static_cast<std::size_t>(channels);
  for (std::size_t p0 = 0; p0 < pixels; p0 += kChunk) {
    const std::size_t count = std::min(kChunk, pixels - p0);
    srgbImageToLab(a + p0 * step, count, channels, la, la + kChunk, la + 2 * kChunk, 1);
    srgbImageToLab(b + p0 * step, count, channels, lb, lb + kChunk, lb + 2 * kChunk, 1);
    deltaE76Planar(la, lb, kChunk, count, e);
    sink(p0, static_cast<const float*>(e), count);
  }
}

} // namespace

void differenceMap(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels, int channels,
                   int comparedChannels, DifferenceMode mode, float* out) {
  if (mode == DifferenceMode::Rgb) {
    const std::size_t step = static_cast<std::size_t>(channels);
    for (std::size_t p = 0; p < pixels; ++p) {
      int sum = 0;
      for (int c = 0; c < comparedChannels; ++c) {
        const int e = static_cast<int>(a[p * step + static_cast<std::size_t>(c)]) -
                      static_cast<int>(b[p * step + static_cast<std::size_t>(c)]);
        sum += e * e;
      }
      out[p] = std::sqrt(static_cast<float>(sum));
    }
    return;
  }
  deltaERun(a, b, pixels, channels, [out](std::size_t p0, const float* e, std::size_t count) {
    std::copy(e, e + count, out + p0);
  });
}

std::vector<float> differenceMap(const std::uint8_t* a, const std::uint8_t* b, std::size_t pixels,
                                 int channels, int comparedChannels, DifferenceMode mode) {
  std::vector<float> out(pixels);
  differenceMap(a, b, pixels, channels, comparedChannels, mode, out.data());
  return out;
}

void differenceHeatMap(const float* difference, std::size_t pixels, float maxValue,
                       std::uint8_t* rgb) {
  const auto toByte = [](float x) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f));
  };
  for (std::size_t p = 0; p < pixels; ++p) {
    const float v = difference[p];
    float t;
    if (!(v > 0.0f)) {
      t = std::isnan(v) ? 1.0f : 0.0f;
    } else {
      t = maxValue > 0.0f ? std::min(v / maxValue, 1.0f) : 1.0f;
    }
    // Three equal thirds: black -> red, red -> yellow, yellow -> white.
    const float s = 3.0f * t;
    rgb[3 * p + 0] = toByte(s);
    rgb[3 * p + 1] = toByte(s - 1.0f);
    rgb[3 * p + 2] = toByte(s - 2.0f);
  }
}

std::vector<std::uint8_t> differenceHeatMap(const float* difference, std::size_t pixels,
                                            float maxValue) {
  std::vector<std::uint8_t> rgb(3 * pixels);
  differenceHeatMap(difference, pixels, maxValue, rgb.data());
  return rgb;
}

// ---- Everything at once ---------------------------------------------------------------------

ImageComparison compareImagesDetailed(const std::uint8_t* a, const std::uint8_t* b, int width,
                                      int height, int channels, int comparedChannels,
                                      const SsimOptions& options) {
  ImageComparison r;
  if (width <= 0 || height <= 0) {
    r.psnr = std::numeric_limits<double>::infinity();
    return r;
  }
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const ImageDifference d = compareImages(a, b, pixels, channels, comparedChannels);
  r.meanSquaredError = d.meanSquaredError;
  r.psnr = d.psnr;
  r.maxAbsError = d.maxAbsError;

  // One pass: each row is converted to Lab once, for SSIM and for dE.
  std::vector<float> rowE(static_cast<std::size_t>(width));
  double sumE = 0.0;
  float maxE = 0.0f;
  r.ssim = ssimLab(a, b, width, height, channels, options, LabRanges{},
                   [&](const float* labA, const float* labB, std::size_t w) {
                     deltaE76Planar(labA, labB, w, w, rowE.data());
                     double rowSum = 0.0;
                     for (std::size_t x = 0; x < w; ++x) {
                       rowSum += static_cast<double>(rowE[x]);
                       maxE = std::max(maxE, rowE[x]);
                     }
                     sumE += rowSum;
                   });
  r.meanDeltaE = sumE / static_cast<double>(pixels);
  r.maxDeltaE = static_cast<double>(maxE);
  return r;
}

} // namespace voxlab::core
