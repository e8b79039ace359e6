#include "core/SamplerCeiling.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/BrickedVolume.h"

namespace voxlab::core {

SamplerCeiling measureSamplerCeiling(double seconds) {
  constexpr int n = 128;
  std::vector<std::int16_t> data(static_cast<std::size_t>(n) * n * n);
  for (int z = 0, i = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x, ++i) data[static_cast<std::size_t>(i)] = static_cast<std::int16_t>((x * 7 + y * 13 + z * 29) & 4095);
  VolumeView<std::int16_t> view;
  view.data = data.data();
  view.nx = view.ny = view.nz = n;
  BrickedVolume<std::int16_t> bricked;
  bricked.build(view);
  BrickedSampler<std::int16_t> s;
  s.b = &bricked;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  volatile float sink = 0;
  long long samples = 0;
  double elapsed = 0;
  do {
    float acc = 0;
    for (int ray = 0; ray < 256; ++ray) { // oblique rays across the volume
      const float ox = 0.5f + static_cast<float>(ray % 16) * 7.9f, oy = 0.5f + static_cast<float>(ray / 16) * 7.9f;
      for (int k = 0; k < 2 * (n - 2); ++k) {
        const float t = 0.5f * static_cast<float>(k);
        acc += s.value(s.locate(ox + 0.11f * t, oy + 0.07f * t, t));
      }
      samples += 2 * (n - 2);
    }
    sink = sink + acc;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  SamplerCeiling c;
  c.samples = samples;
  c.nsPerSample = 1e9 * elapsed / static_cast<double>(samples);
  c.target = "scalar";
  return c;
}

} // namespace voxlab::core
