#include "core/SamplerCeiling.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/BrickedVolume.h"
#include "core/kernels/Packet.h"

namespace voxlab::core {

// Dense oblique rays through a 128^3 int16 volume in the bricked layout, taken by the packet
// MIP kernel with no block tables: every sample is located and interpolated trilinearly and
// nothing is skipped, so the time per sample is the sampler's own cost on this core.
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
  kernels::KernelFrame frame;
  frame.volume.data = bricked.data();
  frame.volume.kind = ScalarKind::Int16;
  frame.volume.strideY = static_cast<std::int32_t>(bricked.strideY());
  frame.volume.strideZ = static_cast<std::int32_t>(bricked.strideZ());
  for (int a = 0; a < 3; ++a) {
    frame.volume.hi[a] = bricked.hi4()[a];
    frame.volume.last[a] = bricked.lastCell4()[a];
  }
  const int lanes = kernels::lanes(), width = std::min(lanes, 4);
  constexpr int steps = 2 * (n - 8);
  kernels::RayPacket packet;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  long long samples = 0;
  double elapsed = 0;
  do {
    for (int block = 0; block < 64; ++block) { // 64 packets of neighbouring rays, 4 x lanes/4 pixels each
      packet = kernels::RayPacket{};
      for (int l = 0; l < lanes; ++l) {
        packet.ox[l] = 2.0f + static_cast<float>(block % 8) * 14.0f + 0.5f * static_cast<float>(l % width);
        packet.oy[l] = 2.0f + static_cast<float>(block / 8) * 14.0f + 0.5f * static_cast<float>(l / width);
        packet.oz[l] = 1.0f;
        packet.dx[l] = 0.05f, packet.dy[l] = 0.03f, packet.dz[l] = 0.5f;
        packet.steps[l] = steps;
        packet.extreme[l] = -INFINITY;
      }
      kernels::projectionPacket(frame, packet, true);
      samples += static_cast<long long>(lanes) * steps;
    }
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < seconds);
  SamplerCeiling c;
  c.samples = samples;
  c.nsPerSample = 1e9 * elapsed / static_cast<double>(samples);
  c.target = kernels::targetName();
  return c;
}

} // namespace voxlab::core
