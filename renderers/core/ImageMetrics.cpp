#include "core/ImageMetrics.h"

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

} // namespace voxlab::core
