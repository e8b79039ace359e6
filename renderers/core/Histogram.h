#pragma once
// Value histogram of a scalar buffer, for the info panel and (later) the transfer-function editor.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace voxlab::core {

struct Histogram {
  double minValue = 0.0; // lower edge of bin 0
  double maxValue = 0.0; // upper edge of the last bin
  std::vector<std::uint64_t> counts;
  std::uint64_t nonFinite = 0; // NaN and +-Inf samples, which no bin holds

  double binWidth() const {
    return counts.empty() ? 0.0 : (maxValue - minValue) / static_cast<double>(counts.size());
  }
};

// Finite minimum and maximum of a buffer; {0, 0} when it holds no finite value.
template <typename T> void valueRange(const T* data, std::size_t n, double& lo, double& hi);

// Histogram with `bins` equal bins over [lo, hi]; values equal to hi fall in the last bin, values
// outside are clamped into the end bins. lo == hi puts everything in bin 0.
template <typename T>
Histogram computeHistogram(const T* data, std::size_t n, double lo, double hi, int bins);

} // namespace voxlab::core
