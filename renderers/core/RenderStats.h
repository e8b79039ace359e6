#pragma once
// What one frame of the ray caster did, counted per ray and summed over threads: how many
// samples the rays stepped over, how many empty-space skipping jumped over without looking,
// how many were interpolated, how many contributed to the image, and how many rays stopped
// early because they were opaque. `voxlab render --stats`, the window's status bar and
// `voxlab bench speed` print it.
#include <cstdint>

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
};

} // namespace voxlab::core
