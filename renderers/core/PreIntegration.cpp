#include "core/PreIntegration.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

namespace voxlab::core {

bool PreIntegrationTable::build(const TransferTable& t, double length, double unitDistance, bool opacityCorrection) {
  // What the table depends on, hashed (FNV-1a): rebuilding costs milliseconds, prepare() runs
  // every frame.
  std::uint64_t key = 1469598103934665603ull;
  auto mix = [&key](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) key = (key ^ b[i]) * 1099511628211ull;
  };
  const double exponent = opacityCorrection && unitDistance > 0.0 ? length / unitDistance : 1.0;
  const double range[2] = {t.lo(), t.hi()};
  mix(range, sizeof range);
  mix(&exponent, sizeof exponent);
  mix(t.entries().data(), t.entries().size() * sizeof(Rgba));
  if (key == key_ && !e_.empty()) return false;
  const auto start = std::chrono::steady_clock::now();
  key_ = key;
  lo_ = t.lo();
  hi_ = t.hi();
  scale_ = hi_ > lo_ ? static_cast<float>((kSize - 1) / (hi_ - lo_)) : 0.0f;
  e_.assign(static_cast<std::size_t>(kSize) * kSize, Rgba{});
  for (int j = 0; j < kSize; ++j) {
    for (int i = 0; i < kSize; ++i) {
      const double vf = value(i), vb = value(j);
      const int m = 1 + 2 * std::abs(i - j);
      const double sub = exponent / m;
      double T = 1.0, r = 0, g = 0, b = 0;
      for (int k = 0; k < m; ++k) { // front to back, the sub-step's midpoint value
        const double v = vf + (vb - vf) * ((k + 0.5) / m);
        const Rgba& c = t.lookup(static_cast<float>(v));
        const double a = c.a >= 1.0f ? 1.0 : 1.0 - std::pow(1.0 - std::max(0.0f, c.a), sub);
        r += T * a * c.r;
        g += T * a * c.g;
        b += T * a * c.b;
        T *= 1.0 - a;
      }
      e_[static_cast<std::size_t>(j) * kSize + i] = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b),
                                                     static_cast<float>(1.0 - T)};
    }
  }
  buildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ++builds_;
  return true;
}

} // namespace voxlab::core
