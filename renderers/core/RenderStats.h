#pragma once
// What one frame of the ray caster did, counted per ray and summed over threads: how many
// samples the rays stepped over, how many empty-space skipping jumped over without looking,
// how many were interpolated, how many contributed to the image, and how many rays stopped
// early because they were opaque. `voxlab render --stats`, the window's status bar and
// `voxlab bench speed` print it.
#include <cstdint>
#include <cstdio>
#include <string>

namespace voxlab::core {

struct RenderStats {
  std::uint64_t rays = 0;                 // rays that hit the volume
  std::uint64_t samplesStepped = 0;       // sample positions along those rays (nominal work)
  std::uint64_t samplesSkipped = 0;       // of those, jumped over by empty-space skipping
  std::uint64_t samplesInterpolated = 0;  // values reconstructed from the voxels
  std::uint64_t samplesContributing = 0;  // samples that changed the pixel
  std::uint64_t raysEndedEarly = 0;       // rays stopped by early termination

  RenderStats& operator+=(const RenderStats& o) {
    rays += o.rays;
    samplesStepped += o.samplesStepped;
    samplesSkipped += o.samplesSkipped;
    samplesInterpolated += o.samplesInterpolated;
    samplesContributing += o.samplesContributing;
    raysEndedEarly += o.raysEndedEarly;
    return *this;
  }

  // "60.24 M stepped, 34.21 M skipped by empty space, 7.39 M interpolated, 5.15 M
  // contributing; 60512 rays ended early" (the CLI's --stats and the status bar).
  std::string describe() const {
    auto m = [](std::uint64_t n) { return static_cast<double>(n) / 1e6; };
    char text[256];
    std::snprintf(text, sizeof text,
                  "%.2f M stepped, %.2f M skipped by empty space, %.2f M interpolated, %.2f M contributing; "
                  "%llu rays ended early",
                  m(samplesStepped), m(samplesSkipped), m(samplesInterpolated), m(samplesContributing),
                  static_cast<unsigned long long>(raysEndedEarly));
    return text;
  }
};

} // namespace voxlab::core
