#include "core/Histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voxlab::core {

template <typename T> void valueRange(const T* data, std::size_t n, double& lo, double& hi) {
  double mn = std::numeric_limits<double>::infinity();
  double mx = -mn;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = static_cast<double>(data[i]);
    if (std::isfinite(v)) {
      mn = std::min(mn, v);
      mx = std::max(mx, v);
    }
  }
  if (mn > mx) {
    mn = mx = 0.0;
  }
  lo = mn;
  hi = mx;
}

template <typename T>
Histogram computeHistogram(const T* data, std::size_t n, double lo, double hi, int bins) {
  Histogram h;
  h.minValue = lo;
  h.maxValue = hi;
  h.counts.assign(static_cast<std::size_t>(std::max(bins, 1)), 0);
  const double width = hi - lo;
  const double scale = width > 0.0 ? static_cast<double>(h.counts.size()) / width : 0.0;
  const auto last = static_cast<long long>(h.counts.size()) - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = static_cast<double>(data[i]);
    if (!std::isfinite(v)) {
      ++h.nonFinite;
      continue;
    }
    const auto bin = static_cast<long long>(std::floor((v - lo) * scale));
    ++h.counts[static_cast<std::size_t>(std::clamp(bin, 0LL, last))];
  }
  return h;
}

#define VOXLAB_INSTANTIATE(T)                                                                     \
  template void valueRange<T>(const T*, std::size_t, double&, double&);                          \
  template Histogram computeHistogram<T>(const T*, std::size_t, double, double, int);
VOXLAB_INSTANTIATE(std::int8_t)
VOXLAB_INSTANTIATE(std::uint8_t)
VOXLAB_INSTANTIATE(std::int16_t)
VOXLAB_INSTANTIATE(std::uint16_t)
VOXLAB_INSTANTIATE(std::int32_t)
VOXLAB_INSTANTIATE(std::uint32_t)
VOXLAB_INSTANTIATE(float)
VOXLAB_INSTANTIATE(double)
#undef VOXLAB_INSTANTIATE

} // namespace voxlab::core
