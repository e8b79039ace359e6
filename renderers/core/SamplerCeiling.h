#pragma once
// The machine's ceiling for our sampler, measured in the same run as a benchmark: dense rays
// through a generated 16-bit volume in the ray caster's bricked layout, one core, nothing but
// trilinear interpolation by the SIMD packet kernels (no classification, no compositing, no
// empty space). `voxlab bench speed` reports our frames' cost per sample as a share of it.
#include <string>

namespace voxlab::core {

struct SamplerCeiling {
  double nsPerSample = 0;   // one core, trilinear samples of the bricked int16 layout
  long long samples = 0;    // how many were timed
  std::string target;       // the SIMD target that ran (e.g. "AVX3", "AVX2", "scalar")
};

// Runs for about `seconds` (at least one pass).
SamplerCeiling measureSamplerCeiling(double seconds = 0.3);

} // namespace voxlab::core
